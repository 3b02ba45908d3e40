#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "geometry/absolute_orientation.hpp"
#include "solvers/e3q3/p3p.hpp"
#include "solvers/e3q3/p3p_formulas.hpp"
#include "solvers/polynomial_roots.hpp"
#include "solvers/sturm_roots.hpp"

namespace cv { namespace poly4 { namespace e3q3 {

namespace detail {

namespace {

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

// p3pDepthQuartic's coefficients (solvers/e3q3/p3p_quartic.hpp) for the triangle, the highest power
// first (for realQuarticRoots)
void depthQuartic(const Triangle& t, double w0, double q[5])
{
    double ascending[5];
    p3pDepthQuartic(t.cosAB, t.cosAC, t.cosBC, t.dAB, t.dAC, t.dBC, w0, ascending);
    for (int k = 0; k <= 4; k++)
        q[k] = ascending[4 - k];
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
    for (int it = 0; it < kP3PNewtonSteps && now > 1e-15; it++)
    {
        const double x = l[0], y = l[1], z = l[2];
        // J's rows: d/d(x, y) of the first equation, d/d(x, z) of the second, d/d(y, z) of the third
        const double j00 = 2 * (x - t.cosAB * y) / t.dAB, j01 = 2 * (y - t.cosAB * x) / t.dAB;
        const double j10 = 2 * (x - t.cosAC * z) / t.dAC, j12 = 2 * (z - t.cosAC * x) / t.dAC;
        const double j21 = 2 * (y - t.cosBC * z) / t.dBC, j22 = 2 * (z - t.cosBC * y) / t.dBC;
        const double det = -j00 * j12 * j21 - j01 * j10 * j22;
        if (!(std::abs(det) > 0))
            break;
        // J step = f by Cramer's rule
        const double step[3] = {(j01 * j12 * f[2] - j12 * j21 * f[0] - j01 * j22 * f[1]) / det,
                                (j00 * j22 * f[1] - j00 * j12 * f[2] - j10 * j22 * f[0]) / det,
                                (j10 * j21 * f[0] - j00 * j21 * f[1] - j01 * j10 * f[2]) / det};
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
        if (newton(t, l) <= kP3PAccepted && l[0] > 0 && l[1] > 0 && l[2] > 0)
            std::copy(l, l + 3, out[count++]);
    }
    return count;
}

// the two depths l of a point whose distance to the point at depth x on the other ray is sqrt(d):
// l^2 - 2 cos x l + x^2 - d = 0; a discriminant short of zero by rounding counts as zero
int otherDepths(double x, double cosine, double d, double l[2])
{
    double disc = d - x * x * (1 - cosine * cosine);
    if (disc < 0 && disc > -kP3PNearlyReal * d)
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
            if (!(std::abs(e) <= kP3PCandidate * t.dBC))
                continue;
            if (!(newton(t, l) <= kP3PAccepted) || !(l[0] > 0 && l[1] > 0 && l[2] > 0))
                continue;
            bool known = false;
            for (int k = 0; k < count && !known; k++)
                known = p3pSameDepths(depths[k], l);
            if (!known && count < 4)
                std::copy(l, l + 3, depths[count++]);
        }
}

// the solutions with depth a hidden: the positive roots w of the quartic within the window of possible
// depths; false where the quartic vanishes (the complete solver then takes the system)
bool depthsHiding(const Triangle& t, double depths[4][3], int& count)
{
    count = 0;
    // (the depth of a is at most |X_a - X_b| / sin(angle ab), and likewise with c; w0, the square of
    // the depth that makes the pair with b isosceles, or the bound, scales the quartic to roots near 1)
    const double wMax = std::min(t.dAB / std::max(1 - t.cosAB * t.cosAB, 1e-300), t.dAC / std::max(1 - t.cosAC * t.cosAC, 1e-300));
    const double w0 = std::min(wMax, t.dAB / std::max(2 * (1 - t.cosAB), 1e-300));
    const double wLimit = wMax * (1 + 1e-9);  // (a root at the bound, by rounding just past it)
    double q[5], size = 0;
    depthQuartic(t, w0, q);
    for (double v : q)
        size = std::max(size, std::abs(v));
    if (!(size > 0) || !std::isfinite(size))
        return false;
    double roots[4];
    int n = 0;
    if (std::abs(q[0]) > kP3PSmallLead * size)
        n = poly4::detail::realQuarticRoots(q, roots);
    else
    {
        // roots far beyond w0 (rays nearly parallel): Ferrari would lose the others, Sturm does not
        const double ascending[5] = {q[4], q[3], q[2], q[1], q[0]};
        n = poly4::detail::realPolynomialRoots(ascending, 4, roots, -1.0, wLimit / w0 - 1);
    }
    for (int i = 0; i < n; i++)
    {
        const double w = w0 * (1 + roots[i]);
        if (w > 0 && w <= wLimit)
            solutionsFrom(t, std::sqrt(w), depths, count);
    }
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
    if (n == 0)
        return 0;
    const poly4::detail::TriadFrame object = poly4::detail::triadFrameOf(objectPoints);
    const double inverseNorm[3] = {1 / norm(rays[0]), 1 / norm(rays[1]), 1 / norm(rays[2])};
    int count = 0;
    for (int s = 0; s < n; s++)
    {
        Vec3d camera[3];
        for (int i = 0; i < 3; i++)
            camera[i] = rays[i] * (depths[s][i] * inverseNorm[i]);
        if (poly4::detail::absoluteOrientationTriad(object, camera, rotations[count], translations[count]))
            count++;
    }
    return count;
}

}}}  // namespace cv::poly4::e3q3
