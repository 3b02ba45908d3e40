// Gao-Tang (6)-(8): the first subresultant of the quartics f2, f4, and x, y, z, w from it.
#include "precomp.hpp"
#include "opencv2/poly4/gao_tang.hpp"
#include "solvers/gao_tang/subresultant.generated.hpp"

namespace cv { namespace poly4 { namespace gao_tang {

namespace {

// A pivot (or i5, i7, i8) below this fraction of its scale counts as zero: the computation fails.
// Where P4P has several solutions f2 and f4 share several roots, and the 6 x 7 matrix of f5 loses
// rank: its last pivots are then rounding errors, about 1e-15 of the coefficients (1e-14 on Table 1).
const double kZeroPivot = 1e-13;

/** f5 = i5 x - u5 up to a common factor: Gaussian elimination with partial pivoting on the matrix of
rows x^2 f2, x f2, f2, x^2 f4, x f4, f4 (columns x^6 .. x^0) reduces its first five columns to a
triangle; the last row is then (0, ..., 0, m55, m56), and the two determinants of the subresultant
are the same product of pivots times m55 and m56. So x = -m56 / m55. False where a pivot vanishes. */
bool firstSubresultantPivoted(const double f2[5], const double f4[5], double& i5, double& u5)
{
    double M[6][7] = {};
    double scale = 0;
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < 5; i++)
        {
            M[k][k + i] = f2[i];
            M[3 + k][k + i] = f4[i];
            scale = std::max(scale, std::max(std::abs(f2[i]), std::abs(f4[i])));
        }
    if (!(scale > 0) || !std::isfinite(scale))
        return false;
    for (int col = 0; col < 5; col++)
    {
        int pivot = col;
        for (int row = col + 1; row < 6; row++)
            if (std::abs(M[row][col]) > std::abs(M[pivot][col]))
                pivot = row;
        if (!(std::abs(M[pivot][col]) > kZeroPivot * scale))
            return false;
        if (pivot != col)
            for (int j = col; j < 7; j++)
                std::swap(M[pivot][j], M[col][j]);
        for (int row = col + 1; row < 6; row++)
        {
            const double factor = M[row][col] / M[col][col];
            for (int j = col; j < 7; j++)
                M[row][j] -= factor * M[col][j];
        }
    }
    i5 = M[5][5];
    u5 = -M[5][6];
    return std::abs(i5) > kZeroPivot * scale;
}

bool firstSubresultantExpanded(const double f2[5], const double f4[5], double& i5, double& u5)
{
    generated::firstSubresultantExpanded(f2, f4, i5, u5);
    // i5 is homogeneous of degree 6 in the coefficients
    double scale = 0;
    for (int i = 0; i < 5; i++)
        scale = std::max(scale, std::max(std::abs(f2[i]), std::abs(f4[i])));
    return std::abs(i5) > kZeroPivot * std::pow(scale, 6);
}

// the coefficient of y (or z) in f1 (f3), and the rest: alpha y + beta = 0
bool solveLinear(double alpha, double beta, double alphaScale, double& out)
{
    if (!(std::abs(alpha) > kZeroPivot * alphaScale))
        return false;
    out = -beta / alpha;
    return true;
}

}  // namespace

bool solveRatios(const Parameters& g, double v[4], int evaluation)
{
    CV_Assert(evaluation == SUBRESULTANT_PIVOTED || evaluation == SUBRESULTANT_EXPANDED);
    double f2[5], f4[5], i5, u5;
    quartics(g, f2, f4);
    const bool ok = evaluation == SUBRESULTANT_PIVOTED ? firstSubresultantPivoted(f2, f4, i5, u5)
                                                       : firstSubresultantExpanded(f2, f4, i5, u5);
    if (!ok)
        return false;
    const double x = u5 / i5;
    // f1 = (p - r x) y + (1 - a + b) x^2 + (qa - bq) x - a + b - 1, f3 likewise in z: (7), (8)
    const double beta1 = (1 - g.a + g.b) * x * x + (g.q * g.a - g.b * g.q) * x - g.a + g.b - 1;
    const double beta3 = (g.d - g.c + 1) * x * x + (g.c * g.q - g.d * g.q) * x - g.c + g.d - 1;
    double y, z;
    if (!solveLinear(g.p - g.r * x, beta1, std::abs(g.p) + std::abs(g.r * x), y) ||
        !solveLinear(g.t - g.s * x, beta3, std::abs(g.t) + std::abs(g.s * x), z))
        return false;
    const double w = x * x + 1 - x * g.q;
    v[0] = x;
    v[1] = y;
    v[2] = z;
    v[3] = w;
    return x > 0 && y > 0 && z > 0 && w > 0 && std::isfinite(x * y * z * w);
}

bool solveDistances(const Vec3d P[4], const Vec3d rays[4], double distances[4], int evaluation)
{
    Parameters g;
    double v[4];
    if (!computeParameters(P, rays, g) || !solveRatios(g, v, evaluation))
        return false;
    const double L = std::sqrt(g.AC2 / v[3]);
    distances[0] = v[0] * L;
    distances[1] = v[1] * L;
    distances[2] = L;
    distances[3] = v[2] * L;
    return true;
}

}}}  // namespace cv::poly4::gao_tang
