#include "precomp.hpp"
#include "solvers/sturm_roots.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const double kNegligibleLead = 1e-14;   // leading coefficients dropped, relative to the largest
const double kNegligibleRemainder = 1e-13;  // a remainder this small ends the sequence (a common factor)
const int kMaxBisections = 100;

//! the Sturm sequence: p, p', and the negated remainders, each in ascending coefficients
struct SturmSequence
{
    double p[kMaxSturmDegree + 1][kMaxSturmDegree + 1];
    int degree[kMaxSturmDegree + 1];
    int length = 0;
};

double evaluate(const double* c, int degree, double x)
{
    double v = c[degree];
    for (int k = degree - 1; k >= 0; k--)
        v = v * x + c[k];
    return v;
}

double largestMagnitude(const double* c, int degree)
{
    double m = 0;
    for (int k = 0; k <= degree; k++)
        m = std::max(m, std::abs(c[k]));
    return m;
}

// r = -(a mod b), returning its degree (-1 when negligible against a)
int negatedRemainder(const double* a, int da, const double* b, int db, double* r)
{
    double work[kMaxSturmDegree + 1];
    std::copy(a, a + da + 1, work);
    for (int k = da; k >= db; k--)
    {
        const double q = work[k] / b[db];
        for (int j = 0; j <= db; j++)
            work[k - db + j] -= q * b[j];
    }
    int dr = db - 1;
    const double scale = largestMagnitude(a, da);
    while (dr >= 0 && std::abs(work[dr]) <= kNegligibleRemainder * scale)
        dr--;
    for (int k = 0; k <= dr; k++)
        r[k] = -work[k];
    return dr;
}

void buildSequence(const double* c, int degree, SturmSequence& s)
{
    std::copy(c, c + degree + 1, s.p[0]);
    s.degree[0] = degree;
    for (int k = 1; k <= degree; k++)
        s.p[1][k - 1] = k * c[k];
    s.degree[1] = degree - 1;
    s.length = 2;
    while (s.degree[s.length - 1] > 0)
    {
        const int i = s.length;
        const int d = negatedRemainder(s.p[i - 2], s.degree[i - 2], s.p[i - 1], s.degree[i - 1], s.p[i]);
        if (d < 0)
            break;
        s.degree[i] = d;
        s.length++;
    }
}

int signChanges(const SturmSequence& s, double x)
{
    int changes = 0;
    double last = 0;
    for (int i = 0; i < s.length; i++)
    {
        const double v = evaluate(s.p[i], s.degree[i], x);
        if (v == 0)
            continue;
        if (last != 0 && (v > 0) != (last > 0))
            changes++;
        last = v;
    }
    return changes;
}

// the root in [lo, hi]: Newton steps from the midpoint, bisection where a step leaves the bracket
double rootInBracket(const SturmSequence& s, double lo, double hi)
{
    const double* p = s.p[0];
    const double* dp = s.p[1];
    const int d = s.degree[0];
    double flo = evaluate(p, d, lo);
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < kMaxBisections; it++)
    {
        const double f = evaluate(p, d, x);
        if (f == 0)
            return x;
        if ((f > 0) == (flo > 0))
        {
            lo = x;
            flo = f;
        }
        else
            hi = x;
        const double df = evaluate(dp, d - 1, x);
        double next = df != 0 ? x - f / df : 0.5 * (lo + hi);
        if (!(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 1e-15 * std::max(1.0, std::abs(x)))
            return next;
        x = next;
    }
    return x;
}

// the roots in (lo, hi], whose Sturm counts are given; appended to roots in ascending order
void isolate(const SturmSequence& s, double lo, double hi, int vlo, int vhi, int depth, double* roots, int& count)
{
    const int inside = vlo - vhi;
    if (inside <= 0)
        return;
    const double width = hi - lo;
    if (depth >= kMaxBisections || width <= 1e-15 * std::max(1.0, std::abs(lo) + std::abs(hi)))
    {
        roots[count++] = 0.5 * (lo + hi);  // a cluster that bisection cannot split: one (multiple) root
        return;
    }
    const double flo = evaluate(s.p[0], s.degree[0], lo), fhi = evaluate(s.p[0], s.degree[0], hi);
    if (inside == 1 && flo != 0 && fhi != 0 && (flo > 0) != (fhi > 0))
    {
        roots[count++] = rootInBracket(s, lo, hi);
        return;
    }
    const double mid = 0.5 * (lo + hi);
    const int vmid = signChanges(s, mid);
    isolate(s, lo, mid, vlo, vmid, depth + 1, roots, count);
    isolate(s, mid, hi, vmid, vhi, depth + 1, roots, count);
}

}  // namespace

int sturmRealRoots(const double* c, int degree, double* roots)
{
    const double scale = largestMagnitude(c, degree);
    if (!(scale > 0) || !std::isfinite(scale))
        return 0;
    while (degree > 0 && std::abs(c[degree]) <= kNegligibleLead * scale)
        degree--;
    if (degree <= 0)
        return 0;
    double monic[kMaxSturmDegree + 1];
    for (int k = 0; k <= degree; k++)
        monic[k] = c[k] / c[degree];
    double bound = 0;  // Cauchy: every root is below 1 + max |a_k / a_n|
    for (int k = 0; k < degree; k++)
        bound = std::max(bound, std::abs(monic[k]));
    bound += 1;
    SturmSequence s;
    buildSequence(monic, degree, s);
    int count = 0;
    isolate(s, -bound, bound, signChanges(s, -bound), signChanges(s, bound), 0, roots, count);
    return count;
}

}}}  // namespace cv::poly4::detail
