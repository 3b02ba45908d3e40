#include "precomp.hpp"
#include "geometry/camera_model.hpp"

#include <ceres/jet.h>
#include <cstring>

namespace cv { namespace poly4 { namespace detail {

void CameraModel::set(const Matx33d& K, const Vec<double, 14>& dist)
{
    // skew and the last row are ignored, as cv::projectPoints and cv::undistortPoints do
    fx = K(0, 0);
    fy = K(1, 1);
    cx = K(0, 2);
    cy = K(1, 2);
    // a coefficient is non-zero when a bit other than its sign is set (an OR the compiler vectorizes,
    // where a compare and branch per coefficient showed in a 4-point call's profile)
    const uint64 magnitude = ~(1ULL << 63);
    uint64 nonZero = 0;
    for (int i = 0; i < 14; i++)
    {
        k[i] = dist.val[i];
        uint64 bits;
        std::memcpy(&bits, &k[i], sizeof(bits));
        nonZero |= bits & magnitude;
    }
    distorted = nonZero != 0;
    rational = k[5] != 0 || k[6] != 0 || k[7] != 0;
    thinPrism = k[8] != 0 || k[9] != 0 || k[10] != 0 || k[11] != 0;
    tilted = k[12] != 0 || k[13] != 0;
    if (!tilted)
        tilt = Matx33d::eye();
    else
    {
        // the same matrix as OpenCV's computeTiltProjectionMatrix(tau_x, tau_y)
        const double cX = std::cos(k[12]), sX = std::sin(k[12]), cY = std::cos(k[13]), sY = std::sin(k[13]);
        const Matx33d rotX(1, 0, 0, 0, cX, sX, 0, -sX, cX);
        const Matx33d rotY(cY, 0, -sY, 0, 1, 0, sY, 0, cY);
        const Matx33d rotXY = rotY * rotX;
        const Matx33d projZ(rotXY(2, 2), 0, -rotXY(0, 2), 0, rotXY(2, 2), -rotXY(1, 2), 0, 0, 1);
        tilt = projZ * rotXY;
    }
}

}}}  // namespace cv::poly4::detail

namespace cv { namespace poly4 { namespace detail {

bool undistortNormalized(const CameraModel& m, double xd, double yd, double& x, double& y)
{
    // Newton's method on distort(x, y) = (xd, yd) with a halving line search, from (xd, yd). OpenCV's
    // fixed-point iteration (cv::undistortPoints) diverges where the distortion terms exceed the
    // undistorted radius (e.g. k2 r^4 > r far off axis); Newton converges monotonically there.
    typedef ceres::Jet<double, 2> J2;
    x = xd;
    y = yd;
    auto residual = [&](double px, double py, double& fx, double& fy) {
        double dx, dy;
        distortNormalized(m, px, py, dx, dy);
        fx = dx - xd;
        fy = dy - yd;
        return fx * fx + fy * fy;
    };
    double fx, fy;
    double cost = residual(x, y, fx, fy);
    const double scale = 1 + xd * xd + yd * yd, tolerance = 1e-30 * scale;
    for (int it = 0; it < 100 && cost > tolerance; it++)
    {
        J2 xj(x, 0), yj(y, 1), dxj, dyj;
        distortNormalized(m, xj, yj, dxj, dyj);
        const double a = dxj.v[0], b = dxj.v[1], c = dyj.v[0], d = dyj.v[1], det = a * d - b * c;
        if (!(std::abs(det) > 0) || !std::isfinite(det))
            break;
        const double sx = (d * fx - b * fy) / det, sy = (a * fy - c * fx) / det;
        double t = 1;
        bool improved = false;
        for (int halving = 0; halving < 30; halving++, t *= 0.5)
        {
            double gx, gy;
            const double nx = x - t * sx, ny = y - t * sy, c2 = residual(nx, ny, gx, gy);
            if (c2 < cost)
            {
                x = nx;
                y = ny;
                fx = gx;
                fy = gy;
                cost = c2;
                improved = true;
                break;
            }
        }
        if (!improved)
            break;
    }
    // converged to the image point to 1e-12 of its size
    return cost <= 1e-24 * scale && std::isfinite(x) && std::isfinite(y);
}

}}}  // namespace cv::poly4::detail
