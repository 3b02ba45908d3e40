// The batch P4P kernel, written once in universal intrinsics (double precision, one 4-tuple per
// lane, structure of arrays) and compiled once per instruction set by p4p_batch_<isa>.cpp, which
// define POLY4_SIMD_NAMESPACE and POLY4_KERNEL_NAME and include simd/intrin_isa.hpp first.
// Every per-lane decision (root choice among the 16 combinations, polish steps, validity) is a
// mask and v_select: no branch depends on a lane. See p4p_batch_kernel.hpp for what it computes.
#include "p4p_batch_kernel.hpp"
#include "scalar_ops.hpp"

namespace cv { namespace POLY4_SIMD_NAMESPACE {

// the arithmetic calls of the generated coefficient code, for vectors (found by argument lookup)
inline v_float64 fma(const v_float64& a, const v_float64& b, const v_float64& c) { return v_fma(a, b, c); }
inline v_float64 mul(const v_float64& a, const v_float64& b) { return v_mul(a, b); }
inline v_float64 add(const v_float64& a, const v_float64& b) { return v_add(a, b); }
inline v_float64 sub(const v_float64& a, const v_float64& b) { return v_sub(a, b); }
inline v_float64 neg(const v_float64& a) { return v_sub(vx_setzero_f64(), a); }

}}  // namespace cv::POLY4_SIMD_NAMESPACE

namespace cv { namespace poly4 { namespace detail {
template <>
inline cv::POLY4_SIMD_NAMESPACE::v_float64 constant<cv::POLY4_SIMD_NAMESPACE::v_float64>(double v)
{
    return cv::POLY4_SIMD_NAMESPACE::vx_setall_f64(v);
}
}}}  // namespace cv::poly4::detail

#include "quadric_coeffs.generated.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

using namespace cv::POLY4_SIMD_NAMESPACE;
typedef v_float64 V;
constexpr int kLanes = CV_SIMD_WIDTH / 8;

inline V vset(double v) { return vx_setall_f64(v); }
inline V dot3(const V a[3], const V b[3]) { return v_add(v_add(v_mul(a[0], b[0]), v_mul(a[1], b[1])), v_mul(a[2], b[2])); }
inline V sq(const V& a) { return v_mul(a, a); }

struct LaneInvariants
{
    V a[3], b[3], c[3], d[3], cosines[3], scale2;
    V u[4][3];
    V ok;  // all-ones where the invariants exist
};

// computeP4PInvariants, lane-wise
LaneInvariants invariants(const V P[4][3], const V L[4][3], const V& minCosine)
{
    LaneInvariants v;
    const V zero = vx_setzero_f64(), inf = vset(HUGE_VAL);
    v.ok = v_eq(zero, zero);
    for (int i = 0; i < 4; i++)
    {
        const V len = v_sqrt(dot3(L[i], L[i]));
        v.ok = v_and(v.ok, v_and(v_gt(len, zero), v_lt(len, inf)));
        const V inv = v_div(vset(1.0), len);
        for (int k = 0; k < 3; k++)
            v.u[i][k] = v_mul(L[i][k], inv);
    }
    V scale2 = zero;
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        V dj[3], di[3];
        for (int e = 0; e < 3; e++)
        {
            dj[e] = v_sub(P[j][e], P[k][e]);
            di[e] = v_sub(P[i][e], P[3][e]);
        }
        v.a[i] = dot3(dj, dj);
        v.c[i] = dot3(di, di);
        scale2 = v_add(scale2, v_add(v.a[i], v.c[i]));
    }
    scale2 = v_div(scale2, vset(6.0));
    v.ok = v_and(v.ok, v_and(v_gt(scale2, zero), v_lt(scale2, inf)));
    v.scale2 = scale2;
    for (int i = 0; i < 3; i++)
    {
        v.a[i] = v_div(v.a[i], scale2);
        v.c[i] = v_div(v.c[i], scale2);
        const V s = dot3(v.u[i], v.u[3]);
        v.ok = v_and(v.ok, v_ge(v_abs(s), minCosine));
        v.cosines[i] = s;
        v.b[i] = v_div(vset(1.0), sq(s));
    }
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        v.d[i] = v_div(dot3(v.u[j], v.u[k]), v_mul(v.cosines[j], v.cosines[k]));
    }
    return v;
}

