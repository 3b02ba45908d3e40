#include "precomp.hpp"
#include "solvers/sturm_roots.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const double kNegligibleLead = 1e-14;  // leading coefficients dropped, relative to the largest
const double kTouching = 1e-13;        // |p| at a critical point below this (relative to its terms): a double root
const int kMaxSteps = 100;
const double kRootPrecision = 1e-15;   // the relative step a root is found to
const double kBreakPrecision = 1e-9;   // the same for the derivatives' roots, which only split intervals

template <class T>
T evaluate(const T* c, int degree, T x)
{
    T v = c[degree];
    for (int k = degree - 1; k >= 0; k--)
        v = v * x + c[k];
    return v;
}

template <class T>
T termsSize(const T* c, int degree, T x)
{
    const T ax = std::abs(x);
    T v = std::abs(c[degree]);
    for (int k = degree - 1; k >= 0; k--)
        v = v * ax + std::abs(c[k]);
    return v;
}

// The root of p in [lo, hi], an interval on which p is monotone and of one convexity and changes sign:
// Newton's method from the end where p and p'' share a sign (Fourier's condition), which approaches
// the root from one side without overshooting, and a bisection wherever a step would not halve the
// distance moved before (far from the root Newton creeps) or leaves the bracket.
template <class T>
T rootInBracket(const T* p, const T* dp, const T* ddp, int d, T lo, T hi, T flo, T precision)
{
    const T curvature = d >= 2 ? evaluate(ddp, d - 2, T(0.5) * (lo + hi)) : T(0);
    T x = (flo > 0) == (curvature > 0) ? lo : hi;
    T moved = hi - lo, movedBefore = 2 * moved;
    for (int it = 0; it < kMaxSteps; it++)
    {
        const T f = evaluate(p, d, x);
        if (f == 0)
            return x;
        if ((f > 0) == (flo > 0))
            lo = x;
        else
            hi = x;
        const T df = evaluate(dp, d - 1, x);
        T next = df != 0 ? x - f / df : lo;
        if (!(next >= lo && next <= hi) || std::abs(next - x) * 2 > movedBefore)
            next = T(0.5) * (lo + hi);
        movedBefore = moved;
        moved = std::abs(next - x);
        if (moved <= precision * std::max(T(1), std::abs(x)) || hi - lo <= precision * std::max(T(1), std::abs(x)))
            return next;
        x = next;
    }
    return x;
}

// The roots of p of degree d within (from, to), ascending; `critical` receives the roots of p' there
// (its own recursion's roots), ncritical their number.
template <class T>
int rootsAndCritical(const T* p, int d, T from, T to, T* roots, T* critical, int& ncritical, T precision)
{
    ncritical = 0;
    if (d == 1)
    {
        roots[0] = -p[0] / p[1];
        return roots[0] > from && roots[0] < to ? 1 : 0;
    }
    T dp[kMaxRootsDegree], ddp[kMaxRootsDegree], inflections[kMaxRootsDegree];
    for (int k = 1; k <= d; k++)
        dp[k - 1] = k * p[k];
    for (int k = 1; k < d; k++)
        ddp[k - 1] = k * dp[k];
    int ninflections = 0;
    ncritical = rootsAndCritical(dp, d - 1, from, to, critical, inflections, ninflections, T(kBreakPrecision));
    // the breaks: critical points and inflections, merged; between two, p is monotone and convex or
    // concave
    T ends[2 * kMaxRootsDegree + 2];
    bool isCritical[2 * kMaxRootsDegree + 2];
    int n = 0;
    ends[n] = from;
    isCritical[n++] = false;
    for (int i = 0, j = 0; i < ncritical || j < ninflections;)
    {
        const bool takeCritical = j >= ninflections || (i < ncritical && critical[i] <= inflections[j]);
        ends[n] = takeCritical ? critical[i++] : inflections[j++];
        isCritical[n++] = takeCritical;
    }
    ends[n] = to;
    isCritical[n++] = false;
    int count = 0;
    T flo = evaluate(p, d, ends[0]);
    for (int i = 0; i + 1 < n; i++)
    {
        const T lo = ends[i], hi = ends[i + 1];
        const T fhi = evaluate(p, d, hi);
        if (flo == 0)
        {
            if (count == 0 || roots[count - 1] != lo)
                roots[count++] = lo;
        }
        else if (fhi != 0 && (flo > 0) != (fhi > 0))
            roots[count++] = rootInBracket(p, dp, ddp, d, lo, hi, flo, precision);
        else if (isCritical[i + 1] && std::abs(fhi) <= T(kTouching) * termsSize(p, d, hi))
            roots[count++] = hi;  // p touches zero at the critical point: a double root
        flo = fhi;
    }
    return count;
}


template <class T>
int realRoots(const T* c, int degree, T* roots, T from, T to)
{
    while (degree > 0 && c[degree] == 0)
        degree--;
    if (degree <= 0 || !std::isfinite(c[degree]) || !std::isfinite(c[0]))
        return 0;
    // x = s u, s a power of two near (|c_0| / |c_n|)^(1/n): the roots' geometric mean is then near 1,
    // and the coefficients of u balanced; exactly, since s is a power of two
    int exponent = 0;
    if (c[0] != 0)
        std::frexp(double(std::pow(std::abs(c[0] / c[degree]), T(1) / degree)), &exponent);
    T u[kMaxRootsDegree + 1], scale = 0;
    for (int k = 0; k <= degree; k++)
    {
        u[k] = std::ldexp(c[k], exponent * k);
        scale = std::max(scale, std::abs(u[k]));
    }
    if (!(scale > 0) || !std::isfinite(scale))
        return 0;
    while (degree > 0 && std::abs(u[degree]) <= T(kNegligibleLead) * scale)
        degree--;
    if (degree <= 0)
        return 0;
    T monic[kMaxRootsDegree + 1];
    for (int k = 0; k <= degree; k++)
        monic[k] = u[k] / u[degree];
    // Fujiwara's bound: every root is below 2 max_k |a_{n-k} / a_n|^(1/k) (the last term halved)
    T bound = 0;
    for (int k = 1; k <= degree; k++)
    {
        const T a = std::abs(monic[degree - k]) / (k == degree ? T(2) : T(1));
        bound = std::max(bound, k == 1 ? a : std::pow(a, T(1) / k));
    }
    bound = 2 * bound * T(1 + 1e-12) + T(1e-300);
    T critical[kMaxRootsDegree];
    int ncritical = 0;
    const T lo = std::max(T(std::ldexp(from, -exponent)), -bound), hi = std::min(T(std::ldexp(to, -exponent)), bound);
    const int n = rootsAndCritical(monic, degree, lo, hi, roots, critical, ncritical, T(kRootPrecision));
    for (int i = 0; i < n; i++)
        roots[i] = std::ldexp(roots[i], exponent);
    return n;
}

}  // namespace

int realPolynomialRoots(const double* c, int degree, double* roots, double from, double to)
{
    return realRoots<double>(c, degree, roots, from, to);
}

int realPolynomialRoots(const long double* c, int degree, long double* roots, long double from, long double to)
{
    return realRoots<long double>(c, degree, roots, from, to);
}

}}}  // namespace cv::poly4::detail
