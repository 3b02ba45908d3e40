// Internal: Horn's absolute orientation for many 4-point pairs, one kernel per instruction set.
//
// Kept free of OpenCV headers on purpose, like batch/p4p_kernel.hpp (the per-instruction-set
// translation units include it).
#ifndef OPENCV_POLY4_HORN_BATCH_KERNEL_HPP
#define OPENCV_POLY4_HORN_BATCH_KERNEL_HPP

namespace cv { namespace poly4 { namespace detail {

/** Row r pairs the object 4-tuple objectQuads[r / solutions] with the camera points cameraPoints[r]
(12 doubles each); poses[r] gets R (row-major) and t of R P + t ~ X (absoluteOrientationHorn's
result), solved[r] 1 where the kernel's closed form applies. A row with solved = 0 (an ill-conditioned
adjugate, non-finite values, or four coincident points) is left to the caller: runHornBatch hands it
to the scalar absoluteOrientationHorn, which has an iterative fallback. */
struct HornBatchKernelArgs
{
    const double* objectQuads;   //!< (count / solutions, rounded up) x 12
    const double* cameraPoints;  //!< count x 12
    int count;
    int solutions;               //!< rows per object 4-tuple
    double* poses;               //!< count x 12
    unsigned char* solved;       //!< count
};

//! The scalar reference of one row (absoluteOrientationHorn); it also takes the rows a vector kernel
//! leaves unsolved.
void hornBatchScalarRow(const HornBatchKernelArgs& args, int row);
void hornBatchKernelSimd128(const HornBatchKernelArgs& args);
void hornBatchKernelAvx2(const HornBatchKernelArgs& args);
void hornBatchKernelAvx512(const HornBatchKernelArgs& args);
void hornBatchKernelAvx512x256(const HornBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
