// P4Pf on coplanar points, where B of Eq. 125 is singular: the plane-to-image homography H ~ K [r1 r2 t]
// with K = diag(f, f, 1). Its columns give two constraints on w = 1/f^2, the orthogonality and the
// equal norms of K^-1 h1 and K^-1 h2 (as in Zhang's calibration, with one unknown); w is their least
// squares solution, then the pose comes from K^-1 H. A plane seen head-on (h31 = h32 = 0) leaves f free.
#include "precomp.hpp"
#include "solvers/e3q3/p4pf.hpp"

#include <Eigen/Dense>

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

namespace {

const double kCollinear = 1e-9;  // the centred points' second singular value below this of the first
const double kHeadOn = 1e-10;  // the constraints' f-free terms below this (H of unit norm): f is free

// the homography from the plane's coordinates (a, b) to the image, of unit Frobenius norm
Eigen::Matrix3d homography(const Vec2d plane[4], const Vec2d image[4])
{
    Eigen::Matrix<double, 8, 9> a;
    for (int i = 0; i < 4; i++)
    {
        const double x = plane[i][0], y = plane[i][1], u = image[i][0], v = image[i][1];
        a.row(2 * i) << x, y, 1, 0, 0, 0, -u * x, -u * y, -u;
        a.row(2 * i + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y, -v;
    }
    const Eigen::JacobiSVD<Eigen::Matrix<double, 8, 9>> svd(a, Eigen::ComputeFullV);
    const Eigen::Matrix<double, 9, 1> h = svd.matrixV().col(8);
    Eigen::Matrix3d H;
    H << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
    return H / H.norm();
}

// w = 1 / f^2 from a w + b = 0 for both constraints; false where f is not determined or not real
bool focalOf(const Eigen::Matrix3d& H, double& f)
{
    const double a1 = H(0, 0) * H(0, 1) + H(1, 0) * H(1, 1), b1 = H(2, 0) * H(2, 1);
    const double a2 = H(0, 0) * H(0, 0) + H(1, 0) * H(1, 0) - H(0, 1) * H(0, 1) - H(1, 1) * H(1, 1);
    const double b2 = H(2, 0) * H(2, 0) - H(2, 1) * H(2, 1);
    if (!(std::abs(b1) + std::abs(b2) > kHeadOn))
        return false;
    const double w = -(a1 * b1 + a2 * b2) / (a1 * a1 + a2 * a2);
    if (!(w > 0) || !std::isfinite(w))
        return false;
    f = 1 / std::sqrt(w);
    return std::isfinite(f);
}

}  // namespace

int solveNormalizedPlanar(const NormalizedP4Pf& p, NormalizedSolution out[kMaxSolutions])
{
    Matx<double, 4, 3> centred;
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            centred(i, k) = p.X[i][k];
    Matx<double, 3, 1> w;
    Matx<double, 4, 4> u;
    Matx33d E;  // rows: the plane's axes and its normal, a right-handed frame
    SVD::compute(centred, w, u, E, SVD::FULL_UV);
    if (!(w(1) > kCollinear * w(0)))
        return 0;
    if (determinant(E) < 0)
        for (int k = 0; k < 3; k++)
            E(2, k) = -E(2, k);
    Vec2d plane[4];
    for (int i = 0; i < 4; i++)
    {
        const Vec3d a = E * p.X[i];
        plane[i] = Vec2d(a[0], a[1]);
    }
    const Eigen::Matrix3d H = homography(plane, p.u);
    double f = 0;
    if (!focalOf(H, f))
        return 0;
    Vec3d m[3];
    for (int k = 0; k < 3; k++)
        m[k] = Vec3d(H(0, k) / f, H(1, k) / f, H(2, k));
    const double n1 = norm(m[0]), n2 = norm(m[1]);
    if (!(n1 > 0) || !(n2 > 0))
        return 0;
    double scale = 2 / (n1 + n2);
    if (m[2][2] * scale < 0)  // the plane's origin in front
        scale = -scale;
    const Vec3d r1 = m[0] * scale, r2 = m[1] * scale, r3 = r1.cross(r2);
    const Matx33d planeToCamera(r1[0], r2[0], r3[0], r1[1], r2[1], r3[1], r1[2], r2[2], r3[2]);
    NormalizedSolution& s = out[0];
    s.R = nearestRotation(planeToCamera * E);
    s.t = m[2] * scale;
    s.f = f;
    s.aspectError = std::abs(std::log(n1 / n2));
    return allInFront(p, s) ? 1 : 0;
}

}}}}  // namespace cv::poly4::e3q3::detail
