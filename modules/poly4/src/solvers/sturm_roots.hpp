// Internal: the real roots of a polynomial of degree up to 8, isolated by Sturm sequences.
#ifndef OPENCV_POLY4_SOLVERS_STURM_ROOTS_HPP
#define OPENCV_POLY4_SOLVERS_STURM_ROOTS_HPP

namespace cv { namespace poly4 { namespace detail {

const int kMaxSturmDegree = 8;

/** The distinct real roots of c[0] + c[1] x + ... + c[degree] x^degree, ascending. Leading coefficients
below 1e-14 of the largest are dropped (a root beyond 1e14 times the others' scale is lost). The roots
are isolated by bisection on the Sturm sequence's sign changes within Cauchy's bound, then found by
Newton steps kept inside their bracket (bisection where a step leaves it). A multiple root is returned
once. Returns their number (0..degree). */
int sturmRealRoots(const double* c, int degree, double* roots);

}}}  // namespace cv::poly4::detail

#endif