// both roots of X2 x^2 + X1 x + X0 as in depths.cpp: cancellation-free, negative discriminant
// clamped, linear root twice when X2 vanishes against the other coefficients
void quadraticRoots(const V X[3], V& r0, V& r1)
{
    const V zero = vx_setzero_f64();
    const V scale = v_max(v_abs(X[0]), v_max(v_abs(X[1]), v_abs(X[2])));
    const V quadratic = v_gt(v_abs(X[2]), v_mul(vset(1e-14), scale));
    const V disc = v_max(v_sub(v_mul(X[1], X[1]), v_mul(vset(4.0), v_mul(X[2], X[0]))), zero);
    const V root = v_sqrt(disc);
    const V q = v_mul(vset(-0.5), v_add(X[1], v_select(v_lt(X[1], zero), v_sub(zero, root), root)));
    const V q0 = v_div(q, X[2]);
    const V q1 = v_select(v_ne(q, zero), v_div(X[0], q), q0);
    const V linear = v_select(v_ne(X[1], zero), v_div(v_sub(zero, X[0]), X[1]), zero);
    r0 = v_select(quadratic, q0, linear);
    r1 = v_select(quadratic, q1, linear);
}

// the six residuals of equations (4) (p4pEquationResiduals) and their sum of squares
inline V equations4(const LaneInvariants& v, const V z[4], V r[6])
{
    V sum = vx_setzero_f64();
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        r[i] = v_sub(v_sub(v_add(v_mul(v_mul(v.b[j], z[j]), z[j]), v_mul(v_mul(v.b[k], z[k]), z[k])),
                           v_mul(v_mul(v_mul(vset(2.0), v.d[i]), z[j]), z[k])),
                     v.a[i]);
        r[3 + i] = v_sub(v_sub(v_add(v_mul(z[3], z[3]), v_mul(v_mul(v.b[i], z[i]), z[i])),
                               v_mul(v_mul(vset(2.0), z[i]), z[3])),
                         v.c[i]);
    }
    for (int e = 0; e < 6; e++)
        sum = v_fma(r[e], r[e], sum);
    return sum;
}

