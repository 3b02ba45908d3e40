// The scalar reference kernels of the batch core (the P4P_BATCH_SCALAR row of the dispatch table):
// the Lehavi-Osserman formula tuple by tuple through the public building blocks, and Horn's
// absolute orientation row by row (also the fallback for rows a vector kernel leaves unsolved), and
// the MSAC score point by point (also the tail of the vector score kernels).
#include "precomp.hpp"
#include "batch/e3q3_kernel.hpp"
#include "batch/horn_kernel.hpp"
#include "batch/p3p_kernel.hpp"
#include "batch/p4p_kernel.hpp"
#include "batch/score_kernel.hpp"
#include "geometry/absolute_orientation.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "solvers/e3q3/particular_solvers.impl.hpp"

namespace cv { namespace poly4 { namespace detail {

void p4pBatchKernelScalar(const P4PBatchKernelArgs& a)
{
    for (int t = 0; t < a.count; t++)
    {
        Vec3d P[4], L[4], u[4];
        for (int i = 0; i < 4; i++)
        {
            P[i] = Vec3d(a.objectQuads + 12 * t + 3 * i);
            L[i] = Vec3d(a.rayQuads + 12 * t + 3 * i);
        }
        double z[16][4], res[16];
        int count = 0;
        lehavi_osserman::Invariants inv;
        if (lehavi_osserman::computeInvariants(P, L, inv, a.minCosine))
            count = lehavi_osserman::solveDepths(inv, z, res, a.solutions, a.polishIterations);
        for (int i = 0; i < 4; i++)
            u[i] = L[i] * (1.0 / norm(L[i]));
        for (int s = 0; s < a.solutions; s++)
        {
            const int row = t * a.solutions + s;
            double* X = a.cameraPoints + 12 * row;
            bool ok = s < count && z[s][3] > 0;
            for (int i = 0; i < 3 && ok; i++)
                ok = z[s][i] / inv.cosines[i] > 0;
            const double scale = ok ? std::sqrt(inv.scale2) : 0.0;
            for (int i = 0; i < 4; i++)
            {
                const double along = !ok ? 0.0 : (i < 3 ? z[s][i] / inv.cosines[i] : z[s][3]);
                for (int k = 0; k < 3; k++)
                    X[3 * i + k] = ok ? u[i][k] * (along * scale) : 0.0;
            }
            a.residuals[row] = ok ? res[s] : HUGE_VAL;
            a.valid[row] = ok ? 1 : 0;
        }
    }
}

namespace {

// whether the four points of a row (12 doubles) all coincide, up to rounding: then no rotation fits
bool coincident(const double* q)
{
    double c[3] = {0, 0, 0}, size = 0, spread = 0;
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
        {
            c[k] += 0.25 * q[3 * i + k];
            size += q[3 * i + k] * q[3 * i + k];
        }
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            spread += (q[3 * i + k] - c[k]) * (q[3 * i + k] - c[k]);
    return !(spread > 1e-24 * size);
}

}  // namespace

void hornBatchScalarRow(const HornBatchKernelArgs& a, int row)
{
    const double* Pr = a.objectQuads + 12 * (row / a.solutions);
    const double* Xr = a.cameraPoints + 12 * row;
    Matx33d R;
    Vec3d t;
    double* pose = a.poses + 12 * row;
    const bool ok = !coincident(Pr) && !coincident(Xr) &&
                    absoluteOrientationHorn(reinterpret_cast<const Vec3d*>(Pr), reinterpret_cast<const Vec3d*>(Xr), 4, R, t);
    for (int k = 0; k < 9; k++)
        pose[k] = ok ? R.val[k] : 0.0;
    for (int k = 0; k < 3; k++)
        pose[9 + k] = ok ? t[k] : 0.0;
    a.solved[row] = ok ? 1 : 0;
}

void msacKernelScalar(MsacKernelArgs& a)
{
    const double* R = a.R;
    double cost = 0;
    int inliers = 0;
    for (int i = a.begin; i < a.end; i++)
    {
        const double x = R[0] * a.X[i] + R[1] * a.Y[i] + R[2] * a.Z[i] + a.t[0];
        const double y = R[3] * a.X[i] + R[4] * a.Y[i] + R[5] * a.Z[i] + a.t[1];
        const double z = R[6] * a.X[i] + R[7] * a.Y[i] + R[8] * a.Z[i] + a.t[2];
        const double iz = 1.0 / z;
        const double dx = a.fx * (x * iz - a.u[i]), dy = a.fy * (y * iz - a.v[i]);
        const double e2 = dx * dx + dy * dy;
        const bool below = z > 0 && e2 < a.threshold2;
        if (a.errors2)
            a.errors2[i - a.begin] = z > 0 ? e2 : HUGE_VAL;
        cost += below ? e2 : a.threshold2;
        inliers += below ? 1 : 0;
    }
    a.cost = cost;
    a.inliers = inliers;
}

void e3q3EliminationScalar(const E3Q3EliminationArgs& a)
{
    using namespace e3q3::detail;
    for (int r = 0; r < a.count; r++)
    {
        const double* src = a.reduced + kE3Q3ReducedValues * r;
        ReducedSystem<double> s;
        s.caseId = 8;
        for (int i = 0; i < 3; i++, src += 7)
            s.L[i] = {{{src[0], src[1]}}, {{src[2], src[3]}}, {{src[4], src[5], src[6]}}};
        HiddenMatrix<double> m;
        caseVIII(s, m);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                std::copy(m.entry[i][j], m.entry[i][j] + 9, a.matrix + kE3Q3MatrixValues * r + 27 * i + 9 * j);
        std::copy(m.det, m.det + 9, a.det + 9 * r);
    }
}

void p3pBatchScalarRow(const P3PBatchKernelArgs& a, int row)
{
    Vec3d X[3], L[3];
    for (int i = 0; i < 3; i++)
    {
        X[i] = Vec3d(a.objectTriples + 9 * row + 3 * i);
        L[i] = Vec3d(a.rayTriples + 9 * row + 3 * i);
    }
    Matx33d R[4];
    Vec3d t[4];
    const int k = e3q3::solveP3P(X, L, R, t);
    double* out = a.poses + kP3PPoseValues * row;
    std::fill(out, out + kP3PPoseValues, 0.0);
    for (int s = 0; s < k; s++)
    {
        std::copy(R[s].val, R[s].val + 9, out + 12 * s);
        std::copy(t[s].val, t[s].val + 3, out + 12 * s + 9);
    }
    a.counts[row] = k;
}

void p3pBatchKernelScalar(const P3PBatchKernelArgs& a)
{
    for (int row = 0; row < a.count; row++)
        p3pBatchScalarRow(a, row);
}

}}}  // namespace cv::poly4::detail
