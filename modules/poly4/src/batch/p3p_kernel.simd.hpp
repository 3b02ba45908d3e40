// P3P on E3Q3 for many triples in universal intrinsics: e3q3::solveP3P's steps (solvers/e3q3/p3p.cpp)
// with its tolerances (solvers/e3q3/p3p_formulas.hpp), lane by lane. Three passes over a chunk of rows:
// 1. triples in the lanes: unit rays, the hidden depth, the quartic (p3pDepthQuartic itself), Ferrari's
//    roots (the resolvent cubic's root by Newton's steps, where the scalar solver's closed form needs
//    cbrt and acos), their Newton polish and order, and for each root the candidate depths y, z kept
//    where the third equation nearly holds;
// 2. candidates in the lanes: Newton's steps on the three equations, and each one's pose by the triad;
// 3. row by row in order: the poses of the accepted, distinct solutions (at most 4).
// Included by batch/kernels_<isa>.cpp after batch/p4p_kernel.simd.hpp (V, vset, kLanes, LaneMask);
// that file defines POLY4_P3P_KERNEL_NAME. See batch/p3p_kernel.hpp.
#include "batch/lanes.simd.hpp"
#include "batch/p3p_kernel.hpp"
#include "solvers/e3q3/p3p_formulas.hpp"
#include "solvers/polynomial_roots.hpp"

#include <algorithm>

