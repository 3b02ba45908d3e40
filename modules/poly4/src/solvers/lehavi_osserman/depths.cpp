// Depths from the quadrics: roots, the 16 root combinations with the signs of §4, and the
// Gauss-Newton polish on equations (4) that makes the formula usable under noise.
#include "precomp.hpp"
#include "solvers/lehavi_osserman/equations4.hpp"
#include "solvers/lehavi_osserman/polish_rules.hpp"

namespace cv { namespace poly4 { namespace lehavi_osserman {

namespace {

// Both roots of X2 x^2 + X1 x + X0 in the cancellation-free form; a negative discriminant (noise)
// is clamped to a double root, a vanishing leading coefficient gives the linear root twice.
void quadraticRoots(const double X[3], double roots[2])
{
    const double scale = std::max(std::abs(X[0]), std::max(std::abs(X[1]), std::abs(X[2])));
    if (!(std::abs(X[2]) > 1e-14 * scale))
    {
        roots[0] = roots[1] = (X[1] != 0) ? -X[0] / X[1] : 0.0;
        return;
    }
    const double disc = std::max(X[1] * X[1] - 4 * X[2] * X[0], 0.0);
    const double q = -0.5 * (X[1] + std::copysign(std::sqrt(disc), X[1]));
    roots[0] = q / X[2];
    roots[1] = (q != 0) ? X[0] / q : roots[0];
}

// Gauss-Newton on the six equations (4) for the four depths, keeping only steps that lower the cost
// (or that are tiny): `iterations` steps, and up to kFinishSteps more on a consistent solution that
// is still moving (polish_rules.hpp).
void polishDepths(const Invariants& inv, double z[4], int iterations)
{
    double cost = equationsSumOfSquares(inv, z);
    bool moving = true;
    for (int it = 0; it < iterations + (iterations > 0 ? kFinishSteps : 0) && cost > 0; it++)
    {
        if (it >= iterations && !(moving && cost < kFinishCost))
            break;
        double r[6], J[6][4] = {};
        equationResiduals(inv, z, r);
        for (int i = 0; i < 3; i++)
        {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            J[i][j] = 2 * (inv.b[j] * z[j] - inv.d[i] * z[k]);
            J[i][k] = 2 * (inv.b[k] * z[k] - inv.d[i] * z[j]);
            J[3 + i][i] = 2 * (inv.b[i] * z[i] - z[3]);
            J[3 + i][3] = 2 * (z[3] - z[i]);
        }
        Matx44d JtJ;
        Vec4d Jtr;
        for (int a = 0; a < 4; a++)
        {
            for (int e = 0; e < 6; e++)
                Jtr[a] += J[e][a] * r[e];
            for (int b = 0; b <= a; b++)
            {
                double s = 0;
                for (int e = 0; e < 6; e++)
                    s += J[e][a] * J[e][b];
                JtJ(a, b) = JtJ(b, a) = s;
            }
        }
        // a little damping, relative to each diagonal entry (batch/p4p_kernel.simd.hpp too): near-singular
        // J^T J stay positive definite, and both solvers take the step
        for (int a = 0; a < 4; a++)
            JtJ(a, a) *= 1 + 1e-12;
        Vec4d step;
        if (!solve(JtJ, Jtr, step, DECOMP_CHOLESKY))
            break;
        double znew[4];
        for (int a = 0; a < 4; a++)
            znew[a] = z[a] - step[a];
        const double newCost = equationsSumOfSquares(inv, znew);
        double stepNorm2 = 0, zNorm2 = 0;
        for (int a = 0; a < 4; a++)
        {
            stepNorm2 += step[a] * step[a];
            zNorm2 += z[a] * z[a];
        }
        if (!(newCost < cost) && !(stepNorm2 <= kTinyStep * kTinyStep * zNorm2 && std::isfinite(newCost)))
            break;
        std::copy(znew, znew + 4, z);
        cost = newCost;
        moving = stepNorm2 > kFinishStep * kFinishStep * zNorm2;
    }
}

}  // namespace

int solveDepths(const Invariants& inv, double depths[][4], double residuals[], int maxSolutions,
                   int polishIterations)
{
    CV_Assert(maxSolutions >= 1 && maxSolutions <= 16 && polishIterations >= 0);
    double X[4][3], roots[4][2];
    computeQuadrics(inv, X);
    for (int i = 0; i < 4; i++)
        quadraticRoots(X[i], roots[i]);
    // z_i takes the sign of L_i . L_3 (§4); z_3 > 0 fixes the global sign
    const double sign[4] = {inv.cosines[0] < 0 ? -1.0 : 1.0, inv.cosines[1] < 0 ? -1.0 : 1.0,
                            inv.cosines[2] < 0 ? -1.0 : 1.0, 1.0};
    double z[16][4], cost[16];
    int order[16];
    for (int m = 0; m < 16; m++)
    {
        for (int i = 0; i < 4; i++)
            z[m][i] = sign[i] * std::sqrt(std::max(roots[i][(m >> i) & 1], 0.0));
        cost[m] = equationsSumOfSquares(inv, z[m]);
        if (!std::isfinite(cost[m]))
            cost[m] = DBL_MAX;
        order[m] = m;
    }
    std::partial_sort(order, order + maxSolutions, order + 16, [&](int p, int q) { return cost[p] < cost[q]; });
    int count = 0;
    for (int n = 0; n < maxSolutions; n++)
    {
        const int m = order[n];
        if (cost[m] == DBL_MAX)
            break;
        polishDepths(inv, z[m], polishIterations);
        std::copy(z[m], z[m] + 4, depths[count]);
        residuals[count] = equationResidual(inv, z[m]);
        count++;
    }
    // rank again after the polish: a worse start can polish to a better solution
    for (int p = 1; p < count; p++)
        for (int q = p; q > 0 && residuals[q] < residuals[q - 1]; q--)
        {
            std::swap(residuals[q], residuals[q - 1]);
            for (int i = 0; i < 4; i++)
                std::swap(depths[q][i], depths[q - 1][i]);
        }
    return count;
}

}}}  // namespace cv::poly4::lehavi_osserman
