// Internal: the refinement of a pose on the pixel reprojection error, run on the instruction set of
// the dispatch table's current row (the TinySolver builds of refine/) or through ceres::Solve.
#ifndef OPENCV_POLY4_DISPATCH_REFINEMENT_HPP
#define OPENCV_POLY4_DISPATCH_REFINEMENT_HPP

#include "refine/refine.hpp"

namespace cv { namespace poly4 { namespace detail {

/** Refines params = (rvec, tvec) in place. A trivial loss runs ceres::TinySolver (dense LM for small
problems, no allocation per iteration beyond its buffers); a Huber or Cauchy loss runs ceres::Solve
with that LossFunction on each point's 2-vector residual. Returns the number of iterations. */
int refinePose(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, const CameraModel& camera,
               double params[6], const RefineSettings& settings);

//! refinePose with the trivial loss on a pose given as R, t (no angle-axis round trip on the way in);
//! `squaredError`, if given, gets the sum of squared pixel errors at the refined pose (the solver's own
//! final cost; NaN when the refinement failed and R, t are unchanged); `stopped`, if given, tells
//! whether settings.stopAt ended the run.
int refinePoseRt(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, const CameraModel& camera, Matx33d& R,
                 Vec3d& t, const RefineSettings& settings, double* squaredError = nullptr, bool* stopped = nullptr);

}}}  // namespace cv::poly4::detail

#endif
