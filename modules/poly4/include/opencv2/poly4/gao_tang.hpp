// The rational P4P formula of Gao & Tang as building blocks: parameters, quartics, subresultant, distances.
//
// X.-S. Gao, J. Tang, "On the probability of the number of solutions for the P4P problem", §3.
// For object points A, B, C, D seen from the centre of perspective P, with X = |PA|, Y = |PB|,
// L = |PC|, Z = |PD|, the distances solve system (1); with x = X/L, y = Y/L, z = Z/L, w = |AC|^2/L^2
// and the ratios a..e below it becomes (2):
//
//     x^2 + y^2 - xyr = aw,  y^2 + 1 - yp = bw,  x^2 + 1 - xq = w,
//     x^2 + z^2 - xzs = cw,  z^2 + 1 - zt = dw,  y^2 + z^2 - yzu = ew.
//
// Eliminating w gives (3); f1 = h1 - h2 and f3 = h3 - h4 are linear in y and z, and the resultants
// f2 = Res(f1, h1, y), f4 = Res(f3, h3, z) are quartics in x (coefficients (5)). Their first
// subresultant f5 = i5 x - u5 gives x = u5 / i5, then y and z from f1 = 0, f3 = 0 (8), w from (2),
// L = sqrt(|AC|^2 / w). With probability one the formula gives the unique solution; where P4P has
// several (Table 1, a set of measure zero) f2 and f4 share more than one root, f5 vanishes
// identically and the formula fails. The sixth distance |BD| (the ratio e) is not used, except by the
// residual of (2).
//
// The text has typos that equations (1) and (2) settle: s = 2cos(APD) and t = 2cos(CPD), and
// a..e are |AB|^2, |BC|^2, |AD|^2, |CD|^2, |BD|^2 divided by |AC|^2 (not by |BC|^2).
#ifndef OPENCV_POLY4_GAO_TANG_HPP
#define OPENCV_POLY4_GAO_TANG_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 {

//! The rational P4P formula of Gao and Tang (SOLVEPNP_GAO_TANG) in its parts @cite GaoTang2006
namespace gao_tang {

//! @addtogroup poly4
//! @{

//! The parameters of §3.1 for the object points A, B, C, D (correspondences 0, 1, 2, 3).
struct CV_EXPORTS Parameters
{
    double a, b, c, d, e;     //!< |AB|^2, |BC|^2, |AD|^2, |CD|^2, |BD|^2, each over |AC|^2
    double p, q, r, s, t, u;  //!< 2cos of the angles BPC, APC, APB, APD, CPD, BPD between the rays
    double AC2;               //!< |AC|^2, in the units of the object points squared
};

/** @brief Computes the parameters of §3.1.
@param objectPoints A, B, C, D.
@param rays their viewing rays (any non-zero length, e.g. normalized image points (x, y, 1)).
@param params the parameters.
@return false for a zero or non-finite ray, or A = C. */
CV_EXPORTS bool computeParameters(const Vec3d objectPoints[4], const Vec3d rays[4], Parameters& params);

/** @brief The quartics (5): f2(x) = f2[0] x^4 + ... + f2[4] and f4 likewise, the resultants that eliminate
y and z from (3). */
CV_EXPORTS void quartics(const Parameters& params, double f2[5], double f4[5]);

//! How solveRatios evaluates the first subresultant of f2 and f4.
enum SubresultantEvaluation
{
    /** The determinant formula of f5 by Gaussian elimination with partial pivoting on its 6 x 7 matrix
    (rows x^2 f2, x f2, f2, x^2 f4, x f4, f4): the default, accurate to about 1e-13 on the paper's data. */
    SUBRESULTANT_PIVOTED = 0,
    /** i5 and u5 as polynomials in the coefficients, generated from the same determinant: the formula
    as the paper gives it. Their monomials cancel in double precision: a poor choice but for study. */
    SUBRESULTANT_EXPANDED = 1
};

/** @brief The formula (8): x = u5 / i5, y, z from f1 = 0, f3 = 0, and w = x^2 + 1 - xq.
@param params from computeParameters.
@param xyzw output x, y, z, w.
@param evaluation a SubresultantEvaluation.
@return false where the computation fails (i5 i7 i8 = 0, relative to the size of the coefficients:
among others every configuration with several solutions), or where x, y, z or w is not positive
(no positive solution of (2)). */
CV_EXPORTS bool solveRatios(const Parameters& params, double xyzw[4], int evaluation = SUBRESULTANT_PIVOTED);

//! @brief The six left-minus-right sides of (2) at xyzw, in the order of (2) (AB, BC, AC, AD, CD, BD).
CV_EXPORTS void systemResiduals(const Parameters& params, const double xyzw[4], double residuals[6]);

/** @brief The RMS of the six equations (1) at the distances of xyzw, relative to the mean squared
distance between the object points: dimensionless, 0 on exact data, about twice the relative distance
error otherwise (the measure lehavi_osserman::equationResidual takes for equations (4)). */
CV_EXPORTS double systemResidual(const Parameters& params, const double xyzw[4]);

/** @brief The whole formula: the distances |PA|, |PB|, |PC|, |PD| from the centre of perspective.
@param objectPoints A, B, C, D.
@param rays their viewing rays (any non-zero length).
@param distances output; the camera-frame point of A is distances[0] times its unit ray, and so on.
@param evaluation a SubresultantEvaluation.
@return false where computeParameters or solveRatios fails. */
CV_EXPORTS bool solveDistances(const Vec3d objectPoints[4], const Vec3d rays[4], double distances[4],
                               int evaluation = SUBRESULTANT_PIVOTED);

//! @}

}  // namespace gao_tang

}}  // namespace cv::poly4

#endif
