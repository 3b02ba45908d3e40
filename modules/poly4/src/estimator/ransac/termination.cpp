#include "precomp.hpp"
#include "estimator/ransac/termination.hpp"

namespace cv { namespace poly4 { namespace detail {

int familiesNeeded(int inliers, int points, int K, double confidence, int maxIterations)
{
    const double w = static_cast<double>(inliers) / points;
    const double pFamily = w * w * w * (1 - std::pow(1 - w, K));  // a family holds an all-inlier seed
    if (!(pFamily > 0))
        return maxIterations;
    if (pFamily >= 1)
        return 1;
    const double needed = std::log(1 - confidence) / std::log(1 - pFamily);
    return needed >= maxIterations ? maxIterations : std::max(1, static_cast<int>(std::ceil(needed)));
}

}}}  // namespace cv::poly4::detail
