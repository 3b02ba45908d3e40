// Internal: the three quadrics at a point, Newton's method on them, and the residual a solution is
// accepted by.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_NEWTON_POLISH_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_NEWTON_POLISH_HPP

#include "solvers/e3q3/canonical_form.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

/** The largest |q_i(s)| relative to the size of its terms at s, sum_k |c_ik m_k(s)|: about 1e-16 at a
solution computed in double precision, whatever the scale of s or of the coefficients. */
double relativeResidual(const Quadrics& q, const double s[3]);

//! Newton steps on the three quadrics from s, while they lower the residual (at most `steps`)
void newtonPolish(const Quadrics& q, double s[3], int steps = 4);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