namespace cv { namespace poly4 { namespace detail { namespace p3p_lanes { namespace {

using e3q3::detail::kP3PAccepted;
using e3q3::detail::kP3PCandidate;
using e3q3::detail::kP3PNearlyReal;
using e3q3::detail::kP3PNewtonSteps;
using e3q3::detail::kP3PSmallLead;
using e3q3::detail::p3pSameDepths;

constexpr int kChunk = 16;                 // rows per pass
constexpr int kMaxCandidates = 16;         // per row: 4 roots x 2 y x 2 z

inline V vabs(const V& x) { return v_abs(x); }
inline LaneMask finite(const V& x) { return lanes_lt(vabs(x), vset(HUGE_VAL)); }
inline V dot3(const V a[3], const V b[3]) { return v_fma(a[0], b[0], v_fma(a[1], b[1], v_mul(a[2], b[2]))); }

// the rows of a chunk, field by field (a block's lanes side by side, written by vector stores): each
// row's problem with depth a hidden (solvers/e3q3/p3p.cpp's Triangle), and what its triads need
enum RowField
{
    kCosAB, kCosAC, kCosBC, kDAB, kDAC, kDBC,
    kShift,                   // (first - a) mod 3: the triad's vertex order against the triangle's
    kRays = kShift + 1,       // the unit rays of the triad's vertices k, j, m (k where the object's longest edge starts)
    kFrameT = kRays + 9,      // the object's frame, transposed (geometry/absolute_orientation.hpp's TriadFrame)
    kCentroid = kFrameT + 9,
    kFrameValid = kCentroid + 3,
    kRowFields
};

struct ChunkRows
{
    alignas(64) double v[kRowFields][kChunk];
};

// a candidate (x, y, z) of a row, in its triangle's order
struct Candidate
{
    int row;
    double l[3];
    double residual;  // after the Newton steps
    double pose[12];  // the triad's pose at the polished depths (R row-major, t)
    bool posed;       // ... finite
};

// the real roots of y^2 + s y + u where they exist (realQuarticRoots' quadraticRoots), as two lanes
void quadraticLanes(const V& s, const V& u, V& r0, V& r1, LaneMask& real)
{
    const V zero = vx_setzero_f64();
    V disc = v_sub(v_mul(s, s), v_mul(vset(4.0), u));
    const LaneMask nearly = v_and(lanes_lt(disc, zero),
                                  lanes_ge(disc, v_mul(vset(-kQuarticNearlyReal), v_fma(s, s, v_mul(vset(4.0), vabs(u))))));
    disc = v_select(nearly, zero, disc);
    real = lanes_ge(disc, zero);
    const V root = v_sqrt(v_max(disc, zero));
    const V q = v_mul(vset(-0.5), v_add(s, v_select(lanes_ge(s, zero), root, v_sub(zero, root))));
    const LaneMask nonzero = lanes_ne(q, zero);
    r0 = v_select(nonzero, q, zero);
    r1 = v_select(nonzero, v_div(u, v_select(nonzero, q, vset(1.0))), zero);
}

V quartic(const V c[5], const V& x)
{
    return v_fma(v_fma(v_fma(v_fma(c[0], x, c[1]), x, c[2]), x, c[3]), x, c[4]);
}

// realQuarticRoots' Newton steps: each only while it lowers |f|
V polishRoot(const V c[5], V x)
{
    LaneMask active = lanes_all();
    const V four = vset(4.0), three = vset(3.0), two = vset(2.0);
    for (int k = 0; k < kRootPolishSteps; k++)
    {
        const V f = quartic(c, x);
        const V df = v_fma(v_fma(v_fma(v_mul(four, c[0]), x, v_mul(three, c[1])), x, v_mul(two, c[2])), x, c[3]);
        const V next = v_sub(x, v_div(f, df));
        const LaneMask ok = v_and(v_and(active, lanes_gt(vabs(df), vx_setzero_f64())),
                                  v_and(finite(next), lanes_lt(vabs(quartic(c, next)), vabs(f))));
        x = v_select(ok, next, x);
        active = ok;
        if (!v_check_any(active))
            break;
    }
    return x;
}

// geometry/absolute_orientation.cpp's triangleFrame: e1 the unit edge a, e3 the unit normal of (a, b)
// (orthogonal to e1 to rounding), e2 = e3 x e1, written as F^T row-major (e1, e2, e3); ok where (a, b)
// spans a plane
void triadFrameLanes(const V a[3], const V b[3], V frameT[9], LaneMask& ok)
{
    const V n[3] = {v_sub(v_mul(a[1], b[2]), v_mul(a[2], b[1])), v_sub(v_mul(a[2], b[0]), v_mul(a[0], b[2])),
                    v_sub(v_mul(a[0], b[1]), v_mul(a[1], b[0]))};
    const V aa = dot3(a, a), nn = dot3(n, n);
    const V la = v_sqrt(aa), ln = v_sqrt(nn);
    // (|n| > 1e-12 |a| |b|, squared: one square root fewer)
    ok = v_and(lanes_gt(nn, v_mul(v_mul(vset(1e-24), aa), dot3(b, b))), finite(ln));
    const V ia = v_div(vset(1.0), la), in = v_div(vset(1.0), ln);
    const V e1[3] = {v_mul(a[0], ia), v_mul(a[1], ia), v_mul(a[2], ia)};
    V e3[3] = {v_mul(n[0], in), v_mul(n[1], in), v_mul(n[2], in)};
    // (e3 taken back into e1's normal plane, as triangleFrame does: a needle's n is off it by rounding)
    const V along = dot3(e3, e1);
    for (int k = 0; k < 3; k++)
        e3[k] = v_sub(e3[k], v_mul(along, e1[k]));
    const V unit = v_div(vset(1.0), v_sqrt(dot3(e3, e3)));
    for (int k = 0; k < 3; k++)
        e3[k] = v_mul(e3[k], unit);
    const V e2[3] = {v_sub(v_mul(e3[1], e1[2]), v_mul(e3[2], e1[1])), v_sub(v_mul(e3[2], e1[0]), v_mul(e3[0], e1[2])),
                     v_sub(v_mul(e3[0], e1[1]), v_mul(e3[1], e1[0]))};
    for (int k = 0; k < 3; k++)
    {
        frameT[k] = e1[k];
        frameT[3 + k] = e2[k];
        frameT[6 + k] = e3[k];
    }
}

// at or above t^(1/3), for t >= 0 (finite): the high word of t divided by 3 plus fdlibm cbrt's bias (within a
// few percent), then one Newton step on y^3 = t, which never lands below the root
V cubeRootAbove(const V& t)
{
    alignas(64) int high[2 * kLanes], bias[2 * kLanes];
    for (int k = 0; k < 2 * kLanes; k++)
    {
        high[k] = k % 2 ? -1 : 0;  // (little-endian: a double's high word is its odd int32)
        bias[k] = k % 2 ? 715094163 : 0;
    }
    const v_int32 third = v_round(v_mul(v_cvt_f32(v_reinterpret_as_s32(t)), vx_setall_f32(1.0f / 3)));
    const V y = v_max(v_reinterpret_as_f64(v_add(v_and(third, vx_load_aligned(high)), vx_load_aligned(bias))), vset(1e-300));
    return v_mul(v_add(v_add(y, y), v_div(t, v_mul(y, y))), vset(1.0 / 3));
}

// The largest real root of x^3 + A x^2 + B x + C (Ferrari's resolvent; largestCubicRoot's result, which
// the scalar solver takes), by Newton's steps from one side of it where they move monotonically. With
// x_c the larger critical point (the inflection where there is none) and f(x_c) <= 0, the root lies
// above x_c, where f(x) >= f(x_c) + (x - x_c)^3: it is at most x_c + cbrt(-f(x_c)), and from there the
// steps descend. Otherwise it lies below the smaller critical point x_m (or the inflection), at least
// x_m - cbrt(f(x_m)), and the steps ascend. `ok` where they settled within the steps allowed.
V largestCubicRootLanes(const V& A, const V& B, const V& C, LaneMask& ok)
{
    const V zero = vx_setzero_f64(), one = vset(1.0), three = vset(3.0);
    auto cubic = [&](const V& x) { return v_fma(v_fma(v_add(x, A), x, B), x, C); };
    const V sq = v_sqrt(v_max(v_sub(v_mul(A, A), v_mul(three, B)), zero));
    const V third = vset(1.0 / 3);
    const V xc = v_mul(v_sub(sq, A), third), xm = v_mul(v_sub(zero, v_add(A, sq)), third);
    const V fc = cubic(xc);
    const LaneMask above = lanes_le(fc, zero);
    const V fm = cubic(xm);
    V x = v_select(above, v_add(xc, cubeRootAbove(v_sub(zero, fc))), v_sub(xm, cubeRootAbove(v_max(fm, zero))));
    const V sigma = v_select(above, one, vset(-1.0));
    LaneMask active = lanes_all();
    ok = lanes_ne(zero, zero);
    const V tolerance = vset(1e-15);
    for (int it = 0; it < 60 && v_check_any(active); it++)
    {
        const V f = cubic(x);
        const V df = v_fma(v_fma(three, x, v_add(A, A)), x, B);
        const V next = v_sub(x, v_div(f, df));
        const V g = v_mul(sigma, f), advance = v_mul(sigma, v_sub(x, next));
        // at the root to rounding: f of the other sign, or a step that does not advance beyond 1e-15 x
        const LaneMask small = lanes_le(advance, v_mul(tolerance, vabs(x)));
        ok = v_or(ok, v_and(active, v_or(lanes_le(g, zero), small)));
        const LaneMask moves = v_and(active, v_and(lanes_gt(g, zero), lanes_gt(advance, zero)));
        x = v_select(moves, next, x);
        active = v_and(moves, lanes_gt(advance, v_mul(tolerance, vabs(x))));
    }
    return v_max(x, zero);
}

inline void compareExchange(V& a, V& b)
{
    const V lo = v_min(a, b);
    b = v_max(a, b);
    a = lo;
}

}}}}}  // namespace cv::poly4::detail::p3p_lanes::(anonymous)

