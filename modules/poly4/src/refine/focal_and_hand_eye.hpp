// Least squares in Ceres for the E3Q3 applications with more data than their minimal problems: a pose
// with its focal length on N points (solvePnPf), and hand-eye calibration on N motions.
#ifndef OPENCV_POLY4_REFINE_FOCAL_AND_HAND_EYE_HPP
#define OPENCV_POLY4_REFINE_FOCAL_AND_HAND_EYE_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace detail {

/** Levenberg-Marquardt on the pixel reprojection errors f (x / z, y / z) - u_i, X_cam = R X_i + t,
image points relative to the principal point. params = (rvec, tvec, f) in place; loss a RefineLoss
with its scale in pixels. Returns the iterations run (0 for a start where a point is not in front). */
int refineFocalPose(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, double params[7], int loss = 0,
                    double lossScale = 1);

//! the sum of squared reprojection errors of a pose and focal length (+inf where a point is not in front)
double focalSquaredError(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, const Matx33d& R,
                         const Vec3d& t, double f);

/** Least squares on the translation equations (119) of every motion, R_A^i t_X + t_A^i - R_X t_B^i - t_X,
over R_X (angle-axis) and t_X, from the given X, in place. */
void refineHandEye(const Matx33d* cameraRotations, const Vec3d* cameraTranslations, const Vec3d* gripperTranslations,
                   int motions, Matx33d& RX, Vec3d& tX);

/** Levenberg-Marquardt on the same residuals without Ceres (6 unknowns, dense normal equations), for the
many starts of a global search: at most `iterations` steps, from R and t in place. Returns the final
sum of squared residuals. */
double descendHandEye(const Matx33d* cameraRotations, const Vec3d* cameraTranslations, const Vec3d* gripperTranslations,
                      int motions, Matx33d& RX, Vec3d& tX, int iterations);

//! the sum of the squared residuals of (119) over the motions
double handEyeSquaredError(const Matx33d* cameraRotations, const Vec3d* cameraTranslations,
                           const Vec3d* gripperTranslations, int motions, const Matx33d& RX, const Vec3d& tX);

}}}  // namespace cv::poly4::detail

#endif
