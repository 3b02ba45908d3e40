// Ceres least squares for solvePnPf (pose and focal length) and for hand-eye calibration on many motions.
#include "precomp.hpp"
#include "geometry/rotation.hpp"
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

double descendHandEye(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, Matx33d& RX, Vec3d& tX,
                      int iterations)
{
    double cost = handEyeSquaredError(RA, tA, tB, motions, RX, tX), lambda = 1e-3;
    for (int it = 0; it < iterations && cost > 0 && std::isfinite(cost); it++)
    {
        // r_i = R_A t + t_A - R t_B - t: dr / domega = [R t_B]x (R <- exp(omega) R), dr / dt = R_A - I
        Matx66d jtj = Matx66d::zeros();
        Vec6d jtr;
        for (int i = 0; i < motions; i++)
        {
            const Vec3d v = RX * tB[i], r = RA[i] * tX + tA[i] - v - tX;
            const Matx33d dw(0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0), dt = RA[i] - Matx33d::eye();
            Matx<double, 3, 6> J;
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                {
                    J(a, b) = dw(a, b);
                    J(a, 3 + b) = dt(a, b);
                }
            jtj += J.t() * J;
            jtr += J.t() * r;
        }
        Matx66d damped = jtj;
        for (int k = 0; k < 6; k++)
            damped(k, k) += lambda * (jtj(k, k) + 1e-12);
        Vec6d d;
        if (!solve(damped, -jtr, d, DECOMP_CHOLESKY))
            break;
        const double w[3] = {d[0], d[1], d[2]};
        const Matx33d R = rotationOf(w) * RX;
        const Vec3d t = tX + Vec3d(d[3], d[4], d[5]);
        const double next = handEyeSquaredError(RA, tA, tB, motions, R, t);
        if (next < cost)
        {
            const bool converged = next > (1 - 1e-10) * cost;
            RX = R;
            tX = t;
            cost = next;
            lambda = std::max(lambda * 0.1, 1e-12);
            if (converged)
                break;
        }
        else
            lambda *= 10;
    }
    return cost;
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
