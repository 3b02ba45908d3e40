// Internal: the RANSAC's local optimisation (LO-RANSAC): a new best hypothesis refined on a sample of
// its inliers and rescored, kept where that lowers its MSAC cost. Its job is an inlier count near the
// truth for the termination; the final refinement makes the accuracy.
#ifndef OPENCV_POLY4_ESTIMATOR_RANSAC_LOCAL_OPTIMIZATION_HPP
#define OPENCV_POLY4_ESTIMATOR_RANSAC_LOCAL_OPTIMIZATION_HPP

#include "estimator/ransac/context.hpp"

namespace cv { namespace poly4 { namespace detail {

//! a new best is optimised locally only with this many times the inliers of the last one that was:
//! a marginally better hypothesis (another all-inlier seed) gains nothing the final refinement would not
const double kLocalOptimizationGain = 1.05;

/** One round: the best refined (a few trivial-loss steps) on at most maxPoints of its inliers at the
threshold times thresholdScale (the first ones in the random order: a random sample, found without a
pass over every point), kept when that lowers its MSAC cost; then true. */
bool localStep(RansacContext& c, double thresholdScale, int maxPoints);

//! The local optimisation of a new best: rounds of localStep at the threshold, while they gain.
void localOptimize(RansacContext& c);

}}}  // namespace cv::poly4::detail

#endif
