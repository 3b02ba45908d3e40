// p4pBatchPoses: Horn's poses of many depth solutions at once, on the kernel of the path chosen at
// run time (horn_batch_kernel.simd.hpp), with the scalar absoluteOrientationHorn for what the closed
// form leaves and as the P4P_BATCH_SCALAR path.
#include "precomp.hpp"
#include "absolute_orientation.hpp"
#include "input_checks.hpp"
#include "p4p_batch.hpp"

namespace cv { namespace poly4 {

namespace detail {

namespace {

// whether the four points of a row (12 doubles) all coincide, up to rounding: then no rotation fits
bool coincident(const double* q)
{
    double c[3] = {0, 0, 0}, size = 0, spread = 0;
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
        {
            c[k] += 0.25 * q[3 * i + k];
            size += q[3 * i + k] * q[3 * i + k];
        }
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            spread += (q[3 * i + k] - c[k]) * (q[3 * i + k] - c[k]);
    return !(spread > 1e-24 * size);
}

void hornBatchScalar(const HornBatchKernelArgs& a, int row)
{
    const double* Pr = a.objectQuads + 12 * (row / a.solutions);
    const double* Xr = a.cameraPoints + 12 * row;
    Matx33d R;
    Vec3d t;
    double* pose = a.poses + 12 * row;
    const bool ok = !coincident(Pr) && !coincident(Xr) &&
                    absoluteOrientationHorn(reinterpret_cast<const Vec3d*>(Pr), reinterpret_cast<const Vec3d*>(Xr), 4, R, t);
    for (int k = 0; k < 9; k++)
        pose[k] = ok ? R.val[k] : 0.0;
    for (int k = 0; k < 3; k++)
        pose[9 + k] = ok ? t[k] : 0.0;
    a.solved[row] = ok ? 1 : 0;
}

}  // namespace

void runHornBatch(const HornBatchKernelArgs& args)
{
    bool simd = true;
    switch (batchPathFor(args.count))
    {
#ifdef POLY4_HAVE_AVX512
    case P4P_BATCH_AVX512: hornBatchKernelAvx512(args); break;
    case P4P_BATCH_AVX512_256: hornBatchKernelAvx512x256(args); break;
#endif
#ifdef POLY4_HAVE_AVX2
    case P4P_BATCH_AVX2: hornBatchKernelAvx2(args); break;
#endif
#ifdef POLY4_HAVE_SIMD128
    case P4P_BATCH_SIMD128: hornBatchKernelSimd128(args); break;
#endif
    default: simd = false; break;
    }
    for (int row = 0; row < args.count; row++)
        if (!simd || !args.solved[row])
            hornBatchScalar(args, row);
}

}  // namespace detail

int p4pBatchPoses(InputArray objectQuads, InputArray cameraPoints, OutputArray poses, OutputArray valid)
{
    const char* func = "poly4::p4pBatchPoses";
    if (!poses.needed())
        CV_Error_(Error::StsNullPtr, ("%s: poses is a required output", func));
    const Mat P = detail::batchQuadsOf(objectQuads, func, "objectQuads");
    Mat X0 = cameraPoints.getMat();
    if (X0.channels() > 1 && X0.isContinuous())  // N x 4S 3-channel, e.g. numpy (N, 4, 3)
        X0 = X0.reshape(1, X0.rows);
    if (!X0.empty() && (X0.depth() != CV_64F && X0.depth() != CV_32F))
        CV_Error_(Error::StsUnsupportedFormat, ("%s: cameraPoints must be CV_64F or CV_32F", func));
    const int n = P.rows;
    if (X0.empty() ? n != 0 : (X0.rows != n || X0.channels() != 1 || X0.cols % 12 != 0 || X0.cols == 0))
        CV_Error_(Error::StsBadSize, ("%s: cameraPoints must be N x 12S, as solveP4PBatch gives it, for the N = %d "
                                      "object 4-tuples (got %d x %d with %d channels)",
                                      func, n, X0.rows, X0.cols, X0.channels()));
    const int S = X0.empty() ? 1 : X0.cols / 12;
    Mat X;
    if (X0.depth() == CV_64F && X0.isContinuous())
        X = X0;
    else if (!X0.empty())
        X0.convertTo(X, CV_64F);
    poses.create(n, 12 * S, CV_64F);
    Mat T = poses.getMat();
    if (!T.isContinuous())
        CV_Error_(Error::StsBadArg, ("%s: a preallocated poses must be continuous", func));
    Mat solved(n, S, CV_8U);
    auto run = [&](int begin, int end) {  // rows of tuples [begin, end)
        detail::HornBatchKernelArgs a;
        a.objectQuads = P.ptr<double>(begin);
        a.cameraPoints = X.ptr<double>(begin);
        a.count = (end - begin) * S;
        a.solutions = S;
        a.poses = T.ptr<double>(begin);
        a.solved = solved.ptr<uchar>(begin);
        detail::runHornBatch(a);
    };
    detail::forEachBatchRange(n, run);
    // all-zero camera points (solveP4PBatch's mark of an invalid solution) coincide, so runHornBatch
    // already left them unsolved with a zero pose; any other unsolved row is checked for NaN or Inf
    int found = 0;
    for (int t = 0; t < n; t++)
        for (int s = 0; s < S; s++)
        {
            const double* x = X.ptr<double>(t) + 12 * s;
            const uchar ok = solved.at<uchar>(t, s);
            if (!ok && !std::all_of(x, x + 12, [](double v) { return v == 0; }) &&
                (!detail::allFinite(P.ptr<double>(t), 12) || !detail::allFinite(X.ptr<double>(t), 12 * S)))
                CV_Error_(Error::StsBadArg, ("%s: NaN or Inf in 4-tuple %d", func, t));
            found += ok;
        }
    if (valid.needed())
        solved.copyTo(valid);
    return found;
}

}}  // namespace cv::poly4
