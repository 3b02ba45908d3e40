// Internal: "score" of the RANSAC: the truncated (MSAC) cost of a pose over every point, in a fixed
// random order, with an early bail-out, on the vectorized score kernel of the dispatch table.
#ifndef OPENCV_POLY4_ESTIMATOR_MSAC_SCORE_HPP
#define OPENCV_POLY4_ESTIMATOR_MSAC_SCORE_HPP

#include <vector>

#include "batch/score_kernel.hpp"
#include "estimator/pnp_estimator.hpp"

namespace cv { namespace poly4 { namespace detail {

class MsacScore
{
public:
    //! the estimator's points and rays in the order `order` (a permutation of its points), as
    //! structure of arrays
    MsacScore(const PnPEstimator& problem, const std::vector<int>& order, double threshold);

    /** sum_i min(e_i^2, threshold^2) of the squared undistorted-pixel errors, or +inf as soon as a prefix
    of k points (k = 16, 32, 64, ...) costs more than k / n of `bound` plus three standard deviations
    of a sum of k per-point costs (at most threshold^2 / 2 each): a hypothesis that cannot beat the
    bound stops after a few points. A point behind the camera costs threshold^2. `inliers` (if given)
    gets the number of points below the threshold when the sum is complete. */
    double cost(const Matx33d& R, const Vec3d& t, double bound, int* inliers = nullptr) const;

    /** The points (indices of the estimator) whose squared undistorted-pixel error is below
    threshold^2 (scaled by `thresholdScale`), in the random order, and their errors (pixels); the first
    maxCount of them. For an undistorted camera and a scale of 1 these are the inliers as
    cv::solvePnPRansac measures them. */
    void inliers(const Matx33d& R, const Vec3d& t, std::vector<int>& out, std::vector<double>* errors,
                 int maxCount, double thresholdScale = 1.0) const;

private:
    MsacKernelArgs args(const Matx33d& R, const Vec3d& t) const;

    const std::vector<int>& order_;
    std::vector<double> X_, Y_, Z_, u_, v_;
    double fx_, fy_, threshold2_;
};

}}}  // namespace cv::poly4::detail

#endif