// Gauss-Newton on (4) for the depths; a step is kept only where it lowers the cost or is tiny (depths.cpp).
// Each row of the 6x4 Jacobian has two non-zeros, so J^T J is assembled from them directly.
void polish(const LaneInvariants& v, V z[4], V& cost, V active, int iterations)
{
    const V zero = vx_setzero_f64(), two = vset(2.0);
    active = v_and(active, v_gt(cost, zero));
    for (int it = 0; it < iterations; it++)
    {
        V r[6];
        equations4(v, z, r);
        V A[3], B[3], C[3], D[3];  // row i: A_i at column j, B_i at k; row 3+i: C_i at i, D_i at 3
        for (int i = 0; i < 3; i++)
        {
            const int j = (i + 1) % 3, k = (i + 2) % 3;
            A[i] = v_mul(two, v_sub(v_mul(v.b[j], z[j]), v_mul(v.d[i], z[k])));
            B[i] = v_mul(two, v_sub(v_mul(v.b[k], z[k]), v_mul(v.d[i], z[j])));
            C[i] = v_mul(two, v_sub(v_mul(v.b[i], z[i]), z[3]));
            D[i] = v_mul(two, v_sub(z[3], z[i]));
        }
        // column m < 3 gets A from row (m+2)%3, B from row (m+1)%3, C from row 3+m
        V N[4][4], g[4];
        for (int m = 0; m < 3; m++)
        {
            const int ia = (m + 2) % 3, ib = (m + 1) % 3;
            N[m][m] = v_add(v_add(sq(A[ia]), sq(B[ib])), sq(C[m]));
            g[m] = v_add(v_add(v_mul(A[ia], r[ia]), v_mul(B[ib], r[ib])), v_mul(C[m], r[3 + m]));
            N[m][3] = N[3][m] = v_mul(C[m], D[m]);
        }
        for (int m = 0; m < 3; m++)
            for (int n = m + 1; n < 3; n++)
                N[m][n] = N[n][m] = v_mul(A[3 - m - n], B[3 - m - n]);
        N[3][3] = v_add(v_add(sq(D[0]), sq(D[1])), sq(D[2]));
        g[3] = v_add(v_add(v_mul(D[0], r[3]), v_mul(D[1], r[4])), v_mul(D[2], r[5]));
        const V damping = v_mul(vset(1e-12), v_add(v_add(N[0][0], N[1][1]), v_add(N[2][2], N[3][3])));
        for (int m = 0; m < 4; m++)
            N[m][m] = v_add(N[m][m], damping);
        // Cholesky N = L L^T, then forward and back substitution
        V Lm[4][4], inv[4];
        V spd = v_eq(zero, zero);
        for (int m = 0; m < 4; m++)
        {
            V s = N[m][m];
            for (int k = 0; k < m; k++)
                s = v_sub(s, sq(Lm[m][k]));
            spd = v_and(spd, v_gt(s, zero));
            Lm[m][m] = v_sqrt(v_max(s, vset(1e-300)));
            inv[m] = v_div(vset(1.0), Lm[m][m]);
            for (int n = m + 1; n < 4; n++)
            {
                V t = N[n][m];
                for (int k = 0; k < m; k++)
                    t = v_sub(t, v_mul(Lm[n][k], Lm[m][k]));
                Lm[n][m] = v_mul(t, inv[m]);
            }
        }
        V y[4], step[4];
        for (int m = 0; m < 4; m++)
        {
            V s = g[m];
            for (int k = 0; k < m; k++)
                s = v_sub(s, v_mul(Lm[m][k], y[k]));
            y[m] = v_mul(s, inv[m]);
        }
        for (int m = 3; m >= 0; m--)
        {
            V s = y[m];
            for (int k = m + 1; k < 4; k++)
                s = v_sub(s, v_mul(Lm[k][m], step[k]));
            step[m] = v_mul(s, inv[m]);
        }
        V znew[4], rnew[6];
        for (int m = 0; m < 4; m++)
            znew[m] = v_sub(z[m], step[m]);
        const V newCost = equations4(v, znew, rnew);
        V stepNorm = v_abs(step[0]), zNorm = v_abs(z[0]);
        for (int m = 1; m < 4; m++)
        {
            stepNorm = v_max(stepNorm, v_abs(step[m]));
            zNorm = v_max(zNorm, v_abs(z[m]));
        }
        const V tiny = v_and(v_le(stepNorm, v_mul(vset(1e-6), zNorm)), v_lt(newCost, vset(HUGE_VAL)));
        const V accept = v_and(v_and(active, spd), v_or(v_lt(newCost, cost), tiny));
        for (int m = 0; m < 4; m++)
            z[m] = v_select(accept, znew[m], z[m]);
        cost = v_select(accept, newCost, cost);
        active = v_and(accept, v_gt(cost, zero));
    }
}

