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

// the parameters of A, B, C that f2 and the distances use (a, b, p, q, r and |AC|^2; the others
// stay unset): computeParameters' for unit rays, with one division
bool triangleParameters(const Vec3d P[3], const Vec3d unit[3], Parameters& g)
{
    const Vec3d AB = P[1] - P[0], BC = P[2] - P[1], AC = P[2] - P[0];
    g.AC2 = AC.dot(AC);
    const double inverse = 1.0 / g.AC2;
    g.a = AB.dot(AB) * inverse;
    g.b = BC.dot(BC) * inverse;
    g.p = 2 * unit[1].dot(unit[2]);
    g.q = 2 * unit[0].dot(unit[2]);
    g.r = 2 * unit[0].dot(unit[1]);
    return g.AC2 > 0 && std::isfinite(inverse) && g.a > 0 && g.b > 0 && std::isfinite(g.a + g.b + g.p + g.q + g.r);
}

}  // namespace

int solveP3PDistances(const Vec3d P[3], const Vec3d unit[3], double distances[4][3])
{
    Parameters g;
    if (!triangleParameters(P, unit, g))
        return 0;
    double f2[5];
    quarticF2(g, f2);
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
