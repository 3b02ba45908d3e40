// Internal: A.2's remedy for solutions of multiplicity: a linear change of the unknowns.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_VARIABLE_CHANGE_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_VARIABLE_CHANGE_HPP

#include "solvers/e3q3/canonical_form.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

//! the changes tried in turn: [x y z]^T = T [x' y' z']^T, T row-major
const int kVariableChanges = 3;
extern const double kVariableChange[kVariableChanges][9];

//! the quadrics in the new unknowns: q'(v) = q(T v), each rescaled to a largest coefficient of 1
Quadrics changedVariables(const Quadrics& q, const double T[9]);

//! u = T v
void applyChange(const double T[9], const double v[3], double u[3]);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