namespace cv { namespace poly4 { namespace detail {

namespace {

using namespace p3p_lanes;

// A block of triples in the lanes: the object points, the unit rays, the squared sides (d[i] opposite
// point i), and where they are usable (non-zero and finite)
struct BlockTriples
{
    V X[3][3], f[3][3], d[3];
    LaneMask usable;
};

BlockTriples loadTriples(const P3PBatchKernelArgs& args, int begin, int lanes)
{
    alignas(64) int offsets[2 * kLanes] = {};
    for (int l = 0; l < kLanes; l++)
        offsets[l] = 9 * std::min(l, lanes - 1);  // (a short block repeats its last row)
    const v_int32 index = vx_load_aligned(offsets);
    const double* objects = args.objectTriples + 9 * begin;
    const double* rays = args.rayTriples + 9 * begin;
    const V zero = vx_setzero_f64(), one = vset(1.0);
    BlockTriples b;
    b.usable = lanes_all();
    for (int i = 0; i < 3; i++)
    {
        V L[3];
        for (int k = 0; k < 3; k++)
        {
            b.X[i][k] = v_lut(objects + 3 * i + k, index);
            L[k] = v_lut(rays + 3 * i + k, index);
        }
        const V n = v_sqrt(dot3(L, L));
        b.usable = v_and(b.usable, v_and(lanes_gt(n, zero), finite(n)));
        const V inv = v_div(one, n);
        for (int k = 0; k < 3; k++)
            b.f[i][k] = v_mul(L[k], inv);
    }
    for (int i = 0; i < 3; i++)
    {
        V e[3];
        for (int k = 0; k < 3; k++)
            e[k] = v_sub(b.X[(i + 1) % 3][k], b.X[(i + 2) % 3][k]);
        b.d[i] = dot3(e, e);
        b.usable = v_and(b.usable, v_and(lanes_gt(b.d[i], zero), finite(b.d[i])));
    }
    return b;
}

// The problem with depth a hidden (solvers/e3q3/p3p.cpp's Triangle and its window of depths)
struct BlockTriangle
{
    V cosAB, cosAC, cosBC, dAB, dAC, dBC;
    V hidden;     // a, as 0, 1, 2
    V w0, wLimit;
};

// the hidden depth a: the largest opposite |cosine| (the lowest index among equals, as the insertion
// sort of solvers/e3q3/p3p.cpp's hiddenOrder)
BlockTriangle hiddenTriangle(const BlockTriples& b)
{
    const V c01 = dot3(b.f[0], b.f[1]), c02 = dot3(b.f[0], b.f[2]), c12 = dot3(b.f[1], b.f[2]);
    const V o0 = vabs(c12), o1 = vabs(c02), o2 = vabs(c01);
    const LaneMask h0 = v_and(lanes_ge(o0, o1), lanes_ge(o0, o2)), h1 = lanes_ge(o1, o2);
    auto pick = [&](const V& v0, const V& v1, const V& v2) { return v_select(h0, v0, v_select(h1, v1, v2)); };
    BlockTriangle t;
    // a = 0: (ab, ac, bc) = (01, 02, 12); a = 1: (12, 01, 02); a = 2: (02, 12, 01)
    t.cosAB = pick(c01, c12, c02);
    t.cosAC = pick(c02, c01, c12);
    t.cosBC = pick(c12, c02, c01);
    t.dAB = pick(b.d[2], b.d[0], b.d[1]);
    t.dAC = pick(b.d[1], b.d[2], b.d[0]);
    t.dBC = pick(b.d[0], b.d[1], b.d[2]);
    t.hidden = pick(vx_setzero_f64(), vset(1.0), vset(2.0));
    const V one = vset(1.0), tiny = vset(1e-300);
    const V wMax = v_min(v_div(t.dAB, v_max(v_sub(one, v_mul(t.cosAB, t.cosAB)), tiny)),
                         v_div(t.dAC, v_max(v_sub(one, v_mul(t.cosAC, t.cosAC)), tiny)));
    t.w0 = v_min(wMax, v_div(t.dAB, v_max(v_mul(vset(2.0), v_sub(one, t.cosAB)), tiny)));
    t.wLimit = v_mul(wMax, vset(1 + 1e-9));
    return t;
}

// The quartic's real roots in u = w / w0 - 1 (p3pDepthQuartic, then realQuarticRoots' Ferrari and
// polish), ascending, +inf past the last; `common` loses the lanes the scalar solver must take: a
// vanishing quartic, a small leading coefficient (Sturm), a resolvent root at zero or unsettled
void quarticRoots(const BlockTriangle& t, LaneMask& common, V roots[4])
{
    const V zero = vx_setzero_f64(), one = vset(1.0), tiny = vset(1e-300);
    Lanes q[5];
    e3q3::detail::p3pDepthQuartic(Lanes(t.cosAB), Lanes(t.cosAC), Lanes(t.cosBC), Lanes(t.dAB), Lanes(t.dAC),
                                  Lanes(t.dBC), Lanes(t.w0), q);
    const V size = v_max(v_max(v_max(vabs(q[0].v), vabs(q[1].v)), v_max(vabs(q[2].v), vabs(q[3].v))), vabs(q[4].v));
    common = v_and(common, v_and(lanes_gt(size, zero), finite(size)));
    common = v_and(common, lanes_gt(vabs(q[4].v), v_mul(vset(kP3PSmallLead), size)));
    // the depressed quartic y^4 + p y^2 + qq y + r, x = y - b/4
    const V c[5] = {q[4].v, q[3].v, q[2].v, q[1].v, q[0].v};  // the highest power first
    const V inv0 = v_div(one, c[0]);
    const V b = v_mul(c[1], inv0), cc = v_mul(c[2], inv0), dd = v_mul(c[3], inv0), e = v_mul(c[4], inv0);
    const V b2 = v_mul(b, b);
    const V p = v_sub(cc, v_mul(vset(3.0 / 8), b2));
    const V qq = v_add(v_sub(dd, v_mul(v_mul(b, cc), vset(0.5))), v_mul(v_mul(b2, b), vset(1.0 / 8)));
    const V r = v_sub(v_add(v_sub(e, v_mul(v_mul(b, dd), vset(0.25))), v_mul(v_mul(b2, cc), vset(1.0 / 16))),
                      v_mul(v_mul(b2, b2), vset(3.0 / 256)));
    LaneMask converged;
    const V m = largestCubicRootLanes(p, v_sub(v_mul(v_mul(p, p), vset(0.25)), r), v_mul(v_mul(qq, qq), vset(-1.0 / 8)), converged);
    common = v_and(common, converged);
    common = v_and(common, lanes_gt(m, v_mul(vset(1e-14), v_add(v_add(vabs(p), v_sqrt(vabs(r))), tiny))));
    // y^4 + p y^2 + qq y + r = (y^2 + p/2 + m)^2 - 2m (y - qq / (4m))^2: two quadratics
    const V s = v_sqrt(v_add(m, m)), h = v_div(qq, v_add(s, s));
    const V half = v_fma(p, vset(0.5), m);
    V y[4];
    LaneMask real01, real23;
    quadraticLanes(v_sub(zero, s), v_add(half, h), y[0], y[1], real01);
    quadraticLanes(s, v_sub(half, h), y[2], y[3], real23);
    const V shift = v_mul(b, vset(0.25)), inf = vset(HUGE_VAL);
    for (int k = 0; k < 4; k++)
        roots[k] = v_select(k < 2 ? real01 : real23, polishRoot(c, v_sub(y[k], shift)), inf);
    compareExchange(roots[0], roots[1]);
    compareExchange(roots[2], roots[3]);
    compareExchange(roots[0], roots[2]);
    compareExchange(roots[1], roots[3]);
    compareExchange(roots[1], roots[2]);
}

// Each root's candidates, in the scalar solver's order (solutionsFrom): the depth x of a, the two
// depths y of b and z of c through it (otherDepths), kept where the third equation nearly holds
struct BlockCandidates
{
    alignas(64) double x[4][kLanes], y[4][2][kLanes], z[4][2][kLanes];
    unsigned kept[4][4];  // lane bits, per root and (y, z) pair
};

void rootCandidates(const BlockTriangle& t, const V roots[4], BlockCandidates& out)
{
    const V zero = vx_setzero_f64(), one = vset(1.0), nearly = vset(-kP3PNearlyReal);
    for (int k = 0; k < 4; k++)
    {
        const V w = v_mul(t.w0, v_add(one, roots[k]));
        const LaneMask inWindow = v_and(lanes_gt(w, zero), lanes_le(w, t.wLimit));
        const V x = v_sqrt(v_select(inWindow, w, zero));
        const V x2 = v_mul(x, x);
        V dy = v_sub(t.dAB, v_mul(x2, v_sub(one, v_mul(t.cosAB, t.cosAB))));
        V dz = v_sub(t.dAC, v_mul(x2, v_sub(one, v_mul(t.cosAC, t.cosAC))));
        dy = v_select(v_and(lanes_lt(dy, zero), lanes_gt(dy, v_mul(nearly, t.dAB))), zero, dy);
        dz = v_select(v_and(lanes_lt(dz, zero), lanes_gt(dz, v_mul(nearly, t.dAC))), zero, dz);
        const V ry = v_sqrt(v_max(dy, zero)), rz = v_sqrt(v_max(dz, zero));
        const V yc = v_mul(t.cosAB, x), zc = v_mul(t.cosAC, x);
        const V yv[2] = {v_add(yc, ry), v_sub(yc, ry)}, zv[2] = {v_add(zc, rz), v_sub(zc, rz)};
        // (a second root only where the discriminant is positive)
        const LaneMask ys[2] = {lanes_ge(dy, zero), lanes_gt(dy, zero)}, zs[2] = {lanes_ge(dz, zero), lanes_gt(dz, zero)};
        const LaneMask base = v_and(inWindow, lanes_gt(x, zero));
        v_store_aligned(out.x[k], x);
        for (int i = 0; i < 2; i++)
        {
            v_store_aligned(out.y[k][i], yv[i]);
            v_store_aligned(out.z[k][i], zv[i]);
            for (int j = 0; j < 2; j++)
            {
                const V third = v_sub(v_fma(yv[i], yv[i], v_mul(zv[j], zv[j])),
                                      v_fma(v_mul(vset(2.0), t.cosBC), v_mul(yv[i], zv[j]), t.dBC));
                const LaneMask ok = v_and(v_and(base, v_and(ys[i], zs[j])), lanes_le(vabs(third), v_mul(vset(kP3PCandidate), t.dBC)));
                out.kept[k][2 * i + j] = laneBits(ok);
            }
        }
    }
}

// the block's fields in the chunk's rows: the triangle, and the object's half of the triad
// (triadFrameOf: the frame of the longest edge) with the unit rays in its vertex order
void storeRowFields(const BlockTriples& b, const BlockTriangle& t, int at, ChunkRows& rows)
{
    const V zero = vx_setzero_f64(), one = vset(1.0);
    V edge2[3];
    for (int i = 0; i < 3; i++)
        edge2[i] = b.d[(i + 2) % 3];  // |P[i+1] - P[i]|^2 is the side opposite i + 2
    const LaneMask e0 = v_and(lanes_ge(edge2[0], edge2[1]), lanes_ge(edge2[0], edge2[2]));
    const LaneMask e1 = lanes_ge(edge2[1], edge2[2]);
    auto pickEdge = [&](const V& v0, const V& v1, const V& v2) { return v_select(e0, v0, v_select(e1, v1, v2)); };
    V frame[9], a[3], c[3], centroid[3];
    LaneMask frameOk;
    for (int k = 0; k < 3; k++)
    {
        const V Pk = pickEdge(b.X[0][k], b.X[1][k], b.X[2][k]);
        a[k] = v_sub(pickEdge(b.X[1][k], b.X[2][k], b.X[0][k]), Pk);
        c[k] = v_sub(pickEdge(b.X[2][k], b.X[0][k], b.X[1][k]), Pk);
        centroid[k] = v_mul(v_add(v_add(b.X[0][k], b.X[1][k]), b.X[2][k]), vset(1.0 / 3));
    }
    triadFrameLanes(a, c, frame, frameOk);
    auto store = [&](int field, const V& value) { v_store_aligned(&rows.v[field][at], value); };
    store(kCosAB, t.cosAB);
    store(kCosAC, t.cosAC);
    store(kCosBC, t.cosBC);
    store(kDAB, t.dAB);
    store(kDAC, t.dAC);
    store(kDBC, t.dBC);
    const V order = v_sub(pickEdge(zero, one, vset(2.0)), t.hidden);
    store(kShift, v_select(lanes_lt(order, zero), v_add(order, vset(3.0)), order));
    for (int p = 0; p < 3; p++)
        for (int k = 0; k < 3; k++)
            store(kRays + 3 * p + k, pickEdge(b.f[p][k], b.f[(p + 1) % 3][k], b.f[(p + 2) % 3][k]));
    for (int k = 0; k < 9; k++)
        store(kFrameT + k, frame[k]);  // (F^T row-major: e1, e2, e3)
    for (int k = 0; k < 3; k++)
        store(kCentroid + k, centroid[k]);
    store(kFrameValid, v_select(frameOk, one, zero));
}

// Pass 1 on one block of triples (rows begin .. begin + lanes): the candidates of each row, in the
// scalar solver's order, appended to `out`; rows outside the common case get counts = -1.
void blockCandidates(const P3PBatchKernelArgs& args, int begin, int lanes, ChunkRows& rows, Candidate* out, int& count)
{
    const BlockTriples b = loadTriples(args, begin, lanes);
    const BlockTriangle t = hiddenTriangle(b);
    LaneMask common = b.usable;
    V roots[4];
    quarticRoots(t, common, roots);
    BlockCandidates found;
    rootCandidates(t, roots, found);
    storeRowFields(b, t, begin % kChunk, rows);
    const unsigned bits = laneBits(common);
    for (int l = 0; l < lanes; l++)
    {
        const int row = begin + l;
        args.counts[row] = (bits >> l) & 1 ? 0 : -1;
        if (args.counts[row] < 0)
            continue;
        for (int k = 0; k < 4; k++)
            for (int ij = 0; ij < 4; ij++)
                if ((found.kept[k][ij] >> l) & 1)
                {
                    Candidate& c = out[count++];  // (field by field: an initializer list would zero the pose)
                    c.row = row;
                    c.l[0] = found.x[k][l];
                    c.l[1] = found.y[k][ij / 2][l];
                    c.l[2] = found.z[k][ij % 2][l];
                }
    }
}

// the three equations at l, each relative to its squared distance
void equationLanes(const V cs[3], const V inv[3], const V d[3], const V l[3], V f[3])
{
    const V two = vset(2.0);
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (int e = 0; e < 3; e++)
    {
        const V& a = l[pairs[e][0]];
        const V& b = l[pairs[e][1]];
        f[e] = v_mul(v_sub(v_fma(a, a, v_mul(b, b)), v_fma(v_mul(two, cs[e]), v_mul(a, b), d[e])), inv[e]);
    }
}

V largestLanes(const V f[3]) { return v_max(vabs(f[0]), v_max(vabs(f[1]), vabs(f[2]))); }

// Newton's steps on the three equations (solvers/e3q3/p3p.cpp's newton) from l, each while it lowers
// the largest relative residual; returns that residual
V newtonLanes(const V cs[3], const V d[3], V l[3])
{
    const V one = vset(1.0), two = vset(2.0), zero = vx_setzero_f64();
    const V inv[3] = {v_div(one, d[0]), v_div(one, d[1]), v_div(one, d[2])};
    V f[3];
    equationLanes(cs, inv, d, l, f);
    V now = largestLanes(f);
    LaneMask active = lanes_gt(now, vset(1e-15));
    for (int it = 0; it < kP3PNewtonSteps && v_check_any(active); it++)
    {
        // J's rows: d/d(x, y) of the first equation, d/d(x, z) of the second, d/d(y, z) of the third
        const V j00 = v_mul(two, v_mul(v_sub(l[0], v_mul(cs[0], l[1])), inv[0]));
        const V j01 = v_mul(two, v_mul(v_sub(l[1], v_mul(cs[0], l[0])), inv[0]));
        const V j10 = v_mul(two, v_mul(v_sub(l[0], v_mul(cs[1], l[2])), inv[1]));
        const V j12 = v_mul(two, v_mul(v_sub(l[2], v_mul(cs[1], l[0])), inv[1]));
        const V j21 = v_mul(two, v_mul(v_sub(l[1], v_mul(cs[2], l[2])), inv[2]));
        const V j22 = v_mul(two, v_mul(v_sub(l[2], v_mul(cs[2], l[1])), inv[2]));
        const V det = v_sub(zero, v_fma(v_mul(j00, j12), j21, v_mul(v_mul(j01, j10), j22)));
        const V invDet = v_div(one, det);
        // J step = f by Cramer's rule
        const V s0 = v_mul(v_sub(v_sub(v_mul(v_mul(j01, j12), f[2]), v_mul(v_mul(j12, j21), f[0])), v_mul(v_mul(j01, j22), f[1])), invDet);
        const V s1 = v_mul(v_sub(v_sub(v_mul(v_mul(j00, j22), f[1]), v_mul(v_mul(j00, j12), f[2])), v_mul(v_mul(j10, j22), f[0])), invDet);
        const V s2 = v_mul(v_sub(v_sub(v_mul(v_mul(j10, j21), f[0]), v_mul(v_mul(j00, j21), f[1])), v_mul(v_mul(j01, j10), f[2])), invDet);
        const V next[3] = {v_sub(l[0], s0), v_sub(l[1], s1), v_sub(l[2], s2)};
        V fn[3];
        equationLanes(cs, inv, d, next, fn);
        const V after = largestLanes(fn);
        const LaneMask ok = v_and(v_and(active, lanes_gt(vabs(det), zero)), lanes_lt(after, now));
        for (int k = 0; k < 3; k++)
        {
            l[k] = v_select(ok, next[k], l[k]);
            f[k] = v_select(ok, fn[k], f[k]);
        }
        now = v_select(ok, after, now);
        active = v_and(ok, lanes_gt(now, vset(1e-15)));
    }
    return now;
}

// absoluteOrientationTriad at the depths l (in the triangle's order) of the candidates' rows, whose
// fields `field` gathers: R row-major and t; `posed` where they are finite
template <class Field>
void triadLanes(const Field& field, const V l[3], V R[9], V t[3], LaneMask& posed)
{
    const V zero = vx_setzero_f64(), one = vset(1.0);
    // the camera points of the triad's vertices k, j, m along their unit rays
    const V shift = field(kShift);
    const LaneMask s0 = lanes_eq(shift, zero), s1 = lanes_eq(shift, one);
    V Xv[3][3];
    for (int p = 0; p < 3; p++)
    {
        const V depth = v_select(s0, l[p], v_select(s1, l[(p + 1) % 3], l[(p + 2) % 3]));
        for (int q = 0; q < 3; q++)
            Xv[p][q] = v_mul(field(kRays + 3 * p + q), depth);
    }
    V a[3], b[3], Fx[9];  // Fx: the camera triangle's e1, e2, e3
    for (int q = 0; q < 3; q++)
    {
        a[q] = v_sub(Xv[1][q], Xv[0][q]);
        b[q] = v_sub(Xv[2][q], Xv[0][q]);
    }
    triadFrameLanes(a, b, Fx, posed);
    posed = v_and(posed, lanes_gt(field(kFrameValid), zero));
    V FT[9];
    for (int q = 0; q < 9; q++)
        FT[q] = field(kFrameT + q);
    for (int r = 0; r < 3; r++)
        for (int c = 0; c < 3; c++)
            R[3 * r + c] = v_fma(Fx[r], FT[c], v_fma(Fx[3 + r], FT[3 + c], v_mul(Fx[6 + r], FT[6 + c])));
    const V pc[3] = {field(kCentroid), field(kCentroid + 1), field(kCentroid + 2)};
    for (int r = 0; r < 3; r++)
    {
        const V xc = v_mul(v_add(v_add(Xv[0][r], Xv[1][r]), Xv[2][r]), vset(1.0 / 3));
        t[r] = v_sub(xc, v_fma(R[3 * r], pc[0], v_fma(R[3 * r + 1], pc[1], v_mul(R[3 * r + 2], pc[2]))));
        posed = v_and(posed, finite(t[r]));
    }
}

// Pass 2 on kLanes candidates: Newton's steps, then the pose at the polished depths, for each one
// (pass 3 keeps the accepted, distinct ones)
void polishAndPose(const ChunkRows& rows, Candidate* cands, int first, int lanes)
{
    alignas(64) int at[2 * kLanes] = {};
    alignas(64) double depths[3][kLanes];
    for (int l = 0; l < kLanes; l++)
    {
        const Candidate& c = cands[first + std::min(l, lanes - 1)];
        at[l] = c.row % kChunk;
        for (int k = 0; k < 3; k++)
            depths[k][l] = c.l[k];
    }
    const v_int32 index = vx_load_aligned(at);
    auto field = [&](int k) { return v_lut(rows.v[k], index); };
    const V cs[3] = {field(kCosAB), field(kCosAC), field(kCosBC)};
    const V d[3] = {field(kDAB), field(kDAC), field(kDBC)};
    V l[3] = {vx_load_aligned(depths[0]), vx_load_aligned(depths[1]), vx_load_aligned(depths[2])};
    const V residual = newtonLanes(cs, d, l);
    V R[9], t[3];
    LaneMask posed;
    triadLanes(field, l, R, t, posed);
    alignas(64) double out[17][kLanes];
    for (int q = 0; q < 3; q++)
        v_store_aligned(out[q], l[q]);
    v_store_aligned(out[3], residual);
    for (int q = 0; q < 9; q++)
        v_store_aligned(out[4 + q], R[q]);
    for (int q = 0; q < 3; q++)
        v_store_aligned(out[13 + q], t[q]);
    v_store_aligned(out[16], v_select(posed, vset(1.0), vx_setzero_f64()));
    for (int k = 0; k < lanes; k++)
    {
        Candidate& c = cands[first + k];
        for (int q = 0; q < 3; q++)
            c.l[q] = out[q][k];
        c.residual = out[3][k];
        for (int q = 0; q < 12; q++)
            c.pose[q] = out[4 + q][k];
        c.posed = out[16][k] != 0;
    }
}

// Pass 3 for one row: the poses of its accepted, distinct candidates [first, last), at most 4, in
// order (solvers/e3q3/p3p.cpp's solutionsFrom and solveP3P)
void rowPoses(const P3PBatchKernelArgs& args, const Candidate* cands, int first, int last, int row)
{
    int kept[4], n = 0, count = 0;
    const double* posed[4] = {nullptr, nullptr, nullptr, nullptr};
    for (int k = first; k < last && n < 4; k++)
    {
        const double* l = cands[k].l;
        if (!(cands[k].residual <= kP3PAccepted) || !(l[0] > 0 && l[1] > 0 && l[2] > 0))
            continue;
        bool known = false;
        for (int s = 0; s < n && !known; s++)
            known = p3pSameDepths(cands[kept[s]].l, l);
        if (known)
            continue;
        kept[n++] = k;
        if (cands[k].posed)
            posed[count++] = cands[k].pose;
    }
    args.counts[row] = count;
    // every slot written, zeros past the count, in 12-value pieces of fixed size (a fill of the rest
    // compiled to a string store, slow to start)
    double* out = args.poses + kP3PPoseValues * row;
    static const double zeros[12] = {};
    for (int s = 0; s < 4; s++)
        std::copy(posed[s] ? posed[s] : zeros, (posed[s] ? posed[s] : zeros) + 12, out + 12 * s);
}

}  // namespace

void POLY4_P3P_KERNEL_NAME(const P3PBatchKernelArgs& args)
{
    ChunkRows rows;
    Candidate cands[kChunk * kMaxCandidates];
    for (int chunk = 0; chunk < args.count; chunk += kChunk)
    {
        const int n = std::min(kChunk, args.count - chunk);
        int count = 0;
        for (int b = 0; b < n; b += kLanes)
            blockCandidates(args, chunk + b, std::min(kLanes, n - b), rows, cands, count);
        for (int k = 0; k < count; k += kLanes)
            polishAndPose(rows, cands, k, std::min(kLanes, count - k));
        for (int row = chunk, k = 0; row < chunk + n; row++)
        {
            const int first = k;
            while (k < count && cands[k].row == row)
                k++;
            if (args.counts[row] >= 0)
                rowPoses(args, cands, first, k, row);
        }
    }
}

}}}  // namespace cv::poly4::detail

#undef POLY4_P3P_KERNEL_NAME
