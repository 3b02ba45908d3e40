// Ceres least squares for solvePnPf (pose and focal length) and for hand-eye calibration on many motions.
#include "precomp.hpp"
#include "refine/focal_and_hand_eye.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

namespace cv { namespace poly4 { namespace detail {

namespace {

template <typename T>
bool finiteValue(const T& v)
{
    return ceres::isfinite(v);
}

// one point: f (x / z, y / z) - u; a point at or behind the camera fails the evaluation (Ceres rejects
// the step, where a non-finite value would make it log the residual block)
struct FocalPointResidual
{
    Vec3d X;
    Vec2d u;
    template <typename T>
    bool operator()(const T* params, T* r) const
    {
        const T P[3] = {T(X[0]), T(X[1]), T(X[2])};
        T c[3];
        ceres::AngleAxisRotatePoint(params, P, c);
        c[0] += params[3];
        c[1] += params[4];
        c[2] += params[5];
        if (!(c[2] > T(0)))
            return false;
        r[0] = params[6] * c[0] / c[2] - T(u[0]);
        r[1] = params[6] * c[1] / c[2] - T(u[1]);
        return finiteValue(r[0]) && finiteValue(r[1]);
    }
};

// one motion's (119): R_A t_X + t_A - R_X t_B - t_X
struct HandEyeResidual
{
    Matx33d RA;
    Vec3d tA, tB;
    template <typename T>
    bool operator()(const T* rotation, const T* t, T* r) const
    {
        const T b[3] = {T(tB[0]), T(tB[1]), T(tB[2])};
        T rb[3];
        ceres::AngleAxisRotatePoint(rotation, b, rb);
        for (int k = 0; k < 3; k++)
            r[k] = T(RA(k, 0)) * t[0] + T(RA(k, 1)) * t[1] + T(RA(k, 2)) * t[2] + T(tA[k]) - rb[k] - t[k];
        return true;
    }
};

ceres::Solver::Options solverOptions()
{
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = 50;
    options.parameter_tolerance = 1e-12;
    options.function_tolerance = 1e-16;
    options.gradient_tolerance = 1e-16;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    options.max_num_consecutive_invalid_steps = 1000;
    return options;
}

}  // namespace

int refineFocalPose(const Vec3d* X, const Vec2d* u, int n, double params[7], int loss, double lossScale)
{
    Matx33d R;
    Rodrigues(Vec3d(params[0], params[1], params[2]), R);
    if (!std::isfinite(focalSquaredError(X, u, n, R, Vec3d(params[3], params[4], params[5]), params[6])))
        return 0;
    double x[7];
    std::copy(params, params + 7, x);
    ceres::Problem problem;
    for (int i = 0; i < n; i++)
    {
        ceres::LossFunction* l = nullptr;
        if (loss == REFINE_LOSS_HUBER)
            l = new ceres::HuberLoss(lossScale);
        else if (loss == REFINE_LOSS_CAUCHY)
            l = new ceres::CauchyLoss(lossScale);
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<FocalPointResidual, 2, 7>(new FocalPointResidual{X[i], u[i]}), l, x);
    }
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(), &problem, &summary);
    if (std::all_of(x, x + 7, [](double v) { return std::isfinite(v); }) && x[6] > 0)
        std::copy(x, x + 7, params);
    return static_cast<int>(summary.iterations.size());
}

double focalSquaredError(const Vec3d* X, const Vec2d* u, int n, const Matx33d& R, const Vec3d& t, double f)
{
    double sum = 0;
    for (int i = 0; i < n; i++)
    {
        const Vec3d c = R * X[i] + t;
        if (!(c[2] > 0))
            return HUGE_VAL;
        const double dx = f * c[0] / c[2] - u[i][0], dy = f * c[1] / c[2] - u[i][1];
        sum += dx * dx + dy * dy;
    }
    return sum;
}

void refineHandEye(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, Matx33d& RX, Vec3d& tX)
{
    Vec3d r;
    Rodrigues(RX, r);
    double rotation[3] = {r[0], r[1], r[2]}, t[3] = {tX[0], tX[1], tX[2]};
    ceres::Problem problem;
    for (int i = 0; i < motions; i++)
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<HandEyeResidual, 3, 3, 3>(
                                     new HandEyeResidual{RA[i], tA[i], tB[i]}),
                                 nullptr, rotation, t);
    ceres::Solver::Summary summary;
    ceres::Solve(solverOptions(), &problem, &summary);
    if (!std::all_of(rotation, rotation + 3, [](double v) { return std::isfinite(v); }) ||
        !std::all_of(t, t + 3, [](double v) { return std::isfinite(v); }))
        return;
    Matx33d R;
    Rodrigues(Vec3d(rotation[0], rotation[1], rotation[2]), R);
    const Vec3d T(t[0], t[1], t[2]);
    if (handEyeSquaredError(RA, tA, tB, motions, R, T) <= handEyeSquaredError(RA, tA, tB, motions, RX, tX))
    {
        RX = R;
        tX = T;
    }
}

double handEyeSquaredError(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, const Matx33d& RX,
                           const Vec3d& tX)
{
    double sum = 0;
    for (int i = 0; i < motions; i++)
        sum += norm(RA[i] * tX + tA[i] - RX * tB[i] - tX, NORM_L2SQR);
    return sum;
}

}}}  // namespace cv::poly4::detail
