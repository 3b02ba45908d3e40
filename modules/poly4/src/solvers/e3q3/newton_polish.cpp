#include "precomp.hpp"
#include "solvers/e3q3/newton_polish.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

namespace {

const int kHalvings = 6;  // a Newton step is halved at most this often before the polish gives up

void monomials(const double s[3], double m[10])
{
    const double x = s[0], y = s[1], z = s[2];
    const double v[10] = {x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1};
    std::copy(v, v + 10, m);
}

double value(const double c[10], const double m[10])
{
    double v = 0;
    for (int k = 0; k < 10; k++)
        v += c[k] * m[k];
    return v;
}

double sumOfSquares(const Quadrics& q, const double s[3])
{
    double m[10], r = 0;
    monomials(s, m);
    for (int i = 0; i < 3; i++)
    {
        const double v = value(q.c[i], m);
        r += v * v;
    }
    return r;
}

}  // namespace

double relativeResidual(const Quadrics& q, const double s[3])
{
    double m[10], worst = 0;
    monomials(s, m);
    for (int i = 0; i < 3; i++)
    {
        double size = 0;
        for (int k = 0; k < 10; k++)
            size += std::abs(q.c[i][k] * m[k]);
        const double v = std::abs(value(q.c[i], m));
        worst = std::max(worst, size > 0 ? v / size : (v > 0 ? 1.0 : 0.0));
    }
    return std::isfinite(worst) ? worst : 1.0;
}

void newtonPolish(const Quadrics& q, double s[3], int steps)
{
    double now = sumOfSquares(q, s);
    for (int it = 0; it < steps && now > 0; it++)
    {
        const double x = s[0], y = s[1], z = s[2];
        double m[10];
        monomials(s, m);
        Matx33d J;
        Vec3d f;
        for (int i = 0; i < 3; i++)
        {
            const double* c = q.c[i];
            f[i] = value(c, m);
            J(i, 0) = 2 * c[0] * x + c[3] * y + c[4] * z + c[6];
            J(i, 1) = 2 * c[1] * y + c[3] * x + c[5] * z + c[7];
            J(i, 2) = 2 * c[2] * z + c[4] * x + c[5] * y + c[8];
        }
        if (!(std::abs(determinant(J)) > 0))
            return;
        const Vec3d step = J.inv(DECOMP_LU) * f;  // (Matx33d::inv is Cramer's rule, no allocation)
        // the full step, or (where it overshoots: a start a few 1e-3 off that a nearly degenerate form's
        // second pass gives) the first of its halves that lowers the residual
        double next[3], after = HUGE_VAL;
        for (int halving = 0; halving <= kHalvings && !(after < now); halving++)
        {
            const double h = std::ldexp(1.0, -halving);
            next[0] = x - h * step[0];
            next[1] = y - h * step[1];
            next[2] = z - h * step[2];
            after = sumOfSquares(q, next);
        }
        if (!(after < now))
            return;
        std::copy(next, next + 3, s);
        now = after;
        // (a step this small has reached rounding: another would not move s)
        if (std::abs(step[0]) + std::abs(step[1]) + std::abs(step[2]) <= 1e-13 * (1 + std::abs(x) + std::abs(y) + std::abs(z)))
            return;
    }
}

}}}}  // namespace cv::poly4::e3q3::detail
