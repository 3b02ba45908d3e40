// solveP4PBatch: argument checks, the choice of kernel at run time, parallel split, and the scalar
// reference kernel.
#include "precomp.hpp"
#include "p4p_batch.hpp"
#include "input_checks.hpp"

#include <atomic>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace cv { namespace poly4 {

namespace detail {

void p4pBatchKernelScalar(const P4PBatchKernelArgs& a)
{
    for (int t = 0; t < a.count; t++)
    {
        Vec3d P[4], L[4], u[4];
        for (int i = 0; i < 4; i++)
        {
            P[i] = Vec3d(a.objectQuads + 12 * t + 3 * i);
            L[i] = Vec3d(a.rayQuads + 12 * t + 3 * i);
        }
        double z[16][4], res[16];
        int count = 0;
        P4PInvariants inv;
        if (computeP4PInvariants(P, L, inv, a.minCosine))
            count = solveP4PDepths(inv, z, res, a.solutions, a.polishIterations);
        for (int i = 0; i < 4; i++)
            u[i] = L[i] * (1.0 / norm(L[i]));
        for (int s = 0; s < a.solutions; s++)
        {
            const int row = t * a.solutions + s;
            double* X = a.cameraPoints + 12 * row;
            bool ok = s < count && z[s][3] > 0;
            for (int i = 0; i < 3 && ok; i++)
                ok = z[s][i] / inv.cosines[i] > 0;
            const double scale = ok ? std::sqrt(inv.scale2) : 0.0;
            for (int i = 0; i < 4; i++)
            {
                const double along = !ok ? 0.0 : (i < 3 ? z[s][i] / inv.cosines[i] : z[s][3]);
                for (int k = 0; k < 3; k++)
                    X[3 * i + k] = ok ? u[i][k] * (along * scale) : 0.0;
            }
            a.residuals[row] = ok ? res[s] : HUGE_VAL;
            a.valid[row] = ok ? 1 : 0;
        }
    }
}

namespace {

const int kLastPath = P4P_BATCH_AVX512_256;

bool compiled(int path)
{
    switch (path)
    {
    case P4P_BATCH_SCALAR: return true;
#ifdef POLY4_HAVE_SIMD128
    case P4P_BATCH_SIMD128: return true;
#endif
#ifdef POLY4_HAVE_AVX2
    case P4P_BATCH_AVX2: return true;
#endif
#ifdef POLY4_HAVE_AVX512
    case P4P_BATCH_AVX512: return true;
    case P4P_BATCH_AVX512_256: return true;
#endif
    default: return false;
    }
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

int bestSupported()
{
    for (int p = P4P_BATCH_AVX512; p > P4P_BATCH_SCALAR; p--)
        if (compiled(p) && cpuHas(p))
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
        CV_Error_(Error::StsBadArg, ("POLY4_BATCH_PATH=%s: expected auto, scalar, simd128, avx2 or avx512", env));
    if (!isP4PBatchPathSupported(p))
        CV_Error_(Error::StsNotImplemented, ("POLY4_BATCH_PATH=%s: not supported by this CPU or build", env));
    return p;
}

// the path asked for: P4P_BATCH_AUTO, or one forced by setP4PBatchPath or POLY4_BATCH_PATH
std::atomic<int>& requestedPath()
{
    static std::atomic<int> path(initialPath());
    return path;
}

// AVX2 + FMA compiled in and supported by the CPU
bool avx2Available()
{
    static const bool avx2 = compiled(P4P_BATCH_AVX2) && cpuHas(P4P_BATCH_AVX2);
    return avx2;
}

// The path a batch of `count` tuples runs on. One 8-lane AVX-512 block costs more than one 4-lane
// block (on this machine 543 ns against 423 with AVX2, 377 with AVX-512 at 256 bits): under AUTO a
// batch of up to 4 tuples, solvePnP's case, takes the 4-lane AVX-512 build there.
int pathFor(int count)
{
    const int requested = requestedPath().load(std::memory_order_relaxed);
    if (requested != P4P_BATCH_AUTO)
        return requested;
    static const int best = bestSupported();
    return best == P4P_BATCH_AVX512 && count <= 4 ? P4P_BATCH_AVX512_256 : best;
}

}  // namespace

Mat batchQuadsOf(InputArray a, const char* func, const char* what)
{
    const Mat m = a.getMat();
    if (m.empty())
        return Mat(0, 12, CV_64F);
    const int depth = m.depth();
    if (depth != CV_64F && depth != CV_32F)
        CV_Error_(Error::StsUnsupportedFormat, ("%s: %s must be CV_64F or CV_32F", func, what));
    const size_t values = m.total() * m.channels();
    if (values % 12 != 0 || !(m.cols * m.channels() == 12 || m.cols * m.channels() == 3 || m.cols == 1 || m.rows == 1))
        CV_Error_(Error::StsBadSize, ("%s: %s must hold 12 numbers per 4-tuple (N x 12, N x 4 "
                                      "3-channel, or 4N points); got %d x %d with %d channels",
                                      func, what, m.rows, m.cols, m.channels()));
    Mat d;
    if (depth == CV_64F && m.isContinuous())
        d = m;
    else
        m.convertTo(d, CV_64F);
    return d.reshape(1, static_cast<int>(values / 12));
}

int batchPathFor(int count)
{
    return pathFor(count);
}

bool wideInstructionsAllowed()
{
    const int requested = requestedPath().load(std::memory_order_relaxed);
    return avx2Available() && requested != P4P_BATCH_SCALAR && requested != P4P_BATCH_SIMD128;
}

void forEachBatchRange(int n, const std::function<void(int, int)>& run)
{
    const int chunk = 1024;
    if (n > 4 * chunk)
        parallel_for_(Range(0, (n + chunk - 1) / chunk),
                      [&](const Range& r) { run(r.start * chunk, std::min(n, r.end * chunk)); });
    else if (n > 0)
        run(0, n);
}

void runP4PBatch(const P4PBatchKernelArgs& args)
{
    switch (batchPathFor(args.count))
    {
#ifdef POLY4_HAVE_AVX512
    case P4P_BATCH_AVX512: p4pBatchKernelAvx512(args); break;
    case P4P_BATCH_AVX512_256: p4pBatchKernelAvx512x256(args); break;
#endif
#ifdef POLY4_HAVE_AVX2
    case P4P_BATCH_AVX2: p4pBatchKernelAvx2(args); break;
#endif
#ifdef POLY4_HAVE_SIMD128
    case P4P_BATCH_SIMD128: p4pBatchKernelSimd128(args); break;
#endif
    default: p4pBatchKernelScalar(args); break;
    }
    if (args.solutions > 1)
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
    if (path == P4P_BATCH_AUTO)
        return true;
    return detail::compiled(path) && detail::cpuHas(path);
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

int solveP4PBatch(InputArray objectQuads, InputArray rayQuads, OutputArray cameraPoints, OutputArray residuals,
                  OutputArray valid, int solutionsPerTuple, int polishIterations, double minCosine)
{
    if (!cameraPoints.needed() || !residuals.needed())
        CV_Error(Error::StsNullPtr, "poly4::solveP4PBatch: cameraPoints and residuals are required outputs");
    if (solutionsPerTuple < 1 || solutionsPerTuple > 16)
        CV_Error_(Error::StsOutOfRange, ("poly4::solveP4PBatch: solutionsPerTuple must be in 1..16, got %d", solutionsPerTuple));
    if (polishIterations < 0 || polishIterations > 100)
        CV_Error_(Error::StsOutOfRange, ("poly4::solveP4PBatch: polishIterations must be in 0..100, got %d", polishIterations));
    if (!(minCosine >= 0 && minCosine < 1))
        CV_Error(Error::StsOutOfRange, "poly4::solveP4PBatch: minCosine must be in [0, 1)");
    const char* func = "poly4::solveP4PBatch";
    const Mat P = detail::batchQuadsOf(objectQuads, func, "objectQuads"), L = detail::batchQuadsOf(rayQuads, func, "rayQuads");
    if (P.rows != L.rows)
        CV_Error_(Error::StsUnmatchedSizes, ("poly4::solveP4PBatch: %d object 4-tuples but %d ray 4-tuples", P.rows, L.rows));
    const int n = P.rows, S = solutionsPerTuple;
    cameraPoints.create(n, 12 * S, CV_64F);
    residuals.create(n, S, CV_64F);
    Mat X = cameraPoints.getMat(), E = residuals.getMat(), ok(n, S, CV_8U);
    if (!X.isContinuous() || !E.isContinuous())
        CV_Error(Error::StsBadArg, "poly4::solveP4PBatch: preallocated cameraPoints and residuals must be continuous");
    auto run = [&](int begin, int end) {
        detail::P4PBatchKernelArgs a;
        a.objectQuads = P.ptr<double>(begin);
        a.rayQuads = L.ptr<double>(begin);
        a.count = end - begin;
        a.solutions = S;
        a.polishIterations = polishIterations;
        a.minCosine = minCosine;
        a.cameraPoints = X.ptr<double>(begin);
        a.residuals = E.ptr<double>(begin);
        a.valid = ok.ptr<uchar>(begin);
        detail::runP4PBatch(a);
    };
    detail::forEachBatchRange(n, run);
    // the kernels mark a tuple with NaN or Inf invalid; only then look for the culprit
    const uchar* flags = ok.ptr<uchar>();
    int found = 0;
    for (int t = 0; t < n; t++)
    {
        if (!flags[t * S] && (!detail::allFinite(P.ptr<double>(t), 12) || !detail::allFinite(L.ptr<double>(t), 12)))
            CV_Error_(Error::StsBadArg, ("poly4::solveP4PBatch: NaN or Inf in 4-tuple %d", t));
        for (int s = 0; s < S; s++)
            found += flags[t * S + s];
    }
    if (valid.needed())
        ok.copyTo(valid);
    return found;
}

}}  // namespace cv::poly4
