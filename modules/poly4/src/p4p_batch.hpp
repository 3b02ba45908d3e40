// Internal: the batch kernels as the solvers call them, on the path chosen at run time, and the input
// helpers of the batch API.
#ifndef OPENCV_POLY4_P4P_BATCH_HPP
#define OPENCV_POLY4_P4P_BATCH_HPP

#include <opencv2/core.hpp>

#include <functional>

#include "horn_batch_kernel.hpp"
#include "p4p_batch_kernel.hpp"

namespace cv { namespace poly4 { namespace detail {

//! Runs the kernel of the current path (setP4PBatchPath) on one contiguous range, then sorts the
//! solutions of each tuple best first. Single-threaded; the caller splits large batches.
void runP4PBatch(const P4PBatchKernelArgs& args);

//! Horn's poses of a range on the current path; rows the kernel leaves unsolved go to the scalar
//! absoluteOrientationHorn (a row it cannot solve either, or whose object or camera points coincide,
//! gets zeros and solved = 0). Single-threaded.
void runHornBatch(const HornBatchKernelArgs& args);

//! The path of the batch kernels for a batch of `count` rows (see setP4PBatchPath).
int batchPathFor(int count);

//! Whether the refinement may run its AVX2 + FMA build: the build has it, the CPU supports it, and
//! the batch path is not forced to scalar or SIMD128 (setP4PBatchPath forces the whole solver).
bool wideInstructionsAllowed();

//! A double, continuous, N x 12 view of a batch input of 4-tuples (converted from float when needed);
//! errors name `func` and the argument `what`.
Mat batchQuadsOf(InputArray a, const char* func, const char* what);

//! Calls run(begin, end) on [0, n): in chunks of 1024 tuples over cv::parallel_for_ when n is over
//! 4096, in one call otherwise (the split of the batch API; results do not depend on it).
void forEachBatchRange(int n, const std::function<void(int, int)>& run);

}}}  // namespace cv::poly4::detail

#endif
