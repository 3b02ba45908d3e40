// The geometry of the object points: solid, planar or collinear, the camera-plane test for planar
// images, and the mirror pose of a planar target.
#include "precomp.hpp"
#include "geometry/object_shape.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace cv { namespace poly4 { namespace detail {

namespace {

// the squared ratio of the spreads below which a set counts as nearly collinear
const double kNearlyCollinear = 1e-3;

}  // namespace

ObjectShape objectShape(const Vec3d* P, int n)
{
    ObjectShape shape;
    for (int i = 0; i < n; i++)
        shape.centre += P[i];
    shape.centre *= 1.0 / n;
    // the scatter matrix in six independent sums (a 3x3 accumulation would be one long dependency chain)
    double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
    for (int i = 0; i < n; i++)
    {
        const Vec3d& p = P[i];
        const double x = p[0] - shape.centre[0], y = p[1] - shape.centre[1], z = p[2] - shape.centre[2];
        sxx += x * x;
        sxy += x * y;
        sxz += x * z;
        syy += y * y;
        syz += y * z;
        szz += z * z;
    }
    // clearly solid (neither planar nor collinear): the axes are not needed. With eigenvalues
    // w0 <= w1 <= w2, w1 w2 <= tr^2 / 4 and w2 <= tr, so w0 / w2 >= 4 det / tr^3.
    const double tr = sxx + syy + szz;
    const double m2 = sxx * syy - sxy * sxy + sxx * szz - sxz * sxz + syy * szz - syz * syz;  // principal 2x2 minors
    const double det = sxx * (syy * szz - syz * syz) - sxy * (sxy * szz - syz * sxz) + sxz * (sxy * syz - syy * sxz);
    // w1 w2 <= m2 and w2 <= tr: w1 / w2 < 1e-3 when m2 < 1e-3 tr^2 (w0 <= w1 adds to m2 at most 2 w1 tr)
    shape.nearlyCollinear = m2 < kNearlyCollinear * tr * tr;
    if (4 * det > 1e-9 * tr * tr * tr)
    {
        shape.collinear = shape.planar = false;
        return shape;
    }
    // w0 by Newton's method on the characteristic polynomial x^3 - tr x^2 + m2 x - det from 0: the
    // polynomial is concave and increasing on [0, w0] (w0 <= tr / 3), so the steps approach w0 from
    // below and never pass it; for a planar set w0 is far below w1, which makes the first step nearly
    // exact (a nearly collinear one takes a few more). Then w1, w2 from the quadratic left, the normal as
    // the null vector of S - w0 I. (Eigen's closed form goes through acos and cos, which cost more.)
    double w0 = 0;
    for (int it = 0; it < 20 && m2 > 0; it++)
    {
        const double f = ((w0 - tr) * w0 + m2) * w0 - det, df = (3 * w0 - 2 * tr) * w0 + m2;
        if (!(f < 0) || !(df > 0))
            break;
        const double step = -f / df;
        w0 += step;
        if (step <= 1e-15 * w0)
            break;
    }
    const double sum = tr - w0, product = std::max(m2 - w0 * sum, 0.0);  // w1 + w2, w1 w2
    const double w2 = 0.5 * (sum + std::sqrt(std::max(sum * sum - 4 * product, 0.0)));
    const double w1 = w2 > 0 ? product / w2 : 0.0;
    shape.collinear = !(w1 > 1e-12 * w2);
    shape.planar = !(w0 > 1e-10 * w2);
    // the null vector of the rank-2 T = S - w0 I: the largest cross product of two of its rows
    const Vec3d rows[3] = {Vec3d(sxx - w0, sxy, sxz), Vec3d(sxy, syy - w0, syz), Vec3d(sxz, syz, szz - w0)};
    Vec3d normal = rows[0].cross(rows[1]);
    for (const Vec3d& c : {rows[0].cross(rows[2]), rows[1].cross(rows[2])})
        if (c.dot(c) > normal.dot(normal))
            normal = c;
    const double length = norm(normal);
    if (!(length > 0))
    {
        shape.collinear = true;  // (rank 1 or 0: collinear or all equal)
        return shape;
    }
    shape.normal = normal * (1.0 / length);
    // an orthonormal basis of the plane (the homography of straddlesCameraPlane does not depend on
    // which one): from the coordinate axis least aligned with the normal
    const Vec3d& u = shape.normal;
    const Vec3d e = std::abs(u[0]) <= std::abs(u[1]) && std::abs(u[0]) <= std::abs(u[2]) ? Vec3d(1, 0, 0)
                    : std::abs(u[1]) <= std::abs(u[2])                                  ? Vec3d(0, 1, 0)
                                                                                        : Vec3d(0, 0, 1);
    const Vec3d across = u.cross(e);
    shape.axis1 = across * (1.0 / norm(across));
    shape.axis2 = u.cross(shape.axis1);
    return shape;
}

