#include "precomp.hpp"
#include "estimator/p3p_seeds.hpp"
#include "geometry/absolute_orientation.hpp"
#include "solvers/gao_tang/p3p.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

double imageArea(const Vec2d& a, const Vec2d& b, const Vec2d& c)
{
    return std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

// A fourth point's coordinates in the frame of an object triangle: d = P - A = alpha u + beta v +
// gamma (u x v), u = B - A, v = C - A. A rigid motion maps u, v, u x v to U, V, U x V, so that the camera
// sees the point at A' + alpha U + beta V + gamma (U x V), with no rotation computed.
struct TriangleCoordinates
{
    double alpha = 0, beta = 0, gamma = 0;
    bool valid = false;
};

TriangleCoordinates triangleCoordinates(const Vec3d object[3], const Vec3d& P)
{
    TriangleCoordinates c;
    const Vec3d u = object[1] - object[0], v = object[2] - object[0], w = u.cross(v), d = P - object[0];
    const double uu = u.dot(u), uv = u.dot(v), vv = v.dot(v), ww = w.dot(w);  // (ww = uu vv - uv^2)
    if (!(ww > 0))
        return c;
    const double du = d.dot(u), dv = d.dot(v), inverse = 1.0 / ww;
    c.alpha = (vv * du - uv * dv) * inverse;
    c.beta = (uu * dv - uv * du) * inverse;
    c.gamma = d.dot(w) * inverse;
    c.valid = std::isfinite(c.alpha) && std::isfinite(c.beta) && std::isfinite(c.gamma);
    return c;
}

// the squared error (scorePoses' units: focal lengths times normalized coordinates) at which the
// camera-frame triangle X sees the fourth point; infinite where it is behind the camera
double fourthPointCost(const Vec3d X[3], const TriangleCoordinates& c, const Vec2d& xy, const CameraModel& cam)
{
    const Vec3d U = X[1] - X[0], V = X[2] - X[0];
    const Vec3d Y = X[0] + c.alpha * U + c.beta * V + c.gamma * U.cross(V);
    if (!(Y[2] > 0))
        return HUGE_VAL;
    const double iz = 1.0 / Y[2], dx = cam.fx * (Y[0] * iz - xy[0]), dy = cam.fy * (Y[1] * iz - xy[1]);
    return dx * dx + dy * dy;
}

}  // namespace

void p3pSeeds(const PnPEstimator& problem, const Vec4i& subset, int triangles, double maxCost, Scratch<PoseCandidate>& out)
{
    // (the fourth point's predicted cost and the pose's own differ by rounding: this margin keeps every
    // seed within maxCost)
    const double predictedBound = maxCost * (1 + 1e-6);
    const bool prefilter = maxCost < 1e299;
    const Vec2d* xy = problem.rays().data();
    const Vec3d* P = problem.objectPoints();
    // triangle k leaves out subset[k]; the largest in the image first (the best conditioned), each
    // next one picked from those left (one or two of four are wanted: no sort)
    double area[4];
    for (int k = 0; k < 4; k++)
        area[k] = imageArea(xy[subset[(k + 1) % 4]], xy[subset[(k + 2) % 4]], xy[subset[(k + 3) % 4]]);
    for (int m = 0; m < std::min(triangles, 4); m++)
    {
        int k = 0;
        for (int j = 1; j < 4; j++)
            k = area[j] > area[k] ? j : k;
        area[k] = -1;  // (areas are at least 0: taken)
        Vec3d object[3], unit[3];
        for (int i = 0; i < 3; i++)
        {
            const int j = subset[(k + 1 + i) % 4];
            object[i] = P[j];
            const double inverseLength = 1.0 / std::sqrt(xy[j][0] * xy[j][0] + xy[j][1] * xy[j][1] + 1.0);
            unit[i] = Vec3d(xy[j][0] * inverseLength, xy[j][1] * inverseLength, inverseLength);
        }
        double distances[4][3];
        const int n = gao_tang::solveP3PDistances(object, unit, distances);
        const TriangleCoordinates fourth = triangleCoordinates(object, P[subset[k]]);
        for (int s = 0; s < n; s++)
        {
            const Vec3d X[3] = {distances[s][0] * unit[0], distances[s][1] * unit[1], distances[s][2] * unit[2]};
            if (prefilter && fourth.valid && !(fourthPointCost(X, fourth, xy[subset[k]], problem.camera()) <= predictedBound))
                continue;
            PoseCandidate c;
            if (absoluteOrientationTriad(object, X, c.R, c.t))
                out.push_back(c);
        }
    }
}

}}}  // namespace cv::poly4::detail
