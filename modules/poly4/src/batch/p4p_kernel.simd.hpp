// The batch P4P kernel, written once in universal intrinsics (double precision, one 4-tuple per
// lane, structure of arrays) and compiled once per instruction set by batch/kernels_<isa>.cpp, which
// define POLY4_SIMD_NAMESPACE and POLY4_KERNEL_NAME and include core/simd/intrin_isa.hpp first.
// Every per-lane decision (root choice among the 16 combinations, polish steps, validity) is a
// mask and v_select: no branch depends on a lane. See batch/p4p_kernel.hpp for what it computes.
#include "batch/p4p_kernel.hpp"
#include "solvers/lehavi_osserman/polish_rules.hpp"
#include "solvers/lehavi_osserman/scalar_ops.hpp"
#include "core/simd/lane_mask.hpp"
#include <cstring>

namespace cv { namespace POLY4_SIMD_NAMESPACE {

// the arithmetic calls of the generated coefficient code, for vectors (found by argument lookup)
inline v_float64 fma(const v_float64& a, const v_float64& b, const v_float64& c) { return v_fma(a, b, c); }
// a*b - c: universal intrinsics have only v_fma, so one instruction where the ISA has it
inline v_float64 fms(const v_float64& a, const v_float64& b, const v_float64& c)
{
#if CV_SIMD_WIDTH == 64 && CV_AVX_512F
    return v_float64(_mm512_fmsub_pd(a.val, b.val, c.val));
#elif CV_SIMD_WIDTH == 32 && CV_AVX2 && CV_FMA3
    return v_float64(_mm256_fmsub_pd(a.val, b.val, c.val));
#else
    return v_sub(v_mul(a, b), c);
#endif
}
// c - a*b, likewise
inline v_float64 fnma(const v_float64& a, const v_float64& b, const v_float64& c)
{
#if CV_SIMD_WIDTH == 64 && CV_AVX_512F
    return v_float64(_mm512_fnmadd_pd(a.val, b.val, c.val));
#elif CV_SIMD_WIDTH == 32 && CV_AVX2 && CV_FMA3
    return v_float64(_mm256_fnmadd_pd(a.val, b.val, c.val));
#else
    return v_sub(c, v_mul(a, b));
#endif
}
inline v_float64 twice(const v_float64& a) { return v_add(a, a); }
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

#include "solvers/lehavi_osserman/quadric_coeffs.generated.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

using namespace cv::POLY4_SIMD_NAMESPACE;
typedef v_float64 V;
constexpr int kLanes = CV_SIMD_WIDTH / 8;
// Blocks go through each phase together, as many as hold at most kItemsInFlight solutions and at
// most kBlocksInFlight blocks (with one solution per tuple: 8 blocks, whose independent chains of
// divisions, square roots and polish steps overlap one another). With 512 bits, 4: the same 32
// tuples as 8 blocks of 4, and a working set (about 20 kB) within a 32 kB L1.
constexpr int kBlocksInFlight = CV_SIMD_WIDTH == 64 ? 4 : 8;
constexpr int kItemsInFlight = 16;
// With 256 and 512 bits, a block's roots (divisions and square roots) are taken while the next
// block's quadrics (multiplications) are computed; with 128 bits that is slower than apart.
constexpr bool kRootsBesideQuadrics = CV_SIMD_WIDTH >= 32;

inline V vset(double v) { return vx_setall_f64(v); }
// 1 / x. AVX-512: the 14-bit estimate and two Newton steps (within 2 ulp, so the paths still agree to
// 1e-12). A 512-bit division blocks the divider for 16 cycles, and the kernel has thirteen per block. 0 and infinity give NaN instead of infinity and 0: every such lane is
// already one the kernel drops (a zero length, scale or pivot), or one whose NaN root v_max turns into
// 0 as it turns an infinite root into infinity. (AVX2 has no double-precision estimate; AVX-512VL has
// it at 256 bits.)
inline V reciprocal(const V& x)
{
#if CV_SIMD_WIDTH == 64 && CV_AVX_512F
    const V one = vset(1.0);
    V r(_mm512_rcp14_pd(x.val));
    r = v_fma(r, fnma(x, r, one), r);
    return v_fma(r, fnma(x, r, one), r);
#elif CV_SIMD_WIDTH == 32 && defined(__AVX512VL__)
    const V one = vset(1.0);
    V r(_mm256_rcp14_pd(x.val));
    r = v_fma(r, fnma(x, r, one), r);
    return v_fma(r, fnma(x, r, one), r);
#else
    return v_div(vset(1.0), x);
#endif
}
inline V dot3(const V a[3], const V b[3]) { return v_add(v_add(v_mul(a[0], b[0]), v_mul(a[1], b[1])), v_mul(a[2], b[2])); }
inline V sq(const V& a) { return v_mul(a, a); }
// +inf in the NaN lanes of x: x86's min returns its second operand when either one is NaN
inline V nanToInf(const V& x)
{
#if CV_SSE2 || CV_AVX2 || CV_AVX_512F
    return v_min(x, vset(HUGE_VAL));
#else
    return v_select(lanes_eq(x, x), x, vset(HUGE_VAL));
#endif
}

struct LaneInvariants
{
    V a[3], b[3], c[3], d[3], scale2;
    V twoD[3];     // 2 d_i
    V cosSign[3];  // sign of L_i . L_3
    V along[3];    // |L_3| / (L_i . L_3): camera point i is z_i * sqrt(scale2) * along_i * L_i
    V along3;      // 1 / |L_3|
    LaneMask ok;   // lanes where the invariants exist
};

// computeInvariants, lane-wise, without normalizing the rays: b and d are ratios of dot products
// (b_i = (L_i.L_i)(L_3.L_3)/(L_i.L_3)^2, d_i = (L_j.L_k)(L_3.L_3)/((L_j.L_3)(L_k.L_3))), which
// saves the square roots and most divisions of the unit rays
LaneInvariants invariants(const V P[4][3], const V L[4][3], double minCosine)
{
    LaneInvariants v;
    const V zero = vx_setzero_f64(), inf = vset(HUGE_VAL);
    v.ok = lanes_all();
    V n2[4];
    for (int i = 0; i < 4; i++)
    {
        n2[i] = dot3(L[i], L[i]);
        v.ok = v_and(v.ok, v_and(lanes_gt(n2[i], zero), lanes_lt(n2[i], inf)));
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
    scale2 = v_mul(scale2, vset(1.0 / 6));
    v.ok = v_and(v.ok, v_and(lanes_gt(scale2, zero), lanes_lt(scale2, inf)));
    v.scale2 = scale2;
    const V invScale2 = reciprocal(scale2);
    const V len3 = v_sqrt(n2[3]);
    v.along3 = reciprocal(len3);
    V inv3[3];  // 1 / (L_i . L_3)
    for (int i = 0; i < 3; i++)
    {
        v.a[i] = v_mul(v.a[i], invScale2);
        v.c[i] = v_mul(v.c[i], invScale2);
        const V s = dot3(L[i], L[3]);
        // |cos| >= minCosine without a square root
        v.ok = v_and(v.ok, lanes_ge(sq(s), v_mul(vset(minCosine * minCosine), v_mul(n2[i], n2[3]))));
        v.cosSign[i] = v_select(lanes_lt(s, zero), vset(-1.0), vset(1.0));
        inv3[i] = reciprocal(s);
        v.b[i] = v_mul(v_mul(n2[i], n2[3]), sq(inv3[i]));
        v.along[i] = v_mul(len3, inv3[i]);
    }
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        v.d[i] = v_mul(v_mul(dot3(L[j], L[k]), n2[3]), v_mul(inv3[j], inv3[k]));
        v.twoD[i] = v_add(v.d[i], v.d[i]);
    }
    return v;
}

// both roots of a quadric Q_i, X2 x^2 + X1 x + X0, as depths.cpp takes them (cancellation-free,
// negative discriminant clamped, linear root twice when X2 vanishes against the other coefficients),
// from its unscaled coefficients U: X = +-(U0, 2 U1, 4 U2) (quadric_coeffs.generated.hpp). In U the
// discriminant, its root and q are those of X over 4, 2 and 2, and every division by q X2, X2 or
// X1 becomes one by 2 q U2, U2 or 2 U1: powers of two, so the roots are those of X bit for bit.
void quadricRoots(const V U[3], V& r0, V& r1)
{
    const V zero = vx_setzero_f64();
    const V a0 = v_abs(U[0]), a1 = twice(v_abs(U[1])), a2 = twice(twice(v_abs(U[2])));  // |X0|, |X1|, |X2|
    const LaneMask quadratic = lanes_gt(a2, v_mul(vset(1e-14), v_max(a0, v_max(a1, a2))));
    const V disc = v_max(v_sub(v_mul(U[1], U[1]), v_mul(vset(4.0), v_mul(U[2], U[0]))), zero);
    const V root = v_sqrt(disc);
    // copysign(root, U1) as depths.cpp: root has no sign bit, U1 gives its own
    const V q = v_mul(vset(-0.5), v_add(U[1], v_or(root, v_and(U[1], vset(-0.0)))));
    // q / X2 and X0 / q from one division (by 2 q U2, or by U2 alone when q = 0: q0 = q^2 / X2 = 0
    // either way); the linear root -X0 / X1 shares it
    const LaneMask qNonZero = lanes_ne(q, zero);
    const V den = v_select(quadratic, v_select(qNonZero, twice(v_mul(q, U[2])), U[2]), twice(U[1]));
    const V inv = reciprocal(den);
    const V q0 = v_mul(v_mul(q, q), inv);
    const V q1 = v_select(qNonZero, v_mul(v_mul(U[0], U[2]), inv), q0);
    const V linear = v_select(lanes_ne(U[1], zero), v_mul(v_sub(zero, U[0]), inv), zero);
    r0 = v_select(quadratic, q0, linear);
    r1 = v_select(quadratic, q1, linear);
}

// the two kinds of equation (4), lane-wise: a_i involves only z_j, z_k; c_i only z_i, z_3
// (Horner in z_j and z_i, from bz_m = b_m z_m: three operations each, three deep)
inline V residualA(const LaneInvariants& v, int i, const V z[4], const V bz[3])
{
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    // zj (b_j zj - 2 d_i zk) + (b_k zk^2 - a_i)
    return v_fma(z[j], v_sub(bz[j], v_mul(v.twoD[i], z[k])), fms(bz[k], z[k], v.a[i]));
}

inline V residualC(const LaneInvariants& v, int i, const V z[4], const V bz[3], const V& twoZ3)
{
    // zi (b_i zi - 2 z3) + (z3^2 - c_i)
    return v_fma(z[i], v_sub(bz[i], twoZ3), fms(z[3], z[3], v.c[i]));
}

// the six residuals of equations (4) (equationResiduals) and their sum of squares
inline V equations4(const LaneInvariants& v, const V z[4], V r[6])
{
    const V twoZ3 = v_add(z[3], z[3]);
    const V bz[3] = {v_mul(v.b[0], z[0]), v_mul(v.b[1], z[1]), v_mul(v.b[2], z[2])};
    for (int i = 0; i < 3; i++)
    {
        r[i] = residualA(v, i, z, bz);
        r[3 + i] = residualC(v, i, z, bz, twoZ3);
    }
    // a tree, not a chain: the polish waits for this sum
    return v_add(v_add(v_fma(r[0], r[0], sq(r[1])), v_fma(r[2], r[2], sq(r[3]))), v_fma(r[4], r[4], sq(r[5])));
}

// N x = g for a symmetric positive definite 4x4 N, by the Schur complement of its leading 3x3 block
// M (with the adjugate of M, c = N[0..2][3], n = N[3][3]): with p = adj(M) c, q = adj(M) g[0..2],
// S = det M n - c.p (= det N) and T = det M g3 - c.q, x3 = T / S and x[0..2] = (q S - p T) / (det M S).
// Returned as u and inv = 1 / (det M S) with x = u inv, which the caller folds into its own products:
// one division, and 49 operations where the full 4x4 adjugate took 76 (the polish is bound by the
// multiplier ports). `ok`: det M > 0, det N > 0 and finite, as for the positive definite N of the
// polish; the step is inexact by ~cond(N) eps either way, which Gauss-Newton absorbs.
inline void solveSymmetric4(const V N[4][4], const V g[4], V u[4], V& inv, LaneMask& ok)
{
    // adj(M), symmetric
    const V A00 = v_sub(v_mul(N[1][1], N[2][2]), v_mul(N[1][2], N[1][2]));
    const V A01 = v_sub(v_mul(N[0][2], N[1][2]), v_mul(N[0][1], N[2][2]));
    const V A02 = v_sub(v_mul(N[0][1], N[1][2]), v_mul(N[0][2], N[1][1]));
    const V A11 = v_sub(v_mul(N[0][0], N[2][2]), v_mul(N[0][2], N[0][2]));
    const V A12 = v_sub(v_mul(N[0][1], N[0][2]), v_mul(N[0][0], N[1][2]));
    const V A22 = v_sub(v_mul(N[0][0], N[1][1]), v_mul(N[0][1], N[0][1]));
    const V detM = v_add(v_add(v_mul(N[0][0], A00), v_mul(N[0][1], A01)), v_mul(N[0][2], A02));
    const V c[3] = {N[0][3], N[1][3], N[2][3]};
    const V p[3] = {v_add(v_add(v_mul(A00, c[0]), v_mul(A01, c[1])), v_mul(A02, c[2])),
                    v_add(v_add(v_mul(A01, c[0]), v_mul(A11, c[1])), v_mul(A12, c[2])),
                    v_add(v_add(v_mul(A02, c[0]), v_mul(A12, c[1])), v_mul(A22, c[2]))};
    const V q[3] = {v_add(v_add(v_mul(A00, g[0]), v_mul(A01, g[1])), v_mul(A02, g[2])),
                    v_add(v_add(v_mul(A01, g[0]), v_mul(A11, g[1])), v_mul(A12, g[2])),
                    v_add(v_add(v_mul(A02, g[0]), v_mul(A12, g[1])), v_mul(A22, g[2]))};
    const V S = v_sub(v_mul(detM, N[3][3]), v_add(v_add(v_mul(c[0], p[0]), v_mul(c[1], p[1])), v_mul(c[2], p[2])));
    const V T = v_sub(v_mul(detM, g[3]), v_add(v_add(v_mul(c[0], q[0]), v_mul(c[1], q[1])), v_mul(c[2], q[2])));
    const V den = v_mul(detM, S);
    inv = reciprocal(den);  // off the chain of the products below
    ok = v_and(v_and(lanes_gt(detM, vx_setzero_f64()), lanes_gt(S, vx_setzero_f64())), lanes_lt(den, vset(HUGE_VAL)));
    for (int i = 0; i < 3; i++)
        u[i] = v_sub(v_mul(q[i], S), v_mul(p[i], T));
    u[3] = v_mul(T, detM);
}

// One solution of a block under the polish: its depths and their cost, the lanes still polishing, and
// the point the next step starts from (the last step's candidate, with its residuals of (4)). In an
// active lane that point is the accepted one; a lane whose candidate was rejected is inactive from
// then on, so what its later steps compute is never taken. Starting from the candidate instead of
// the selection keeps the cost comparison and the selects out of the chain from step to step.
struct PolishItem
{
    const LaneInvariants* inv;
    V z[4], cost;
    V zc[4], rc[6];
    LaneMask active;
    LaneMask moving;  // lanes whose last accepted step was above kFinishStep (polish_rules.hpp)
    LaneMask ok;  // lanes where the solution exists (kept by the polish)
    V u[4], invDen;  // the step in flight from polishSolve to polishUpdate: -invDen u / 2
    LaneMask spd;
};

// One Gauss-Newton step on (4) for the depths, in two halves: polishSolve takes the normal equations
// and solves them, polishUpdate takes the step where it lowers the cost or is tiny (depths.cpp).
// polishBlocks runs another block's half between them. Each row of the 6x4 Jacobian has two
// non-zeros, so J^T J is assembled from them directly.
inline __attribute__((always_inline)) void polishSolve(PolishItem& item)
{
    const LaneInvariants& v = *item.inv;
    const V* z = item.zc;
    const V* r = item.rc;
    // the Jacobian halved (J = 2 J'), so N' = J'^T J' = N / 4, g' = J'^T r = g / 2 and the step is
    // N^-1 g = N'^-1 g' / 2: the factors of two are exact and cost nothing
    V A[3], B[3], C[3], D[3];  // row i: A_i at column j, B_i at k; row 3+i: C_i at i, D_i at 3
    const V bz[3] = {v_mul(v.b[0], z[0]), v_mul(v.b[1], z[1]), v_mul(v.b[2], z[2])};
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        A[i] = v_sub(bz[j], v_mul(v.d[i], z[k]));
        B[i] = v_sub(bz[k], v_mul(v.d[i], z[j]));
        C[i] = v_sub(bz[i], z[3]);
        D[i] = v_sub(z[3], z[i]);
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
    // a little damping (as in depths.cpp), relative to each diagonal entry: near-singular N stay
    // positive definite, so that both solveSymmetric4 and depths.cpp's Cholesky take their step
    for (int m = 0; m < 4; m++)
        N[m][m] = v_mul(N[m][m], vset(1 + 1e-12));
    solveSymmetric4(N, g, item.u, item.invDen, item.spd);
}

inline __attribute__((always_inline)) void polishUpdate(PolishItem& item)
{
    const LaneInvariants& v = *item.inv;
    const V* z = item.zc;
    const V* u = item.u;
    V& cost = item.cost;
    LaneMask& active = item.active;
    const V zero = vx_setzero_f64();
    // the step is -h u, h = inv / 2; tiny: |step|_2 <= kTinyStep |z|_2 (polish_rules.hpp)
    const V h = v_mul(vset(-0.5), item.invDen);
    V znew[4], rnew[6];
    for (int m = 0; m < 4; m++)
        znew[m] = v_fma(h, u[m], z[m]);
    const V newCost = equations4(v, znew, rnew);
    const V u2 = v_add(v_fma(u[0], u[0], sq(u[1])), v_fma(u[2], u[2], sq(u[3])));
    const V z2 = v_add(v_fma(z[0], z[0], sq(z[1])), v_fma(z[2], z[2], sq(z[3])));
    const V step2 = v_mul(sq(h), u2);
    const LaneMask tiny = v_and(lanes_le(step2, v_mul(vset(lehavi_osserman::kTinyStep * lehavi_osserman::kTinyStep), z2)),
                                lanes_lt(newCost, vset(HUGE_VAL)));
    const LaneMask accept = v_and(v_and(active, item.spd), v_or(lanes_lt(newCost, cost), tiny));
    item.moving = lanes_gt(step2, v_mul(vset(lehavi_osserman::kFinishStep * lehavi_osserman::kFinishStep), z2));
    for (int m = 0; m < 4; m++)
    {
        item.z[m] = v_select(accept, znew[m], item.z[m]);
        item.zc[m] = znew[m];
    }
    for (int e = 0; e < 6; e++)
        item.rc[e] = rnew[e];
    cost = v_select(accept, newCost, cost);
    active = v_and(accept, lanes_gt(cost, zero));
}

// One block of kLanes tuples between the formula and the output: its invariants, rays, and the
// solutions the polish works on.
struct Block
{
    LaneInvariants v;
    V L[4][3];
    V U[4][3];   // the quadrics' unscaled coefficients
    V zr[4][2];  // the two roots of each quadric, as signed depths
    PolishItem* items;  // its `solutions` polish items
};

// The formula for one block runs in three phases, each applied to every block in flight before the
// next (with kRootsBesideQuadrics, a block's roots right after the next block's quadrics): the first
// two end in chains of divisions and square roots, whose latency the other blocks' independent work
// then hides.
// Phase 1, lane-wise (P[i][k] and L[i][k] are coordinate k of object point i and of ray i): the
// invariants and the quadrics' coefficients.
void blockQuadrics(const V P[4][3], const V L[4][3], double minCosine, Block& block)
{
    for (int i = 0; i < 4; i++)
        for (int k = 0; k < 3; k++)
            block.L[i][k] = L[i][k];
    // a NaN or an infinity among the inputs fails v.ok by itself: every coordinate of P enters the
    // squared distances summed into scale2 (NaN or +inf then), every coordinate of L its |L_i|^2
    block.v = invariants(P, L, minCosine);
    quadricCoefficientsUnscaled(block.v.a, block.v.b, block.v.c, block.v.d, block.U);
}

// Phase 2: the quadrics' roots as depths, z_i = sign(L_i . L_3) sqrt(root), z_3 > 0 (§4)
void blockRoots(Block& block)
{
    const V zero = vx_setzero_f64();
    for (int i = 0; i < 4; i++)
    {
        V r0, r1;
        quadricRoots(block.U[i], r0, r1);
        const V sign = i < 3 ? block.v.cosSign[i] : vset(1.0);
        block.zr[i][0] = v_mul(sign, v_sqrt(v_max(r0, zero)));
        block.zr[i][1] = v_mul(sign, v_sqrt(v_max(r1, zero)));
    }
}

// Phase 3: the `solutions` best of the 16 root combinations, as polish items. (A kernel body over the
// length and branching the project allows, as hornLanes: the unrolled tree of pairwise minima is meant
// to keep the 16 costs and the winners' depths in registers; a split into calls is not measured yet.)
void blockCombinations(int solutions, Block& block)
{
    const LaneInvariants& v = block.v;
    const V (&zr)[4][2] = block.zr;
    const V zero = vx_setzero_f64(), inf = vset(HUGE_VAL);
    // equation a_i involves only z_j, z_k and equation c_i only z_i, z_3: their squares for the four
    // root pairs each, from the square terms b_i z_i^2 and z_3^2 shared among them; then the cost of
    // a combination is a sum of six table entries
    V bz2[3][2], z3sq[2] = {sq(zr[3][0]), sq(zr[3][1])};
    for (int i = 0; i < 3; i++)
        for (int r = 0; r < 2; r++)
            bz2[i][r] = v_mul(v.b[i], sq(zr[i][r]));
    const V twoZ3[2] = {v_add(zr[3][0], zr[3][0]), v_add(zr[3][1], zr[3][1])};
    V ea[3][4], ec[3][4];
    for (int i = 0; i < 3; i++)
    {
        const int j = (i + 1) % 3, k = (i + 2) % 3;
        for (int sj = 0; sj < 2; sj++)
        {
            const V base = v_sub(bz2[j][sj], v.a[i]), cross = v_mul(v.twoD[i], zr[j][sj]);
            for (int sk = 0; sk < 2; sk++)
                ea[i][2 * sj + sk] = sq(v_sub(v_add(base, bz2[k][sk]), v_mul(cross, zr[k][sk])));  // residualA
        }
        for (int si = 0; si < 2; si++)
        {
            const V base = v_sub(bz2[i][si], v.c[i]);
            for (int s3 = 0; s3 < 2; s3++)
                ec[i][2 * si + s3] = sq(v_sub(v_add(base, z3sq[s3]), v_mul(zr[i][si], twoZ3[s3])));  // residualC
        }
    }
    // cost[m], bit i of m the root of z_i: partial sums shared along the bits
    V costA[8], costC[16];
    for (int m = 0; m < 8; m++)
    {
        const int s0 = m & 1, s1 = (m >> 1) & 1, s2 = (m >> 2) & 1;
        costA[m] = v_add(v_add(ea[2][2 * s0 + s1], ea[0][2 * s1 + s2]), ea[1][2 * s2 + s0]);
    }
    for (int s3 = 0; s3 < 2; s3++)
        for (int m = 0; m < 4; m++)
        {
            const int s0 = m & 1, s1 = (m >> 1) & 1;
            const V c01 = v_add(ec[0][2 * s0 + s3], ec[1][2 * s1 + s3]);
            costC[8 * s3 + m] = v_add(c01, ec[2][s3]);
            costC[8 * s3 + 4 + m] = v_add(c01, ec[2][2 + s3]);
        }
    V cost[16];
    for (int m = 0; m < 16; m++)
        cost[m] = v_add(costA[m & 7], costC[m]);
    for (int s = 0; s < solutions; s++)
    {
        // the s-th best combination: the first minimum of the costs not taken yet, from a tree of
        // pairwise minima over neighbouring indices (4 compares deep, not 16; at a tie the lower index
        // wins, as in a scan); a NaN cost counts as +inf. The pairs of level i differ in bit i of the
        // index, the root of z_i: the winners' depths are picked along the tree, and the index itself
        // is only followed when a later solution has to skip it.
        const bool skipLater = s + 1 < solutions;
        V c[16], id[16], zs[4][8];
        for (int m = 0; m < 16; m++)
        {
            c[m] = nanToInf(cost[m]);
            if (skipLater)
                id[m] = vset(m);
        }
        // (unrolled, so that the tree stays in registers)
#pragma GCC unroll 4
        for (int level = 0; level < 4; level++)
        {
            const int w = 8 >> level;
#pragma GCC unroll 8
            for (int m = 0; m < w; m++)
            {
                const LaneMask better = lanes_lt(c[2 * m + 1], c[2 * m]);
                c[m] = v_select(better, c[2 * m + 1], c[2 * m]);
                if (skipLater)
                    id[m] = v_select(better, id[2 * m + 1], id[2 * m]);
#pragma GCC unroll 4
                for (int i = 0; i < level; i++)
                    zs[i][m] = v_select(better, zs[i][2 * m + 1], zs[i][2 * m]);
                zs[level][m] = v_select(better, zr[level][1], zr[level][0]);
            }
        }
        const V best = c[0];
        PolishItem& item = block.items[s];
        for (int i = 0; i < 4; i++)
            item.z[i] = item.zc[i] = zs[i][0];
        if (skipLater)
            for (int m = 0; m < 16; m++)
                cost[m] = v_select(lanes_eq(id[0], vset(m)), inf, cost[m]);
        item.inv = &v;
        item.ok = v_and(v.ok, lanes_lt(best, inf));
        item.cost = equations4(v, item.z, item.rc);  // the table's cost, in the polish's own arithmetic
        item.active = v_and(item.ok, lanes_gt(item.cost, zero));  // a zero cost is polished already
        item.moving = lanes_all();
    }
}

// Rows of 12 numbers in memory (AoS: a tuple's 4 points, or its 4 camera points) against 12
// vectors, one number of every lane's row each (SoA): transposes in registers, which cost less than
// 24 gathers on the way in and than interleaves plus a copy per lane on the way out.
#if CV_SIMD_WIDTH == 64 && CV_AVX_512F
// out[j] lane i = in[i] lane j: pairs, then 128-bit lanes, then 256-bit lanes (24 shuffles)
inline void transpose8x8(const __m512d in[8], __m512d out[8])
{
    __m512d t[8], u[8];
    for (int r = 0; r < 8; r += 2)
    {
        t[r] = _mm512_unpacklo_pd(in[r], in[r + 1]);      // a0 b0 a2 b2 a4 b4 a6 b6
        t[r + 1] = _mm512_unpackhi_pd(in[r], in[r + 1]);  // a1 b1 a3 b3 a5 b5 a7 b7
    }
    for (int h = 0; h < 8; h += 4)
        for (int o = 0; o < 2; o++)
        {
            u[h + o] = _mm512_shuffle_f64x2(t[h + o], t[h + 2 + o], 0x88);      // numbers o, o+4 of 4 rows
            u[h + 2 + o] = _mm512_shuffle_f64x2(t[h + o], t[h + 2 + o], 0xDD);  // numbers o+2, o+6
        }
    for (int c = 0; c < 4; c++)
    {
        const int number = (c & 1) + 2 * (c >> 1);  // u[c] holds numbers `number` and `number + 4`
        out[number] = _mm512_shuffle_f64x2(u[c], u[c + 4], 0x88);
        out[number + 4] = _mm512_shuffle_f64x2(u[c], u[c + 4], 0xDD);
    }
}
#endif

// kLanes rows (row l at src + 12 l) into out[k] = number k of every row
inline void loadRows(const double* src, V out[12])
{
#if CV_SIMD_WIDTH == 64 && CV_AVX_512F
    __m512d a[8], t[8];
    for (int r = 0; r < 8; r++)
        a[r] = _mm512_loadu_pd(src + 12 * r);
    transpose8x8(a, t);
    for (int k = 0; k < 8; k++)
        out[k] = V(t[k]);
    // numbers 8-11: rows r and r+4 side by side, then a 4x4 transpose in each half
    __m512d w[4], x[4];
    for (int r = 0; r < 4; r++)
        w[r] = _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_loadu_pd(src + 12 * r + 8)),
                                  _mm256_loadu_pd(src + 12 * (r + 4) + 8), 1);
    x[0] = _mm512_unpacklo_pd(w[0], w[1]);  // rows 0 1 (4 5): numbers 8, 10
    x[1] = _mm512_unpackhi_pd(w[0], w[1]);  // numbers 9, 11
    x[2] = _mm512_unpacklo_pd(w[2], w[3]);
    x[3] = _mm512_unpackhi_pd(w[2], w[3]);
    const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 4, 5, 12, 13), hi = _mm512_setr_epi64(2, 3, 10, 11, 6, 7, 14, 15);
    out[8] = V(_mm512_permutex2var_pd(x[0], lo, x[2]));
    out[10] = V(_mm512_permutex2var_pd(x[0], hi, x[2]));
    out[9] = V(_mm512_permutex2var_pd(x[1], lo, x[3]));
    out[11] = V(_mm512_permutex2var_pd(x[1], hi, x[3]));
