#include "precomp.hpp"
#include "estimator/ransac/final_refinement.hpp"
#include "estimator/ransac/local_optimization.hpp"

#include <climits>

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kFinalRounds = 2;  // refine, take the inliers again, refine again
const int kFinalIterations = 30;
// before those, a local refinement on the inliers of twice the threshold, kept where it lowers the
// MSAC cost (the wide first step of the shrinking threshold of LO+, Lebeda, Matas and Chum 2012): with
// few inliers the best hypothesis can leave a true inlier just beyond the threshold, and the pose
// refined without it stays in that basin (the narrower steps of LO+ add nothing on the scenes of
// doc/benchmarks_archive.md)
const double kWidenedThresholdScale = 2.0;
const int kWidenedPoints = 256;      // that step refines on at most this many inliers
const int kFinalFirstPoints = 1024;  // the first final round refines on at most this many inliers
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

// adds to `inliers` the `candidates` (far off axis) within kGateSigmas of their predicted position
void admitFarOffAxis(const RansacContext& c, const Matx33d& R, const Vec3d& t, const std::vector<int>& candidates,
                     std::vector<int>& inliers)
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
    const Mat Js = projectionJacobians(c.problem, sample, rvec, t);
    Mat A = Js.t() * Js * (static_cast<double>(m) / sample.size());
    double sum2 = 0;
    for (int i : inliers)
        sum2 += c.problem.pointSquaredError(R, t, i);
    const double sigma2 = sum2 / std::max(1, 2 * m - 6);
    Mat covariance;
    if (invert(A, covariance, DECOMP_CHOLESKY) == 0)
        return;
    covariance *= sigma2;
    const Mat Jc = projectionJacobians(c.problem, candidates, rvec, t);
    for (size_t k = 0; k < candidates.size(); k++)
    {
        const Mat Jk = Jc.rowRange(2 * static_cast<int>(k), 2 * static_cast<int>(k) + 2);
        const double spread = std::sqrt(trace(Jk * covariance * Jk.t())[0]);
        const double gate = c.params.threshold + kGateSigmas * spread;
        if (c.problem.pointSquaredError(R, t, candidates[k]) < gate * gate)
            inliers.push_back(candidates[k]);
    }
    std::sort(inliers.begin(), inliers.end());
}

// the rounds on the inliers within the noise level: the first on a random sample of them (the first
// ones in the random order: no pass over every point), the second on all of them
void refineOnInliers(const RansacContext& c, Matx33d& R, Vec3d& t)
{
    std::vector<int> used, fitted;
    std::vector<double> errors;
    for (int round = 0; round < kFinalRounds; round++)
    {
        c.inliersOf(R, t, used, &errors, round == 0 ? kFinalFirstPoints : INT_MAX);
        if (static_cast<int>(used.size()) < kMinInliers)
            break;
        std::vector<int> fit = withinNoise(used, errors);
        if (fit == fitted)  // the problem the last round solved: (R, t) is its minimum already
            break;
        Matx33d R2 = R;
        Vec3d t2 = t;
        c.refineOn(fit, R2, t2, kFinalIterations, true);
        if (!std::isfinite(t2[0] + t2[1] + t2[2]))
            break;
        R = R2;
        t = t2;
        fitted = std::move(fit);
    }
}

}  // namespace

bool finalRefinement(RansacContext& c, Matx33d& R, Vec3d& t, std::vector<int>& inliers)
{
    if (c.best.cost == HUGE_VAL)
        return false;
    localStep(c, kWidenedThresholdScale, kWidenedPoints);
    R = c.best.R;
    t = c.best.t;
    refineOnInliers(c, R, t);
    std::vector<int> farOffAxis;
    c.problem.inliers(R, t, c.thr2, inliers, nullptr, nullptr, INT_MAX, &farOffAxis);
    if (static_cast<int>(inliers.size()) < kMinInliers)
        return false;
    admitFarOffAxis(c, R, t, farOffAxis, inliers);
    return true;
}

}}}  // namespace cv::poly4::detail
