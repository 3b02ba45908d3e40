// Internal: P3P on E3Q3 for many triples, one kernel per instruction set: every step of
// e3q3::solveP3P (solvers/e3q3/p3p.cpp) on the instruction set's lanes, triple by triple in the
// lanes for the quartic and its roots, candidate by candidate for the Newton polish and the triads.
// Rows that leave the common case (a ray or side that is zero or not finite, a quartic that vanishes or
// whose leading coefficient is small, a resolvent root at zero or unsettled) are left to the scalar
// solver.
//
// Kept free of OpenCV headers on purpose, like batch/p4p_kernel.hpp.
#ifndef OPENCV_POLY4_P3P_BATCH_KERNEL_HPP
#define OPENCV_POLY4_P3P_BATCH_KERNEL_HPP

namespace cv { namespace poly4 { namespace detail {

//! doubles per row of `poses`: up to 4 x (R row-major, t)
const int kP3PPoseValues = 48;

struct P3PBatchKernelArgs
{
    const double* objectTriples;  //!< count x 9: the three object points
    const double* rayTriples;     //!< count x 9: their rays (any non-zero length)
    int count;
    double* poses;                //!< count x kP3PPoseValues, zeros past the row's count
    int* counts;                  //!< count: the poses of each row, or -1 for a row left to the scalar solver
};

//! one row by e3q3::solveP3P (the reference, and the rows the vector kernels leave)
void p3pBatchScalarRow(const P3PBatchKernelArgs& args, int row);
//! every row by p3pBatchScalarRow
void p3pBatchKernelScalar(const P3PBatchKernelArgs& args);
void p3pBatchKernelSimd128(const P3PBatchKernelArgs& args);
void p3pBatchKernelAvx2(const P3PBatchKernelArgs& args);
void p3pBatchKernelAvx512(const P3PBatchKernelArgs& args);
void p3pBatchKernelAvx512x256(const P3PBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
