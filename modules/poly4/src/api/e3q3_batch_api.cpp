// solve3Q3Batch and solveP3PBatch: the batch API of E3Q3 and its argument checks (batches split as
// solveP4PBatch's, api/batch_ranges.hpp).
#include "precomp.hpp"
#include "api/batch_ranges.hpp"
#include "dispatch/e3q3_batch.hpp"

#include <functional>

namespace cv { namespace poly4 {

namespace {

// a continuous CV_64F view with `width` numbers per row (any layout with N * width values, CV_64F or
// CV_32F); NaN or Inf named by its row
Mat rowsOf(InputArray a, int width, const char* func, const char* what)
{
    const Mat m = a.getMat();
    if (m.empty())
        return Mat(0, width, CV_64F);
    if (m.depth() != CV_64F && m.depth() != CV_32F)
        CV_Error_(Error::StsUnsupportedFormat, ("%s: %s must be CV_64F or CV_32F", func, what));
    const size_t values = m.total() * m.channels();
    if (values % width != 0)
        CV_Error_(Error::StsBadSize, ("%s: %s must hold %d numbers per row; got %d x %d with %d channels", func, what,
                                      width, m.rows, m.cols, m.channels()));
    Mat d;
    if (m.depth() == CV_64F && m.isContinuous())
        d = m;
    else
        m.convertTo(d, CV_64F);
    d = d.reshape(1, static_cast<int>(values / width));
    for (int r = 0; r < d.rows; r++)
        for (int k = 0; k < width; k++)
            if (!std::isfinite(d.at<double>(r, k)))
                CV_Error_(Error::StsBadArg, ("%s: NaN or Inf in row %d of %s", func, r, what));
    return d;
}

// the outputs, continuous CV_64F N x width and CV_32S N x 1
void createOutputs(OutputArray values, OutputArray counts, int n, int width, const char* func, Mat& V, Mat& C)
{
    if (!values.needed() || !counts.needed())
        CV_Error_(Error::StsNullPtr, ("%s: both outputs are required", func));
    values.create(n, width, CV_64F);
    counts.create(n, 1, CV_32S);
    V = values.getMat();
    C = counts.getMat();
    if (!V.isContinuous() || !C.isContinuous())
        CV_Error_(Error::StsBadArg, ("%s: preallocated outputs must be continuous", func));
}

}  // namespace

int solve3Q3Batch(InputArray coefficients, OutputArray solutions, OutputArray counts)
{
    const char* func = "poly4::solve3Q3Batch";
    const Mat c = rowsOf(coefficients, 30, func, "coefficients");
    const int n = c.rows;
    Mat S, C;
    createOutputs(solutions, counts, n, 24, func, S, C);
    std::vector<int> totals(n / detail::kBatchChunk + 1, 0);
    detail::forEachBatchRange(n, [&](int begin, int end) {
        totals[begin / detail::kBatchChunk] =
            detail::solve3Q3Rows(c.ptr<double>(begin), end - begin, S.ptr<double>(begin), C.ptr<int>(begin));
    });
    int total = 0;
    for (int t : totals)
        total += t;
    return total;
}

int solveP3PBatch(InputArray objectTriples, InputArray rayTriples, OutputArray poses, OutputArray counts)
{
    const char* func = "poly4::solveP3PBatch";
    const Mat X = rowsOf(objectTriples, 9, func, "objectTriples"), L = rowsOf(rayTriples, 9, func, "rayTriples");
    if (X.rows != L.rows)
        CV_Error_(Error::StsUnmatchedSizes, ("%s: %d object triples but %d ray triples", func, X.rows, L.rows));
    const int n = X.rows;
    Mat T, C;
    createOutputs(poses, counts, n, 48, func, T, C);
    std::vector<int> totals(n / detail::kBatchChunk + 1, 0);
    detail::forEachBatchRange(n, [&](int begin, int end) {
        totals[begin / detail::kBatchChunk] = detail::solveP3PRows(X.ptr<double>(begin), L.ptr<double>(begin), end - begin,
                                                    T.ptr<double>(begin), C.ptr<int>(begin));
    });
    int total = 0;
    for (int t : totals)
        total += t;
    return total;
}

int solveP4PfBatch(InputArray objectQuads, InputArray imageQuads, OutputArray poses, OutputArray counts)
{
    const char* func = "poly4::solveP4PfBatch";
    const Mat X = rowsOf(objectQuads, 12, func, "objectQuads"), u = rowsOf(imageQuads, 8, func, "imageQuads");
    if (X.rows != u.rows)
        CV_Error_(Error::StsUnmatchedSizes, ("%s: %d object quads but %d image quads", func, X.rows, u.rows));
    const int n = X.rows;
    Mat T, C;
    createOutputs(poses, counts, n, 104, func, T, C);
    std::vector<int> totals(n / detail::kBatchChunk + 1, 0);
    detail::forEachBatchRange(n, [&](int begin, int end) {
        totals[begin / detail::kBatchChunk] = detail::solveP4PfRows(X.ptr<double>(begin), u.ptr<double>(begin),
                                                                    end - begin, T.ptr<double>(begin), C.ptr<int>(begin));
    });
    int total = 0;
    for (int t : totals)
        total += t;
    return total;
}

}}  // namespace cv::poly4
