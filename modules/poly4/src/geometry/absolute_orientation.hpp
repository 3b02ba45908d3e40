// Absolute orientation: Horn's closed form with unit quaternions, and the triad of a congruent triangle.
#ifndef OPENCV_POLY4_ABSOLUTE_ORIENTATION_HPP
#define OPENCV_POLY4_ABSOLUTE_ORIENTATION_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace detail {

/** R, t minimizing sum |R P_i + t - X_i|^2 (B.K.P. Horn, "Closed-form solution of absolute orientation
using unit quaternions", JOSA A 4(4), 1987). Returns false for fewer than 3 points or non-finite input. */
bool absoluteOrientationHorn(const Vec3d* P, const Vec3d* X, int n, Matx33d& R, Vec3d& t);

/** R, t taking the triangle P to the congruent triangle X (a P3P solution): the orthonormal frames of
both triangles (the longest edge, the normal, their cross product) matched, t through the centroids.
Exact for congruent triangles, without Horn's eigenvalue search; where they are not congruent the
fit favours that edge. Returns false for a degenerate (collinear or non-finite) triangle. */
bool absoluteOrientationTriad(const Vec3d P[3], const Vec3d X[3], Matx33d& R, Vec3d& t);

//! The object triangle's half of absoluteOrientationTriad, for several congruent triangles X of one P
struct TriadFrame
{
    int first = 0;           //!< the vertex where the longest edge starts
    Matx33d frameT;          //!< P's frame, transposed
    Vec3d centroid;
    bool valid = false;      //!< false for a degenerate P
};

TriadFrame triadFrameOf(const Vec3d P[3]);

//! absoluteOrientationTriad(P, X, R, t) with P's frame already known
bool absoluteOrientationTriad(const TriadFrame& P, const Vec3d X[3], Matx33d& R, Vec3d& t);

}}}  // namespace cv::poly4::detail

#endif
