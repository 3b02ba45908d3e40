// Internal: the SOLVEPNP_POLY4 RANSAC driver over the estimator: seed families (generate), the
// truncated score with early bail-out (score), local optimisation and the final refinement on the
// inliers (refine), adaptive termination.
#ifndef OPENCV_POLY4_ESTIMATOR_RANSAC_HPP
#define OPENCV_POLY4_ESTIMATOR_RANSAC_HPP

#include <vector>

#include "core/pnp_input.hpp"
#include "estimator/solver_family.hpp"

namespace cv { namespace poly4 { namespace detail {

struct RansacOutcome
{
    bool found = false;
    Matx33d R;
    Vec3d t;
    std::vector<int> inliers;
    RansacStats stats;
};

/** Runs the RANSAC on the checked input with checked parameters; `guess` (rvec, tvec), if given, is
the first hypothesis. The seeds come from `family`. */
void runRansac(const PnPInput& input, SolverFamily family, const RansacParams& params, const double* guess,
               RansacOutcome& out);

}}}  // namespace cv::poly4::detail

#endif