namespace {

// A^T A of the DLT rows (a, b, 1, 0, 0, 0, -ua, -ub, -u) and (0, 0, 0, a, b, 1, -va, -vb, -v) of each
// correspondence: three 3x3 blocks of sums over p = (a, b, 1), p p^T, u p p^T, v p p^T and
// (u^2 + v^2) p p^T, accumulated as 4 x 6 numbers (the 9x9 outer products cost 20 times more)
Eigen::Matrix<double, 9, 9> homographyNormalMatrix(const std::vector<Vec2d>& ab, const std::vector<Vec2d>& uv,
                                                   const Vec2d& ca, const Vec2d& cu, double sa, double su)
{
    double m[4][6] = {};  // weights 1, u, v, u^2 + v^2 times (aa, ab, a, bb, b, 1)
    for (size_t k = 0; k < ab.size(); k++)
    {
        const double a = (ab[k][0] - ca[0]) * sa, b = (ab[k][1] - ca[1]) * sa;
        const double u = (uv[k][0] - cu[0]) * su, v = (uv[k][1] - cu[1]) * su;
        const double pp[6] = {a * a, a * b, a, b * b, b, 1};
        const double w[4] = {1, u, v, u * u + v * v};
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 6; j++)
                m[i][j] += w[i] * pp[j];
    }
    auto block = [&](int i) {
        Eigen::Matrix3d B;
        B << m[i][0], m[i][1], m[i][2], m[i][1], m[i][3], m[i][4], m[i][2], m[i][4], m[i][5];
        return B;
    };
    const Eigen::Matrix3d B = block(0), U = block(1), V = block(2), W = block(3);
    Eigen::Matrix<double, 9, 9> AtA = Eigen::Matrix<double, 9, 9>::Zero();
    AtA.block<3, 3>(0, 0) = B;
    AtA.block<3, 3>(3, 3) = B;
    AtA.block<3, 3>(0, 6) = -U;
    AtA.block<3, 3>(6, 0) = -U;
    AtA.block<3, 3>(3, 6) = -V;
    AtA.block<3, 3>(6, 3) = -V;
    AtA.block<3, 3>(6, 6) = W;
    return AtA;
}

// The unit eigenvector of the smallest eigenvalue of a symmetric positive semi-definite 9x9 M: a few
// steps of inverse iteration (the DLT's smallest eigenvalue is the fit's noise, far below the next
// one), checked by its residual; the full eigen-solver when they do not converge (a near-degenerate
// configuration)
Eigen::Matrix<double, 9, 1> smallestEigenvector(const Eigen::Matrix<double, 9, 9>& M)
{
    const double shift = 1e-12 * M.trace();
    Eigen::Matrix<double, 9, 9> S = M;
    S.diagonal().array() += shift;
    const Eigen::LDLT<Eigen::Matrix<double, 9, 9>> ldlt(S);
    Eigen::Matrix<double, 9, 1> h = Eigen::Matrix<double, 9, 1>::Ones().normalized();
    if (ldlt.info() == Eigen::Success)
        for (int it = 0; it < 8; it++)
        {
            const Eigen::Matrix<double, 9, 1> next = ldlt.solve(h);
            const double len = next.norm();
            if (!(len > 0) || !std::isfinite(len))
                break;
            h = next / len;
            // converged: M h is lambda h up to 1e-9 of the largest eigenvalue (at most the trace)
            const Eigen::Matrix<double, 9, 1> Mh = M * h;
            if (it >= 1 && (Mh - h.dot(Mh) * h).norm() <= 1e-9 * M.trace())
                return h;
        }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(M);
    return eig.eigenvectors().col(0);
}

}  // namespace

