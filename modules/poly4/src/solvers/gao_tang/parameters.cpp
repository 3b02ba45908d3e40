// Gao-Tang §3.1: the parameters of a 4-tuple, the quartics (5) and the residuals of system (2).
#include "precomp.hpp"
#include "opencv2/poly4/gao_tang.hpp"
#include "solvers/gao_tang/p3p.hpp"

namespace cv { namespace poly4 { namespace gao_tang {

namespace {

double sqDistance(const Vec3d& u, const Vec3d& v)
{
    const Vec3d d = u - v;
    return d.dot(d);
}

}  // namespace

bool computeParameters(const Vec3d P[4], const Vec3d rays[4], Parameters& prm)
{
    Vec3d unit[4];
    for (int i = 0; i < 4; i++)
    {
        const double len = std::sqrt(rays[i].dot(rays[i]));
        if (!(len > 0) || !std::isfinite(len))
            return false;
        unit[i] = rays[i] / len;
    }
    const Vec3d &A = P[0], &B = P[1], &C = P[2], &D = P[3];
    prm.AC2 = sqDistance(A, C);
    if (!(prm.AC2 > 0) || !std::isfinite(prm.AC2))
        return false;
    prm.a = sqDistance(A, B) / prm.AC2;
    prm.b = sqDistance(B, C) / prm.AC2;
    prm.c = sqDistance(A, D) / prm.AC2;
    prm.d = sqDistance(C, D) / prm.AC2;
    prm.e = sqDistance(B, D) / prm.AC2;
    const Vec3d &uA = unit[0], &uB = unit[1], &uC = unit[2], &uD = unit[3];
    prm.p = 2 * uB.dot(uC);
    prm.q = 2 * uA.dot(uC);
    prm.r = 2 * uA.dot(uB);
    prm.s = 2 * uA.dot(uD);
    prm.t = 2 * uC.dot(uD);
    prm.u = 2 * uB.dot(uD);
    return true;
}

// (5) as printed (tools/gen_gao_tang_subresultant.py checks it against the resultants)
void quarticF2(const Parameters& g, double f2[5])
{
    const double a = g.a, b = g.b, p = g.p, q = g.q, r = g.r;
    f2[0] = b * b + a * a - b * r * r - 2 * a * b + 2 * b + 1 - 2 * a;
    f2[1] = -2 * a * a * q + (4 * b * q + p * r + 2 * q) * a - p * r + p * r * b - 2 * b * b * q - 2 * b * q + b * q * r * r;
    f2[2] = (2 + q * q) * a * a + (-p * r * q - p * p - 4 * b - 2 * q * q * b) * a - 2 + 2 * b * b - b * r * r +
            b * b * q * q + r * r - p * r * b * q + p * p;
    f2[3] = -2 * a * a * q + (p * p * q + p * r - 2 * q + 4 * b * q) * a - p * r - 2 * b * b * q + 2 * b * q + p * r * b;
    f2[4] = 1 + 2 * a - 2 * b + b * b + a * a - 2 * a * b - p * p * a;
}

void quartics(const Parameters& g, double f2[5], double f4[5])
{
    quarticF2(g, f2);
    const double c = g.c, d = g.d, q = g.q, s = g.s, t = g.t;
    f4[0] = d * d + c * c - 2 * c * d + 2 * d - d * s * s - 2 * c + 1;
    f4[1] = -2 * d * d * q + (-2 * q + q * s * s + 4 * c * q + t * s) * d + 2 * c * q - 2 * c * c * q - t * s + t * s * c;
    f4[2] = (2 + q * q) * d * d + (-t * s * q - 2 * c * q * q - s * s - 4 * c) * d + 2 * c * c + c * c * q * q + s * s -
            t * t * c - 2 + t * t - t * s * c * q;
    f4[3] = -2 * d * d * q + (t * s + 2 * q + 4 * c * q) * d + t * t * c * q - 2 * c * q - 2 * c * c * q - t * s + t * s * c;
    f4[4] = 1 - t * t * c - 2 * d + 2 * c + c * c - 2 * c * d + d * d;
}

void systemResiduals(const Parameters& g, const double v[4], double res[6])
{
    const double x = v[0], y = v[1], z = v[2], w = v[3];
    res[0] = x * x + y * y - x * y * g.r - g.a * w;
    res[1] = y * y + 1 - y * g.p - g.b * w;
    res[2] = x * x + 1 - x * g.q - w;
    res[3] = x * x + z * z - x * z * g.s - g.c * w;
    res[4] = z * z + 1 - z * g.t - g.d * w;
    res[5] = y * y + z * z - y * z * g.u - g.e * w;
}

// (2) is (1) divided by L^2 = |AC|^2 / w; (1) relative to the mean of the six squared distances,
// |AC|^2 (1 + a + b + c + d + e) / 6, is (2) times 6 / (w (1 + a + b + c + d + e))
double systemResidual(const Parameters& g, const double v[4])
{
    double res[6];
    systemResiduals(g, v, res);
    double sum = 0;
    for (double r : res)
        sum += r * r;
    const double unit = 6 / (v[3] * (1 + g.a + g.b + g.c + g.d + g.e));
    return std::sqrt(sum / 6) * std::abs(unit);
}

}}}  // namespace cv::poly4::gao_tang