#elif CV_SIMD_WIDTH == 32 && CV_AVX2
    // three 4x4 transposes: rows 0 and 2 (1 and 3) side by side by 128-bit loads, then pairs
    for (int b = 0; b < 12; b += 4)
        for (int o = 0; o < 4; o += 2)
        {
            const __m256d even = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(src + b + o)),
                                                      _mm_loadu_pd(src + 24 + b + o), 1);
            const __m256d odd = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(src + 12 + b + o)),
                                                     _mm_loadu_pd(src + 36 + b + o), 1);
            out[b + o] = V(_mm256_unpacklo_pd(even, odd));
            out[b + o + 1] = V(_mm256_unpackhi_pd(even, odd));
        }
#elif CV_SIMD_WIDTH == 16 && CV_SSE2
    for (int k = 0; k < 12; k += 2)
    {
        const __m128d a = _mm_loadu_pd(src + k), b = _mm_loadu_pd(src + 12 + k);
        out[k] = V(_mm_unpacklo_pd(a, b));
        out[k + 1] = V(_mm_unpackhi_pd(a, b));
    }
#else
    alignas(64) int rowOffsets[CV_SIMD_WIDTH / 4];  // v_lut reads the first kLanes
    for (int l = 0; l < CV_SIMD_WIDTH / 4; l++)
        rowOffsets[l] = 12 * (l < kLanes ? l : 0);
    const v_int32 rows = vx_load(rowOffsets);
    for (int k = 0; k < 12; k++)
        out[k] = v_lut(src + k, rows);
