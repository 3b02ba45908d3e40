// Internal: hand-eye calibration with known translation on any number of motions (the API's
// calibrateHandEyeKnownTranslation): E3Q3's minimal solutions on pairs, then least squares.
#ifndef OPENCV_POLY4_ESTIMATOR_HAND_EYE_MOTIONS_HPP
#define OPENCV_POLY4_ESTIMATOR_HAND_EYE_MOTIONS_HPP

#include "opencv2/poly4/e3q3.hpp"

namespace cv { namespace poly4 { namespace detail {

/** Two motions: every solution of e3q3::handEyeKnownTranslation. More: the minimal solutions of pairs of
motions (every pair up to 12 motions, 64 pairs spread over the sequence beyond), the one with the least
squared residual of (119) over all motions, refined on all of them by refineHandEye; 1 solution. Where
noise leaves no exact solution (two nearly parallel rotation axes), the least-squares solution of (119)
from 24 starts; 0 only where no two rotation axes differ (or a rotation is the identity). RX, tX hold up
to e3q3::kMaxSolutions. */
int estimateHandEye(const Matx33d* cameraRotations, const Vec3d* cameraTranslations,
                    const Vec3d* gripperTranslations, int motions, Matx33d* RX, Vec3d* tX);

}}}  // namespace cv::poly4::detail

#endif
