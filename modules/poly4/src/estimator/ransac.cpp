// The RANSAC loop: families of seeds are drawn in batches (one batch-core call each), their
// hypotheses scored by the truncated (MSAC) cost with early bail-out in a fixed random order of the
// points; each new best is refined on its inliers (LO-RANSAC); the number of families still needed
// follows the best inlier ratio. The best is refined once more on the inliers of twice the threshold
// (kept when that lowers its cost), then on its inliers, then the inliers are taken again at that pose.
#include "precomp.hpp"
#include "estimator/ransac.hpp"
#include "estimator/msac_score.hpp"
#include "estimator/seed_families.hpp"
#include "estimator/seed_search.hpp"
#include "geometry/rotation.hpp"

#include <climits>

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kSeedsPerBatch = 64;      // seeds solved per batch-core call
const int kLocalSteps = 2;          // refine-and-rescore rounds of the local optimisation
const int kLocalPoints = 32;        // it refines on at most this many inliers (a pose for the inlier count only)
const int kLocalIterations = 5;
// a new best is optimised locally only with this many more inliers than the last one that was: a
// marginally better hypothesis (another all-inlier seed) gains nothing the final refinement would not
const double kLocalGain = 1.05;
const int kFinalRounds = 2;         // refine, take the inliers again, refine again
// before those, a local refinement on the inliers of twice the threshold, kept where it lowers the
// MSAC cost (the wide first step of the shrinking threshold of LO+, Lebeda, Matas and Chum 2012): with
// few inliers the best hypothesis can leave a true inlier just beyond the threshold, and the pose
// refined without it stays in that basin (the narrower steps of LO+ add nothing on the scenes of
// doc/benchmarks.md)
const double kWidenedThresholdScale = 2.0;
const int kWidenedPoints = 256;     // that step refines on at most this many inliers
const int kFinalFirstPoints = 1024; // the first final round refines on at most this many inliers
const int kMinInliers = 4;
// the final refinement leaves out inliers far beyond the noise level that the inliers' median error
// implies (2D Gaussian noise: the median error is 1.1774 sigma): kNoiseCap sigmas at most
const double kNoiseCap = 3.5;
const double kRayleighMedian = 1.1774;
// A point far off axis (normalized radius above 2: beyond 63 degrees) moves by many pixels for
// a tiny change of the pose, so that a pixel threshold rejects it even at the best pose the data allow;
// such a point also counts as an inlier when its error is within kGateSigmas standard deviations of its
// predicted position (the pose's covariance from the inliers propagated to it)
const double kGateSigmas = 3.0;
const int kCovariancePoints = 256;  // the pose covariance from at most this many inliers

// a random permutation of [0, n) (Fisher-Yates with the call's own generator): the order of scoring
std::vector<int> randomOrder(int n, RNG& rng)
{
    std::vector<int> order(n);
    for (int i = 0; i < n; i++)
        order[i] = i;
    for (int i = n - 1; i > 0; i--)
        std::swap(order[i], order[rng.uniform(0, i + 1)]);
    return order;
}

// the inliers `used` whose errors are within kNoiseCap sigmas of the noise their median error
// implies (all of them when fewer than 6 would be left)
std::vector<int> withinNoise(const std::vector<int>& used, const std::vector<double>& errors)
{
    std::vector<double> sorted = errors;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double cap = kNoiseCap * sorted[sorted.size() / 2] / kRayleighMedian;
    std::vector<int> tight;
    for (size_t k = 0; k < used.size(); k++)
        if (errors[k] <= cap)
            tight.push_back(used[k]);
    return tight.size() >= 6 ? tight : used;
}

struct Best
{
    Matx33d R;
    Vec3d t;
    double cost = HUGE_VAL;
    int inliers = 0;

    //! takes (R, t) when its MSAC cost is lower; false otherwise
    bool improve(const Matx33d& R_, const Vec3d& t_, double cost_, int inliers_)
    {
        if (!(cost_ < cost))
            return false;
        R = R_;
        t = t_;
        cost = cost_;
        inliers = inliers_;
        return true;
    }
};

class RansacDriver
{
public:
    RansacDriver(const PnPEstimator& problem, const RansacParams& params, RansacStats& stats)
        : problem_(problem), params_(params), stats_(stats), thr2_(params.threshold * params.threshold),
          rng_(static_cast<uint64>(static_cast<uint32_t>(params.randomSeed)) ^ 0x9E3779B97F4A7C15ULL),
          order_(randomOrder(problem.size(), rng_)), score_(problem, order_, params.threshold)
    {
    }

