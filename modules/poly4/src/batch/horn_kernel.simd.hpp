// Horn's absolute orientation for 4-point pairs, lane-wise: the steps of geometry/absolute_orientation.cpp
// (the largest eigenvalue of N by Newton's method on its characteristic polynomial, the quaternion
// from a column of the adjugate of N - lambda I), with masks where the scalar code branches. A lane
// whose adjugate is ill-conditioned (the scalar code's Eigen fallback) is reported, not solved.
// Included by batch/kernels_<isa>.cpp after batch/p4p_kernel.simd.hpp, whose lane helpers it uses; that
// file defines POLY4_HORN_KERNEL_NAME. See batch/horn_kernel.hpp for the interface.
#include "batch/horn_kernel.hpp"
#include "core/simd/lane_mask.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

inline V det3v(const V& a, const V& b, const V& c, const V& d, const V& e, const V& f, const V& g, const V& h,
               const V& i)
{
    return v_add(v_sub(v_mul(a, v_sub(v_mul(e, i), v_mul(f, h))), v_mul(b, v_sub(v_mul(d, i), v_mul(f, g)))),
                 v_mul(c, v_sub(v_mul(d, h), v_mul(e, g))));
}

// the minor of the symmetric 4x4 A without row i and column j (absolute_orientation.cpp's minor3)
CV_ALWAYS_INLINE V minor3v(const V A[4][4], int i, int j)
{
    int r[3], c[3];
    for (int k = 0, m = 0; k < 4; k++)
        if (k != i)
            r[m++] = k;
    for (int k = 0, m = 0; k < 4; k++)
        if (k != j)
            c[m++] = k;
    return det3v(A[r[0]][c[0]], A[r[0]][c[1]], A[r[0]][c[2]], A[r[1]][c[0]], A[r[1]][c[1]], A[r[1]][c[2]],
                 A[r[2]][c[0]], A[r[2]][c[1]], A[r[2]][c[2]]);
}

// the determinant of a 4x4 matrix by complementary 2x2 minors of its first two and last two rows
V det4v(const V N[4][4])
{
    auto m2 = [&](int r0, int r1, int c0, int c1) { return v_sub(v_mul(N[r0][c0], N[r1][c1]), v_mul(N[r0][c1], N[r1][c0])); };
    return v_add(v_add(v_sub(v_mul(m2(0, 1, 0, 1), m2(2, 3, 2, 3)), v_mul(m2(0, 1, 0, 2), m2(2, 3, 1, 3))),
                       v_add(v_mul(m2(0, 1, 0, 3), m2(2, 3, 1, 2)), v_mul(m2(0, 1, 1, 2), m2(2, 3, 0, 3)))),
                 v_sub(v_mul(m2(0, 1, 2, 3), m2(2, 3, 0, 1)), v_mul(m2(0, 1, 1, 3), m2(2, 3, 0, 2))));
}

