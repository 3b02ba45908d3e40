// Internal: real roots of low-degree polynomials in closed form, polished by Newton's method.
#ifndef OPENCV_POLY4_SOLVERS_POLYNOMIAL_ROOTS_HPP
#define OPENCV_POLY4_SOLVERS_POLYNOMIAL_ROOTS_HPP

namespace cv { namespace poly4 { namespace detail {

//! realQuarticRoots' default for nearlyReal, and the Newton steps it (and largestCubicRoot) polishes with
const double kQuarticNearlyReal = 1e-10;
const int kRootPolishSteps = 3;

/** The real roots of c[0] x^4 + c[1] x^3 + c[2] x^2 + c[3] x + c[4] (c[0] != 0), by Ferrari's
method: the depressed quartic, a positive root of its resolvent cubic, two quadratics. A quadratic
whose discriminant is negative by no more than `nearlyReal` of its terms (the default: rounding) gives
its real part as a double root: a double root of the quartic, as where P3P has two solutions with the
same ratio (Table 1 of Gao and Tang). Each root is polished by Newton steps on the quartic.
Returns their number (0..4), ascending. */
int realQuarticRoots(const double c[5], double roots[4], double nearlyReal = kQuarticNearlyReal);

//! The largest real root of x^3 + a x^2 + b x + c (Cardano or the trigonometric form, then Newton).
double largestCubicRoot(double a, double b, double c);

}}}  // namespace cv::poly4::detail

#endif
