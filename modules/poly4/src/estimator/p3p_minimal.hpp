// Internal: SOLVEPNP_P3P_E3Q3 on 3 and 4 points, as OpenCV's P3P takes them: every P3P solution of
// three points, or the one of the first three that the fourth fits best.
#ifndef OPENCV_POLY4_ESTIMATOR_P3P_MINIMAL_HPP
#define OPENCV_POLY4_ESTIMATOR_P3P_MINIMAL_HPP

#include "core/pnp_input.hpp"
#include "estimator/minima.hpp"

namespace cv { namespace poly4 { namespace detail {

/** 3 points: every pose in front of the camera (e3q3::solveP3P on the undistorted rays), by ascending
reprojection error. 4 points: of the first three's poses, the one whose fourth point reprojects best,
refined by Levenberg-Marquardt on all four (at most 1 pose). `refine` = false leaves it unrefined (as
cv::solveP3P returns it). None for collinear points. Solutions draw from `memory`. */
Poly4Solutions solveMinimalP3P(const PnPInput& input, bool refine, std::pmr::memory_resource* memory);

}}}  // namespace cv::poly4::detail

#endif
