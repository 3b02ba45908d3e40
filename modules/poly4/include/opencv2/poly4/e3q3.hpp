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

//! @}

}  // namespace e3q3

}}  // namespace cv::poly4

#endif
