// Three-quadric systems for the E3Q3 tests and benchmarks: planted solutions in a chosen canonical
// form, random systems, and the reference every solver is held to, multi-start Newton.
#ifndef OPENCV_POLY4_TEST_E3Q3_SYSTEMS_HPP
#define OPENCV_POLY4_TEST_E3Q3_SYSTEMS_HPP

#include <opencv2/core.hpp>
#include <opencv2/poly4/e3q3.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace e3q3_systems {

using cv::Matx33d;
using cv::RNG;
using cv::Vec3d;

//! the canonical form C_k of case k (1..8) with the bullets alpha, beta (the appendix's (5))
inline Matx33d canonicalForm(int k, double alpha, double beta)
{
    switch (k)
    {
    case 1: return Matx33d::zeros();
    case 2: return Matx33d(0, 0, 1, 0, 0, 0, 0, 0, 0);
    case 3: return Matx33d(0, 1, alpha, 0, 0, 0, 0, 0, 0);
    case 4: return Matx33d(0, 1, 0, 0, 0, 1, 0, 0, 0);
    case 5: return Matx33d(1, alpha, beta, 0, 0, 0, 0, 0, 0);
    case 6: return Matx33d(1, alpha, 0, 0, 0, 1, 0, 0, 0);
    case 7: return Matx33d(1, 0, alpha, 0, 1, beta, 0, 0, 0);
    default: return Matx33d::eye();
    }
}

//! the case that interchanging y and z turns case k into (III's [0 1 a] becomes V's [1 0 a])
inline int caseAfterSwap(int k) { return k == 3 ? 5 : k; }

//! the most solutions of each case: the degree of det M(x)
inline int caseDegree(int k)
{
    const int d[9] = {0, 4, 6, 6, 7, 6, 8, 8, 8};
    return d[k];
}

inline double quadric(const double c[10], const Vec3d& s)
{
    const double x = s[0], y = s[1], z = s[2];
    return c[0] * x * x + c[1] * y * y + c[2] * z * z + c[3] * x * y + c[4] * x * z + c[5] * y * z + c[6] * x +
           c[7] * y + c[8] * z + c[9];
}

//! max_i |q_i(s)| / sum_k |c_ik m_k(s)|: the residual relative to the size of the terms
inline double relativeResidual(const double c[30], const Vec3d& s)
{
    const double x = s[0], y = s[1], z = s[2];
    const double m[10] = {x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1};
    double worst = 0;
    for (int i = 0; i < 3; i++)
    {
        double size = 0;
        for (int k = 0; k < 10; k++)
            size += std::abs(c[10 * i + k] * m[k]);
        worst = std::max(worst, std::abs(quadric(c + 10 * i, s)) / std::max(size, 1e-300));
    }
    return worst;
}

/** The condition number of the solution s: that of the Jacobian with each row scaled by the size of its
quadric's terms at s, and columns by max(1, |s|). A solution is only defined to about 1e-16 times this. */
inline double conditionNumber(const double c[30], const Vec3d& s)
{
    const double x = s[0], y = s[1], z = s[2];
    const double m[10] = {x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1};
    const double scale = std::max(1.0, cv::norm(s));
    cv::Matx33d J;
    for (int i = 0; i < 3; i++)
    {
        const double* q = c + 10 * i;
        double size = 0;
        for (int k = 0; k < 10; k++)
            size += std::abs(q[k] * m[k]);
        size = std::max(size, 1e-300);
        J(i, 0) = (2 * q[0] * x + q[3] * y + q[4] * z + q[6]) * scale / size;
        J(i, 1) = (2 * q[1] * y + q[3] * x + q[5] * z + q[7]) * scale / size;
        J(i, 2) = (2 * q[2] * z + q[4] * x + q[5] * y + q[8]) * scale / size;
    }
    cv::Vec3d w;
    cv::SVD::compute(J, w);
    return w[2] > 0 ? w[0] / w[2] : 1e300;
}

inline double relativeDistance(const Vec3d& a, const Vec3d& b)
{
    return cv::norm(a - b) / std::max(1.0, cv::norm(b));
}

inline Matx33d randomMixing(RNG& rng)
{
    for (;;)
    {
        Matx33d G;
        for (int i = 0; i < 9; i++)
            G.val[i] = rng.uniform(-1.0, 1.0);
        Matx33d inv;
        if (std::abs(cv::determinant(G)) > 0.2)
            return G;
    }
}

