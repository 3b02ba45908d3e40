#include "precomp.hpp"
#include "solvers/sturm_roots.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const double kNegligibleLead = 1e-14;   // leading coefficients dropped, relative to the largest
const double kNegligibleRemainder = 1e-14;  // a remainder this small (relative) ends the sequence
const double kRootPrecision = 1e-15;    // the relative step a root is found to
const int kMaxSteps = 100;

template <class T>
T evaluate(const T* c, int degree, T x)
{
    T v = c[degree];
    for (int k = degree - 1; k >= 0; k--)
        v = v * x + c[k];
    return v;
}

template <class T>
T largestMagnitude(const T* c, int degree)
{
    T m = 0;
    for (int k = 0; k <= degree; k++)
        m = std::max(m, std::abs(c[k]));
    return m;
}

/** The Sturm sequence p_0 = p, p_1 = p', p_{k+1} = -(p_{k-1} mod p_k), each member evaluated on its
own (the three-term recurrence p_{k+1} = q_k p_k - p_{k-1} is cheaper, but loses the signs where its
two terms cancel). */
template <class T>
struct SturmSequence
{
    T p[kMaxRootsDegree + 1][kMaxRootsDegree + 1];
    int degree[kMaxRootsDegree + 1];
    int length = 0;

    void build(const T* monic, int d)
    {
        std::copy(monic, monic + d + 1, p[0]);
        degree[0] = d;
        for (int k = 1; k <= d; k++)
            p[1][k - 1] = k * monic[k];
        degree[1] = d - 1;
        length = 2;
        while (degree[length - 1] > 0)
        {
            const int i = length;
            T* r = p[i];
            const T *u = p[i - 2], *v = p[i - 1];
            const int du = degree[i - 2], dv = degree[i - 1];
            // (work: the remainder; size: the sum of the magnitudes that went into each of its
            // coefficients, against which a coefficient is told from rounding)
            T work[kMaxRootsDegree + 1], size[kMaxRootsDegree + 1];
            for (int k = 0; k <= du; k++)
            {
                work[k] = u[k];
                size[k] = std::abs(u[k]);
            }
            for (int k = du; k >= dv; k--)
            {
                const T q = work[k] / v[dv];
                for (int j = 0; j <= dv; j++)
                {
                    work[k - dv + j] -= q * v[j];
                    size[k - dv + j] += std::abs(q * v[j]);
                }
            }
            int dr = dv - 1;
            while (dr >= 0 && std::abs(work[dr]) <= T(kNegligibleRemainder) * size[dr])
                dr--;
            if (dr < 0)
                break;  // a common factor of p and p': the sequence ends (multiple roots count once)
            for (int k = 0; k <= dr; k++)
                r[k] = -work[k];
            degree[i] = dr;
            length++;
        }
    }

    int signChanges(T x) const
    {
        int changes = 0;
        T previous = 0;
        for (int i = 0; i < length; i++)
        {
            const T v = evaluate(p[i], degree[i], x);
            if (v == 0)
                continue;
            if (previous != 0 && (v > 0) != (previous > 0))
                changes++;
            previous = v;
        }
        return changes;
    }
};

// the root of p in [lo, hi] where p changes sign: Newton steps, bisection where a step leaves the
// bracket or does not halve the one before
template <class T>
T rootInBracket(const SturmSequence<T>& s, T lo, T hi)
{
    const T* p = s.p[0];
    const T* dp = s.p[1];
    const int d = s.degree[0];
    T flo = evaluate(p, d, lo);
    T x = T(0.5) * (lo + hi), moved = hi - lo, movedBefore = 2 * moved;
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
        T next = df != 0 ? x - f / df : T(0.5) * (lo + hi);
        if (!(next > lo && next < hi) || 2 * std::abs(next - x) > movedBefore)
            next = T(0.5) * (lo + hi);
        movedBefore = moved;
        moved = std::abs(next - x);
        if (moved <= T(kRootPrecision) * std::max(T(1), std::abs(x)))
            return next;
        x = next;
    }
    return x;
}

