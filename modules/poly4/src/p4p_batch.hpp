// Internal: the batch core as the solvers call it (no cv::Mat), on the path chosen at run time.
#ifndef OPENCV_POLY4_P4P_BATCH_HPP
#define OPENCV_POLY4_P4P_BATCH_HPP

#include "p4p_batch_kernel.hpp"

namespace cv { namespace poly4 { namespace detail {

//! Runs the kernel of the current path (setP4PBatchPath) on one contiguous range, then sorts the
//! solutions of each tuple best first. Single-threaded; the caller splits large batches.
void runP4PBatch(const P4PBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
