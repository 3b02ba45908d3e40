// Internal: E3Q3's elimination for many systems in case VIII, one kernel per instruction set: the
// identities (96-98) substituted twice, M(x) and det M(x) (solvers/e3q3/particular_solvers.impl.hpp's
// caseVIII, instantiated on the instruction set's lanes).
//
// Kept free of OpenCV headers on purpose, like batch/p4p_kernel.hpp.
#ifndef OPENCV_POLY4_E3Q3_BATCH_KERNEL_HPP
#define OPENCV_POLY4_E3Q3_BATCH_KERNEL_HPP

namespace cv { namespace poly4 { namespace detail {

//! doubles per system of `reduced`: the three rows L_i of the form y^2 + L_0 = z^2 + L_1 = yz + L_2 = 0,
//! each y (2 coefficients, ascending in x), z (2), 1 (3)
const int kE3Q3ReducedValues = 21;
//! doubles per system of `matrix`: M(x)'s 3 x 3 entries, 9 coefficients each
const int kE3Q3MatrixValues = 81;

struct E3Q3EliminationArgs
{
    const double* reduced;  //!< count x kE3Q3ReducedValues
    int count;
    double* matrix;         //!< count x kE3Q3MatrixValues
    double* det;            //!< count x 9: det M(x), ascending
};

void e3q3EliminationScalar(const E3Q3EliminationArgs& args);
void e3q3EliminationSimd128(const E3Q3EliminationArgs& args);
void e3q3EliminationAvx2(const E3Q3EliminationArgs& args);
void e3q3EliminationAvx512(const E3Q3EliminationArgs& args);
void e3q3EliminationAvx512x256(const E3Q3EliminationArgs& args);

}}}  // namespace cv::poly4::detail

#endif
