// The additions and multiplications each particular solver of E3Q3 spends, beside the appendix's.
//
// The case solvers (src/solvers/e3q3/particular_solvers.impl.hpp) are templates on the scalar; here
// they run on a type that counts every + - and * it performs, from the canonical form's rows to the
// coefficients of det M(x) (what the appendix's counts cover: Gauss-Jordan and the roots are not in
// them). Negations are not counted. Every count is the same for any input: the code has no branches
// on values.
//
//   poly4_e3q3_operation_counts
#include "solvers/e3q3/particular_solvers.impl.hpp"

#include <cstdio>

namespace {

struct Tally
{
    long additions = 0, multiplications = 0;
};
Tally tally;

//! a double that counts its arithmetic
struct Counted
{
    double v = 0;
    Counted() = default;
    explicit Counted(double x) : v(x) {}
};

Counted operator+(Counted a, Counted b) { tally.additions++; return Counted(a.v + b.v); }
Counted operator-(Counted a, Counted b) { tally.additions++; return Counted(a.v - b.v); }
Counted operator-(Counted a) { return Counted(-a.v); }
Counted operator*(Counted a, Counted b) { tally.multiplications++; return Counted(a.v * b.v); }

using namespace cv::poly4::e3q3::detail;

Tally countCase(int k)
{
    ReducedSystem<Counted> s;
    s.caseId = k;
    s.alpha = Counted(0.5);
    s.beta = Counted(-1.5);
    for (int i = 0; i < 3; i++)
    {
        for (int j = 0; j < 2; j++)
        {
            s.L[i].y.c[j] = Counted(1 + i + j);
            s.L[i].z.c[j] = Counted(2 - i + j);
        }
        for (int j = 0; j < 3; j++)
            s.L[i].one.c[j] = Counted(0.5 * i - j);
    }
    HiddenMatrix<Counted> m;
    tally = Tally();
    buildHiddenMatrix(s, m);
    return tally;
}

}  // namespace

int main()
{
    // A.1.1 .. A.1.7 (the appendix gives no count for case VIII, the main paper's general case)
    const int appendixAdditions[9] = {0, 67, 193, 206, 308, 213, 562, 878, -1};
    const int appendixMultiplications[9] = {0, 144, 391, 377, 596, 393, 1156, 1807, -1};
    const char* names[9] = {"", "I", "II", "III", "IV", "V", "VI", "VII", "VIII"};
    std::printf("| case | deg det M | additions | multiplications | appendix additions | appendix multiplications |\n");
    std::printf("|---|---|---|---|---|---|\n");
    for (int k = 1; k <= 8; k++)
    {
        const Tally t = countCase(k);
        char a[16] = "-", b[16] = "-";
        if (appendixAdditions[k] >= 0)
        {
            std::snprintf(a, sizeof a, "%d", appendixAdditions[k]);
            std::snprintf(b, sizeof b, "%d", appendixMultiplications[k]);
        }
        std::printf("| %s | %d | %ld | %ld | %s | %s |\n", names[k], kDeterminantDegree[k], t.additions, t.multiplications, a, b);
    }
    return 0;
}
