// The RANSAC loop: families of seeds are drawn in batches (one batch-core call each), their
// hypotheses scored by the truncated (MSAC) cost with early bail-out in a fixed random order of the
// points; each new best is refined on its inliers (local_optimization.hpp); the number of families
// still needed follows the best inlier ratio (termination.hpp). The best is then refined on its
// inliers (final_refinement.hpp).
#include "precomp.hpp"
#include "estimator/ransac.hpp"
#include "estimator/ransac/context.hpp"
#include "estimator/ransac/final_refinement.hpp"
#include "estimator/ransac/local_optimization.hpp"
#include "estimator/ransac/termination.hpp"
#include "estimator/seed_families.hpp"
#include "estimator/seed_search.hpp"
#include "geometry/rotation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kSeedsPerBatch = 64;  // seeds solved per batch-core call

// the loop over the parts, on one call's context
class RansacDriver
{
public:
    RansacDriver(const PnPEstimator& problem, const RansacParams& params, RansacStats& stats)
        : c_(problem, params, stats)
    {
    }

    //! scores (R, t); a new best is optimised locally
    void consider(const Matx33d& R, const Vec3d& t);
    //! draws seed families from `pool` until the termination's count is reached
    void sample(const std::vector<int>& pool);
    bool finish(RansacOutcome& out);

private:
    int familiesNeeded(int K) const
    {
        return detail::familiesNeeded(c_.best.inliers, c_.problem.size(), K, c_.params.confidence,
                                      c_.params.maxIterations);
    }
    FamilySettings familySettings() const;

    RansacContext c_;
    int optimizedInliers_ = 0;  // the inliers of the last locally optimised best
};

void RansacDriver::consider(const Matx33d& R, const Vec3d& t)
{
    int inliers = 0;
    const double cost = c_.score.cost(R, t, c_.best.cost, &inliers);
    if (cost == HUGE_VAL)
        return;
    c_.stats.posesScored++;
    if (!c_.best.improve(R, t, cost, inliers))
        return;
    if (c_.params.localOptimization && c_.best.inliers > kLocalOptimizationGain * optimizedInliers_)
    {
        localOptimize(c_);
        optimizedInliers_ = c_.best.inliers;
    }
}

FamilySettings RansacDriver::familySettings() const
{
    FamilySettings settings;
    settings.seedsPerFamily = c_.params.seedsPerFamily;
    settings.angularTolerance = c_.params.threshold / (0.5 * (c_.problem.camera().fx + c_.problem.camera().fy));
    settings.rejection = c_.params.seedRejection;
    settings.uniting = c_.params.unitingTolerance;
    return settings;
}

void RansacDriver::sample(const std::vector<int>& pool)
{
    SeedFamilies families(c_.problem, pool, familySettings());
    FamilyCounters counters;
    std::vector<Hypothesis> hypotheses;
    const int K = families.seedsPerFamily(), familiesPerBatch = std::max(1, kSeedsPerBatch / K);
    int drawn = 0;
    while (drawn < familiesNeeded(K))
    {
        const int batch = std::min(familiesPerBatch, familiesNeeded(K) - drawn);
        hypotheses.clear();
        families.generate(c_.rng, batch, hypotheses, counters);
        // the families of the batch beyond the count that the confidence needs at the best so far are
        // discarded as if never drawn (the count only falls as the best improves): a good hypothesis
        // early in the first batch ends the search there instead of at the batch's end. (Families come
        // most supported first; one considered before the count fell below it stays considered: more
        // hypotheses than counted, never fewer.)
        for (const Hypothesis& h : hypotheses)
            if (drawn + h.family < familiesNeeded(K))
                consider(h.R, h.t);
        drawn += std::min(batch, std::max(0, familiesNeeded(K) - drawn));
    }
    c_.stats.iterations += drawn;
    c_.stats.seedsDrawn += counters.seeds;
    c_.stats.seedsRejected += counters.rejected;
    c_.stats.seedsUnited += counters.united;
    c_.stats.poses += counters.poses;
}

bool RansacDriver::finish(RansacOutcome& out)
{
    Matx33d R;
    Vec3d t;
    if (!finalRefinement(c_, R, t, out.inliers))
        return false;
    out.R = R;
    out.t = t;
    return true;
}

// four points: the solutions of the seed search, the one with the most inliers
bool fourPoints(const PnPInput& input, const PnPEstimator& problem, double thr2, RansacOutcome& out)
{
    const Poly4Solutions solutions =
        solveSeedSearch(input, problem.family(), 4, nullptr, std::pmr::get_default_resource());
    std::vector<int> inliers;
    for (const Poly4Solution& s : solutions)
    {
        problem.inliers(s.R, s.t, thr2, inliers);
        if (inliers.size() > out.inliers.size())
        {
            out.R = s.R;
            out.t = s.t;
            out.inliers = inliers;
        }
    }
    out.stats.poses = static_cast<int>(solutions.size());
    return static_cast<int>(out.inliers.size()) == 4;
}

}  // namespace

void runRansac(const PnPInput& input, SolverFamily family, const RansacParams& params, const double* guess,
               RansacOutcome& out)
{
    PnPEstimator problem(input, family, std::pmr::get_default_resource());
    out = RansacOutcome();
    if (problem.degenerate())  // collinear object points: no unique pose, as for solvePnP
        return;
    const double thr2 = params.threshold * params.threshold;
    if (problem.size() == 4)
    {
        out.found = fourPoints(input, problem, thr2, out);
        out.stats.inliers = static_cast<int>(out.inliers.size());
        return;
    }
    problem.computeRays();
    const std::vector<int> pool(problem.reliable().begin(), problem.reliable().end());
    RansacDriver driver(problem, params, out.stats);
    if (guess)
        driver.consider(rotationOf(guess), Vec3d(guess[3], guess[4], guess[5]));
    if (pool.size() >= 4)
        driver.sample(pool);
    out.found = driver.finish(out);
    out.stats.inliers = out.found ? static_cast<int>(out.inliers.size()) : 0;
}

}}}  // namespace cv::poly4::detail