// Whether the image of a planar object needs the plane to cross the camera plane z = 0: the
// homography from the object plane to the normalized image, H ~ [r1 r2 t], gives each point's camera
// depth up to one common factor, (H (a, b, 1))_3. Mixed signs mean that no pose with every point in
// front of the camera explains the image (cv::projectPoints mirrors points behind the camera).
bool straddlesCameraPlane(const Vec3d* P, const Vec2d* xy, const int* used, int count,
                          const ObjectShape& shape, double minDepth)
{
    const int n = count;
    std::vector<Vec2d> ab(n), uv(n);
    Vec2d ca, cu;
    for (int k = 0; k < n; k++)
    {
        const Vec3d d = P[used[k]] - shape.centre;
        ab[k] = Vec2d(d.dot(shape.axis1), d.dot(shape.axis2));
        uv[k] = xy[used[k]];
        ca += ab[k];
        cu += uv[k];
    }
    ca *= 1.0 / n;
    cu *= 1.0 / n;
    double sa = 0, su = 0;
    for (int k = 0; k < n; k++)
    {
        sa += norm(ab[k] - ca);
        su += norm(uv[k] - cu);
    }
    if (!(sa > 0) || !(su > 0))
        return false;
    sa = n / sa;
    su = n / su;
    // DLT on Hartley-normalized coordinates: H is the null vector of A^T A
    const Eigen::Matrix<double, 9, 9> AtA = homographyNormalMatrix(ab, uv, ca, cu, sa, su);
    const Eigen::Matrix<double, 9, 1> h = smallestEigenvector(AtA);
    // the third row of H in normalized coordinates is the depth's: w = h6 a + h7 b + h8
    std::vector<double> w(n);
    double largest = 0;
    for (int k = 0; k < n; k++)
    {
        const double a = (ab[k][0] - ca[0]) * sa, b = (ab[k][1] - ca[1]) * sa;
        w[k] = h[6] * a + h[7] * b + h[8];
        if (std::abs(w[k]) > std::abs(largest))
            largest = w[k];
    }
    for (int k = 0; k < n; k++)
        if (w[k] * largest < -minDepth * largest * largest)
            return true;
    return false;
}

bool hasCoincidentPoints(const Vec3d P[4])
{
    double scale = 0, smallest = DBL_MAX;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
        {
            const double d = (P[i] - P[j]).dot(P[i] - P[j]);
            scale = std::max(scale, d);
            smallest = std::min(smallest, d);
        }
    return !(smallest > 1e-12 * scale);
}

// The other local minimum of a planar target (the two-fold ambiguity): the plane normal mirrored
// about the line of sight through the object centre, turned about that centre.
void flippedPlanarPose(const Matx33d& R, const Vec3d& t, const Vec3d& objectCentre, const Vec3d& objectNormal,
                       Matx33d& R2, Vec3d& t2)
{
    const Vec3d c = R * objectCentre + t, v = c * (1.0 / norm(c));
    const Vec3d n = R * objectNormal, n2 = 2 * n.dot(v) * v - n;
    // the least rotation taking the unit vector n to n2, from the quaternion (1 + cos, n x n2) made unit
    // length: a rotation to rounding however close n2 comes to -n (the Rodrigues form's 1 / (1 + cos)
    // amplified rounding there into a non-rigid matrix); n2 = -n (the line of sight in the plane) has
    // no least rotation and keeps R, as a vanishing turn does
    const Vec3d a = n.cross(n2);
    const double w = 1 + n.dot(n2), q2 = w * w + a.dot(a);
    Matx33d Q = Matx33d::eye();
    if (q2 > 1e-24)
    {
        const double s = 1 / std::sqrt(q2), qw = w * s, qx = a[0] * s, qy = a[1] * s, qz = a[2] * s;
        Q = Matx33d(1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy - qw * qz), 2 * (qx * qz + qw * qy),
                    2 * (qx * qy + qw * qz), 1 - 2 * (qx * qx + qz * qz), 2 * (qy * qz - qw * qx),
                    2 * (qx * qz - qw * qy), 2 * (qy * qz + qw * qx), 1 - 2 * (qx * qx + qy * qy));
    }
    R2 = Q * R;
    t2 = c - R2 * objectCentre;
}

}}}  // namespace cv::poly4::detail
