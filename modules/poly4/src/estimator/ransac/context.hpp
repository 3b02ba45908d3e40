// Internal: what every part of one RANSAC call reads and updates: the problem and its parameters, the
// call's random generator and the random order the points are scored in, the MSAC score in that
// order, the best hypothesis so far; and the two operations the parts share (a pose's inliers, a
// refinement on chosen points). The parts: the sampler (estimator/seed_families.hpp), the score
// (estimator/msac_score.hpp), termination.hpp, local_optimization.hpp, final_refinement.hpp; the
// loop that drives them is estimator/ransac.cpp.
#ifndef OPENCV_POLY4_ESTIMATOR_RANSAC_CONTEXT_HPP
#define OPENCV_POLY4_ESTIMATOR_RANSAC_CONTEXT_HPP

#include <vector>

#include "estimator/msac_score.hpp"
#include "estimator/pnp_estimator.hpp"

namespace cv { namespace poly4 { namespace detail {

//! The best hypothesis so far, by MSAC cost.
struct BestHypothesis
{
    Matx33d R;
    Vec3d t;
    double cost = HUGE_VAL;
    int inliers = 0;

    //! takes (R, t) when its MSAC cost is lower; false otherwise
    bool improve(const Matx33d& R_, const Vec3d& t_, double cost_, int inliers_);
};

class RansacContext
{
public:
    RansacContext(const PnPEstimator& problem, const RansacParams& params, RansacStats& stats);

    const PnPEstimator& problem;
    const RansacParams& params;
    RansacStats& stats;
    const double thr2;  //!< the threshold squared (pixels^2)
    RNG rng;            //!< the call's own generator, from params.randomSeed
    const std::vector<int> order;  //!< a random permutation of the points: the order of scoring
    const MsacScore score;         //!< in that order
    BestHypothesis best;

    /** The inliers of (R, t) at the threshold times thresholdScale and their errors (pixels), the first
    maxCount in the random order: by the score kernel for an undistorted camera, with the full camera
    model otherwise. */
    void inliersOf(const Matx33d& R, const Vec3d& t, std::vector<int>& used, std::vector<double>* errors, int maxCount,
                   double thresholdScale = 1.0) const;
    /** Refines (R, t) on the points `used`: `iterations` trivial-loss steps, or with `finalLoss` the
    final refinement's loss (params.finalLoss, which may be robust). */
    void refineOn(const std::vector<int>& used, Matx33d& R, Vec3d& t, int iterations, bool finalLoss) const;
};

}}}  // namespace cv::poly4::detail

#endif
