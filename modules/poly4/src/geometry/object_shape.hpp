// Internal: the geometry of the object points that decides what is solvable and how (collinear,
// planar, a planar image that needs points behind the camera, the mirror pose of a planar target).
#ifndef OPENCV_POLY4_OBJECT_SHAPE_HPP
#define OPENCV_POLY4_OBJECT_SHAPE_HPP

#include <opencv2/core.hpp>

#include <vector>

namespace cv { namespace poly4 { namespace detail {

// Centre and spread of the object points: collinear points (or all equal) admit a rotation about
// their line, so no unique pose; planar points have a two-fold ambiguity.
struct ObjectShape
{
    Vec3d centre;
    Vec3d normal, axis1, axis2;  // the best-fitting plane's normal and an orthonormal basis of it (set only when planar)
    bool collinear, planar;
    //! the second spread axis under 3% of the first (sqrt of the scatter's eigenvalue ratio): a
    //! rotation about the near-line is weakly determined, and local minima crowd along it
    bool nearlyCollinear;
};

ObjectShape objectShape(const Vec3d* P, int n);

//! Whether two of the four points (nearly) coincide, relative to the largest distance.
bool hasCoincidentPoints(const Vec3d P[4]);

/** Whether the image of a planar object needs the plane to cross the camera plane z = 0 (checked on
the `count` points `used`, normalized rays xy indexed as P): some point's depth from the plane-to-image homography has the
other sign than the deepest point's, by more than minDepth of it. */
bool straddlesCameraPlane(const Vec3d* P, const Vec2d* xy, const int* used, int count,
                          const ObjectShape& shape, double minDepth);

//! The other local minimum of a planar target's pose (the two-fold ambiguity), from R, t.
void flippedPlanarPose(const Matx33d& R, const Vec3d& t, const Vec3d& objectCentre, const Vec3d& objectNormal,
                       Matx33d& R2, Vec3d& t2);

}}}  // namespace cv::poly4::detail

#endif
