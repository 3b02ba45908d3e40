// A pose and focal length from N points, with and without outliers, on P4Pf's minimal solutions.
#include "precomp.hpp"
#include "estimator/focal_pose.hpp"
#include "estimator/ransac/termination.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "refine/focal_and_hand_eye.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kSubsets = 16;        // four-point subsets tried by estimateFocalPose
const int kScoredPoints = 64;   // points a candidate is scored on
const int kSampleTries = 100;   // draws of four distinct points before a sample is given up
// at most this many samples, whatever maxIterations says: 0.999 confidence down to 14% inliers, and a
// bound of about half a second on a call that finds no consensus
const int kMaxSamples = 20000;

struct Points
{
    const Vec3d* X;
    const Vec2d* u;
    int n;
};

// every minimal solution of the four points at idx, through fn(pose)
template <typename Fn>
void forEachSolution(const Points& p, const int idx[4], Fn fn)
{
    Vec3d X[4];
    Vec2d u[4];
    for (int k = 0; k < 4; k++)
    {
        X[k] = p.X[idx[k]];
        u[k] = p.u[idx[k]];
    }
    Matx33d R[e3q3::kMaxSolutions];
    Vec3d t[e3q3::kMaxSolutions];
    double f[e3q3::kMaxSolutions];
    const int k = e3q3::solveP4Pf(X, u, R, t, f);
    for (int s = 0; s < k; s++)
        fn(FocalPose{R[s], t[s], f[s]});
}

// four distinct indices; false where n < 4
bool drawSample(RNG& rng, int n, int idx[4])
{
    for (int k = 0; k < 4; k++)
    {
        int tries = 0;
        do
            idx[k] = rng.uniform(0, n);
        while (std::find(idx, idx + k, idx[k]) != idx + k && ++tries < kSampleTries);
        if (tries >= kSampleTries)
            return false;
    }
    return true;
}

double scoreOnSpread(const Points& p, const FocalPose& c)
{
    const int step = std::max(1, p.n / kScoredPoints);
    double sum = 0;
    for (int i = 0; i < p.n; i += step)
        sum += focalSquaredError(p.X + i, p.u + i, 1, c.R, c.t, c.f);
    return sum;
}

void refine(const Points& p, FocalPose& pose, int loss = 0, double lossScale = 1)
{
    Vec3d r;
    Rodrigues(pose.R, r);
    double params[7] = {r[0], r[1], r[2], pose.t[0], pose.t[1], pose.t[2], pose.f};
    if (refineFocalPose(p.X, p.u, p.n, params, loss, lossScale) == 0)
        return;
    Rodrigues(Vec3d(params[0], params[1], params[2]), pose.R);
    pose.t = Vec3d(params[3], params[4], params[5]);
    pose.f = params[6];
}

// the truncated squared error at threshold^2, stopping once it exceeds `bound`
double msac(const Points& p, const FocalPose& c, double threshold2, double bound)
{
    double sum = 0;
    for (int i = 0; i < p.n && sum < bound; i++)
        sum += std::min(focalSquaredError(p.X + i, p.u + i, 1, c.R, c.t, c.f), threshold2);
    return sum;
}

std::vector<int> inliersOf(const Points& p, const FocalPose& c, double threshold2)
{
    std::vector<int> in;
    for (int i = 0; i < p.n; i++)
        if (focalSquaredError(p.X + i, p.u + i, 1, c.R, c.t, c.f) < threshold2)
            in.push_back(i);
    return in;
}

// the pose refined on the points at `indices` (with the loss), kept if it does not raise the MSAC cost
// (`cost`, the pose's own); returns the cost of the pose kept
double refineOnInliers(const Points& p, const std::vector<int>& indices, FocalPose& pose, double threshold2,
                       double cost, int loss, double lossScale)
{
    std::vector<Vec3d> X;
    std::vector<Vec2d> u;
    for (int i : indices)
    {
        X.push_back(p.X[i]);
        u.push_back(p.u[i]);
    }
    FocalPose refined = pose;
    refine(Points{X.data(), u.data(), static_cast<int>(X.size())}, refined, loss, lossScale);
    const double refinedCost = msac(p, refined, threshold2, HUGE_VAL);
    if (!(refinedCost <= cost))
        return cost;
    pose = refined;
    return refinedCost;
}

}  // namespace

bool estimateFocalPose(const Vec3d* X, const Vec2d* u, int n, FocalPose& pose)
{
    const Points p{X, u, n};
    RNG rng(0x50345066);
    std::vector<int> order(n);
    for (int i = 0; i < n; i++)
        order[i] = i;
    double best = HUGE_VAL;
    const int subsets = n == 4 ? 1 : kSubsets;
    for (int s = 0; s < subsets; s++)
    {
        int idx[4];
        if (4 * (s + 1) <= n)  // disjoint subsets of a shuffled order first: every point once
        {
            if (s == 0)
                randShuffle(order, 1.0, &rng);
            std::copy(order.begin() + 4 * s, order.begin() + 4 * s + 4, idx);
        }
        else if (!drawSample(rng, n, idx))
            continue;
        forEachSolution(p, idx, [&](const FocalPose& c) {
            const double e = scoreOnSpread(p, c);
            if (e < best)
            {
                best = e;
                pose = c;
            }
        });
    }
    if (!std::isfinite(best))
        return false;
    refine(p, pose);
    return true;
}

bool ransacFocalPose(const Vec3d* X, const Vec2d* u, int n, const RansacParams& params, FocalPose& pose,
                     std::vector<int>& inliers, RansacStats& stats)
{
    const Points p{X, u, n};
    const double threshold2 = params.threshold * params.threshold;
    RNG rng(static_cast<uint64>(static_cast<unsigned>(params.randomSeed)));
    double best = HUGE_VAL;
    int needed = std::min(params.maxIterations, kMaxSamples);
    stats = RansacStats();
    for (int it = 0; it < needed; it++)
    {
        int idx[4];
        if (!drawSample(rng, n, idx))
            break;
        stats.iterations++;
        stats.seedsDrawn++;
        forEachSolution(p, idx, [&](FocalPose c) {
            stats.poses++;
            double e = msac(p, c, threshold2, best);  // (below `best`, it ran over every point)
            if (!(e < best))
                return;
            stats.posesScored++;
            if (params.localOptimization)
                e = refineOnInliers(p, inliersOf(p, c, threshold2), c, threshold2, e, 0, 1);
            best = e;
            pose = c;
            const int count = static_cast<int>(inliersOf(p, c, threshold2).size());
            needed = std::min(needed, familiesNeeded(count, n, 1, params.confidence, params.maxIterations));
        });
    }
    if (!std::isfinite(best))
        return false;
    refineOnInliers(p, inliersOf(p, pose, threshold2), pose, threshold2, best, params.finalLoss, params.finalLossScale);
    inliers = inliersOf(p, pose, threshold2);
    stats.inliers = static_cast<int>(inliers.size());
    return inliers.size() >= 4;
}

}}}  // namespace cv::poly4::detail