// R (row-major) and t of each lane into out[0..8] and out[9..11]; `solved` where the adjugate gave
// a well-conditioned quaternion and the pose is finite. (One function on purpose, over the length
// the project allows: its ~60 live vectors stay in registers from the cross-covariance to the pose;
// split into calls, they would go through memory at every boundary.)
void hornLanes(const V P[4][3], const V X[4][3], V out[12], LaneMask& solved)
{
    const V zero = vx_setzero_f64(), quarter = vset(0.25);
    V pc[3], xc[3];
    for (int k = 0; k < 3; k++)
    {
        pc[k] = v_mul(v_add(v_add(P[0][k], P[1][k]), v_add(P[2][k], P[3][k])), quarter);
        xc[k] = v_mul(v_add(v_add(X[0][k], X[1][k]), v_add(X[2][k], X[3][k])), quarter);
    }
    V S[3][3], Gp = zero, Gx = zero, sizeP = zero, sizeX = zero;  // S[a][b] = sum (P - pc)_a (X - xc)_b
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            S[a][b] = zero;
    for (int i = 0; i < 4; i++)
    {
        V p[3], x[3];
        for (int k = 0; k < 3; k++)
        {
            p[k] = v_sub(P[i][k], pc[k]);
            x[k] = v_sub(X[i][k], xc[k]);
        }
        Gp = v_add(Gp, dot3(p, p));
        Gx = v_add(Gx, dot3(x, x));
        sizeP = v_add(sizeP, dot3(P[i], P[i]));
        sizeX = v_add(sizeX, dot3(X[i], X[i]));
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                S[a][b] = v_fma(p[a], x[b], S[a][b]);
    }
    const V G = v_add(Gp, Gx);  // both squared spreads: 2 lambda_max <= G
    const V &Sxx = S[0][0], &Sxy = S[0][1], &Sxz = S[0][2], &Syx = S[1][0], &Syy = S[1][1], &Syz = S[1][2],
            &Szx = S[2][0], &Szy = S[2][1], &Szz = S[2][2];
    V N[4][4];
    N[0][0] = v_add(v_add(Sxx, Syy), Szz);
    N[1][1] = v_sub(v_sub(Sxx, Syy), Szz);
    N[2][2] = v_sub(v_sub(Syy, Sxx), Szz);
    N[3][3] = v_sub(v_sub(Szz, Sxx), Syy);
    N[0][1] = N[1][0] = v_sub(Syz, Szy);
    N[0][2] = N[2][0] = v_sub(Szx, Sxz);
    N[0][3] = N[3][0] = v_sub(Sxy, Syx);
    N[1][2] = N[2][1] = v_add(Sxy, Syx);
    N[1][3] = N[3][1] = v_add(Szx, Sxz);
    N[2][3] = N[3][2] = v_add(Syz, Szy);
    // det(N - l I) = l^4 + c2 l^2 + c1 l + c0 (N is traceless)
    V c2 = zero;
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
            c2 = v_fma(S[a][b], S[a][b], c2);
    c2 = v_mul(c2, vset(-2.0));
    const V c1 = v_mul(vset(-8.0), det3v(Sxx, Sxy, Sxz, Syx, Syy, Syz, Szx, Szy, Szz));
    const V c0 = det4v(N);
    // Newton from above the largest root, each lane until its step is tiny (as the scalar loop)
    V l = v_mul(vset(0.5), G);
    LaneMask active = lanes_all();
    for (int it = 0; it < 50 && v_check_any(active); it++)
    {
        const V l2 = v_mul(l, l);
        const V f = v_add(v_mul(v_add(l2, c2), l2), v_fma(c1, l, c0));
        const V df = v_add(v_mul(vset(4.0), v_mul(l2, l)), v_fma(v_mul(vset(2.0), c2), l, c1));
        const V ddf = v_fma(vset(12.0), l2, v_mul(vset(2.0), c2));
        active = v_and(active, lanes_ne(df, zero));
        const V inv = v_div(vset(1.0), v_select(active, df, vset(1.0)));
        const V step = v_mul(f, inv);
        const V next = v_sub(l, step);
        l = v_select(active, next, l);
        // converged, or the next step (f'' / 2 f' times this one squared) would be tiny (absolute_orientation.cpp)
        const V tiny = v_mul(vset(1e-14), v_abs(next));
        const V predicted = v_mul(v_abs(v_mul(v_mul(vset(0.5), ddf), inv)), v_mul(step, step));
        active = v_and(active, v_and(lanes_gt(v_abs(step), tiny), lanes_gt(predicted, tiny)));
    }
    V A[4][4];
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++)
            A[a][b] = a == b ? v_sub(N[a][b], l) : N[a][b];
    // the column of adj(A) with the largest diagonal cofactor (the first of equal ones)
    V d[4], bestAbs = zero, q[4];
    for (int j = 0; j < 4; j++)
        d[j] = minor3v(A, j, j);
    V off[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
            off[i][j] = off[j][i] = minor3v(A, i, j);
    for (int r = 0; r < 4; r++)
        q[r] = zero;
    for (int j = 0; j < 4; j++)
    {
        const V a = v_abs(d[j]);
        const LaneMask better = lanes_gt(a, bestAbs);
        bestAbs = v_select(better, a, bestAbs);
        for (int r = 0; r < 4; r++)
        {
            const V qr = r == j ? d[j] : (((r + j) % 2) ? v_sub(zero, off[j][r]) : off[j][r]);
            q[r] = v_select(better, qr, q[r]);
        }
    }
    const V q2 = v_add(v_add(sq(q[0]), sq(q[1])), v_add(sq(q[2]), sq(q[3])));
    const V inf = vset(HUGE_VAL);
    // |adj| is the product of the three other eigenvalue gaps, each up to G
    const V G3 = v_mul(v_mul(G, G), G);
    // (four coincident points, up to rounding, admit any rotation: left to the caller's check)
    const LaneMask spread = v_and(lanes_gt(Gp, v_mul(vset(1e-24), sizeP)), lanes_gt(Gx, v_mul(vset(1e-24), sizeX)));
    solved = v_and(v_and(spread, lanes_lt(G, inf)), v_and(lanes_gt(bestAbs, zero), lanes_lt(bestAbs, inf)));
    solved = v_and(solved, v_and(lanes_lt(v_abs(l), inf), lanes_gt(q2, v_mul(vset(1e-12), v_mul(G3, G3)))));
    const V s = v_div(vset(1.0), q2);
    const V &w = q[0], &x = q[1], &y = q[2], &z = q[3];
    const V two = vset(2.0);
    V R[9];
    R[0] = v_sub(v_add(sq(w), sq(x)), v_add(sq(y), sq(z)));
    R[1] = v_mul(two, v_sub(v_mul(x, y), v_mul(w, z)));
    R[2] = v_mul(two, v_add(v_mul(x, z), v_mul(w, y)));
    R[3] = v_mul(two, v_add(v_mul(x, y), v_mul(w, z)));
    R[4] = v_sub(v_add(sq(w), sq(y)), v_add(sq(x), sq(z)));
    R[5] = v_mul(two, v_sub(v_mul(y, z), v_mul(w, x)));
    R[6] = v_mul(two, v_sub(v_mul(x, z), v_mul(w, y)));
    R[7] = v_mul(two, v_add(v_mul(y, z), v_mul(w, x)));
    R[8] = v_sub(v_add(sq(w), sq(z)), v_add(sq(x), sq(y)));
    for (int k = 0; k < 9; k++)
        out[k] = v_mul(R[k], s);
    for (int r = 0; r < 3; r++)
    {
        const V Rp = v_add(v_add(v_mul(out[3 * r], pc[0]), v_mul(out[3 * r + 1], pc[1])), v_mul(out[3 * r + 2], pc[2]));
        out[9 + r] = v_sub(xc[r], Rp);
        solved = v_and(solved, lanes_lt(v_abs(out[9 + r]), inf));
    }
}

}  // namespace

