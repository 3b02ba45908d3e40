// The table of instruction-set builds, the choice of its row at run time, and the public functions
// that force or report that choice.
#include "precomp.hpp"
#include "dispatch/kernel_table.hpp"
#include "refine/refine_tiny.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace cv { namespace poly4 {

namespace detail {

namespace {

// Every build compiled in, one row per path. A path missing here is not compiled for this target.
const InstructionSetKernels kTable[] = {
    {P4P_BATCH_SCALAR, p4pBatchKernelScalar, nullptr, refineTinyBaseline, msacKernelScalar, e3q3EliminationScalar, p3pBatchKernelScalar},
#ifdef POLY4_HAVE_SIMD128
    {P4P_BATCH_SIMD128, p4pBatchKernelSimd128, hornBatchKernelSimd128, refineTinyBaseline, msacKernelSimd128,
     e3q3EliminationSimd128, p3pBatchKernelSimd128},
#endif
#ifdef POLY4_HAVE_AVX2
    {P4P_BATCH_AVX2, p4pBatchKernelAvx2, hornBatchKernelAvx2, refineTinyAvx2, msacKernelAvx2, e3q3EliminationAvx2, p3pBatchKernelAvx2},
#endif
#ifdef POLY4_HAVE_AVX512
    {P4P_BATCH_AVX512, p4pBatchKernelAvx512, hornBatchKernelAvx512, refineTinyAvx2, msacKernelAvx512,
     e3q3EliminationAvx512, p3pBatchKernelAvx512},
    {P4P_BATCH_AVX512_256, p4pBatchKernelAvx512x256, hornBatchKernelAvx512x256, refineTinyAvx2, msacKernelAvx512x256,
     e3q3EliminationAvx512x256, p3pBatchKernelAvx512x256},
#endif
};

const int kLastPath = P4P_BATCH_AVX512_256;

const InstructionSetKernels* rowOf(int path)
{
    for (const InstructionSetKernels& row : kTable)
        if (row.path == path)
            return &row;
    return nullptr;
}

bool cpuHas(int path)
{
    switch (path)
    {
    case P4P_BATCH_SCALAR: return true;
#if defined(__x86_64__) || defined(_M_X64)
    case P4P_BATCH_SIMD128: return checkHardwareSupport(CV_CPU_SSE2);
#else
    case P4P_BATCH_SIMD128: return true;  // the baseline of the target (NEON on AArch64)
#endif
    case P4P_BATCH_AVX2: return checkHardwareSupport(CV_CPU_AVX2) && checkHardwareSupport(CV_CPU_FMA3);
    case P4P_BATCH_AVX512:
    case P4P_BATCH_AVX512_256: return checkHardwareSupport(CV_CPU_AVX512_SKX);
    default: return false;
    }
}

bool supported(int path)
{
    return rowOf(path) != nullptr && cpuHas(path);
}

// the widest supported path: AVX-512 (8 lanes) over AVX2 over SIMD128 over scalar
int widestSupported()
{
    for (int p : {P4P_BATCH_AVX512, P4P_BATCH_AVX2, P4P_BATCH_SIMD128})
        if (supported(p))
            return p;
    return P4P_BATCH_SCALAR;
}

int pathFromName(const char* name)
{
    for (int p = P4P_BATCH_AUTO; p <= kLastPath; p++)
        if (std::strcmp(name, p4pBatchPathName(p)) == 0)
            return p;
    return -1;
}

// POLY4_BATCH_PATH, read once: P4P_BATCH_AUTO when unset
int initialPath()
{
    const char* env = std::getenv("POLY4_BATCH_PATH");
    if (!env || !*env)
        return P4P_BATCH_AUTO;
    const int p = pathFromName(env);
    if (p < 0)
        CV_Error_(Error::StsBadArg,
                  ("POLY4_BATCH_PATH=%s: expected auto, scalar, simd128, avx2, avx512 or avx512_256", env));
    if (!supported(p))
        CV_Error_(Error::StsNotImplemented, ("POLY4_BATCH_PATH=%s: not supported by this CPU or build", env));
    return p;
}

// the path asked for: P4P_BATCH_AUTO, or one forced by setP4PBatchPath or POLY4_BATCH_PATH
std::atomic<int>& requestedPath()
{
    static std::atomic<int> path(initialPath());
    return path;
}

// The path a batch of `count` rows runs on. One 8-lane AVX-512 block costs more than one 4-lane
// block (doc/benchmarks_archive.md): under AUTO a batch of up to 4 rows, solvePnP's case, takes the 4-lane
// AVX-512 build there.
int pathFor(int count)
{
    const int requested = requestedPath().load(std::memory_order_relaxed);
    if (requested != P4P_BATCH_AUTO)
        return requested;
    static const int widest = widestSupported();
    return widest == P4P_BATCH_AVX512 && count <= 4 ? P4P_BATCH_AVX512_256 : widest;
}

}  // namespace

const InstructionSetKernels& kernelsFor(int count)
{
    return *rowOf(pathFor(count));  // (every path pathFor returns is supported, so it has a row)
}

void runP4PBatch(const P4PBatchKernelArgs& args)
{
    kernelsFor(args.count).p4p(args);
    if (args.solutions == 1)
        return;
    for (int t = 0; t < args.count; t++)
    {
        // best first by the polished residual (invalid ones are +inf, so last)
        const int S = args.solutions, base = t * S;
        for (int p = 1; p < S; p++)
            for (int q = p; q > 0 && args.residuals[base + q] < args.residuals[base + q - 1]; q--)
            {
                std::swap(args.residuals[base + q], args.residuals[base + q - 1]);
                std::swap(args.valid[base + q], args.valid[base + q - 1]);
                std::swap_ranges(args.cameraPoints + 12 * (base + q), args.cameraPoints + 12 * (base + q + 1),
                                 args.cameraPoints + 12 * (base + q - 1));
            }
    }
}

void runHornBatch(const HornBatchKernelArgs& args)
{
    const HornBatchKernel kernel = kernelsFor(args.count).horn;
    if (kernel)
        kernel(args);
    for (int row = 0; row < args.count; row++)
        if (!kernel || !args.solved[row])
            hornBatchScalarRow(args, row);
}

void runE3Q3Elimination(const E3Q3EliminationArgs& args)
{
    kernelsFor(args.count).e3q3(args);
}

void runP3PBatch(const P3PBatchKernelArgs& args)
{
    kernelsFor(args.count).p3p(args);
    for (int row = 0; row < args.count; row++)
        if (args.counts[row] < 0)
            p3pBatchScalarRow(args, row);
}

}  // namespace detail

