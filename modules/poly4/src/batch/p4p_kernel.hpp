// Internal: the batch P4P kernels, one per instruction set (what they compute: core/p4p_tuples.hpp).
//
// Kept free of OpenCV headers on purpose: the per-instruction-set translation units include it, and
// an inline function they compiled with AVX-512 must never be the copy the linker keeps for others.
#ifndef OPENCV_POLY4_P4P_BATCH_KERNEL_HPP
#define OPENCV_POLY4_P4P_BATCH_KERNEL_HPP

#include "core/p4p_tuples.hpp"

namespace cv { namespace poly4 { namespace detail {

void p4pBatchKernelScalar(const P4PBatchKernelArgs& args);
void p4pBatchKernelSimd128(const P4PBatchKernelArgs& args);
void p4pBatchKernelAvx2(const P4PBatchKernelArgs& args);
void p4pBatchKernelAvx512(const P4PBatchKernelArgs& args);
void p4pBatchKernelAvx512x256(const P4PBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
