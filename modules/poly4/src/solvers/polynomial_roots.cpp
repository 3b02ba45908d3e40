#include "precomp.hpp"
#include "solvers/polynomial_roots.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kNewtonSteps = kRootPolishSteps;

double polishQuartic(const double c[5], double x)
{
    for (int k = 0; k < kNewtonSteps; k++)
    {
        const double f = (((c[0] * x + c[1]) * x + c[2]) * x + c[3]) * x + c[4];
        const double df = ((4 * c[0] * x + 3 * c[1]) * x + 2 * c[2]) * x + c[3];
        if (!(std::abs(df) > 0))
            break;
        const double next = x - f / df;
        if (!std::isfinite(next))
            break;
        // (a step that does not lower |f| is kept out: near a double root Newton can overshoot)
        const double fn = (((c[0] * next + c[1]) * next + c[2]) * next + c[3]) * next + c[4];
        if (!(std::abs(fn) < std::abs(f)))
            break;
        x = next;
    }
    return x;
}

// the real roots of y^2 + s y + u (a discriminant negative by at most nearlyReal of its terms: the
// double root of its real part), appended to out
void quadraticRoots(double s, double u, double nearlyReal, double* out, int& count)
{
    double disc = s * s - 4 * u;
    if (disc < 0 && disc >= -nearlyReal * (s * s + 4 * std::abs(u)))
        disc = 0;
    if (!(disc >= 0))
        return;
    const double root = std::sqrt(disc);
    // (the larger root in magnitude without cancellation, the other from the product u)
    const double q = -0.5 * (s + (s >= 0 ? root : -root));
    if (q != 0)
    {
        out[count++] = q;
        out[count++] = u / q;
    }
    else
    {
        out[count++] = 0;
        out[count++] = 0;
    }
}

}  // namespace

double largestCubicRoot(double a, double b, double c)
{
    // x = y - a/3: y^3 + p y + q
    const double p = b - a * a / 3, q = 2 * a * a * a / 27 - a * b / 3 + c;
    const double disc = q * q / 4 + p * p * p / 27;
    double y;
    if (disc > 0)
    {
        const double s = std::sqrt(disc);
        y = std::cbrt(-q / 2 + s) + std::cbrt(-q / 2 - s);
    }
    else
    {
        // three real roots: the largest of 2 sqrt(-p/3) cos(phi/3 - 2 pi k/3)
        const double r = std::sqrt(std::max(-p / 3, 0.0));
        const double arg = r > 0 ? std::max(-1.0, std::min(1.0, (3 * q) / (2 * p * r))) : 0;
        y = 2 * r * std::cos(std::acos(arg) / 3);
    }
    double x = y - a / 3;
    for (int k = 0; k < kNewtonSteps; k++)
    {
        const double f = ((x + a) * x + b) * x + c, df = (3 * x + 2 * a) * x + b;
        if (!(std::abs(df) > 0))
            break;
        const double next = x - f / df;
        if (!std::isfinite(next) || !(std::abs(((next + a) * next + b) * next + c) < std::abs(f)))
            break;
        x = next;
    }
    return x;
}

int realQuarticRoots(const double c[5], double roots[4], double nearlyReal)
{
    if (!(c[0] != 0) || !std::isfinite(c[0]))
        return 0;
    const double b = c[1] / c[0], cc = c[2] / c[0], d = c[3] / c[0], e = c[4] / c[0];
    // x = y - b/4: y^4 + p y^2 + q y + r
    const double b2 = b * b;
    const double p = cc - 3 * b2 / 8;
    const double q = d - b * cc / 2 + b2 * b / 8;
    const double r = e - b * d / 4 + b2 * cc / 16 - 3 * b2 * b2 / 256;
    double y[4];
    int count = 0;
    // the resolvent 8 m^3 + 8 p m^2 + (2 p^2 - 8 r) m - q^2 has a root m >= 0, and then
    // y^4 + p y^2 + q y + r = (y^2 + p/2 + m)^2 - 2m (y - q / (4m))^2
    const double m = std::max(0.0, largestCubicRoot(p, p * p / 4 - r, -q * q / 8));
    if (m > 1e-14 * (std::abs(p) + std::sqrt(std::abs(r)) + 1e-300))
    {
        const double s = std::sqrt(2 * m), h = q / (2 * s);
        quadraticRoots(-s, p / 2 + m + h, nearlyReal, y, count);
        quadraticRoots(s, p / 2 + m - h, nearlyReal, y, count);
    }
    else
    {
        // q = 0 (within rounding): the biquadratic y^4 + p y^2 + r, roots y^2 = z
        double z[2];
        int nz = 0;
        quadraticRoots(p, r, nearlyReal, z, nz);
        for (int k = 0; k < nz; k++)
            if (z[k] >= 0)
            {
                y[count++] = std::sqrt(z[k]);
                y[count++] = -std::sqrt(z[k]);
            }
    }
    for (int k = 0; k < count; k++)
        roots[k] = polishQuartic(c, y[k] - b / 4);
    std::sort(roots, roots + count);
    return count;
}

}}}  // namespace cv::poly4::detail