#endif
}

// in[k] = number k of every lane's row into kLanes rows (row l at dst + stride l)
inline void storeRows(const V in[12], double* dst, int stride)
{
#if CV_SIMD_WIDTH == 64 && CV_AVX_512F
    __m512d a[8], t[8];
    for (int k = 0; k < 8; k++)
        a[k] = in[k].val;
    transpose8x8(a, t);
    for (int r = 0; r < 8; r++)
        _mm512_storeu_pd(dst + stride * r, t[r]);
    // numbers 8-11: pairs, then the four numbers of rows r and r+2 (r+4, r+6) side by side
    const __m512d y0 = _mm512_unpacklo_pd(in[8].val, in[9].val), y1 = _mm512_unpackhi_pd(in[8].val, in[9].val);
    const __m512d y2 = _mm512_unpacklo_pd(in[10].val, in[11].val), y3 = _mm512_unpackhi_pd(in[10].val, in[11].val);
    const __m512i lo = _mm512_setr_epi64(0, 1, 8, 9, 2, 3, 10, 11), hi = _mm512_setr_epi64(4, 5, 12, 13, 6, 7, 14, 15);
    const __m512d z[4] = {_mm512_permutex2var_pd(y0, lo, y2),   // rows 0, 2
                          _mm512_permutex2var_pd(y1, lo, y3),   // rows 1, 3
                          _mm512_permutex2var_pd(y0, hi, y2),   // rows 4, 6
                          _mm512_permutex2var_pd(y1, hi, y3)};  // rows 5, 7
    for (int q = 0; q < 4; q++)
    {
        const int r = (q & 1) + 4 * (q >> 1);
        _mm256_storeu_pd(dst + stride * r + 8, _mm512_castpd512_pd256(z[q]));
        _mm256_storeu_pd(dst + stride * (r + 2) + 8, _mm512_extractf64x4_pd(z[q], 1));
    }
#elif CV_SIMD_WIDTH == 32 && CV_AVX2
    // three 4x4 transposes: pairs, then the halves of rows 0 and 2 (1 and 3) stored apart
    for (int b = 0; b < 12; b += 4)
        for (int o = 0; o < 4; o += 2)
        {
            const __m256d even = _mm256_unpacklo_pd(in[b + o].val, in[b + o + 1].val);  // rows 0 | 2
            const __m256d odd = _mm256_unpackhi_pd(in[b + o].val, in[b + o + 1].val);   // rows 1 | 3
            _mm_storeu_pd(dst + b + o, _mm256_castpd256_pd128(even));
            _mm_storeu_pd(dst + 2 * stride + b + o, _mm256_extractf128_pd(even, 1));
            _mm_storeu_pd(dst + stride + b + o, _mm256_castpd256_pd128(odd));
            _mm_storeu_pd(dst + 3 * stride + b + o, _mm256_extractf128_pd(odd, 1));
        }
#elif CV_SIMD_WIDTH == 16 && CV_SSE2
    for (int k = 0; k < 12; k += 2)
    {
        _mm_storeu_pd(dst + k, _mm_unpacklo_pd(in[k].val, in[k + 1].val));
        _mm_storeu_pd(dst + stride + k, _mm_unpackhi_pd(in[k].val, in[k + 1].val));
    }
#else
    alignas(64) double lanes[12][kLanes];
    for (int k = 0; k < 12; k++)
        v_store(lanes[k], in[k]);
    for (int l = 0; l < kLanes; l++)
        for (int k = 0; k < 12; k++)
            dst[stride * l + k] = lanes[k][l];
#endif
}

