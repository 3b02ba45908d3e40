#include "precomp.hpp"
#include "solvers/e3q3/canonical_form.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

namespace {

// a row of Eq. 3 as Gauss-Jordan sees it: [y^2, z^2, yz | y: 1, x | z: 1, x | 1: 1, x, x^2]
using GJRow = double[10];

void toRow(const double c[10], GJRow r)
{
    const double v[10] = {c[1], c[2], c[5], c[7], c[3], c[8], c[4], c[9], c[6], c[0]};
    std::copy(v, v + 10, r);
}

LinRow<double, 1> linearPart(const GJRow r)
{
    return {{{r[3], r[4]}}, {{r[5], r[6]}}, {{r[7], r[8], r[9]}}};
}

// the pivot columns found (bit j for column j of A), the rows reduced in place; weakest, the smallest
// pivot relative to A's largest entry
int reduce(GJRow rows[3], double zeroPivot, double& weakest)
{
    weakest = 1;
    double largest = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            largest = std::max(largest, std::abs(rows[i][j]));
    int rank = 0, pivots = 0;
    for (int col = 0; col < 3 && largest > 0; col++)
    {
        int best = rank;
        for (int i = rank + 1; i < 3; i++)
            if (std::abs(rows[i][col]) > std::abs(rows[best][col]))
                best = i;
        if (rank == 3 || !(std::abs(rows[best][col]) > zeroPivot * largest))
            continue;
        weakest = std::min(weakest, std::abs(rows[best][col]) / largest);
        std::swap_ranges(rows[rank], rows[rank] + 10, rows[best]);
        const double inv = 1.0 / rows[rank][col];
        for (int k = 0; k < 10; k++)
            rows[rank][k] *= inv;
        for (int i = 0; i < 3; i++)
        {
            if (i == rank)
                continue;
            const double f = rows[i][col];
            for (int k = 0; k < 10; k++)
                rows[i][k] -= f * rows[rank][k];
        }
        pivots |= 1 << col;
        rank++;
    }
    return pivots;
}

// the case of each set of pivot columns (bit 0: y^2, bit 1: z^2, bit 2: yz)
const int kCaseOfPivots[8] = {1, 5, 3, 7, 2, 6, 4, 8};

void formOf(const GJRow rows[3], int pivots, ReducedSystem<double>& s)
{
    s.caseId = kCaseOfPivots[pivots];
    s.alpha = s.beta = 0;
    switch (s.caseId)
    {
    case 3: s.alpha = rows[0][2]; break;                          // [0 1 a]
    case 5: s.alpha = rows[0][1]; s.beta = rows[0][2]; break;     // [1 a b]
    case 6: s.alpha = rows[0][1]; break;                          // [1 a 0; 0 0 1]
    case 7: s.alpha = rows[0][2]; s.beta = rows[1][2]; break;     // [1 0 a; 0 1 b]
    default: break;
    }
    for (int i = 0; i < 3; i++)
        s.L[i] = linearPart(rows[i]);
}

double canonicalFormOnce(const Quadrics& q, ReducedSystem<double>& s, double zeroPivot)
{
    GJRow rows[3];
    for (int i = 0; i < 3; i++)
        toRow(q.c[i], rows[i]);
    double weakest = 1;
    formOf(rows, reduce(rows, zeroPivot, weakest), s);
    if (s.caseId == 6)
        weakest = std::min(weakest, std::abs(s.alpha));
    if (s.caseId == 7)
        weakest = std::min(weakest, std::abs(1 - s.alpha * s.beta));
    return weakest;
}

}  // namespace

bool normalizedQuadrics(const double coefficients[30], Quadrics& q)
{
    for (int i = 0; i < 3; i++)
    {
        double largest = 0;
        for (int k = 0; k < 10; k++)
            largest = std::max(largest, std::abs(coefficients[10 * i + k]));
        if (!(largest > 0) || !std::isfinite(largest))
            return false;
        // (by a power of two: exactly, so that the solutions do not depend on the scale at all)
        int exponent = 0;
        std::frexp(largest, &exponent);
        const double half = std::ldexp(1.0, -exponent / 2), rest = std::ldexp(1.0, -exponent - (-exponent / 2));
        for (int k = 0; k < 10; k++)
            q.c[i][k] = coefficients[10 * i + k] * half * rest;  // (in two factors: 2^-exponent may overflow)
    }
    return true;
}

Quadrics swappedYZ(const Quadrics& q)
{
    Quadrics r;
    const int from[10] = {0, 2, 1, 4, 3, 5, 6, 8, 7, 9};
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 10; k++)
            r.c[i][k] = q.c[i][from[k]];
    return r;
}

double canonicalForm(const Quadrics& q, ReducedSystem<double>& s, bool& swapped, double zeroPivot)
{
    double weakest = canonicalFormOnce(q, s, zeroPivot);
    swapped = s.caseId == 6 && !(std::abs(s.alpha) > zeroPivot);
    if (swapped)
        weakest = canonicalFormOnce(swappedYZ(q), s, zeroPivot);
    return weakest;
}

}}}}  // namespace cv::poly4::e3q3::detail
