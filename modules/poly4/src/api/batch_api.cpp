// The public batch API: solveP4PBatch and p4pBatchPoses, their argument checks, and the split of
// large batches over cv::parallel_for_.
#include "precomp.hpp"
#include "api/batch_ranges.hpp"
#include "api/input_checks.hpp"
#include "dispatch/kernel_table.hpp"

#include <functional>

namespace cv { namespace poly4 {

namespace {

// A double, continuous, N x 12 view of a batch input of 4-tuples (converted from float when needed);
// errors name `func` and the argument `what`.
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




}  // namespace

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
    const Mat P = batchQuadsOf(objectQuads, func, "objectQuads"), L = batchQuadsOf(rayQuads, func, "rayQuads");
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
    // the valid solutions (a loop of its own, which the compiler vectorizes); the kernels mark a tuple
    // with NaN or Inf invalid: only when some solution is invalid are the tuples whose first solution
    // is looked at for the culprit
    const uchar* flags = ok.ptr<uchar>();
    int found = 0;
    for (int k = 0; k < n * S; k++)
        found += flags[k];
    if (found < n * S)
    {
        for (int t = 0; t < n; t++)
            if (!flags[t * S] && (!detail::allFinite(P.ptr<double>(t), 12) || !detail::allFinite(L.ptr<double>(t), 12)))
                CV_Error_(Error::StsBadArg, ("poly4::solveP4PBatch: NaN or Inf in 4-tuple %d", t));
    }
    if (valid.needed())
        ok.copyTo(valid);
    return found;
}


namespace {

// p4pBatchPoses' cameraPoints as N x 12S CV_64F, continuous (N x 4S 3-channel input reshaped, CV_32F
// converted); S is set to the solutions per tuple it holds
Mat batchCameraPointsOf(InputArray cameraPoints, int n, const char* func, int& S)
{
    Mat X0 = cameraPoints.getMat();
    if (X0.channels() > 1 && X0.isContinuous())  // N x 4S 3-channel, e.g. numpy (N, 4, 3)
        X0 = X0.reshape(1, X0.rows);
    if (!X0.empty() && (X0.depth() != CV_64F && X0.depth() != CV_32F))
        CV_Error_(Error::StsUnsupportedFormat, ("%s: cameraPoints must be CV_64F or CV_32F", func));
    if (X0.empty() ? n != 0 : (X0.rows != n || X0.channels() != 1 || X0.cols % 12 != 0 || X0.cols == 0))
        CV_Error_(Error::StsBadSize, ("%s: cameraPoints must be N x 12S, as solveP4PBatch gives it, for the N = %d "
                                      "object 4-tuples (got %d x %d with %d channels)",
                                      func, n, X0.rows, X0.cols, X0.channels()));
    S = X0.empty() ? 1 : X0.cols / 12;
    if (X0.depth() == CV_64F && X0.isContinuous())
        return X0;
    Mat X;
    if (!X0.empty())
        X0.convertTo(X, CV_64F);
    return X;
}

// the solved rows; all-zero camera points (solveP4PBatch's mark of an invalid solution) coincide, so
// runHornBatch already left them unsolved with a zero pose; any other unsolved row is checked for NaN
// or Inf
int countSolvedPoses(const Mat& P, const Mat& X, const Mat& solved, const char* func)
{
    const int S = solved.cols;
    int found = 0;
    for (int t = 0; t < solved.rows; t++)
        for (int s = 0; s < S; s++)
        {
            const double* x = X.ptr<double>(t) + 12 * s;
            const uchar ok = solved.at<uchar>(t, s);
            if (!ok && !std::all_of(x, x + 12, [](double v) { return v == 0; }) &&
                (!detail::allFinite(P.ptr<double>(t), 12) || !detail::allFinite(X.ptr<double>(t), 12 * S)))
                CV_Error_(Error::StsBadArg, ("%s: NaN or Inf in 4-tuple %d", func, t));
            found += ok;
        }
    return found;
}

}  // namespace

int p4pBatchPoses(InputArray objectQuads, InputArray cameraPoints, OutputArray poses, OutputArray valid)
{
    const char* func = "poly4::p4pBatchPoses";
    if (!poses.needed())
        CV_Error_(Error::StsNullPtr, ("%s: poses is a required output", func));
    const Mat P = batchQuadsOf(objectQuads, func, "objectQuads");
    const int n = P.rows;
    int S = 1;
    const Mat X = batchCameraPointsOf(cameraPoints, n, func, S);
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
    const int found = countSolvedPoses(P, X, solved, func);
    if (valid.needed())
        solved.copyTo(valid);
    return found;
}

}}  // namespace cv::poly4
