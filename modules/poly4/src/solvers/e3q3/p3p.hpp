// Internal: P3P as E3Q3 (A.2.1): the law of cosines in the three depths.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_P3P_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_P3P_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

/** The depths of the three points along their unit rays: for each pair i, j of points,
l_i^2 + l_j^2 - 2 cos_ij l_i l_j = |X_i - X_j|^2 (103-105), a 3Q3 whose A (106) is regular when the
hidden depth's opposite cosine is away from 0 (the largest |cos| is hidden first; the others where it
is near 0). That is case VIII. The hidden depth is written x0 + x', x0 near the depths, so that the
roots of det M(x') are of the object's size and do not cluster; they are found by Sturm sequences
in the window of possible depths. y and z come from the other two equations through the hidden point
(two each, kept where the third holds), then Newton steps on the three equations. Where no hidden
depth can be used, the 3Q3 goes to the complete solver, with its change of unknowns. Returns up to 4
rows of positive depths, each satisfying the equations to 1e-9 of |X_i - X_j|^2. rays need not be
unit; they must be non-zero. */
int p3pDepths(const Vec3d objectPoints[3], const Vec3d rays[3], double depths[4][3]);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
