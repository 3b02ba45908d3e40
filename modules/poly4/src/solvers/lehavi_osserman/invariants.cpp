// Invariants of §2.4: squared distances on the object side, ray dot products on the image side.
#include "precomp.hpp"
#include "solvers/lehavi_osserman/equations4.hpp"

namespace cv { namespace poly4 { namespace lehavi_osserman {

bool computeInvariants(const Vec3d P[4], const Vec3d L[4], Invariants& inv, double minCosine)
{
    Vec3d u[4];
    for (int i = 0; i < 4; i++)
    {
        const double len = norm(L[i]);
        if (!(len > 0) || !std::isfinite(len))
            return false;
        u[i] = L[i] * (1.0 / len);
    }
    double scale2 = 0;
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        inv.a[i] = (P[j] - P[k]).dot(P[j] - P[k]);
        inv.c[i] = (P[i] - P[3]).dot(P[i] - P[3]);
        scale2 += inv.a[i] + inv.c[i];
    }
    scale2 /= 6;
    if (!(scale2 > 0) || !std::isfinite(scale2))
        return false;
    inv.scale2 = scale2;
    for (int i = 0; i < 3; i++)
    {
        inv.a[i] /= scale2;
        inv.c[i] /= scale2;
        const double s = u[i].dot(u[3]);
        if (std::abs(s) < minCosine)
            return false;
        inv.cosines[i] = s;
        inv.b[i] = 1.0 / (s * s);
    }
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        inv.d[i] = u[j].dot(u[k]) / (inv.cosines[j] * inv.cosines[k]);
    }
    return true;
}

void equationResiduals(const Invariants& inv, const double z[4], double r[6])
{
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        r[i] = inv.b[j] * z[j] * z[j] + inv.b[k] * z[k] * z[k] - 2 * inv.d[i] * z[j] * z[k] - inv.a[i];
        r[3 + i] = z[3] * z[3] + inv.b[i] * z[i] * z[i] - 2 * z[i] * z[3] - inv.c[i];
    }
}

double equationsSumOfSquares(const Invariants& inv, const double z[4])
{
    double r[6];
    equationResiduals(inv, z, r);
    double s = 0;
    for (double v : r)
        s += v * v;
    return s;
}

double equationResidual(const Invariants& inv, const double z[4])
{
    return std::sqrt(equationsSumOfSquares(inv, z) / 6);  // a, c are already relative to the mean squared distance
}

}}}  // namespace cv::poly4::lehavi_osserman
