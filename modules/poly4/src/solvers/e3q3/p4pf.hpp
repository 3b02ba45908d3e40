// Internal: P4Pf as E3Q3 (e3q3::solveP4Pf) in its steps, on points normalized for conditioning.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_P4PF_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_P4PF_HPP

#include <opencv2/core.hpp>
#include "opencv2/poly4/e3q3.hpp"

#include <Eigen/Dense>

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

//! the object centred and scaled to an RMS radius of 1, the image points divided by their mean norm
struct NormalizedP4Pf
{
    Vec3d X[4];
    Vec2d u[4];
    Vec3d center;
    double objectScale = 1;
    double imageScale = 1;
};

//! a solution on the normalized points: X_cam = R X~ + t, f (x / z, y / z) = u~
struct NormalizedSolution
{
    Matx33d R;
    Vec3d t;
    double f = 0;
    double aspectError = 0;  //!< |log(f_x / f_y)| of the algebraic solution: the fourth constraint's miss
    double residual = 0;     //!< the sum of the squared reprojection errors (normalized image units)
};

//! the parametrization (124)-(126) and the four constraints on the rows of P, quadrics in g
struct P4PfSystem
{
    Eigen::Matrix<double, 8, 4> nullSpace;  //!< (p1, p2) = nullSpace [g, 1]
    Eigen::Matrix4d d;                      //!< p3 = d [g, 1]
    double constraints[4][10];              //!< r1.r2, r1.r3, r2.r3, |r1|^2 - |r2|^2 in Eq. 1's monomials
};

//! the constraint triples tried in turn: the three orthogonalities, then each of two with the norms
const int kTriples = 3;

//! the system of non-coplanar points; false where B of (125) is singular
bool buildP4PfSystem(const NormalizedP4Pf& p, P4PfSystem& sys);

//! the 3Q3 of triple 0..kTriples-1
void tripleCoefficients(const P4PfSystem& sys, int triple, double c[30]);

//! the poses of the k solutions g (3 each) with f_x / f_y within 2x and the points in front
int admissibleSolutions(const NormalizedP4Pf& p, const P4PfSystem& sys, const double* g, int k,
                        NormalizedSolution out[kMaxSolutions]);

//! polishes the k solutions, keeps those in front with f > 0, best first, in the caller's units
int finishP4Pf(const NormalizedP4Pf& p, NormalizedSolution s[kMaxSolutions], int k, Matx33d rotations[kMaxSolutions],
               Vec3d translations[kMaxSolutions], double focals[kMaxSolutions]);

//! false for non-finite input, coincident object points or image points all at the principal point
bool normalizeP4Pf(const Vec3d X[4], const Vec2d u[4], NormalizedP4Pf& p);

//! true where the points' tetrahedron has a volume below 1e-9 of the product of its edges from the first point
bool isCoplanar(const NormalizedP4Pf& p);

//! the 3Q3 of three orthogonality constraints (non-coplanar points); the solutions in front, f_x / f_y within 2x
int solveNormalizedGeneral(const NormalizedP4Pf& p, NormalizedSolution out[kMaxSolutions]);

//! coplanar points: f from the homography's two constraints, the pose from K^-1 H; 0 or 1 solution
int solveNormalizedPlanar(const NormalizedP4Pf& p, NormalizedSolution out[kMaxSolutions]);

//! Gauss-Newton on the four reprojection errors in R, t and f (a few steps, each lowering the error); sets residual
void polishP4Pf(const NormalizedP4Pf& p, NormalizedSolution& s);

//! the rotation nearest r (Frobenius), by SVD
Matx33d nearestRotation(const Matx33d& r);

//! every point at positive depth
bool allInFront(const NormalizedP4Pf& p, const NormalizedSolution& s);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
