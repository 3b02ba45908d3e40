// Pose refinement with Ceres: one templated residual (camera_model.hpp) behind both solvers.
#include "precomp.hpp"
#include "refine.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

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

// All points in one functor, for ceres::TinySolver.
struct AllPointsResidual
{
    enum { NUM_RESIDUALS = Eigen::Dynamic, NUM_PARAMETERS = 6 };
    const Vec3d* P;
    const Vec2d* p;
    int n;
    const CameraModel* cam;

    int NumResiduals() const { return 2 * n; }
    template <typename T>
    bool operator()(const T* params, T* residuals) const
    {
        for (int i = 0; i < n; i++)
            pointResidual(*cam, P[i], p[i], params, residuals + 2 * i);
        return true;
    }
};

// One point, for ceres::Problem with a robust loss.
struct PointResidual
{
    Vec3d P;
    Vec2d p;
    const CameraModel* cam;
    template <typename T>
    bool operator()(const T* params, T* residuals) const
    {
        pointResidual(*cam, P, p, params, residuals);
        return true;
    }
};

int refineTiny(const AllPointsResidual& f, double params[6], const RefineSettings& s)
{
    using AutoDiff = ceres::TinySolverAutoDiffFunction<AllPointsResidual, Eigen::Dynamic, 6>;
    AutoDiff function(f);
    ceres::TinySolver<AutoDiff> solver;
    // scale-free stopping: only the relative step size and the iteration count end the run (the
    // absolute cost and gradient thresholds of TinySolver would stop early at tiny focal lengths)
    solver.options.max_num_iterations = s.maxIterations + 1;  // TinySolver counts from 1
    solver.options.parameter_tolerance = s.parameterTolerance;
    solver.options.gradient_tolerance = 0;
    solver.options.function_tolerance = 0;
    solver.options.cost_threshold = 0;
    Eigen::Matrix<double, 6, 1> x;
    for (int i = 0; i < 6; i++)
        x[i] = params[i];
    solver.Solve(function, &x);
    if (x.allFinite())
        for (int i = 0; i < 6; i++)
            params[i] = x[i];
    return solver.summary.iterations;
}

int refineRobust(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, double params[6],
                 const RefineSettings& s)
{
    double x[6];
    std::copy(params, params + 6, x);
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
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    if (std::all_of(x, x + 6, [](double v) { return std::isfinite(v); }))
        std::copy(x, x + 6, params);
    return static_cast<int>(summary.iterations.size());
}

}  // namespace

int refinePose(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, double params[6],
               const RefineSettings& s)
{
    if (s.loss == REFINE_LOSS_TRIVIAL)
        return refineTiny(AllPointsResidual{P, p, n, &cam}, params, s);
    return refineRobust(P, p, n, cam, params, s);
}

double reprojectionSquaredError(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam,
                                const double params[6], bool* inFront)
{
    Matx33d R;
    Rodrigues(Vec3d(params[0], params[1], params[2]), R);
    const Vec3d t(params[3], params[4], params[5]);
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
