// Internal: the RANSAC's final refinement of the best hypothesis: a wide step on the inliers of twice
// the threshold (kept where it lowers the cost), then rounds on the inliers within the noise level,
// then the inliers taken again at the refined pose, far off-axis points admitted by their predicted
// spread.
#ifndef OPENCV_POLY4_ESTIMATOR_RANSAC_FINAL_REFINEMENT_HPP
#define OPENCV_POLY4_ESTIMATOR_RANSAC_FINAL_REFINEMENT_HPP

#include <vector>

#include "estimator/ransac/context.hpp"

namespace cv { namespace poly4 { namespace detail {

/** Refines c.best as above into (R, t) and its sorted inliers; false when there is no best or fewer
than 4 inliers are left. */
bool finalRefinement(RansacContext& c, Matx33d& R, Vec3d& t, std::vector<int>& inliers);

}}}  // namespace cv::poly4::detail

#endif