    void consider(const Matx33d& R, const Vec3d& t);
    void sample(const std::vector<int>& pool);
    bool finish(RansacOutcome& out);

private:
    //! the families of K seeds needed for the confidence at the best inlier ratio (at most maxIterations)
    int familiesNeeded(int K) const;
    void localOptimize();
    //! one round of the local optimisation: the best refined on at most maxPoints of its inliers at
    //! the threshold times thresholdScale, kept when that lowers its MSAC cost (then true)
    bool localStep(double thresholdScale, int maxPoints);
    //! the inliers of (R, t) at the threshold times thresholdScale and their errors (pixels), the
    //! first maxCount in the random order: by the score kernel for an undistorted camera, with the full
    //! camera model otherwise
    void inliersOf(const Matx33d& R, const Vec3d& t, std::vector<int>& used, std::vector<double>* errors,
                   int maxCount, double thresholdScale = 1.0) const;
    //! adds to `inliers` the `candidates` (far off axis) within kGateSigmas of their predicted position
    void admitFarOffAxis(const Matx33d& R, const Vec3d& t, const std::vector<int>& candidates,
                         std::vector<int>& inliers) const;
    //! refine (R, t) on the points `used`: a few trivial-loss steps, or the final refinement (with
    //! the final loss)
    void refineOn(const std::vector<int>& used, Matx33d& R, Vec3d& t, bool final) const;

    const PnPEstimator& problem_;
    const RansacParams& params_;
    RansacStats& stats_;
    const double thr2_;
    RNG rng_;
    std::vector<int> order_;
    MsacScore score_;  // in that order
    Best best_;
    int optimizedInliers_ = 0;  // the inliers of the last locally optimised best
};

void RansacDriver::consider(const Matx33d& R, const Vec3d& t)
{
    int inliers = 0;
    const double cost = score_.cost(R, t, best_.cost, &inliers);
    if (cost == HUGE_VAL)
        return;
    stats_.posesScored++;
    if (!best_.improve(R, t, cost, inliers))
        return;
    if (params_.localOptimization && best_.inliers > kLocalGain * optimizedInliers_)
    {
        localOptimize();
        optimizedInliers_ = best_.inliers;
    }
}

int RansacDriver::familiesNeeded(int K) const
{
    const double w = static_cast<double>(best_.inliers) / problem_.size();
    const double pFamily = w * w * w * (1 - std::pow(1 - w, K));  // a family holds an all-inlier seed
    if (!(pFamily > 0))
        return params_.maxIterations;
    if (pFamily >= 1)
        return 1;
    const double needed = std::log(1 - params_.confidence) / std::log(1 - pFamily);
    return needed >= params_.maxIterations ? params_.maxIterations : std::max(1, static_cast<int>(std::ceil(needed)));
}

