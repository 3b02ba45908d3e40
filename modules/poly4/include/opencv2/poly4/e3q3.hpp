// E3Q3, the complete solver for the intersection of three quadrics, in its scalar entries.
//
// Z. Kukelova, J. Heller, A. Fitzgibbon, "Efficient intersection of three quadrics and applications in
// computer vision", CVPR 2016, with its appendix. Three quadrics
//
//     q_i = c_i . [x^2, y^2, z^2, xy, xz, yz, x, y, z, 1],  i = 1, 2, 3   (Eq. 1)
//
// have at most 8 common points. Hiding x, A [y^2, z^2, yz]^T = P(x) [y, z, 1]^T (Eq. 3); Gauss-Jordan
// elimination on A gives one of eight canonical forms (cases I-VIII, (5)), each with its own way to
// three equations linear in y and z, M(x) [y, z, 1]^T = 0, whose determinant has degree 4 (I), 6 (II,
// III, V), 7 (IV) or 8 (VI, VII, VIII). design.md, "E3Q3", says how each case is solved.
#ifndef OPENCV_POLY4_E3Q3_HPP
#define OPENCV_POLY4_E3Q3_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 {

//! The complete three-quadric solver of Kukelova, Heller and Fitzgibbon (E3Q3) @cite KukelovaHellerFitzgibbon2016
namespace e3q3 {

//! @addtogroup poly4
//! @{

//! the most real solutions three quadrics in general position have (Bezout)
const int kMaxSolutions = 8;

/** @brief Every real solution (x, y, z) of three quadrics.
@param coefficients c_1, c_2, c_3 of Eq. 1, 10 each, in that order (the scale of each is free).
@param solutions output, x, y, z of each solution, in ascending x.
@return their number, 0..8. 0 as well for a zero, NaN or infinite quadric, and for a system with a
curve of solutions. Each returned solution satisfies the quadrics to about 1e-8 of the size of their
terms there (in practice to rounding). */
CV_EXPORTS int solve(const double coefficients[30], double solutions[3 * kMaxSolutions]);

/** @brief The case, 1..8 for I..VIII, that the Gauss-Jordan form of A selects (0 for a quadric that is
zero or not finite). An entry of A below 1e-10 of A's largest (each quadric scaled to a largest
coefficient of 1) counts as zero; case VI with a zero entry is case IV after interchanging y and z. */
CV_EXPORTS int canonicalCase(const double coefficients[30]);

/** @brief P3P as E3Q3 (A.2.1): every pose (R, t), X_cam = R X + t, that puts the three object points on
their rays, in front of the camera.
@param objectPoints three points, not collinear.
@param rays their viewing rays, any non-zero length (normalized image points (x, y, 1), or bearings).
@param rotations, translations up to four poses.
@return their number, 0..4 (0 for collinear or coincident points and for zero or non-finite rays). */
CV_EXPORTS int solveP3P(const Vec3d objectPoints[3], const Vec3d rays[3], Matx33d rotations[4], Vec3d translations[4]);

/** @brief P4Pf as E3Q3 (A.4 and the main paper's 5.1): the poses and the focal length f of a camera
with square pixels and no skew that put four object points on their image points,
f (X_cam,x / X_cam,z, X_cam,y / X_cam,z) = u_i, X_cam = R X_i + t.
@param objectPoints four points, not coplanar (coplanar points: the homography's focal length, below).
@param imagePoints their image points in pixels, relative to the principal point.
@param rotations, translations, focals up to kMaxSolutions solutions, best first: each with f > 0 and
the four points in front of the camera, and with the two focal lengths that the first two rows of
the projection give (f_x and f_y, equal without noise) within a factor of 2; f is their mean, refined
with R and t by Gauss-Newton on the four reprojection errors.
@return their number (0 for points at the principal point, collinear or coincident points, and
non-finite input). Coplanar points (the 4 x 4 system of Eq. 125 singular) are solved through their
homography: its two constraints on f (orthogonal, equally long columns of K^-1 H), then the pose
from K^-1 H; a plane seen head-on leaves f free and gives 0. */
CV_EXPORTS int solveP4Pf(const Vec3d objectPoints[4], const Vec2d imagePoints[4], Matx33d rotations[kMaxSolutions],
                         Vec3d translations[kMaxSolutions], double focals[kMaxSolutions]);

/** @brief Hand-eye calibration with known translation (A.3): every X = (R_X, t_X), x_cam = R_X x_grip
+ t_X, that satisfies R_A^i t_X + t_A^i = R_X t_B^i + t_X (119) for two motions i = 0, 1, with the
gripper's rotations unknown.
@param cameraRotations R_A^i, cameraTranslations t_A^i: the camera's motion i, x_cam1 = R_A x_cam2 + t_A.
@param gripperTranslations t_B^i: the gripper's translation in motion i, in its first station's frame.
@param rotations, translations up to kMaxSolutions solutions.
@return their number; 0 where the two rotation axes are parallel or a rotation is the identity (the
problem then has a curve of solutions). R_X is found in Cayley's form in a rotated frame, so that
rotations by pi are found like any other. */
CV_EXPORTS int handEyeKnownTranslation(const Matx33d cameraRotations[2], const Vec3d cameraTranslations[2],
                                       const Vec3d gripperTranslations[2], Matx33d rotations[kMaxSolutions],
                                       Vec3d translations[kMaxSolutions]);

//! @}

}  // namespace e3q3

}}  // namespace cv::poly4

#endif
