// Internal: the RANSAC's adaptive termination: how many seed families the confidence needs at the
// best inlier ratio so far.
#ifndef OPENCV_POLY4_ESTIMATOR_RANSAC_TERMINATION_HPP
#define OPENCV_POLY4_ESTIMATOR_RANSAC_TERMINATION_HPP

namespace cv { namespace poly4 { namespace detail {

/** The families of K seeds (sharing a triple) needed so that, with probability `confidence`, one of them
holds an all-inlier seed, at `inliers` of `points` inliers: log(1 - confidence) / log(1 - w^3 (1 - (1 -
w)^K)), w the inlier ratio; between 1 and maxIterations. */
int familiesNeeded(int inliers, int points, int K, double confidence, int maxIterations);

}}}  // namespace cv::poly4::detail

#endif
