// The P4P formula of Lehavi & Osserman as building blocks: invariants, quadrics, depths, residual.
//
// D. Lehavi, B. Osserman, "A polynomial formula for the perspective four points problem", 2025.
// For four object points P_0..P_3 and their viewing rays L_0..L_3, with L_3 playing the role of the
// optical axis, the depths z_i (the z-coordinates of the camera-frame points in a frame whose optical
// axis is L_3) satisfy the six equations (4), cyclic indices i, j = i+1, k = i+2 (mod 3):
//
//     a_i = b_j z_j^2 + b_k z_k^2 - 2 d_i z_j z_k,        c_i = z_3^2 + b_i z_i^2 - 2 z_i z_3,
//
// with a_i = |P_j - P_k|^2, c_i = |P_i - P_3|^2, b_i = (L_i.L_i)(L_3.L_3)/(L_i.L_3)^2 and
// d_i = (L_j.L_k)(L_3.L_3)/((L_j.L_3)(L_k.L_3)) (§2.4; the text's L_j in b_i is a typo for L_i).
// Eliminating three depths at a time gives quadrics Q_i(z_i^2) = 0 whose coefficients are the
// polynomials of Appendix A (Lemma 3.3).
#ifndef OPENCV_POLY4_LEHAVI_OSSERMAN_HPP
#define OPENCV_POLY4_LEHAVI_OSSERMAN_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 {

//! The Lehavi-Osserman P4P formula (SOLVEPNP_POLY4) in its parts @cite LehaviOsserman2025
namespace lehavi_osserman {

//! @addtogroup poly4
//! @{

/** @brief The invariants of §2.4 of one 4-tuple, with correspondence 3 as L_3.

The squared distances a, c are divided by `scale2` (the mean of the six squared distances of the
object points) so that the formula works on numbers of order one; depths computed from these
invariants are in units of sqrt(scale2). `cosines[i]` is the cosine of the angle between L_i and L_3:
its sign is the sign of z_i (§4), and the camera-frame point i is z_i * sqrt(scale2) * u_i / cosines[i]
for the unit ray u_i (z_3 * sqrt(scale2) * u_3 for i = 3).
*/
struct CV_EXPORTS Invariants
{
    double a[3];       //!< a_i = |P_j - P_k|^2 / scale2
    double b[3];       //!< b_i = 1 / cosines[i]^2
    double c[3];       //!< c_i = |P_i - P_3|^2 / scale2
    double d[3];       //!< d_i = (u_j . u_k) / (cosines[j] cosines[k])
    double cosines[3]; //!< u_i . u_3 for the unit rays u_i
    double scale2;     //!< mean squared distance between the object points
};

/** @brief Computes the invariants of §2.4.

@param objectPoints four object points; the last one is P_3.
@param rays four viewing rays (any non-zero length, e.g. normalized image points (x, y, 1)), the last is L_3.
@param inv the invariants.
@param minCosine smallest |cos| allowed between a ray and L_3: below it b_i, d_i blow up.
@return false when a ray is (nearly) orthogonal to L_3, a ray is zero, or all object points coincide.
*/
CV_EXPORTS bool computeInvariants(const Vec3d objectPoints[4], const Vec3d rays[4], Invariants& inv,
                                     double minCosine = 1e-3);

/** @brief Coefficients of the quadrics Q_0..Q_3 (Lemma 3.3, Appendix A):
Q_i(x) = X[i][2] x^2 + X[i][1] x + X[i][0] vanishes at x = z_i^2. Q_1 and Q_2 are Q_0 under the index
transpositions tau01 and tau02 of Definition 3.5. */
CV_EXPORTS void computeQuadrics(const Invariants& inv, double X[4][3]);

/** @brief The six left-minus-right sides of equations (4) at the depths z (a_0, a_1, a_2, c_0, c_1, c_2 order). */
CV_EXPORTS void equationResiduals(const Invariants& inv, const double z[4], double residuals[6]);

/** @brief The error measure of §4.2: the RMS of the six residuals of equations (4), relative to the
mean squared distance. Dimensionless: 0 for a consistent 4-tuple, about 2 * (relative distance error)
otherwise; it separates all-inlier 4-tuples from 4-tuples with a wrong match before any pose is computed. */
CV_EXPORTS double equationResidual(const Invariants& inv, const double z[4]);

/** @brief Depths from the quadrics: the 16 combinations of the roots of Q_0..Q_3, signs from §4,
ranked by the residual of equations (4); each of the best `maxSolutions` is then polished by
Gauss-Newton on equations (4).

@param inv invariants from computeInvariants.
@param depths output, up to maxSolutions rows of (z_0, z_1, z_2, z_3), best first.
@param residuals output, equationResidual of each row.
@param maxSolutions how many combinations to polish and return (1..16).
@param polishIterations Gauss-Newton steps per combination (0 gives the paper's procedure as stated); a
step is kept when it lowers the sum of squares of (4), or when it is below 1e-6 of the depths (near the
minimum the cost cannot rank such steps).
@return the number of rows written.
*/
CV_EXPORTS int solveDepths(const Invariants& inv, double depths[][4], double residuals[],
                              int maxSolutions = 4, int polishIterations = 4);

//! @}

}  // namespace lehavi_osserman

}}  // namespace cv::poly4

#endif
