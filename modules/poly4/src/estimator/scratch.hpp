// Internal: the working vectors of one solver call, drawn from a stack arena of the call (the heap
// only once that is used up), so that a 4-point call allocates almost nothing.
#ifndef OPENCV_POLY4_ESTIMATOR_SCRATCH_HPP
#define OPENCV_POLY4_ESTIMATOR_SCRATCH_HPP

#include <memory_resource>
#include <vector>

namespace cv { namespace poly4 { namespace detail {

template <typename T>
using Scratch = std::pmr::vector<T>;

}}}  // namespace cv::poly4::detail

#endif