void POLY4_HORN_KERNEL_NAME(const HornBatchKernelArgs& args)
{
    for (int start = 0; start < args.count; start += kLanes)
    {
        const int lanes = std::min(args.count - start, kLanes);
        V P[4][3], X[4][3], pose[12];
        LaneMask solved;
        V p[12], x[12];
        if (lanes == kLanes && args.solutions == 1)  // one object 4-tuple per row: transposed in place
        {
            loadRows(args.objectQuads + 12 * start, p);
            loadRows(args.cameraPoints + 12 * start, x);
        }
        else
        {
            // the rows' object 4-tuples beside their camera points; a short tail repeats its last pair
            alignas(64) double rows[2][12 * kLanes];
            for (int l = 0; l < kLanes; l++)
            {
                const int row = start + (l < lanes ? l : lanes - 1);
                std::memcpy(rows[0] + 12 * l, args.objectQuads + 12 * (row / args.solutions), 12 * sizeof(double));
                std::memcpy(rows[1] + 12 * l, args.cameraPoints + 12 * row, 12 * sizeof(double));
            }
            loadRows(rows[0], p);
            loadRows(rows[1], x);
        }
        for (int k = 0; k < 12; k++)
        {
            P[k / 3][k % 3] = p[k];
            X[k / 3][k % 3] = x[k];
        }
        hornLanes(P, X, pose, solved);
        if (lanes == kLanes)
            storeRows(pose, args.poses + 12 * start, 12);
        else
        {
            alignas(64) double rows[12 * kLanes];
            storeRows(pose, rows, 12);
            std::memcpy(args.poses + 12 * start, rows, 12 * lanes * sizeof(double));
        }
        alignas(64) double ok[kLanes];
        v_store(ok, v_select(solved, vset(1.0), vx_setzero_f64()));
        for (int l = 0; l < lanes; l++)
            args.solved[start + l] = ok[l] != 0 ? 1 : 0;
    }
}

}}}  // namespace cv::poly4::detail