// the roots in (lo, hi], whose sign-change counts are vlo and vhi, appended in ascending order
template <class T>
void isolate(const SturmSequence<T>& s, T lo, T hi, int vlo, int vhi, int depth, T* roots, int& count)
{
    const int inside = vlo - vhi;
    if (inside <= 0)
        return;
    if (inside == 1)
    {
        const T flo = evaluate(s.p[0], s.degree[0], lo), fhi = evaluate(s.p[0], s.degree[0], hi);
        if (flo != 0 && fhi != 0 && (flo > 0) != (fhi > 0))
        {
            roots[count++] = rootInBracket(s, lo, hi);
            return;
        }
    }
    if (depth >= kMaxSteps || hi - lo <= T(kRootPrecision) * std::max(T(1), std::abs(lo) + std::abs(hi)))
    {
        roots[count++] = T(0.5) * (lo + hi);  // roots that bisection cannot split: one (multiple) root
        return;
    }
    const T mid = T(0.5) * (lo + hi);
    const int vmid = s.signChanges(mid);
    isolate(s, lo, mid, vlo, vmid, depth + 1, roots, count);
    isolate(s, mid, hi, vmid, vhi, depth + 1, roots, count);
}

// x = s u, s a power of two near (|c_0| / |c_n|)^(1/n): the roots' geometric mean is then near 1,
// and the coefficients of u balanced; exactly, since s is a power of two. Returns s.
template <class T>
T scaledToUnitRoots(const T* c, int degree, T* u)
{
    int exponent = 0;
    if (c[0] != 0)
    {
        std::frexp(double(c[0] / c[degree]), &exponent);  // |c_0 / c_n| is near 2^exponent
        exponent = exponent / degree;
    }
    exponent = std::max(-120, std::min(120, exponent));  // (2^(8 exponent) stays finite)
    const T step = std::ldexp(T(1), exponent);
    T power = 1;
    for (int k = 0; k <= degree; k++, power *= step)
        u[k] = c[k] * power;
    return step;
}

// Fujiwara's bound on the roots of a monic polynomial, 2 max_k |a_{n-k}|^(1/k) (the last term halved),
// each k-th root rounded up to a power of two (within a factor 2 of the bound, without pow)
template <class T>
T rootBound(const T* monic, int degree)
{
    T bound = 0;
    for (int k = 1; k <= degree; k++)
    {
        const T a = std::abs(monic[degree - k]) / (k == degree ? 2 : 1);
        if (!(a > 0))
            continue;
        int e = 0;
        std::frexp(double(a), &e);  // a < 2^e, so a^(1/k) < 2^ceil(e / k)
        const int ceiling = e >= 0 ? (e + k - 1) / k : e / k;  // (integer division truncates toward 0)
        bound = std::max(bound, T(std::ldexp(1.0, ceiling)));
    }
    return 2 * bound * 2 + T(1e-300);  // (and a factor 2 of margin)
}

template <class T>
int realRoots(const T* c, int degree, T* roots, T from, T to)
{
    while (degree > 0 && c[degree] == 0)
        degree--;
    if (degree <= 0 || !std::isfinite(c[degree]) || !std::isfinite(c[0]))
        return 0;
    T u[kMaxRootsDegree + 1];
    const T step = scaledToUnitRoots(c, degree, u);
    const T scale = largestMagnitude(u, degree);
    if (!(scale > 0) || !std::isfinite(scale))
        return 0;
    while (degree > 0 && std::abs(u[degree]) <= T(kNegligibleLead) * scale)
        degree--;
    if (degree <= 0)
        return 0;
    T monic[kMaxRootsDegree + 1];
    for (int k = 0; k <= degree; k++)
        monic[k] = u[k] / u[degree];
    const T bound = rootBound(monic, degree);
    const T lo = std::max(from / step, -bound), hi = std::min(to / step, bound);
    if (!(lo < hi))
        return 0;
    SturmSequence<T> s;
    s.build(monic, degree);
    int count = 0;
    isolate(s, lo, hi, s.signChanges(lo), s.signChanges(hi), 0, roots, count);
    for (int i = 0; i < count; i++)
        roots[i] *= step;
    return count;
}

}  // namespace

int realPolynomialRoots(const double* c, int degree, double* roots, double from, double to)
{
    return realRoots<double>(c, degree, roots, from, to);
}

}}}  // namespace cv::poly4::detail
