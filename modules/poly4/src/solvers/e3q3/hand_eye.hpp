// Internal: the degeneracy test of hand-eye calibration with known translation (e3q3::handEyeKnownTranslation).
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_HAND_EYE_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_HAND_EYE_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

//! whether [R_A^i - I] has rank 3 (its third singular value above 1e-9 of its first): two rotation axes
//! differ. Otherwise the translations leave a curve of solutions.
bool independentRotationAxes(const Matx33d* cameraRotations, int motions);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
