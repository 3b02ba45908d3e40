#include "precomp.hpp"
#include "estimator/ransac/context.hpp"
#include "geometry/rotation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

// a random permutation of [0, n) (Fisher-Yates with the call's own generator)
std::vector<int> randomOrder(int n, RNG& rng)
{
    std::vector<int> order(n);
    for (int i = 0; i < n; i++)
        order[i] = i;
    for (int i = n - 1; i > 0; i--)
        std::swap(order[i], order[rng.uniform(0, i + 1)]);
    return order;
}

}  // namespace

bool BestHypothesis::improve(const Matx33d& R_, const Vec3d& t_, double cost_, int inliers_)
{
    if (!(cost_ < cost))
        return false;
    R = R_;
    t = t_;
    cost = cost_;
    inliers = inliers_;
    return true;
}

RansacContext::RansacContext(const PnPEstimator& problem_, const RansacParams& params_, RansacStats& stats_)
    : problem(problem_), params(params_), stats(stats_), thr2(params_.threshold * params_.threshold),
      rng(static_cast<uint64>(static_cast<uint32_t>(params_.randomSeed)) ^ 0x9E3779B97F4A7C15ULL),
      order(randomOrder(problem_.size(), rng)), score(problem_, order, params_.threshold)
{
}

void RansacContext::inliersOf(const Matx33d& R, const Vec3d& t, std::vector<int>& used, std::vector<double>* errors,
                              int maxCount, double thresholdScale) const
{
    if (problem.camera().distorted)
        problem.inliers(R, t, thr2 * thresholdScale * thresholdScale, used, errors, order.data(), maxCount);
    else
        score.inliers(R, t, used, errors, maxCount, thresholdScale);
}

void RansacContext::refineOn(const std::vector<int>& used, Matx33d& R, Vec3d& t, int iterations, bool finalLoss) const
{
    // (per thread, so that a large problem's copies do not fault their pages in again on every call)
    thread_local std::vector<Vec3d> P;
    thread_local std::vector<Vec2d> p;
    P.resize(used.size());
    p.resize(used.size());
    for (size_t k = 0; k < used.size(); k++)
    {
        P[k] = problem.objectPoints()[used[k]];
        p[k] = problem.imagePoints()[used[k]];
    }
    RefineSettings s;
    s.maxIterations = iterations;
    s.parameterTolerance = 1e-10;
    s.relativeCostTolerance = 1e-6;
    const int n = static_cast<int>(used.size());
    if (finalLoss && params.finalLoss != REFINE_LOSS_TRIVIAL)
    {
        s.loss = params.finalLoss;
        s.lossScale = params.finalLossScale;
        double x[6];
        toParams(R, t, x);
        refinePose(P.data(), p.data(), n, problem.camera(), x, s);
        R = rotationOf(x);
        t = Vec3d(x[3], x[4], x[5]);
        return;
    }
    refinePoseRt(P.data(), p.data(), n, problem.camera(), R, t, s);
}

}}}  // namespace cv::poly4::detail
