// Internal: P3P as E3Q3 (A.2.1): the law of cosines in the three depths.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_P3P_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_P3P_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

/** The depths of the three points along their unit rays: for each pair i, j of points,
l_i^2 + l_j^2 - 2 cos_ij l_i l_j = |X_i - X_j|^2 (103-105), a 3Q3 in case VIII's form (106) when the
hidden depth's opposite cosine is nonzero, whose det M is even (107): a quartic in w = x^2, x the hidden
depth (the largest |cos| is hidden first; the others where the quartic vanishes). Its coefficients come
in closed form, written in w / w0 - 1 for a w0 near the roots, which cluster near the squared distance
of the object; its roots in the window of possible depths by Ferrari, or by Sturm sequences where it
has roots far beyond w0. y and z come from the other two equations through the hidden point (two
each, kept where the third holds), then Newton steps on the three equations. Where no hidden depth can
be used, the 3Q3 goes to the complete solver, with its change of unknowns. Returns up to 4 rows of
positive depths, each satisfying the equations to 1e-9 of |X_i - X_j|^2. rays need not be unit; they
must be non-zero. */
int p3pDepths(const Vec3d objectPoints[3], const Vec3d rays[3], double depths[4][3]);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