// The polished solutions of a block, written as the output rows of its first `lanes` tuples (row
// (begin + l) * solutions + s: 12 coordinates of camera points, the residual, validity). The 12
// coordinates leave the lanes as three 4-channel interleaves, whose 4-number pieces are the rows.
void finishBlock(const Block& block, int solutions, const P4PBatchKernelArgs& args, int begin, int lanes)
{
    const V zero = vx_setzero_f64(), inf = vset(HUGE_VAL);
    const LaneInvariants& v = block.v;
    const V scale = v_sqrt(v.scale2);
    for (int s = 0; s < solutions; s++)
    {
        const PolishItem& item = block.items[s];
        const V* z = item.z;
        // camera-frame points: z_i is the depth along L_3, X_i = z_i sqrt(scale2) |L_3| / (L_i . L_3) L_i
        LaneMask ok = v_and(item.ok, lanes_gt(z[3], zero));
        V lambda[4];
        for (int i = 0; i < 3; i++)
        {
            ok = v_and(ok, lanes_gt(v_mul(z[i], v.cosSign[i]), zero));
            lambda[i] = v_mul(v_mul(z[i], scale), v.along[i]);
        }
        lambda[3] = v_mul(v_mul(z[3], scale), v.along3);
        V coordinates[12];
        for (int i = 0; i < 4; i++)
            for (int k = 0; k < 3; k++)
                coordinates[3 * i + k] = v_select(ok, v_mul(block.L[i][k], lambda[i]), zero);
        const V residual = v_select(ok, v_sqrt(v_mul(item.cost, vset(1.0 / 6))), inf);
        const int row0 = begin * solutions + s;
        if (lanes == kLanes)
            storeRows(coordinates, args.cameraPoints + 12 * row0, 12 * solutions);
        else
        {
            alignas(64) double rows[kLanes * 12];
            storeRows(coordinates, rows, 12);
            for (int l = 0; l < lanes; l++)
                std::memcpy(args.cameraPoints + 12 * (row0 + l * solutions), rows + 12 * l, 12 * sizeof(double));
        }
        if (lanes == kLanes && solutions == 1)  // the residuals of consecutive rows
            v_store(args.residuals + row0, residual);
        else
        {
            alignas(64) double r[kLanes];
            v_store(r, residual);
            for (int l = 0; l < lanes; l++)
                args.residuals[row0 + l * solutions] = r[l];
        }
        const unsigned okBits = laneBits(ok);
        for (int l = 0; l < lanes; l++)
            args.valid[row0 + l * solutions] = static_cast<uchar>((okBits >> l) & 1);
    }
}

