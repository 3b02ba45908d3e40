// Internal: the complete solver in its two halves, for the batch (dispatch/e3q3_batch.cpp), which
// builds M(x) of case VIII rows in SIMD between them.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_SOLVE3Q3_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_SOLVE3Q3_HPP

#include "solvers/e3q3/canonical_form.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

//! a system scaled and in canonical form
struct PreparedSystem
{
    Quadrics q;
    ReducedSystem<double> form;
    bool swapped = false;
    double weakest = 1;
};

//! every solution of the scaled quadrics (e3q3::solve after the scaling); at most kMaxSolutions
int solveQuadrics(const Quadrics& q, double* solutions);

//! steps 1 and 2 (the scale, the canonical form); false for a zero or non-finite quadric
bool prepareSystem(const double coefficients[30], PreparedSystem& p);

//! steps 4 to 6 from M(x) of p's form (built by buildHiddenMatrix, or a batch kernel for case VIII)
int finishSystem(const PreparedSystem& p, const HiddenMatrix<double>& m, double* solutions);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
