#include "precomp.hpp"
#include "estimator/ransac/local_optimization.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {
const int kLocalSteps = 2;        // refine-and-rescore rounds
const int kLocalPoints = 32;      // each refines on at most this many inliers (a pose for the inlier count only)
const int kLocalIterations = 5;   // trivial-loss steps per round
}  // namespace

bool localStep(RansacContext& c, double thresholdScale, int maxPoints)
{
    std::vector<int> used;
    c.inliersOf(c.best.R, c.best.t, used, nullptr, maxPoints, thresholdScale);
    if (static_cast<int>(used.size()) < 6)
        return false;
    Matx33d R = c.best.R;
    Vec3d t = c.best.t;
    c.refineOn(used, R, t, kLocalIterations, false);
    int inliers = 0;
    const double cost = c.score.cost(R, t, c.best.cost, &inliers);
    return c.best.improve(R, t, cost, inliers);
}

void localOptimize(RansacContext& c)
{
    for (int step = 0; step < kLocalSteps; step++)
        if (!localStep(c, 1.0, kLocalPoints))
            return;
}

}}}  // namespace cv::poly4::detail
