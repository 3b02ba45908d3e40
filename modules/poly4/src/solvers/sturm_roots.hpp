// Internal: the real roots of a polynomial of degree up to 8, isolated between the critical points.
#ifndef OPENCV_POLY4_SOLVERS_STURM_ROOTS_HPP
#define OPENCV_POLY4_SOLVERS_STURM_ROOTS_HPP

#include <cmath>

namespace cv { namespace poly4 { namespace detail {

const int kMaxRootsDegree = 8;

/** The distinct real roots of c[0] + c[1] x + ... + c[degree] x^degree in (from, to), ascending. The unknown is first
scaled by a power of two to roots of geometric mean near 1; leading coefficients below 1e-14 of the
largest are then dropped (a root beyond about 1e14 times the others is lost).

The roots of the derivative split the line into intervals on which p is monotone, so each holds at
most one root, and holds one exactly when p changes sign over it; the derivative's roots come the same
way from its own derivative, down to a linear polynomial. Split again at the roots of p'', each
interval also has one convexity, and Newton's method from the end where p and p'' share a sign
(Fourier's condition) converges to its root without overshooting (kept inside the bracket). The outermost intervals end at Fujiwara's bound.
Like Sturm sequences, which the appendix of E3Q3 names, this isolates every simple root with certainty
as far as the signs of p are computed correctly; unlike them it needs no bisection to separate close
roots. A double root, where p touches zero without changing sign, is found where |p| there is below
rounding. Returns their number (0..degree). */
int realPolynomialRoots(const double* c, int degree, double* roots, double from = -HUGE_VAL, double to = HUGE_VAL);

//! the same in extended precision (where clustered roots need more digits than double's)
int realPolynomialRoots(const long double* c, int degree, long double* roots, long double from, long double to);

}}}  // namespace cv::poly4::detail

#endif
