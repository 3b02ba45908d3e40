// Horn (1987): the rotation is the unit quaternion of the largest eigenvalue of a symmetric 4x4
// matrix N built from the cross-covariance of the centred point sets. The eigenvalue comes from
// Newton's method on the characteristic polynomial of N, started above the largest root (the
// "quaternion characteristic polynomial" route of Theobald 2005), the eigenvector from the
// adjugate of N - lambda I; Eigen's iterative solver is the fallback when that is ill-conditioned.
#include "precomp.hpp"
#include "geometry/absolute_orientation.hpp"

#include <Eigen/Eigenvalues>

namespace cv { namespace poly4 { namespace detail {

namespace {

void quaternionToRotation(double w, double x, double y, double z, Matx33d& R)
{
    const double s = 1.0 / (w * w + x * x + y * y + z * z);
    R = Matx33d(w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
                2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
                2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z) * s;
}

double det3(double a, double b, double c, double d, double e, double f, double g, double h, double i)
{
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
}

// the determinant of a 4x4 matrix by complementary 2x2 minors of its first two and last two rows
double det4(const double N[4][4])
{
    auto m2 = [&](int r0, int r1, int c0, int c1) { return N[r0][c0] * N[r1][c1] - N[r0][c1] * N[r1][c0]; };
    return (m2(0, 1, 0, 1) * m2(2, 3, 2, 3) - m2(0, 1, 0, 2) * m2(2, 3, 1, 3)) +
           (m2(0, 1, 0, 3) * m2(2, 3, 1, 2) + m2(0, 1, 1, 2) * m2(2, 3, 0, 3)) +
           (m2(0, 1, 2, 3) * m2(2, 3, 0, 1) - m2(0, 1, 1, 3) * m2(2, 3, 0, 2));
}

// the minor of the symmetric 4x4 A without row i and column j (the other indices from a table: the
// index loops cost more than the determinant)
inline double minor3(const double A[4][4], int i, int j)
{
    static const int kOthers[4][3] = {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}};
    const int* r = kOthers[i];
    const int* c = kOthers[j];
    return det3(A[r[0]][c[0]], A[r[0]][c[1]], A[r[0]][c[2]], A[r[1]][c[0]], A[r[1]][c[1]], A[r[1]][c[2]],
                A[r[2]][c[0]], A[r[2]][c[1]], A[r[2]][c[2]]);
}

// The null vector of the singular symmetric 4x4 A: a column of its adjugate. For rank 3,
// adj(A) = c q q^T, so the column with the largest diagonal cofactor c q_j^2 is the largest column:
// 4 diagonal minors pick it, 3 more complete it (7 3x3 determinants instead of 16).
bool nullVector(const double A[4][4], double q[4])
{
    int best = 0;
    double diag = 0;
    for (int j = 0; j < 4; j++)
    {
        const double d = std::abs(minor3(A, j, j));
        if (d > diag)
        {
            diag = d;
            best = j;
        }
    }
    if (!(diag > 0) || !std::isfinite(diag))
        return false;
    for (int r = 0; r < 4; r++)
        q[r] = r == best ? minor3(A, best, best) : (((r + best) % 2) ? -1.0 : 1.0) * minor3(A, best, r);
    return true;
}

// the columns of F: the unit edge a, the unit normal of (a, b), and their cross product; false when
// (a, b) spans no plane
bool triangleFrame(const Vec3d& a, const Vec3d& b, Matx33d& F)
{
    const Vec3d n = a.cross(b);
    const double la = std::sqrt(a.dot(a)), ln = std::sqrt(n.dot(n));
    if (!(ln > 1e-12 * la * std::sqrt(b.dot(b))) || !std::isfinite(ln))
        return false;
    const Vec3d e1 = a * (1.0 / la);
    // n's direction to its rounding: on a needle of a triangle (two long edges, one short) the cross
    // product of the long edges cancels to a few digits, and e3 leaves e1's normal plane; taken back
    // into it, the frame is orthonormal to rounding whatever the shape
    Vec3d e3 = n * (1.0 / ln);
    e3 -= e3.dot(e1) * e1;
    e3 *= 1.0 / std::sqrt(e3.dot(e3));
    const Vec3d e2 = e3.cross(e1);
    F = Matx33d(e1[0], e2[0], e3[0], e1[1], e2[1], e3[1], e1[2], e2[2], e3[2]);
    return true;
}

}  // namespace

TriadFrame triadFrameOf(const Vec3d P[3])
{
    // the longest edge of P first: the best conditioned frame
    TriadFrame f;
    double longest = -1;
    for (int i = 0; i < 3; i++)
    {
        const Vec3d e = P[(i + 1) % 3] - P[i];
        if (e.dot(e) > longest)
        {
            longest = e.dot(e);
            f.first = i;
        }
    }
    const int k = f.first, j = (k + 1) % 3, l = (k + 2) % 3;
    Matx33d F;
    f.valid = triangleFrame(P[j] - P[k], P[l] - P[k], F);
    f.frameT = F.t();
    f.centroid = (P[0] + P[1] + P[2]) * (1.0 / 3);
    return f;
}

bool absoluteOrientationTriad(const TriadFrame& P, const Vec3d X[3], Matx33d& R, Vec3d& t)
{
    const int k = P.first, j = (k + 1) % 3, l = (k + 2) % 3;
    Matx33d Fx;
    if (!P.valid || !triangleFrame(X[j] - X[k], X[l] - X[k], Fx))
        return false;
    R = Fx * P.frameT;
    const Vec3d xc = (X[0] + X[1] + X[2]) * (1.0 / 3);
    t = xc - R * P.centroid;
    return std::isfinite(t[0]) && std::isfinite(t[1]) && std::isfinite(t[2]);
}

bool absoluteOrientationTriad(const Vec3d P[3], const Vec3d X[3], Matx33d& R, Vec3d& t)
{
    return absoluteOrientationTriad(triadFrameOf(P), X, R, t);
}

namespace {

// Horn's 4x4 matrix N of the centred pairs, and the characteristic polynomial's coefficients:
// det(N - l I) = l^4 + c2 l^2 + c1 l + c0 (N is traceless). G is the sum of both squared spreads
// (2 lambda_max <= G); pc, xc the centroids.
void hornMatrix(const Vec3d* P, const Vec3d* X, int n, Vec3d& pc, Vec3d& xc, double N[4][4], double c[3], double& G)
{
    pc = Vec3d();
    xc = Vec3d();
    for (int i = 0; i < n; i++)
    {
        pc += P[i];
        xc += X[i];
    }
    pc *= 1.0 / n;
    xc *= 1.0 / n;
    double S[3][3] = {};  // S[a][b] = sum (P - pc)_a (X - xc)_b
    G = 0;
    for (int i = 0; i < n; i++)
    {
        const Vec3d p = P[i] - pc, x = X[i] - xc;
        G += p.dot(p) + x.dot(x);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                S[a][b] += p[a] * x[b];
    }
    const double Sxx = S[0][0], Sxy = S[0][1], Sxz = S[0][2], Syx = S[1][0], Syy = S[1][1], Syz = S[1][2],
                 Szx = S[2][0], Szy = S[2][1], Szz = S[2][2];
    const double M[4][4] = {{Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx},
                            {Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz},
                            {Szx - Sxz, Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy},
                            {Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz}};
    std::copy(&M[0][0], &M[0][0] + 16, &N[0][0]);
    c[2] = -2 * ((Sxx * Sxx + Sxy * Sxy + Sxz * Sxz) + (Syx * Syx + Syy * Syy + Syz * Syz) +
                 (Szx * Szx + Szy * Szy + Szz * Szz));
    c[1] = -8 * det3(Sxx, Sxy, Sxz, Syx, Syy, Syz, Szx, Szy, Szz);
    c[0] = det4(N);
}

// the largest root of l^4 + c2 l^2 + c1 l + c0 by Newton's method from G / 2, above it
double largestEigenvalue(const double c[3], double G)
{
    const double c0 = c[0], c1 = c[1], c2 = c[2];
    double l = 0.5 * G;
    for (int it = 0; it < 50; it++)
    {
        const double l2 = l * l;
        const double f = (l2 + c2) * l2 + c1 * l + c0, df = 4 * l2 * l + 2 * c2 * l + c1, ddf = 12 * l2 + 2 * c2;
        if (!(df != 0))
            break;
        const double step = f / df;
        l -= step;
        // converged, or converging so that the next step would be tiny: Newton's next error is
        // (f'' / 2 f') times this one squared (one iteration fewer than waiting for the tiny step)
        const double tiny = 1e-14 * std::abs(l);
        if (std::abs(step) <= tiny || std::abs(ddf) * step * step <= 2 * std::abs(df) * tiny)
            break;
    }
    return l;
}

// the eigenvector q of N for lambda_max = l: a column of the adjugate of N - l I where lambda_max is
// well separated (its norm tells), Eigen's symmetric eigensolver otherwise
bool largestEigenvector(const double N[4][4], double l, double G, double q[4])
{
    double A[4][4];
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++)
            A[a][b] = N[a][b] - (a == b ? l : 0.0);
    bool ok = std::isfinite(l) && nullVector(A, q);
    if (ok)
    {
        // |adj| is the product of the three other eigenvalue gaps, each up to G: |q| > 1e-6 G^3
        const double q2 = (q[0] * q[0] + q[1] * q[1]) + (q[2] * q[2] + q[3] * q[3]), G3 = G * G * G;
        ok = q2 > 1e-12 * G3 * G3;
    }
    if (ok)
        return true;
    const Eigen::Matrix4d Ne = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(&N[0][0]);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(Ne);
    if (eig.info() != Eigen::Success)
        return false;
    const Eigen::Vector4d e = eig.eigenvectors().col(3);  // eigenvalues ascending: the largest is last
    for (int k = 0; k < 4; k++)
        q[k] = e[k];
    return true;
}

}  // namespace

bool absoluteOrientationHorn(const Vec3d* P, const Vec3d* X, int n, Matx33d& R, Vec3d& t)
{
    if (n < 3)
        return false;
    Vec3d pc, xc;
    double N[4][4], c[3], G;
    hornMatrix(P, X, n, pc, xc, N, c, G);
    if (!(G > 0) || !std::isfinite(G))
        return false;
    double q[4];
    if (!largestEigenvector(N, largestEigenvalue(c, G), G, q))
        return false;
    quaternionToRotation(q[0], q[1], q[2], q[3], R);
    t = xc - R * pc;
    return std::isfinite(t[0]) && std::isfinite(t[1]) && std::isfinite(t[2]);
}

}}}  // namespace cv::poly4::detail
