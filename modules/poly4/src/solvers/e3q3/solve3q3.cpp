// E3Q3, the complete solver (A.1, A.2): canonical form, the case's M(x), the real roots of det M(x) by
// Sturm sequences, y and z from M(x)'s null vector, Newton on the three quadrics. Where a root leaves
// M(x) of rank below 2, or roots cluster (solutions of multiplicity, A.2.1.2), or the form is case VII's
// with 1 - alpha beta = 0, the system is solved again after a linear change of the unknowns.
#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "solvers/e3q3/canonical_form.hpp"
#include "solvers/e3q3/newton_polish.hpp"
#include "solvers/e3q3/solve3q3.hpp"
#include "solvers/e3q3/particular_solvers.impl.hpp"
#include "solvers/e3q3/variable_change.hpp"
#include "solvers/sturm_roots.hpp"

namespace cv { namespace poly4 { namespace e3q3 {

namespace detail {

namespace {

const double kAccepted = 1e-8;       // relativeResidual of a returned solution
const double kRankTwo = 1e-8;        // M(x0) has rank 2 when a 2 x 2 minor is above this (rows scaled by their terms' size)
const double kAtInfinity = 1e-12;    // the null vector's last entry, relative to its norm
const double kSameRoot = 1e-7;       // two roots of det M closer than this (relative) are a cluster
const double kSimpleRoot = 1e-6;     // |det M'| at a simple root, relative to the size of its terms
const double kSameSolution = 1e-7;   // two solutions closer than this (relative) are one

struct Candidates
{
    double s[3 * kMaxSolutions * 2];
    int count = 0;
    bool ambiguous = false;  // some solution may be missing: solve again in other unknowns
};

// M(x), each row divided by the size of its terms (sum over its entries' sum_k |c_k x^k|): a row that
// vanishes at x is then small, as M does at a root of multiplicity (A.2.1.2)
void evaluateMatrix(const HiddenMatrix<double>& m, double x, double out[4][4])
{
    for (int i = 0; i < m.size; i++)
    {
        double size = 0;
        for (int j = 0; j < m.size; j++)
        {
            const double* c = m.entry[i][j];
            double v = c[8], a = std::abs(c[8]);
            for (int k = 7; k >= 0; k--)
            {
                v = v * x + c[k];
                a = a * std::abs(x) + std::abs(c[k]);
            }
            out[i][j] = v;
            size += a;
        }
        for (int j = 0; j < m.size; j++)
            out[i][j] = size > 0 ? out[i][j] / size : 0.0;
    }
}

// a root where det M' is small against the size of its terms: a multiple root, or a cluster
bool nearlyMultiple(const double det[9], double x)
{
    double d = 0, size = 0;
    for (int k = 8; k >= 1; k--)
    {
        d = d * x + k * det[k];
        size = size * std::abs(x) + k * std::abs(det[k]);
    }
    return !(std::abs(d) > kSimpleRoot * size);
}

// the null vector of the n x n matrix (n = 3 or 4) from the best n - 1 of its rows; false below rank n - 1
bool nullVector(const double rows[4][4], int n, double v[4])
{
    double best = -1;
    for (int skip = 0; skip < n; skip++)
    {
        double w[4], norm = 0;
        for (int j = 0; j < n; j++)
        {
            // (-1)^j times the minor without column j of the rows other than `skip`
            Matx33d minor = Matx33d::zeros();
            for (int i = 0, r = 0; i < n; i++)
            {
                if (i == skip)
                    continue;
                for (int k = 0, col = 0; k < n; k++)
                    if (k != j)
                        minor(r, col++) = rows[i][k];
                r++;
            }
            w[j] = (j % 2 ? -1.0 : 1.0) * (n == 4 ? determinant(minor) : minor(0, 0) * minor(1, 1) - minor(0, 1) * minor(1, 0));
            norm += w[j] * w[j];
        }
        if (norm > best)
        {
            best = norm;
            std::copy(w, w + n, v);
        }
    }
    return std::sqrt(best) > kRankTwo;
}

// y and z at the root x of det M, or false (M of low rank: `ambiguous`; a solution at infinity)
bool solutionAt(const HiddenMatrix<double>& m, double x, double s[3], bool& ambiguous)
{
    double rows[4][4], v[4];
    evaluateMatrix(m, x, rows);
    if (!nullVector(rows, m.size, v))
    {
        ambiguous = true;
        return false;
    }
    const int n = m.size;
    const double norm = std::sqrt(v[n - 1] * v[n - 1] + v[n - 2] * v[n - 2] + v[n - 3] * v[n - 3]);
    if (!(std::abs(v[n - 1]) > kAtInfinity * norm))
        return false;
    s[0] = x;
    s[1] = v[n - 3] / v[n - 1];
    s[2] = v[n - 2] / v[n - 1];
    return std::isfinite(s[1]) && std::isfinite(s[2]);
}

// the candidates that M(x) of the form gives, unpolished
void candidatesFrom(const HiddenMatrix<double>& m, bool swapped, Candidates& out)
{
    double roots[poly4::detail::kMaxRootsDegree];
    const int k = poly4::detail::realPolynomialRoots(m.det, poly4::detail::kMaxRootsDegree, roots);
    bool allZero = true;
    for (int i = 0; i < 9; i++)
        allZero = allZero && m.det[i] == 0;
    out.ambiguous = out.ambiguous || allZero;
    for (int i = 0; i < k; i++)
    {
        if ((i > 0 && roots[i] - roots[i - 1] <= kSameRoot * std::max(1.0, std::abs(roots[i]))) ||
            nearlyMultiple(m.det, roots[i]))
            out.ambiguous = true;
        double* s = out.s + 3 * out.count;
        if (!solutionAt(m, roots[i], s, out.ambiguous))
            continue;
        if (swapped)
            std::swap(s[1], s[2]);
        out.count++;
    }
}

// every solution that M(x) of the system's case gives, unpolished; returns the form's weakest pivot
double solveInCase(const Quadrics& q, Candidates& out, double zeroPivot = kZeroPivot)
{
    ReducedSystem<double> form;
    bool swapped = false;
    const double weakest = canonicalForm(q, form, swapped, zeroPivot);
    if (form.caseId == 7 && !(std::abs(1 - form.alpha * form.beta) > zeroPivot))
    {
        out.ambiguous = true;  // the conics share a point at infinity: not one of the eight forms
        return weakest;
    }
    HiddenMatrix<double> m;
    buildHiddenMatrix(form, m);
    candidatesFrom(m, swapped, out);
    return weakest;
}

bool sameSolution(const double a[3], const double b[3])
{
    const double scale = std::max(1.0, std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]));
    const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    return d <= kSameSolution * scale;
}

struct Accepted
{
    double s[3 * 2 * kMaxSolutions];
    double residual[2 * kMaxSolutions];
    int count = 0;
};

// polished on the quadrics as given, kept when they satisfy them and are new
void accept(const Quadrics& q, const double* candidates, int n, const double* change, Accepted& into)
{
    for (int i = 0; i < n && into.count < 2 * kMaxSolutions; i++)
    {
        double s[3];
        if (change)
            applyChange(change, candidates + 3 * i, s);
        else
            std::copy(candidates + 3 * i, candidates + 3 * i + 3, s);
        newtonPolish(q, s);
        const double r = relativeResidual(q, s);
        if (!(r <= kAccepted))
            continue;
        int known = -1;
        for (int j = 0; j < into.count && known < 0; j++)
            known = sameSolution(s, into.s + 3 * j) ? j : -1;
        if (known >= 0 && into.residual[known] <= r)
            continue;
        const int slot = known >= 0 ? known : into.count++;  // (the better of two copies stays)
        std::copy(s, s + 3, into.s + 3 * slot);
        into.residual[slot] = r;
    }
}

// at most kMaxSolutions, the best by residual, in ascending x
int writeSolutions(Accepted& a, double* solutions)
{
    int order[2 * kMaxSolutions];
    for (int i = 0; i < a.count; i++)
        order[i] = i;
    std::sort(order, order + a.count, [&](int i, int j) { return a.residual[i] < a.residual[j]; });
    const int n = std::min(a.count, kMaxSolutions);
    std::sort(order, order + n, [&](int i, int j) { return a.s[3 * i] < a.s[3 * j]; });
    for (int i = 0; i < n; i++)
        std::copy(a.s + 3 * order[i], a.s + 3 * order[i] + 3, solutions + 3 * i);
    return n;
}

// steps 5 and 6 from the first candidates: polish and accept, the second pass of a nearly degenerate
// form, the changes of unknowns where a solution may be missing
int finishQuadrics(const Quadrics& q, const Candidates& first, double weakest, double* solutions)
{
    Accepted accepted;
    accept(q, first.s, first.count, nullptr, accepted);
    if (weakest < kNearlyZeroPivot)
    {
        Candidates nearby;
        solveInCase(q, nearby, kNearlyZeroPivot);
        accept(q, nearby.s, nearby.count, nullptr, accepted);
    }
    for (int t = 0; t < kVariableChanges && first.ambiguous; t++)
    {
        Candidates again;
        solveInCase(changedVariables(q, kVariableChange[t]), again);
        accept(q, again.s, again.count, kVariableChange[t], accepted);
        if (!again.ambiguous)
            break;
    }
    return writeSolutions(accepted, solutions);
}

}  // namespace

int solveQuadrics(const Quadrics& q, double* solutions)
{
    Candidates first;
    const double weakest = solveInCase(q, first);
    return finishQuadrics(q, first, weakest, solutions);
}

bool prepareSystem(const double coefficients[30], PreparedSystem& p)
{
    if (!normalizedQuadrics(coefficients, p.q))
        return false;
    p.weakest = canonicalForm(p.q, p.form, p.swapped);
    return true;
}

int finishSystem(const PreparedSystem& p, const HiddenMatrix<double>& m, double* solutions)
{
    Candidates first;
    candidatesFrom(m, p.swapped, first);
    return finishQuadrics(p.q, first, p.weakest, solutions);
}

}  // namespace detail

int solve(const double coefficients[30], double solutions[3 * kMaxSolutions])
{
    detail::Quadrics q;
    if (!detail::normalizedQuadrics(coefficients, q))
        return 0;
    return detail::solveQuadrics(q, solutions);
}

int canonicalCase(const double coefficients[30])
{
    detail::Quadrics q;
    if (!detail::normalizedQuadrics(coefficients, q))
        return 0;
    detail::ReducedSystem<double> form;
    bool swapped = false;
    detail::canonicalForm(q, form, swapped);
    return form.caseId;
}

}}}  // namespace cv::poly4::e3q3
