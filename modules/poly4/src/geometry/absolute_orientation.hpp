// Horn's closed-form absolute orientation with unit quaternions.
#ifndef OPENCV_POLY4_ABSOLUTE_ORIENTATION_HPP
#define OPENCV_POLY4_ABSOLUTE_ORIENTATION_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace detail {

/** R, t minimizing sum |R P_i + t - X_i|^2 (B.K.P. Horn, "Closed-form solution of absolute orientation
using unit quaternions", JOSA A 4(4), 1987). Returns false for fewer than 3 points or non-finite input. */
bool absoluteOrientationHorn(const Vec3d* P, const Vec3d* X, int n, Matx33d& R, Vec3d& t);

}}}  // namespace cv::poly4::detail

#endif