const char* p4pBatchPathName(int path)
{
    switch (path)
    {
    case P4P_BATCH_AUTO: return "auto";
    case P4P_BATCH_SCALAR: return "scalar";
    case P4P_BATCH_SIMD128: return "simd128";
    case P4P_BATCH_AVX2: return "avx2";
    case P4P_BATCH_AVX512: return "avx512";
    case P4P_BATCH_AVX512_256: return "avx512_256";
    default: return "unknown";
    }
}

bool isP4PBatchPathSupported(int path)
{
    return path == P4P_BATCH_AUTO || detail::supported(path);
}

void setP4PBatchPath(int path)
{
    if (path < P4P_BATCH_AUTO || path > detail::kLastPath)
        CV_Error_(Error::StsOutOfRange, ("poly4::setP4PBatchPath: unknown path %d", path));
    if (!isP4PBatchPathSupported(path))
        CV_Error_(Error::StsNotImplemented,
                  ("poly4::setP4PBatchPath: path %s is not supported by this CPU or build", p4pBatchPathName(path)));
    detail::requestedPath() = path;
}

int getP4PBatchPath(int batchSize)
{
    if (batchSize < 0)
        CV_Error_(Error::StsOutOfRange, ("poly4::getP4PBatchPath: batchSize must be >= 0 (got %d)", batchSize));
    return detail::pathFor(batchSize);
}

int getRequestedP4PBatchPath()
{
    return detail::requestedPath();
}

}}  // namespace cv::poly4