// The polish of several solutions at once, step by step. Each step is one long dependency chain
// (through a division); issued as solve(q) beside update(q - 1), the chains of neighbouring blocks
// overlap in the out-of-order window, which the whole step of one block fills alone.
void polishBlocks(Block* blocks, int count, int solutions, int iterations)
{
    for (int it = 0; it < iterations; it++)
        for (int s = 0; s < solutions; s++)
        {
            polishSolve(blocks[0].items[s]);
            for (int q = 1; q < count; q++)
            {
                polishSolve(blocks[q].items[s]);
                polishUpdate(blocks[q - 1].items[s]);
            }
            polishUpdate(blocks[count - 1].items[s]);
        }
}

// Up to kFinishSteps more steps for the consistent solutions still moving (polish_rules.hpp), with
// the other lanes inactive: rare (ill-conditioned noise-free tuples), so a block that has one takes
// its steps alone.
void finishPolish(Block* blocks, int count, int solutions)
{
    const V finishCost = vset(lehavi_osserman::kFinishCost);
    for (int q = 0; q < count; q++)
        for (int s = 0; s < solutions; s++)
        {
            PolishItem& item = blocks[q].items[s];
            for (int it = 0; it < lehavi_osserman::kFinishSteps; it++)
            {
                item.active = v_and(item.active, v_and(item.moving, lanes_lt(item.cost, finishCost)));
                if (!v_check_any(item.active))
                    break;
                polishSolve(item);
                polishUpdate(item);
            }
        }
}

}  // namespace

