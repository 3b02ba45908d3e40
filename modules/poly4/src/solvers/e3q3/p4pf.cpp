// P4Pf as E3Q3: the appendix's A.4 and the main paper's 5.1 (design.md, "P4Pf").
//
// P = diag(1, 1, w) [R t] up to scale, w = 1/f. The third row of u_i x (P X_i) = 0 is linear in the
// first two rows of P: four points leave a 4-dimensional null space, v = g1 n1 + g2 n2 + g3 n3 + n4
// (124). One of the other two rows per point gives B p3 = C [g, 1] (125), p3 = D [g, 1] (126). The
// rows r1, r2, r3 of P's left 3 x 3 block are then affine in g, and the three orthogonality
// constraints r1.r2 = r1.r3 = r2.r3 = 0 are three quadrics in g: the 3Q3. The fourth constraint,
// |r1| = |r2|, holds at the true solution and ranks the others.
#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "solvers/e3q3/p4pf.hpp"

#include <algorithm>

namespace cv { namespace poly4 { namespace e3q3 {

namespace detail {

namespace {

const double kCoplanar = 1e-9;    // the tetrahedron's volume below this of its edges' product: coplanar
const int kPolarSteps = 12;       // Newton steps toward the nearest rotation
const double kSingularB = 1e-12;  // |det B| relative to the product of its rows' norms
const double kAspect = 2.0;       // f_x / f_y beyond this (or its inverse) is not a square-pixel camera
const double kSamePolished = 1e-6; // two polished solutions this close (relative) are one minimum

using Matrix34 = Eigen::Matrix<double, 3, 4>;

// the three quadrics a . b of two affine maps g -> A [g, 1], in Eq. 1's monomial order
void productQuadric(const Matrix34& a, const Matrix34& b, double c[10])
{
    const Eigen::Matrix4d s = a.transpose() * b;
    c[0] = s(0, 0);
    c[1] = s(1, 1);
    c[2] = s(2, 2);
    c[3] = s(0, 1) + s(1, 0);
    c[4] = s(0, 2) + s(2, 0);
    c[5] = s(1, 2) + s(2, 1);
    c[6] = s(0, 3) + s(3, 0);
    c[7] = s(1, 3) + s(3, 1);
    c[8] = s(2, 3) + s(3, 2);
    c[9] = s(3, 3);
}

// the null space of the third rows (124), and D of (126); false where B is singular
bool parametrize(const NormalizedP4Pf& p, Eigen::Matrix<double, 8, 4>& nullSpace, Eigen::Matrix4d& d)
{
    Eigen::Matrix<double, 8, 4> mt;  // M^T: column i is point i's third-row equation
    for (int i = 0; i < 4; i++)
    {
        const Eigen::Vector4d x(p.X[i][0], p.X[i][1], p.X[i][2], 1);
        mt.col(i) << -p.u[i][1] * x, p.u[i][0] * x;
    }
    const Eigen::Matrix<double, 8, 8> q = mt.householderQr().householderQ();
    nullSpace = q.rightCols<4>();
    Eigen::Matrix4d b, c;
    double rowNorms = 1;
    for (int i = 0; i < 4; i++)
    {
        // the second row of (122), (p1 . X) - u (p3 . X) = 0, or the first, (p2 . X) - v (p3 . X) = 0
        const bool useU = std::abs(p.u[i][0]) >= std::abs(p.u[i][1]);
        const Eigen::RowVector4d x(p.X[i][0], p.X[i][1], p.X[i][2], 1);
        b.row(i) = (useU ? p.u[i][0] : p.u[i][1]) * x;
        c.row(i) = x * nullSpace.block<4, 4>(useU ? 0 : 4, 0);
        rowNorms *= b.row(i).norm();
    }
    const Eigen::PartialPivLU<Eigen::Matrix4d> lu(b);
    if (!(std::abs(lu.determinant()) > kSingularB * rowNorms))
        return false;
    d = lu.solve(c);
    return true;
}

// the pose and focal lengths of one solution g; false unless all four points are in front
bool poseOf(const NormalizedP4Pf& p, const Eigen::Matrix<double, 8, 4>& n, const Eigen::Matrix4d& d, const double g[3],
            NormalizedSolution& s)
{
    const Eigen::Vector4d a(g[0], g[1], g[2], 1);
    const Eigen::Matrix<double, 8, 1> v = n * a;
    Matrix34 P;
    P.row(0) = v.head<4>().transpose();
    P.row(1) = v.tail<4>().transpose();
    P.row(2) = (d * a).transpose();
    if (P.leftCols<3>().determinant() < 0)
        P = -P;
    const double n3 = P.block<1, 3>(2, 0).norm();
    if (!(n3 > 0))
        return false;
    P /= n3;
    const double fx = P.block<1, 3>(0, 0).norm(), fy = P.block<1, 3>(1, 0).norm();
    if (!(fx > 0) || !(fy > 0) || !(std::max(fx / fy, fy / fx) < kAspect))
        return false;
    Matx33d r;
    for (int k = 0; k < 3; k++)
    {
        r(0, k) = P(0, k) / fx;
        r(1, k) = P(1, k) / fy;
        r(2, k) = P(2, k);
    }
    s.R = nearestRotation(r);
    s.t = Vec3d(P(0, 3) / fx, P(1, 3) / fy, P(2, 3));
    s.f = 0.5 * (fx + fy);
    s.aspectError = std::abs(std::log(fx / fy));
    return allInFront(p, s);
}

// two polished solutions within kSamePolished of each other: in R, t (the normalized object is of
// radius 1) and f, relative
bool samePolished(const NormalizedSolution& a, const NormalizedSolution& b)
{
    const double tScale = 1 + std::max(norm(a.t), norm(b.t));
    return norm(a.R - b.R, NORM_INF) <= kSamePolished && norm(a.t - b.t, NORM_INF) <= kSamePolished * tScale &&
           std::abs(a.f - b.f) <= kSamePolished * std::max(a.f, b.f);
}

}  // namespace

bool buildP4PfSystem(const NormalizedP4Pf& p, P4PfSystem& sys)
{
    if (!parametrize(p, sys.nullSpace, sys.d))
        return false;
    const Matrix34 r1 = sys.nullSpace.block<4, 4>(0, 0).topRows<3>(), r2 = sys.nullSpace.block<4, 4>(4, 0).topRows<3>();
    const Matrix34 r3 = sys.d.topRows<3>();
    double n1[10], n2[10];
    productQuadric(r1, r2, sys.constraints[0]);
    productQuadric(r1, r3, sys.constraints[1]);
    productQuadric(r2, r3, sys.constraints[2]);
    productQuadric(r1, r1, n1);
    productQuadric(r2, r2, n2);
    for (int m = 0; m < 10; m++)
        sys.constraints[3][m] = n1[m] - n2[m];
    return true;
}

void tripleCoefficients(const P4PfSystem& sys, int triple, double c[30])
{
    static const int triples[kTriples][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}};
    for (int l = 0; l < 3; l++)
        std::copy(sys.constraints[triples[triple][l]], sys.constraints[triples[triple][l]] + 10, c + 10 * l);
}

int admissibleSolutions(const NormalizedP4Pf& p, const P4PfSystem& sys, const double* g, int k,
                        NormalizedSolution out[kMaxSolutions])
{
    int found = 0;
    for (int i = 0; i < k; i++)
        if (poseOf(p, sys.nullSpace, sys.d, g + 3 * i, out[found]))
            found++;
    return found;
}

int solveNormalizedGeneral(const NormalizedP4Pf& p, NormalizedSolution out[kMaxSolutions])
{
    P4PfSystem sys;
    if (!buildP4PfSystem(p, sys))
        return 0;
    int found = 0;
    for (int triple = 0; triple < kTriples && found == 0; triple++)
    {
        double c[30], g[3 * kMaxSolutions];
        tripleCoefficients(sys, triple, c);
        found = admissibleSolutions(p, sys, g, solve(c, g), out);
    }
    return found;
}

bool normalizeP4Pf(const Vec3d X[4], const Vec2d u[4], NormalizedP4Pf& p)
{
    p.center = Vec3d();
    p.imageScale = 0;
    for (int i = 0; i < 4; i++)
    {
        for (int k = 0; k < 3; k++)
            if (!std::isfinite(X[i][k]))
                return false;
        if (!std::isfinite(u[i][0]) || !std::isfinite(u[i][1]))
            return false;
        p.center += 0.25 * X[i];
        p.imageScale += 0.25 * norm(u[i]);
    }
    double spread = 0;
    for (int i = 0; i < 4; i++)
        spread += 0.25 * norm(X[i] - p.center, NORM_L2SQR);
    p.objectScale = std::sqrt(spread);
    if (!(p.objectScale > 0) || !(p.imageScale > 0) || !std::isfinite(p.objectScale * p.imageScale))
        return false;
    for (int i = 0; i < 4; i++)
    {
        p.X[i] = (X[i] - p.center) / p.objectScale;
        p.u[i] = u[i] / p.imageScale;
    }
    return true;
}

bool isCoplanar(const NormalizedP4Pf& p)
{
    // the tetrahedron's volume against its edges' lengths (the points are centred and of RMS radius 1)
    const Vec3d a = p.X[1] - p.X[0], b = p.X[2] - p.X[0], c = p.X[3] - p.X[0];
    return !(std::abs(a.dot(b.cross(c))) > kCoplanar * norm(a) * norm(b) * norm(c));
}

Matx33d nearestRotation(const Matx33d& r)
{
    // the orthogonal factor of the polar decomposition by Newton's iteration, R <- (R + R^-T) / 2, which
    // converges quadratically from a matrix of positive determinant; the SVD where it does not
    Matx33d q = r;
    for (int k = 0; k < kPolarSteps; k++)
    {
        const double d = determinant(q);
        if (!(d > 0))
            break;
        // R^-T = cofactor(R) / det R
        const Matx33d cof(q(1, 1) * q(2, 2) - q(1, 2) * q(2, 1), q(1, 2) * q(2, 0) - q(1, 0) * q(2, 2),
                          q(1, 0) * q(2, 1) - q(1, 1) * q(2, 0), q(0, 2) * q(2, 1) - q(0, 1) * q(2, 2),
                          q(0, 0) * q(2, 2) - q(0, 2) * q(2, 0), q(0, 1) * q(2, 0) - q(0, 0) * q(2, 1),
                          q(0, 1) * q(1, 2) - q(0, 2) * q(1, 1), q(0, 2) * q(1, 0) - q(0, 0) * q(1, 2),
                          q(0, 0) * q(1, 1) - q(0, 1) * q(1, 0));
        const Matx33d next = 0.5 * (q + cof * (1 / d));
        const double change = norm(next - q, NORM_INF);
        q = next;
        if (change < 1e-15)
            return q;
    }
    Matx31d w;
    Matx33d u, vt;
    SVD::compute(r, w, u, vt, SVD::FULL_UV);
    q = u * vt;
    if (determinant(q) < 0)
    {
        for (int k = 0; k < 3; k++)
            u(k, 2) = -u(k, 2);
        q = u * vt;
    }
    return q;
}

bool allInFront(const NormalizedP4Pf& p, const NormalizedSolution& s)
{
    for (int i = 0; i < 4; i++)
        if (!((s.R * p.X[i] + s.t)[2] > 0))
            return false;
    return true;
}

int finishP4Pf(const NormalizedP4Pf& p, NormalizedSolution s[kMaxSolutions], int k, Matx33d rotations[kMaxSolutions],
               Vec3d translations[kMaxSolutions], double focals[kMaxSolutions])
{
    int found = 0;
    for (int i = 0; i < k; i++)
    {
        polishP4Pf(p, s[i]);
        if (allInFront(p, s[i]) && s[i].f > 0 && std::isfinite(s[i].f))
            s[found++] = s[i];
    }
    // the fourth constraint decides: the polished reprojection error, then the algebraic aspect ratio
    std::sort(s, s + found, [](const NormalizedSolution& a, const NormalizedSolution& b) {
        return a.residual < b.residual || (a.residual == b.residual && a.aspectError < b.aspectError);
    });
    // two algebraic solutions of a nearly double root polish to one minimum: it is returned once
    int distinct = 0;
    for (int i = 0; i < found; i++)
    {
        bool seen = false;
        for (int j = 0; j < distinct && !seen; j++)
            seen = samePolished(s[j], s[i]);
        if (!seen)
            s[distinct++] = s[i];
    }
    found = distinct;
    for (int i = 0; i < found; i++)
    {
        // R X~ + t~ with X~ = (X - c) / s is (R X + s t~ - R c) / s: the same image
        rotations[i] = s[i].R;
        translations[i] = p.objectScale * s[i].t - s[i].R * p.center;
        focals[i] = s[i].f * p.imageScale;
    }
    return found;
}

}  // namespace detail

int solveP4Pf(const Vec3d objectPoints[4], const Vec2d imagePoints[4], Matx33d rotations[kMaxSolutions],
              Vec3d translations[kMaxSolutions], double focals[kMaxSolutions])
{
    detail::NormalizedP4Pf p;
    if (!detail::normalizeP4Pf(objectPoints, imagePoints, p))
        return 0;
    detail::NormalizedSolution s[kMaxSolutions];
    const int k = detail::isCoplanar(p) ? detail::solveNormalizedPlanar(p, s) : detail::solveNormalizedGeneral(p, s);
    return detail::finishP4Pf(p, s, k, rotations, translations, focals);
}

}}}  // namespace cv::poly4::e3q3
