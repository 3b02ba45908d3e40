// Internal: the real roots of a polynomial of degree up to 8, isolated between the critical points.
#ifndef OPENCV_POLY4_SOLVERS_STURM_ROOTS_HPP
#define OPENCV_POLY4_SOLVERS_STURM_ROOTS_HPP

#include <cmath>

namespace cv { namespace poly4 { namespace detail {

const int kMaxRootsDegree = 8;

/** The distinct real roots of c[0] + c[1] x + ... + c[degree] x^degree in (from, to), ascending.

The unknown is first scaled by a power of two to roots of geometric mean near 1; leading
coefficients below 1e-14 of the largest are then dropped (a root beyond about 1e14 times the others
is lost). The roots are isolated by bisection on the sign changes of the Sturm sequence (the appendix
of E3Q3 names the method), within Fujiwara's bound. An isolated root is found by Newton
steps kept inside its bracket (bisection where a step leaves it, or creeps). A multiple root is
returned once. Returns their number (0..degree). */
int realPolynomialRoots(const double* c, int degree, double* roots, double from = -HUGE_VAL, double to = HUGE_VAL);

}}}  // namespace cv::poly4::detail

#endif