void POLY4_KERNEL_NAME(const P4PBatchKernelArgs& args)
{
    const int S = args.solutions;
    // structure of arrays: a full block is transposed from the rows in place, a short tail from a
    // copy that repeats its last tuple in the unused lanes
    auto load = [&](int start, V P[4][3], V L[4][3]) {
        const int lanes = std::min(args.count - start, kLanes);
        const double* objects = args.objectQuads + 12 * start;
        const double* rays = args.rayQuads + 12 * start;
        alignas(64) double tail[2][12 * kLanes];
        if (lanes < kLanes)
        {
            for (int l = 0; l < kLanes; l++)
            {
                const int t = l < lanes ? l : lanes - 1;
                std::memcpy(tail[0] + 12 * l, objects + 12 * t, 12 * sizeof(double));
                std::memcpy(tail[1] + 12 * l, rays + 12 * t, 12 * sizeof(double));
            }
            objects = tail[0];
            rays = tail[1];
        }
        V p[12], l[12];
        loadRows(objects, p);
        loadRows(rays, l);
        for (int k = 0; k < 12; k++)
        {
            P[k / 3][k % 3] = p[k];
            L[k / 3][k % 3] = l[k];
        }
    };
    // the blocks' state stays on the stack, in one struct whose layout the compiler does not arrange
    // among the other locals: the kernel is sensitive to where its state lies (on Zen 2 one build
    // with the two arrays apart took 160-166 ns per tuple instead of 96, in the same instructions)
    struct
    {
        Block blocks[kBlocksInFlight];
        PolishItem items[kItemsInFlight];
    } state;
    Block* blocks = state.blocks;
    PolishItem* items = state.items;
    const int inFlight = std::max(1, std::min(kBlocksInFlight, kItemsInFlight / S));
    for (int q = 0; q < inFlight; q++)
        blocks[q].items = items + q * S;
    for (int start = 0; start < args.count;)
    {
        int begin[kBlocksInFlight], lanes[kBlocksInFlight], count = 0;
        for (; count < inFlight && start < args.count; count++)
        {
            begin[count] = start;
            lanes[count] = std::min(args.count - start, kLanes);
            V P[4][3], L[4][3];
            load(start, P, L);
            blockQuadrics(P, L, args.minCosine, blocks[count]);
            if (kRootsBesideQuadrics && count >= 1)
                blockRoots(blocks[count - 1]);
            start += lanes[count];
        }
        for (int q = kRootsBesideQuadrics ? count - 1 : 0; q < count; q++)
            blockRoots(blocks[q]);
        for (int q = 0; q < count; q++)
            blockCombinations(S, blocks[q]);
        polishBlocks(blocks, count, S, args.polishIterations);
        if (args.polishIterations > 0)
            finishPolish(blocks, count, S);
        for (int q = 0; q < count; q++)
            finishBlock(blocks[q], S, args, begin[q], lanes[q]);
    }
}

}}}  // namespace cv::poly4::detail
