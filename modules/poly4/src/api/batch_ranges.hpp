// Internal: the split of a large batch over cv::parallel_for_, shared by the batch APIs.
#ifndef OPENCV_POLY4_API_BATCH_RANGES_HPP
#define OPENCV_POLY4_API_BATCH_RANGES_HPP

#include <opencv2/core.hpp>

#include <functional>

namespace cv { namespace poly4 { namespace detail {

//! the rows of one chunk
const int kBatchChunk = 1024;

/** Calls run(begin, end) on [0, n): in chunks of kBatchChunk rows over cv::parallel_for_ when n is over
4 kBatchChunk, in one call otherwise (the results do not depend on the split). */
inline void forEachBatchRange(int n, const std::function<void(int, int)>& run)
{
    if (n > 4 * kBatchChunk)
        parallel_for_(Range(0, (n + kBatchChunk - 1) / kBatchChunk),
                      [&](const Range& r) { run(r.start * kBatchChunk, std::min(n, r.end * kBatchChunk)); });
    else if (n > 0)
        run(0, n);
}

}}}  // namespace cv::poly4::detail

#endif
