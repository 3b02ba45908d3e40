#include "precomp.hpp"
#include "opencv2/poly4/gao_tang.hpp"
#include "solvers/gao_tang/p3p.hpp"
#include "solvers/polynomial_roots.hpp"

namespace cv { namespace poly4 { namespace gao_tang {

namespace {

// f1 = alpha y + beta counts as vanishing in y below this fraction of its terms
const double kVanishing = 1e-9;
const double kResidualTolerance = 1e-6;

// the relative residuals of the three distance equations of A, B, C at ratios x, y (and w)
double p3pResidual(const Parameters& g, double x, double y, double w)
{
    const double e1 = x * x + y * y - x * y * g.r - g.a * w;
    const double e2 = y * y + 1 - y * g.p - g.b * w;
    return std::max(std::abs(e1) / (g.a * w), std::abs(e2) / (g.b * w));
}

// the y of a root x: from f1 = 0, or from h1 = 0 where f1 vanishes identically in y
int ratiosOfRoot(const Parameters& g, double x, double ys[2])
{
    const double w = x * x + 1 - x * g.q;
    const double alpha = g.p - g.r * x;
    const double beta = (1 - g.a + g.b) * x * x + (g.q * g.a - g.b * g.q) * x - g.a + g.b - 1;
    if (std::abs(alpha) > kVanishing * (std::abs(g.p) + std::abs(g.r * x)))
    {
        ys[0] = -beta / alpha;
        return 1;
    }
    // h1 = y^2 - (x r) y + x^2 - a w
    const double s = -x * g.r, u = x * x - g.a * w, disc = s * s - 4 * u;
    if (!(disc >= 0))
        return 0;
    ys[0] = 0.5 * (-s + std::sqrt(disc));
    ys[1] = 0.5 * (-s - std::sqrt(disc));
    return 2;
}

}  // namespace

int solveP3PDistances(const Vec3d P[3], const Vec3d rays[3], double distances[4][3])
{
    // the parameters of A, B, C (D unused: a copy of C keeps computeParameters' checks)
    const Vec3d P4[4] = {P[0], P[1], P[2], P[2]}, L4[4] = {rays[0], rays[1], rays[2], rays[2]};
    Parameters g;
    if (!computeParameters(P4, L4, g) || !(g.a > 0) || !(g.b > 0))
        return 0;
    double f2[5], f4[5];
    quartics(g, f2, f4);
    double roots[4];
    const int nr = detail::realQuarticRoots(f2, roots);
    int count = 0;
    for (int k = 0; k < nr && count < 4; k++)
    {
        const double x = roots[k], w = x * x + 1 - x * g.q;
        double ys[2];
        const int ny = x > 0 && w > 0 ? ratiosOfRoot(g, x, ys) : 0;
        for (int j = 0; j < ny && count < 4; j++)
        {
            const double y = ys[j];
            if (!(y > 0) || !(p3pResidual(g, x, y, w) < kResidualTolerance))
                continue;
            const double L = std::sqrt(g.AC2 / w);
            bool duplicate = false;  // (a double root of f2 polished to two copies of one solution)
            for (int m = 0; m < count; m++)
                duplicate = duplicate || (std::abs(distances[m][0] - x * L) < 1e-9 * L &&
                                          std::abs(distances[m][1] - y * L) < 1e-9 * L);
            if (duplicate)
                continue;
            distances[count][0] = x * L;
            distances[count][1] = y * L;
            distances[count][2] = L;
            count++;
        }
    }
    return count;
}

}}}  // namespace cv::poly4::gao_tang
