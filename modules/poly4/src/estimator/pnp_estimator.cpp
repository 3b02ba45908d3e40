#include "precomp.hpp"
#include "estimator/pnp_estimator.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

double sqNorm(const Vec3d& v)
{
    return v.dot(v);
}

}  // namespace

PnPEstimator::PnPEstimator(const PnPInput& in, SolverFamily family, std::pmr::memory_resource* arena)
    : family_(family), P_(in.objectPoints.data()), p_(in.imagePoints.data()), n_(static_cast<int>(in.objectPoints.size())),
      shape_(objectShape(P_, n_)), xy_(arena), reliable_(arena)
{
    cam_.set(in.cameraMatrix, in.distCoeffs);
    double scale2 = 0;
    for (int i = 0; i < n_; i++)
        scale2 = std::max(scale2, sqNorm(P_[i] - P_[0]));
    scale_ = std::sqrt(scale2);
}

bool PnPEstimator::degenerate() const
{
    return shape_.collinear || (n_ == 4 && hasCoincidentPoints(P_));
}

void PnPEstimator::computeRays()
{
    xy_.resize(n_);
    reliable_.clear();
    reliable_.reserve(n_);
    for (int i = 0; i < n_; i++)
    {
        const double xd = (p_[i][0] - cam_.cx) / cam_.fx, yd = (p_[i][1] - cam_.cy) / cam_.fy;
        bool ok = true;
        if (cam_.distorted)
            ok = undistortNormalized(cam_, xd, yd, xy_[i][0], xy_[i][1]);
        else
            xy_[i] = Vec2d(xd, yd);
        if (ok)
            reliable_.push_back(i);
    }
    if (reliable_.size() < 4)
    {
        reliable_.resize(n_);
        for (int i = 0; i < n_; i++)
            reliable_[i] = i;
    }
}

SeedBatch PnPEstimator::generate(const Scratch<Vec4i>& subsets, int S, int polish) const
{
    return SeedBatch(family_, P_, xy_.data(), subsets, S, polish, xy_.get_allocator().resource());
}

void PnPEstimator::scoreSeeds(const SeedBatch& batch, int begin, int end, int rankingPoints,
                              Scratch<ScoredPose>& out) const
{
    scorePoses(batch.poses(begin, end), rankingPoints, out);
}

void PnPEstimator::scorePoses(const Scratch<PoseCandidate>& poses, int rankingPoints, Scratch<ScoredPose>& out) const
{
    const int nr = static_cast<int>(reliable_.size());
    const int step = (nr + rankingPoints - 1) / rankingPoints;
    for (const PoseCandidate& c : poses)
    {
        double cost = 0;
        int behind = 0;
        for (int k = 0; k < nr; k += step)
        {
            const int i = reliable_[k];
            const Vec3d X = c.R * P_[i] + c.t;
            behind += X[2] > 0 ? 0 : 1;
            const double iz = 1.0 / X[2];
            const double dx = cam_.fx * (X[0] * iz - xy_[i][0]), dy = cam_.fy * (X[1] * iz - xy_[i][1]);
            cost += dx * dx + dy * dy;
        }
        if (!std::isfinite(cost))
            continue;
        ScoredPose s;
        s.R = c.R;
        s.t = c.t;
        s.cost = cost + behind * 1e300;  // lexicographic: fewer points behind first
        out.push_back(s);
    }
}

void PnPEstimator::inliers(const Matx33d& R, const Vec3d& t, double threshold2, std::vector<int>& out,
                           std::vector<double>* errors, const int* order, int maxCount,
                           std::vector<int>* farOffAxis) const
{
    out.clear();
    if (errors)
        errors->clear();
    if (farOffAxis)
        farOffAxis->clear();
    for (int k = 0; k < n_ && static_cast<int>(out.size()) < maxCount; k++)
    {
        const int i = order ? order[k] : k;
        const Vec3d X = R * P_[i] + t;
        if (!(X[2] > 0))
            continue;
        double uv[2];
        projectCameraPoint(cam_, X.val, uv);
        const double dx = uv[0] - p_[i][0], dy = uv[1] - p_[i][1], e2 = dx * dx + dy * dy;
        if (e2 < threshold2)
        {
            out.push_back(i);
            if (errors)
                errors->push_back(std::sqrt(e2));
        }
        else if (farOffAxis && X[0] * X[0] + X[1] * X[1] > 4 * X[2] * X[2])
            farOffAxis->push_back(i);
    }
}

double PnPEstimator::squaredError(const Matx33d& R, const Vec3d& t, bool* inFront) const
{
    return reprojectionSquaredError(P_, p_, n_, cam_, R, t, inFront);
}

double PnPEstimator::pointSquaredError(const Matx33d& R, const Vec3d& t, int i) const
{
    const Vec3d X = R * P_[i] + t;
    if (!(X[2] > 0))
        return HUGE_VAL;
    double uv[2];
    projectCameraPoint(cam_, X.val, uv);
    const double dx = uv[0] - p_[i][0], dy = uv[1] - p_[i][1];
    return dx * dx + dy * dy;
}

int PnPEstimator::refine(Matx33d& R, Vec3d& t, const RefineSettings& settings, double* squaredError,
                         bool* stopped) const
{
    return refinePoseRt(P_, p_, n_, cam_, R, t, settings, squaredError, stopped);
}

}}}  // namespace cv::poly4::detail
