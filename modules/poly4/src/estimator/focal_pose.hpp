// Internal: a pose and focal length from N >= 4 points (solvePnPf) and its RANSAC (solvePnPfRansac),
// both on e3q3::solveP4Pf's minimal solutions and refineFocalPose. Image points are relative to the
// principal point.
#ifndef OPENCV_POLY4_ESTIMATOR_FOCAL_POSE_HPP
#define OPENCV_POLY4_ESTIMATOR_FOCAL_POSE_HPP

#include "opencv2/poly4.hpp"

#include <vector>

namespace cv { namespace poly4 { namespace detail {

struct FocalPose
{
    Matx33d R;
    Vec3d t;
    double f = 0;
};

/** Minimal solutions on up to 16 four-point subsets (every point once before any twice, then random
ones from a fixed seed), each scored by its reprojection error on up to 64 evenly spaced points; the
best refined on all points. false where no subset has a solution. */
bool estimateFocalPose(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, FocalPose& pose);

/** LO-MSAC on four-point samples: each minimal solution scored by the truncated squared error at
params.threshold, the adaptive termination at params.confidence (at most params.maxIterations samples,
and 20000),
each new best refined on its inliers (params.localOptimization), the final one on its inliers with
params.finalLoss. inliers: the indices with error below the threshold at the returned pose. false
where no sample has a solution with 4 inliers. */
bool ransacFocalPose(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, const RansacParams& params,
                     FocalPose& pose, std::vector<int>& inliers, RansacStats& stats);

}}}  // namespace cv::poly4::detail

#endif