/** A system whose A (Eq. 4) is G (C_k + perturbation) for a random invertible G, with the solutions
`planted` (at most 6): each row's linear part solves its rows' constraints at them, the rest random.
perturbation is added to every entry of C_k, times a uniform number in [-1, 1]. */
inline void plantedSystem(RNG& rng, const Matx33d& C, const std::vector<Vec3d>& planted, double coeffs[30],
                          double perturbation = 0)
{
    const int n = static_cast<int>(planted.size());
    double rows[3][10];
    for (int i = 0; i < 3; i++)
    {
        double a[3];
        for (int j = 0; j < 3; j++)
            a[j] = C(i, j) + perturbation * rng.uniform(-1.0, 1.0);
        // unknowns [x^2, xy, xz, x, y, z, 1]: the linear part (and x^2) of Eq. 1
        cv::Mat B(std::max(n, 1), 7, CV_64F, cv::Scalar(0)), rhs(std::max(n, 1), 1, CV_64F, cv::Scalar(0));
        for (int j = 0; j < n; j++)
        {
            const double x = planted[j][0], y = planted[j][1], z = planted[j][2];
            const double m[7] = {x * x, x * y, x * z, x, y, z, 1};
            for (int k = 0; k < 7; k++)
                B.at<double>(j, k) = m[k];
            rhs.at<double>(j) = -(a[0] * y * y + a[1] * z * z + a[2] * y * z);
        }
        cv::Mat r(7, 1, CV_64F);
        rng.fill(r, RNG::UNIFORM, -1.0, 1.0);
        cv::Mat pseudoInverse;
        cv::invert(B, pseudoInverse, cv::DECOMP_SVD);
        const cv::Mat l = r + (n > 0 ? cv::Mat(pseudoInverse * (rhs - B * r)) : cv::Mat::zeros(7, 1, CV_64F));
        const double* v = l.ptr<double>();
        const double row[10] = {v[0], a[0], a[1], v[1], v[2], a[2], v[3], v[4], v[5], v[6]};
        std::copy(row, row + 10, rows[i]);
    }
    const Matx33d G = randomMixing(rng);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 10; k++)
            coeffs[10 * i + k] = G(i, 0) * rows[0][k] + G(i, 1) * rows[1][k] + G(i, 2) * rows[2][k];
}

//! the coefficients with y and z interchanged
inline void swapYZ(double c[30])
{
    for (int i = 0; i < 3; i++)
    {
        double* r = c + 10 * i;
        std::swap(r[1], r[2]);
        std::swap(r[3], r[4]);
        std::swap(r[7], r[8]);
    }
}

inline std::vector<Vec3d> randomPoints(RNG& rng, int n, double scale)
{
    std::vector<Vec3d> p(n);
    for (auto& s : p)
        s = Vec3d(rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale));
    return p;
}

//! the solutions e3q3::solve returns, as points
inline std::vector<Vec3d> solveAll(const double c[30])
{
    double s[3 * cv::poly4::e3q3::kMaxSolutions];
    const int k = cv::poly4::e3q3::solve(c, s);
    std::vector<Vec3d> out;
    for (int i = 0; i < k; i++)
        out.push_back(Vec3d(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
    return out;
}

//! whether a solution lies within `tolerance` (relative, relativeDistance) of p
inline bool contains(const std::vector<Vec3d>& solutions, const Vec3d& p, double tolerance)
{
    for (const Vec3d& s : solutions)
        if (relativeDistance(s, p) <= tolerance)
            return true;
    return false;
}

/** The real solutions Newton's method reaches from `starts` random points in [-scale, scale]^3
(converged: relative residual below 1e-13), without repeats. The reference of completeness. */
inline std::vector<Vec3d> multiStartNewton(const double c[30], RNG& rng, int starts, double scale)
{
    std::vector<Vec3d> found;
    for (int s = 0; s < starts; s++)
    {
        Vec3d p(rng.uniform(-scale, scale), rng.uniform(-scale, scale), rng.uniform(-scale, scale));
        for (int it = 0; it < 60; it++)
        {
            Matx33d J;
            Vec3d f;
            for (int i = 0; i < 3; i++)
            {
                const double* q = c + 10 * i;
                f[i] = quadric(q, p);
                J(i, 0) = 2 * q[0] * p[0] + q[3] * p[1] + q[4] * p[2] + q[6];
                J(i, 1) = 2 * q[1] * p[1] + q[3] * p[0] + q[5] * p[2] + q[7];
                J(i, 2) = 2 * q[2] * p[2] + q[4] * p[0] + q[5] * p[1] + q[8];
            }
            Vec3d step;
            if (!cv::solve(J, f, step, cv::DECOMP_LU) || !std::isfinite(step[0]))
                break;
            p -= step;
            if (cv::norm(step) < 1e-14 * std::max(1.0, cv::norm(p)))
                break;
        }
        if (!(relativeResidual(c, p) < 1e-13) || !std::isfinite(p[0]))
            continue;
        bool known = false;
        for (const Vec3d& q : found)
            known = known || relativeDistance(p, q) < 1e-6;
        if (!known)
            found.push_back(p);
    }
    return found;
}

}  // namespace e3q3_systems

#endif
