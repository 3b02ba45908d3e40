// Internal: P3P from the quartic of Gao & Tang. For a triangle A, B, C, f2 = Res(f1, h1, y) of (4) is
// the P3P quartic in x = |PA| / |PC| (its coefficients (5) use a, b, p, q, r only); each real root
// gives y = |PB| / |PC| from f1 = 0 (or, where f1 vanishes in y, as at a double root shared by two
// solutions, from h1 = 0 and h2 = 0), then w = x^2 + 1 - xq and |PC| = |AC| / sqrt(w).
#ifndef OPENCV_POLY4_SOLVERS_GAO_TANG_P3P_HPP
#define OPENCV_POLY4_SOLVERS_GAO_TANG_P3P_HPP

#include <opencv2/core.hpp>

#include "opencv2/poly4/gao_tang.hpp"

namespace cv { namespace poly4 { namespace gao_tang {

/** The P3P solutions for object points A, B, C and their unit rays: up to four rows of the distances
|PA|, |PB|, |PC|, each positive and satisfying the three distance equations to 1e-6 (relative).
Returns their number (0 for coincident or non-finite points). */
int solveP3PDistances(const Vec3d objectPoints[3], const Vec3d unitRays[3], double distances[4][3]);

//! f2 of (5) alone: the first of quartics' two (solvers/gao_tang/parameters.cpp)
void quarticF2(const Parameters& params, double f2[5]);

}}}  // namespace cv::poly4::gao_tang

#endif