void RansacDriver::sample(const std::vector<int>& pool)
{
    FamilySettings settings;
    settings.seedsPerFamily = params_.seedsPerFamily;
    settings.angularTolerance = params_.threshold / (0.5 * (problem_.camera().fx + problem_.camera().fy));
    settings.rejection = params_.seedRejection;
    settings.uniting = params_.unitingTolerance;
    SeedFamilies families(problem_, pool, settings);
    FamilyCounters counters;
    std::vector<Hypothesis> hypotheses;
    const int K = families.seedsPerFamily(), familiesPerBatch = std::max(1, kSeedsPerBatch / K);
    int drawn = 0;
    while (drawn < familiesNeeded(K))
    {
        const int batch = std::min(familiesPerBatch, familiesNeeded(K) - drawn);
        hypotheses.clear();
        families.generate(rng_, batch, hypotheses, counters);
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
    stats_.iterations += drawn;
    stats_.seedsDrawn += counters.seeds;
    stats_.seedsRejected += counters.rejected;
    stats_.seedsUnited += counters.united;
    stats_.poses += counters.poses;
}

void RansacDriver::refineOn(const std::vector<int>& used, Matx33d& R, Vec3d& t, bool final) const
{
    // (per thread, so that a large problem's copies do not fault their pages in again on every call)
    thread_local std::vector<Vec3d> P;
    thread_local std::vector<Vec2d> p;
    P.resize(used.size());
    p.resize(used.size());
    for (size_t k = 0; k < used.size(); k++)
    {
        P[k] = problem_.objectPoints()[used[k]];
        p[k] = problem_.imagePoints()[used[k]];
    }
    RefineSettings s;
    s.maxIterations = final ? 30 : kLocalIterations;
    s.parameterTolerance = 1e-10;
    s.relativeCostTolerance = 1e-6;
    const int n = static_cast<int>(used.size());
    if (final && params_.finalLoss != REFINE_LOSS_TRIVIAL)
    {
        s.loss = params_.finalLoss;
        s.lossScale = params_.finalLossScale;
        double x[6];
        toParams(R, t, x);
        refinePose(P.data(), p.data(), n, problem_.camera(), x, s);
        R = rotationOf(x);
        t = Vec3d(x[3], x[4], x[5]);
        return;
    }
    refinePoseRt(P.data(), p.data(), n, problem_.camera(), R, t, s);
}

void RansacDriver::inliersOf(const Matx33d& R, const Vec3d& t, std::vector<int>& used, std::vector<double>* errors,
                             int maxCount, double thresholdScale) const
{
    if (problem_.camera().distorted)
        problem_.inliers(R, t, thr2_ * thresholdScale * thresholdScale, used, errors, order_.data(), maxCount);
    else
        score_.inliers(R, t, used, errors, maxCount, thresholdScale);
}

bool RansacDriver::localStep(double thresholdScale, int maxPoints)
{
    // the first maxPoints inliers in the random order: a random sample, found without a pass over
    // every point
    std::vector<int> used;
    inliersOf(best_.R, best_.t, used, nullptr, maxPoints, thresholdScale);
    if (static_cast<int>(used.size()) < 6)
        return false;
    Matx33d R = best_.R;
    Vec3d t = best_.t;
    refineOn(used, R, t, false);
    int inliers = 0;
    const double cost = score_.cost(R, t, best_.cost, &inliers);
    return best_.improve(R, t, cost, inliers);
}

void RansacDriver::localOptimize()
{
    for (int step = 0; step < kLocalSteps; step++)
        if (!localStep(1.0, kLocalPoints))
            return;
}

bool RansacDriver::finish(RansacOutcome& out)
{
    if (best_.cost == HUGE_VAL)
        return false;
    localStep(kWidenedThresholdScale, kWidenedPoints);
    Matx33d R = best_.R;
    Vec3d t = best_.t;
    std::vector<int> used, fitted;
    std::vector<double> errors;
    for (int round = 0; round < kFinalRounds; round++)
    {
        // the first round refines on a random sample of the inliers (the first ones in the random
        // order: no pass over every point), the second on all of them
        inliersOf(R, t, used, &errors, round == 0 ? kFinalFirstPoints : INT_MAX);
        if (static_cast<int>(used.size()) < kMinInliers)
            break;
        std::vector<int> fit = withinNoise(used, errors);
        if (fit == fitted)  // the problem the last round solved: (R, t) is its minimum already
            break;
        Matx33d R2 = R;
        Vec3d t2 = t;
        refineOn(fit, R2, t2, true);
        if (!std::isfinite(t2[0] + t2[1] + t2[2]))
            break;
        R = R2;
        t = t2;
        fitted = std::move(fit);
    }
    std::vector<int> farOffAxis;
    problem_.inliers(R, t, thr2_, out.inliers, nullptr, nullptr, INT_MAX, &farOffAxis);
    if (static_cast<int>(out.inliers.size()) < kMinInliers)
        return false;
    admitFarOffAxis(R, t, farOffAxis, out.inliers);
    out.R = R;
    out.t = t;
    return true;
}

// the 2 x 6 Jacobians (rvec, tvec) of the projections of points `idx`, as cv::projectPoints gives them
Mat projectionJacobians(const PnPEstimator& problem, const std::vector<int>& idx, const Vec3d& rvec, const Vec3d& t)
{
    std::vector<Point3d> P;
    for (int i : idx)
        P.push_back(Point3d(problem.objectPoints()[i]));
    const CameraModel& cam = problem.camera();
    const Matx33d K(cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1);
    std::vector<Point2d> uv;
    Mat J;
    projectPoints(P, rvec, t, K, Mat(1, 14, CV_64F, const_cast<double*>(cam.k)), uv, J);
    return J.colRange(0, 6).clone();
}

void RansacDriver::admitFarOffAxis(const Matx33d& R, const Vec3d& t, const std::vector<int>& candidates,
                                   std::vector<int>& inliers) const
{
    if (candidates.empty())
        return;
    // the pose covariance sigma^2 (J^T J)^-1, from evenly spaced inliers (J^T J scaled to all of them)
    std::vector<int> sample;
    const int m = static_cast<int>(inliers.size()), step = std::max(1, m / kCovariancePoints);
    for (int k = 0; k < m; k += step)
        sample.push_back(inliers[k]);
    Vec3d rvec;
    Rodrigues(R, rvec);
    const Mat Js = projectionJacobians(problem_, sample, rvec, t);
    Mat A = Js.t() * Js * (static_cast<double>(m) / sample.size());
    double sum2 = 0;
    for (int i : inliers)
        sum2 += problem_.pointSquaredError(R, t, i);
    const double sigma2 = sum2 / std::max(1, 2 * m - 6);
    Mat covariance;
    if (invert(A, covariance, DECOMP_CHOLESKY) == 0)
        return;
    covariance *= sigma2;
    const Mat Jc = projectionJacobians(problem_, candidates, rvec, t);
    for (size_t k = 0; k < candidates.size(); k++)
    {
        const Mat Jk = Jc.rowRange(2 * static_cast<int>(k), 2 * static_cast<int>(k) + 2);
        const double spread = std::sqrt(trace(Jk * covariance * Jk.t())[0]);
        const double gate = params_.threshold + kGateSigmas * spread;
        if (problem_.pointSquaredError(R, t, candidates[k]) < gate * gate)
            inliers.push_back(candidates[k]);
    }
    std::sort(inliers.begin(), inliers.end());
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
