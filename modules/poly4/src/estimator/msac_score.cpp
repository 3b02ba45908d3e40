#include "precomp.hpp"
#include "estimator/msac_score.hpp"
#include "dispatch/kernel_table.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kFirstCheckpoint = 16, kLastCheckpoint = 1024;

}  // namespace

MsacScore::MsacScore(const PnPEstimator& problem, const std::vector<int>& order, double threshold)
    : order_(order), fx_(problem.camera().fx), fy_(problem.camera().fy), threshold2_(threshold * threshold)
{
    const size_t n = order.size();
    X_.resize(n);
    Y_.resize(n);
    Z_.resize(n);
    u_.resize(n);
    v_.resize(n);
    for (size_t k = 0; k < n; k++)
    {
        const Vec3d& P = problem.objectPoints()[order[k]];
        const Vec2d& xy = problem.rays()[order[k]];
        X_[k] = P[0];
        Y_[k] = P[1];
        Z_[k] = P[2];
        u_[k] = xy[0];
        v_[k] = xy[1];
    }
}

MsacKernelArgs MsacScore::args(const Matx33d& R, const Vec3d& t) const
{
    MsacKernelArgs a;
    a.X = X_.data();
    a.Y = Y_.data();
    a.Z = Z_.data();
    a.u = u_.data();
    a.v = v_.data();
    std::copy(R.val, R.val + 9, a.R);
    std::copy(t.val, t.val + 3, a.t);
    a.fx = fx_;
    a.fy = fy_;
    a.threshold2 = threshold2_;
    a.errors2 = nullptr;
    return a;
}

void MsacScore::inliers(const Matx33d& R, const Vec3d& t, std::vector<int>& out, std::vector<double>* errors,
                        int maxCount, double thresholdScale) const
{
    const int n = static_cast<int>(X_.size()), chunk = 256;
    const double threshold2 = threshold2_ * thresholdScale * thresholdScale;
    out.clear();
    if (errors)
        errors->clear();
    MsacKernelArgs a = args(R, t);
    a.threshold2 = threshold2;
    double e2[chunk];
    a.errors2 = e2;
    const MsacKernel kernel = kernelsFor(n).msac;
    for (int begin = 0; begin < n && static_cast<int>(out.size()) < maxCount; begin += chunk)
    {
        a.begin = begin;
        a.end = std::min(n, begin + chunk);
        kernel(a);
        for (int i = begin; i < a.end && static_cast<int>(out.size()) < maxCount; i++)
            if (e2[i - begin] < threshold2)
            {
                out.push_back(order_[i]);
                if (errors)
                    errors->push_back(std::sqrt(e2[i - begin]));
            }
    }
}

double MsacScore::cost(const Matx33d& R, const Vec3d& t, double bound, int* inliers) const
{
    const int n = static_cast<int>(X_.size());
    MsacKernelArgs a = args(R, t);
    const MsacKernel kernel = kernelsFor(n).msac;
    const double perPoint = bound / n, spread = 1.5 * threshold2_;  // 3 standard deviations of threshold2 / 2
    double cost = 0;
    int below = 0;
    // the prefixes [0, 16), [16, 32), [32, 64), ... [512, 1024), then the rest in one call (past the
    // checkpoints that bail most hypotheses out)
    for (int begin = 0; begin < n;)
    {
        const int end = begin == 0 ? std::min(n, kFirstCheckpoint) : (begin >= kLastCheckpoint ? n : std::min(n, 2 * begin));
        a.begin = begin;
        a.end = end;
        kernel(a);
        cost += a.cost;
        below += a.inliers;
        if (end < n && cost > perPoint * end + spread * std::sqrt(static_cast<double>(end)))
            return HUGE_VAL;
        begin = end;
    }
    if (inliers)
        *inliers = below;
    return cost;
}

}}}  // namespace cv::poly4::detail
