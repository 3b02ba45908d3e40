// Internal: the minimal samples of solvePnP without RANSAC, well spread over the object.
#ifndef OPENCV_POLY4_ESTIMATOR_SEED_SUBSETS_HPP
#define OPENCV_POLY4_ESTIMATOR_SEED_SUBSETS_HPP

#include <opencv2/core.hpp>

#include "estimator/scratch.hpp"

namespace cv { namespace poly4 { namespace detail {

//! How many 4-subsets seedSubsets gives for more than 4 points.
const int kSeedSubsets = 8;

/** Appends well-spread 4-subsets of the n points: {0, 1, 2, 3} for n = 4; otherwise a greedy
farthest-point one (out of the plane of the first three where the object has depth), then
pseudo-random ones from a fixed seed (the result does not depend on cv::theRNG()). */
void seedSubsets(const Vec3d* P, int n, Scratch<Vec4i>& subsets);

}}}  // namespace cv::poly4::detail

#endif