// One block of kLanes tuples: in[k][lane], k < 12 object coordinates, 12..23 ray coordinates.
void solveLanes(const double in[24][kLanes], int solutions, int polishIterations, double minCosine,
                double out[][13][kLanes], double okOut[][kLanes])
{
    V P[4][3], L[4][3];
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
        {
            P[i][k] = vx_load(in[3 * i + k]);
            L[i][k] = vx_load(in[12 + 3 * i + k]);
        }
    const V zero = vx_setzero_f64(), inf = vset(HUGE_VAL);
    const LaneInvariants v = invariants(P, L, vset(minCosine));

    V X[4][3];
    quadricQ0Coefficients(v.a[0], v.a[1], v.a[2], v.b[0], v.b[1], v.b[2], v.c[0], v.c[1], v.c[2], v.d[0], v.d[1], v.d[2], X[0]);
    quadricQ0Coefficients(v.a[1], v.a[0], v.a[2], v.b[1], v.b[0], v.b[2], v.c[1], v.c[0], v.c[2], v.d[1], v.d[0], v.d[2], X[1]);
    quadricQ0Coefficients(v.a[2], v.a[1], v.a[0], v.b[2], v.b[1], v.b[0], v.c[2], v.c[1], v.c[0], v.d[2], v.d[1], v.d[0], X[2]);
    quadricQ3Coefficients(v.a[0], v.a[1], v.a[2], v.b[0], v.b[1], v.b[2], v.c[0], v.c[1], v.c[2], v.d[0], v.d[1], v.d[2], X[3]);

    // z_i = sign(L_i . L_3) sqrt(root), z_3 > 0 (§4)
    V zr[4][2];
    for (int i = 0; i < 4; i++)
    {
        V r0, r1;
        quadraticRoots(X[i], r0, r1);
        const V sign = i < 3 ? v_select(v_lt(v.cosines[i], zero), vset(-1.0), vset(1.0)) : vset(1.0);
        zr[i][0] = v_mul(sign, v_sqrt(v_max(r0, zero)));
        zr[i][1] = v_mul(sign, v_sqrt(v_max(r1, zero)));
    }
    V cost[16];
    for (int m = 0; m < 16; m++)
    {
        const V z[4] = {zr[0][m & 1], zr[1][(m >> 1) & 1], zr[2][(m >> 2) & 1], zr[3][(m >> 3) & 1]};
        V r[6];
        const V c = equations4(v, z, r);
        cost[m] = v_select(v_lt(c, inf), c, inf);  // NaN ranks last
    }
    const V scale = v_sqrt(v.scale2);
    for (int s = 0; s < solutions; s++)
    {
        // the s-th best combination: the first minimum of the costs not taken yet
        V best = inf, z[4] = {zero, zero, zero, zero}, taken[16];
        V bestIndex = vset(-1.0);
        for (int m = 0; m < 16; m++)
        {
            const V better = v_lt(cost[m], best);
            best = v_select(better, cost[m], best);
            bestIndex = v_select(better, vset(m), bestIndex);
            z[0] = v_select(better, zr[0][m & 1], z[0]);
            z[1] = v_select(better, zr[1][(m >> 1) & 1], z[1]);
            z[2] = v_select(better, zr[2][(m >> 2) & 1], z[2]);
            z[3] = v_select(better, zr[3][(m >> 3) & 1], z[3]);
        }
        for (int m = 0; m < 16; m++)
        {
            taken[m] = v_eq(bestIndex, vset(m));
            cost[m] = v_select(taken[m], inf, cost[m]);
        }
        V ok = v_and(v.ok, v_lt(best, inf));
        V c = best;
        polish(v, z, c, ok, polishIterations);
        // camera-frame points: z_i is the depth along L_3, so the distance along u_i is z_i / cos_i
        ok = v_and(ok, v_gt(z[3], zero));
        V along[4];
        for (int i = 0; i < 3; i++)
        {
            along[i] = v_div(z[i], v.cosines[i]);
            ok = v_and(ok, v_gt(along[i], zero));
        }
        along[3] = z[3];
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 3; k++)
                v_store(out[s][3 * i + k], v_select(ok, v_mul(v.u[i][k], v_mul(along[i], scale)), zero));
        v_store(out[s][12], v_select(ok, v_sqrt(v_div(c, vset(6.0))), inf));
        v_store(okOut[s], v_select(ok, vset(1.0), zero));
    }
}

}  // namespace

void POLY4_KERNEL_NAME(const P4PBatchKernelArgs& args)
{
    const int S = args.solutions;
    alignas(64) double in[24][kLanes];
    alignas(64) double out[16][13][kLanes];
    alignas(64) double ok[16][kLanes];
    for (int start = 0; start < args.count; start += kLanes)
    {
        const int lanes = args.count - start < kLanes ? args.count - start : kLanes;
        // structure of arrays; a short tail repeats its last tuple in the unused lanes
        for (int l = 0; l < kLanes; l++)
        {
            const int t = start + (l < lanes ? l : lanes - 1);
            for (int k = 0; k < 12; k++)
            {
                in[k][l] = args.objectQuads[12 * t + k];
                in[12 + k][l] = args.rayQuads[12 * t + k];
            }
        }
        solveLanes(in, S, args.polishIterations, args.minCosine, out, ok);
        for (int l = 0; l < lanes; l++)
            for (int s = 0; s < S; s++)
            {
                const int row = (start + l) * S + s;
                for (int k = 0; k < 12; k++)
                    args.cameraPoints[12 * row + k] = out[s][k][l];
                args.residuals[row] = out[s][12][l];
                args.valid[row] = ok[s][l] != 0 ? 1 : 0;
            }
    }
}

}}}  // namespace cv::poly4::detail
