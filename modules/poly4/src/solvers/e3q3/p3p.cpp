#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "geometry/absolute_orientation.hpp"
#include "solvers/e3q3/p3p.hpp"
#include "solvers/e3q3/particular_solvers.impl.hpp"
#include "solvers/sturm_roots.hpp"

namespace cv { namespace poly4 { namespace e3q3 {

namespace detail {

namespace {

const double kAccepted = 1e-9;     // the relative residual of a returned solution
const int kNewtonSteps = 6;
const double kNearlyReal = 1e-8;    // a discriminant this short of zero (relative) is a double root
const double kCandidate = 1e-3;     // the third equation's residual (relative) of a candidate worth polishing

// the pair (b, c) opposite the hidden depth a, and the problem in that order
struct Triangle
{
    double cosAB, cosAC, cosBC;  // cosines of the angles between the unit rays
    double dAB, dAC, dBC;        // squared distances between the object points
    int order[3];                // a, b, c as indices of the caller's points
};

// the unit rays and the squared distances; false for a zero or non-finite ray or coincident points
bool unitRays(const Vec3d X[3], const Vec3d rays[3], Vec3d f[3], double d[3])
{
    for (int i = 0; i < 3; i++)
    {
        const double n = norm(rays[i]);
        if (!(n > 0) || !std::isfinite(n))
            return false;
        f[i] = rays[i] / n;
        const Vec3d e = X[(i + 1) % 3] - X[(i + 2) % 3];  // d[i]: the side opposite point i
        d[i] = e.dot(e);
        if (!(d[i] > 0) || !std::isfinite(d[i]))
            return false;
    }
    return true;
}

// the problem with depth a hidden
Triangle triangleOf(const Vec3d f[3], const double d[3], int a)
{
    Triangle t;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    t.order[0] = a;
    t.order[1] = b;
    t.order[2] = c;
    t.cosAB = f[a].dot(f[b]);
    t.cosAC = f[a].dot(f[c]);
    t.cosBC = f[b].dot(f[c]);
    t.dAB = d[c];
    t.dAC = d[b];
    t.dBC = d[a];
    return t;
}

// the hidden depths to try, by the magnitude of the opposite cosine (A of (106) is regular iff it is
// nonzero)
void hiddenOrder(const Vec3d f[3], int order[3])
{
    const double opposite[3] = {std::abs(f[1].dot(f[2])), std::abs(f[0].dot(f[2])), std::abs(f[0].dot(f[1]))};
    for (int i = 0; i < 3; i++)
        order[i] = i;
    std::sort(order, order + 3, [&](int i, int j) { return opposite[i] > opposite[j]; });
}

// (103-105) in the depths of a, b, c written x0 + x, x0 + y, x0 + z, as E3Q3 coefficients: with x0
// near the depths, the unknowns are of the object's size rather than its distance
void quadricsOf(const Triangle& t, double x0, double c[30])
{
    const double cosines[3] = {t.cosAB, t.cosAC, t.cosBC}, d[3] = {t.dAB, t.dAC, t.dBC};
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}}, cross[3] = {3, 4, 5};
    for (int e = 0; e < 3; e++)
    {
        double* q = c + 10 * e;
        std::fill(q, q + 10, 0.0);
        const int i = pairs[e][0], j = pairs[e][1];
        q[i] = q[j] = 1;  // (x^2, y^2, z^2 are coefficients 0, 1, 2; x, y, z are 6, 7, 8)
        q[cross[e]] = -2 * cosines[e];
        q[6 + i] = q[6 + j] = 2 * x0 * (1 - cosines[e]);
        q[9] = 2 * x0 * x0 * (1 - cosines[e]) - d[e];
    }
}

// p(x0 + x) for p of degree up to 2 in x
template <int D>
XPoly<double, D> shifted(const XPoly<double, D>& p, double x0)
{
    XPoly<double, D> r = p;
    if (D >= 1)
        r.c[0] += p.c[1] * x0;
    if (D >= 2)
    {
        r.c[0] += p.c[D] * x0 * x0;
        r.c[1] += 2 * p.c[D] * x0;
    }
    return r;
}

/** The system in case VIII's form, y^2 + L0 = 0, z^2 + L1 = 0, and (bc - ab - ac) / (-2 cos_bc):
yz + L2 = 0, in the hidden unknown x - x0. With x0 near the solutions' first depths, the roots of
det M are of the size of the object, not of its distance: near them its terms no longer cancel to the
last digits (as they do in x, where the roots cluster at the distance, near the danger cylinder). */
ReducedSystem<double> reducedOf(const Triangle& t, double x0)
{
    ReducedSystem<double> s;
    s.caseId = 8;
    s.L[0] = {{{0, -2 * t.cosAB}}, {{0, 0}}, {{-t.dAB, 0, 1}}};
    s.L[1] = {{{0, 0}}, {{0, -2 * t.cosAC}}, {{-t.dAC, 0, 1}}};
    const double k = -1 / (2 * t.cosBC);
    s.L[2] = {{{0, 2 * t.cosAB * k}}, {{0, 2 * t.cosAC * k}}, {{(t.dAB + t.dAC - t.dBC) * k, 0, -2 * k}}};
    for (LinRow<double, 1>& r : s.L)
        r = {shifted(r.y, x0), shifted(r.z, x0), shifted(r.one, x0)};
    return s;
}

// the three equations at l, each relative to its squared distance
Vec3d equations(const Triangle& t, const double l[3])
{
    const double x = l[0], y = l[1], z = l[2];
    return Vec3d((x * x + y * y - 2 * t.cosAB * x * y - t.dAB) / t.dAB, (x * x + z * z - 2 * t.cosAC * x * z - t.dAC) / t.dAC,
                 (y * y + z * z - 2 * t.cosBC * y * z - t.dBC) / t.dBC);
}

double largest(const Vec3d& v)
{
    return std::max(std::abs(v[0]), std::max(std::abs(v[1]), std::abs(v[2])));
}

// Newton steps on the three equations while they lower the largest relative residual; returns it
double newton(const Triangle& t, double l[3])
{
    Vec3d f = equations(t, l);
    double now = largest(f);
    for (int it = 0; it < kNewtonSteps && now > 1e-15; it++)
    {
        const double x = l[0], y = l[1], z = l[2];
        const Matx33d J(2 * (x - t.cosAB * y) / t.dAB, 2 * (y - t.cosAB * x) / t.dAB, 0, 2 * (x - t.cosAC * z) / t.dAC, 0,
                        2 * (z - t.cosAC * x) / t.dAC, 0, 2 * (y - t.cosBC * z) / t.dBC, 2 * (z - t.cosBC * y) / t.dBC);
        if (!(std::abs(determinant(J)) > 0))
            break;
        const Vec3d step = J.inv(DECOMP_LU) * f;  // (Matx33d::inv is Cramer's rule, no allocation)
        const double next[3] = {x - step[0], y - step[1], z - step[2]};
        const Vec3d fn = equations(t, next);
        const double after = largest(fn);
        if (!(after < now))
            break;
        std::copy(next, next + 3, l);
        f = fn;
        now = after;
    }
    return now;
}

// the positive solutions of the complete solver, where no hidden depth can be used
int depthsByCompleteSolver(const Triangle& t, double out[4][3])
{
    // x0: the depth that makes the triangle's pairs isosceles, on average
    const double x0 = (std::sqrt(t.dAB / (2 * (1 - t.cosAB))) + std::sqrt(t.dAC / (2 * (1 - t.cosAC))) +
                       std::sqrt(t.dBC / (2 * (1 - t.cosBC)))) / 3;
    double c[30], s[3 * kMaxSolutions];
    quadricsOf(t, std::isfinite(x0) ? x0 : 0.0, c);
    const int k = solve(c, s);
    int count = 0;
    for (int i = 0; i < k && count < 4; i++)
    {
        double l[3] = {x0 + s[3 * i], x0 + s[3 * i + 1], x0 + s[3 * i + 2]};
        if (newton(t, l) <= kAccepted && l[0] > 0 && l[1] > 0 && l[2] > 0)
            std::copy(l, l + 3, out[count++]);
    }
    return count;
}

bool sameDepths(const double a[3], const double b[3])
{
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 1e-9 * (b[0] + b[1] + b[2]);
}

// the two depths l of a point whose distance to the point at depth x on the other ray is sqrt(d):
// l^2 - 2 cos x l + x^2 - d = 0; a discriminant short of zero by rounding counts as zero
int otherDepths(double x, double cosine, double d, double l[2])
{
    double disc = d - x * x * (1 - cosine * cosine);
    if (disc < 0 && disc > -kNearlyReal * d)
        disc = 0;
    if (!(disc >= 0))
        return 0;
    const double r = std::sqrt(disc);
    l[0] = cosine * x + r;
    l[1] = cosine * x - r;
    return disc > 0 ? 2 : 1;
}

/** The solutions with first depth near x: y from the equation of a and b, z from that of a
and c (two each), kept where the equation of b and c nearly holds, polished, new and in front. Taking y
and z this way rather than from M(x)'s null vector keeps both of two solutions with nearly the same x,
which a root of the quartic too close to double gives once. */
void solutionsFrom(const Triangle& t, double x, double depths[4][3], int& count)
{
    if (!(x > 0))
        return;
    double ys[2], zs[2];
    const int ny = otherDepths(x, t.cosAB, t.dAB, ys), nz = otherDepths(x, t.cosAC, t.dAC, zs);
    for (int i = 0; i < ny; i++)
        for (int j = 0; j < nz; j++)
        {
            double l[3] = {x, ys[i], zs[j]};
            const double e = l[1] * l[1] + l[2] * l[2] - 2 * t.cosBC * l[1] * l[2] - t.dBC;
            if (!(std::abs(e) <= kCandidate * t.dBC))
                continue;
            if (!(newton(t, l) <= kAccepted) || !(l[0] > 0 && l[1] > 0 && l[2] > 0))
                continue;
            bool known = false;
            for (int k = 0; k < count && !known; k++)
                known = sameDepths(depths[k], l);
            if (!known && count < 4)
                std::copy(l, l + 3, depths[count++]);
        }
}

// the solutions with depth a hidden; false where its opposite cosine is too small for case VIII's A
bool depthsHiding(const Triangle& t, double depths[4][3], int& count)
{
    count = 0;
    if (!(std::abs(t.cosBC) > 1e-6))
        return false;
    // (the depth of a is at most |X_a - X_b| / sin(angle ab), and likewise with c; x0 the depth that
    // makes the pair with b isosceles, or the bound)
    const double xMax = std::sqrt(std::min(t.dAB / std::max(1 - t.cosAB * t.cosAB, 1e-300),
                                           t.dAC / std::max(1 - t.cosAC * t.cosAC, 1e-300)));
    const double x0 = std::min(xMax, std::sqrt(t.dAB / std::max(2 * (1 - t.cosAB), 1e-300)));
    HiddenMatrix<double> m;
    caseVIII(reducedOf(t, x0), m);
    double roots[8];
    const int n = poly4::detail::realPolynomialRoots(m.det, 8, roots, -x0, (xMax - x0) + 1e-9 * xMax);
    for (int i = 0; i < n; i++)
        solutionsFrom(t, x0 + roots[i], depths, count);
    return true;
}

}  // namespace

int p3pDepths(const Vec3d X[3], const Vec3d rays[3], double depths[4][3])
{
    Vec3d f[3];
    double d[3];
    if (!unitRays(X, rays, f, d))
        return 0;
    int hidden[3];
    hiddenOrder(f, hidden);
    double ordered[4][3];
    int n = 0;
    Triangle t;
    bool trusted = false;
    for (int attempt = 0; attempt < 3 && !trusted; attempt++)
    {
        t = triangleOf(f, d, hidden[attempt]);
        trusted = depthsHiding(t, ordered, n);
    }
    if (!trusted)
        n = depthsByCompleteSolver(t, ordered);
    for (int s = 0; s < n; s++)
        for (int i = 0; i < 3; i++)
            depths[s][t.order[i]] = ordered[s][i];
    return n;
}

}  // namespace detail

int solveP3P(const Vec3d objectPoints[3], const Vec3d rays[3], Matx33d rotations[4], Vec3d translations[4])
{
    double depths[4][3];
    const int n = detail::p3pDepths(objectPoints, rays, depths);
    int count = 0;
    for (int s = 0; s < n; s++)
    {
        Vec3d camera[3];
        for (int i = 0; i < 3; i++)
            camera[i] = rays[i] * (depths[s][i] / norm(rays[i]));
        if (poly4::detail::absoluteOrientationTriad(objectPoints, camera, rotations[count], translations[count]))
            count++;
    }
    return count;
}

}}}  // namespace cv::poly4::e3q3
