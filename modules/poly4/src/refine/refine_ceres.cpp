// Pose refinement with a robust loss through ceres::Solve, and the squared reprojection error. (The
// trivial loss runs ceres::TinySolver, refine_tiny.impl.hpp, on the instruction set of the dispatch
// table's row: dispatch/refinement.cpp chooses.)
#include "precomp.hpp"
#include "refine/refine.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

namespace cv { namespace poly4 { namespace detail {

namespace {

template <typename T>
void pointResidual(const CameraModel& cam, const Vec3d& P, const Vec2d& p, const T* params, T* r)
{
    const T Pw[3] = {T(P[0]), T(P[1]), T(P[2])};
    T X[3], uv[2];
    ceres::AngleAxisRotatePoint(params, Pw, X);
    X[0] += params[3];
    X[1] += params[4];
    X[2] += params[5];
    projectCameraPoint(cam, X, uv);
    r[0] = uv[0] - p[0];
    r[1] = uv[1] - p[1];
}

inline bool finite(double v)
{
    return std::isfinite(v);
}
template <int N>
inline bool finite(const ceres::Jet<double, N>& j)
{
    return std::isfinite(j.a) && j.v.allFinite();  // the value and every derivative
}

// One point, for ceres::Problem with a robust loss.
struct PointResidual
{
    Vec3d P;
    Vec2d p;
    const CameraModel* cam;
    // a non-finite residual (a point at or behind the camera centre, an overflow) is reported as a
    // failed evaluation: Ceres then rejects the step silently, where a non-finite value makes it log
    // the whole residual block to stderr through glog
    template <typename T>
    bool operator()(const T* params, T* residuals) const
    {
        pointResidual(*cam, P, p, params, residuals);
        return finite(residuals[0]) && finite(residuals[1]);
    }
};

}  // namespace

int refinePoseRobust(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, double params[6],
                 const RefineSettings& s)
{
    double x[6];
    std::copy(params, params + 6, x);
    // a start where some residual or derivative is not finite is left as it is: Ceres would log its
    // failed first evaluation to stderr (whatever the logging_type), and has nothing to descend from
    typedef ceres::Jet<double, 6> Jet6;
    Jet6 start[6];
    for (int k = 0; k < 6; k++)
        start[k] = Jet6(x[k], k);
    for (int i = 0; i < n; i++)
    {
        Jet6 r[2];
        pointResidual(cam, P[i], p[i], start, r);
        if (!finite(r[0]) || !finite(r[1]))
            return 0;
    }
    ceres::Problem problem;
    for (int i = 0; i < n; i++)
    {
        ceres::LossFunction* loss = nullptr;
        if (s.loss == REFINE_LOSS_HUBER)
            loss = new ceres::HuberLoss(s.lossScale);
        else if (s.loss == REFINE_LOSS_CAUCHY)
            loss = new ceres::CauchyLoss(s.lossScale);
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointResidual, 2, 6>(new PointResidual{P[i], p[i], &cam}),
                                 loss, x);
    }
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = s.maxIterations;
    options.parameter_tolerance = s.parameterTolerance;
    options.function_tolerance = 1e-16;
    options.gradient_tolerance = 1e-16;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    // Ceres logs "Number of consecutive invalid steps ..." to stderr when it gives up after this many
    // trial points without a finite cost; the trust region shrinks at each one instead, until the step
    // or iteration limit ends the run as usual
    options.max_num_consecutive_invalid_steps = 1000;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (std::all_of(x, x + 6, [](double v) { return std::isfinite(v); }))
        std::copy(x, x + 6, params);
    return static_cast<int>(summary.iterations.size());
}


double reprojectionSquaredError(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, const Matx33d& R,
                                  const Vec3d& t, bool* inFront)
{
    double sum = 0;
    bool front = true;
    for (int i = 0; i < n; i++)
    {
        const Vec3d X = R * P[i] + t;
        front = front && X[2] > 0;
        double uv[2];
        projectCameraPoint(cam, X.val, uv);
        const double dx = uv[0] - p[i][0], dy = uv[1] - p[i][1];
        sum += dx * dx + dy * dy;
    }
    if (inFront)
        *inFront = front;
    return sum;
}

}}}  // namespace cv::poly4::detail
