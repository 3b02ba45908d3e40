// ceres::TinySolver on the pose, the refinement of SOLVEPNP_POLY4: included by refine_tiny.cpp
// (baseline instruction set) and refine_tiny_avx2.cpp (AVX2 + FMA, chosen at run time), which define
// POLY4_REFINE_TINY_NAME, the entry point's name, and include core/simd/intrin_isa.hpp first (the
// functor's per-point loop runs in universal intrinsics for an undistorted camera).
//
// Eigen multiplies through its blocked GEMM (with packing) unless the size sum is below this
// threshold. TinySolver's J^T J of the 2n x 6 Jacobian is 36 dot products of contiguous columns,
// which the coefficient-based product vectorizes without packing, faster at every n measured
// (doc/benchmarks_archive.md). So: never GEMM here. Only the
// two units including this file instantiate TinySolver's products.
#define EIGEN_GEMM_TO_COEFFBASED_THRESHOLD 1000000000
#include "precomp.hpp"
#include "refine/refine.hpp"

#include <ceres/jet.h>

#include <climits>

// TinySolver's normal equations for 4 points, J^T J and J^T r of its 8 x 6 column-major Jacobian
// (and any A^T B, A^T b of those shapes), in the AVX2 unit. Eigen makes each entry a dot product of
// two columns with its own horizontal sum (about ten instructions an entry).
// Here the column products are summed four at a time. (Eigen's products of these types, specialized
// in this unit only: its Eigen is renamed, see refine_tiny_avx2.cpp.)
#if defined(__AVX2__) && defined(__FMA__)
namespace Eigen { namespace internal {

//! out[i] = column i of a . (b0, b1) for six 8-row columns of a (column-major), b the 8-vector in halves
inline void columnDots6(const double* a, __m256d b0, __m256d b1, double out[8])
{
    __m256d p[8];
    for (int i = 0; i < 6; i++)
        p[i] = _mm256_fmadd_pd(_mm256_loadu_pd(a + 8 * i), b0, _mm256_mul_pd(_mm256_loadu_pd(a + 8 * i + 4), b1));
    p[6] = p[7] = _mm256_setzero_pd();
    for (int g = 0; g < 8; g += 4)  // four horizontal sums at once
    {
        const __m256d h01 = _mm256_hadd_pd(p[g], p[g + 1]), h23 = _mm256_hadd_pd(p[g + 2], p[g + 3]);
        _mm256_storeu_pd(out + g, _mm256_add_pd(_mm256_permute2f128_pd(h01, h23, 0x20), _mm256_permute2f128_pd(h01, h23, 0x31)));
    }
}

template <>
struct generic_product_impl<Transpose<Matrix<double, 8, 6>>, Matrix<double, 8, 6>, DenseShape, DenseShape, GemmProduct>
{
    template <typename Dst>
    static void evalTo(Dst& dst, const Transpose<Matrix<double, 8, 6>>& lhs, const Matrix<double, 8, 6>& rhs)
    {
        const double* a = lhs.nestedExpression().data();
        for (int j = 0; j < 6; j++)
        {
            double column[8];
            columnDots6(a, _mm256_loadu_pd(rhs.data() + 8 * j), _mm256_loadu_pd(rhs.data() + 8 * j + 4), column);
            for (int i = 0; i < 6; i++)
                dst(i, j) = column[i];
        }
    }
};

template <>
struct generic_product_impl<Transpose<Matrix<double, 8, 6>>, Matrix<double, 8, 1>, DenseShape, DenseShape, CoeffBasedProductMode>
{
    template <typename Dst>
    static void evalTo(Dst& dst, const Transpose<Matrix<double, 8, 6>>& lhs, const Matrix<double, 8, 1>& rhs)
    {
        double out[8];
        columnDots6(lhs.nestedExpression().data(), _mm256_loadu_pd(rhs.data()), _mm256_loadu_pd(rhs.data() + 4), out);
        for (int i = 0; i < 6; i++)
            dst(i) = out[i];
    }
};

//! for every pair (a, b) of `pairs`: out[a][b] = the sum of column a times column b of the
//! column-major J (n rows) over rows [0, n4), four rows at a time
template <int P>
inline void columnPairSums(const double* J, Index n, Index n4, const int (&pairs)[P][2], double out[6][6])
{
    __m256d acc[P];
    for (int p = 0; p < P; p++)
        acc[p] = _mm256_setzero_pd();
    for (Index i = 0; i < n4; i += 4)
        for (int p = 0; p < P; p++)
            acc[p] = _mm256_fmadd_pd(_mm256_loadu_pd(J + pairs[p][0] * n + i), _mm256_loadu_pd(J + pairs[p][1] * n + i), acc[p]);
    for (int p = 0; p < P; p++)
    {
        alignas(32) double h[4];
        _mm256_store_pd(h, acc[p]);
        out[pairs[p][0]][pairs[p][1]] = (h[0] + h[1]) + (h[2] + h[3]);
    }
}

// J^T J of the n x 6 Jacobian of TinySolver for variable sizes (the RANSAC's final refinement on
// thousands of inliers): the 21 entries of the upper triangle in two passes over the rows, 11 and 10
// accumulators each (within the 16 registers), where Eigen's coefficient-based product makes 36
// passes over two columns each
template <>
struct generic_product_impl<Transpose<Matrix<double, Dynamic, 6>>, Matrix<double, Dynamic, 6>, DenseShape, DenseShape, GemmProduct>
{
    template <typename Dst>
    static void evalTo(Dst& dst, const Transpose<Matrix<double, Dynamic, 6>>& lhs, const Matrix<double, Dynamic, 6>& rhs)
    {
        const double* J = rhs.data();
        const Index n = rhs.rows(), n4 = n - n % 4;
        if (lhs.nestedExpression().data() != J)  // A^T B of two matrices: not TinySolver's, plainly
        {
            const double* A = lhs.nestedExpression().data();
            for (int a = 0; a < 6; a++)
                for (int b = 0; b < 6; b++)
                {
                    double sum = 0;
                    for (Index i = 0; i < n; i++)
                        sum += A[a * n + i] * J[b * n + i];
                    dst(a, b) = sum;
                }
            return;
        }
        static const int first[11][2] = {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}, {1, 1}, {1, 2}, {1, 3}, {1, 4}, {1, 5}};
        static const int second[10][2] = {{2, 2}, {2, 3}, {2, 4}, {2, 5}, {3, 3}, {3, 4}, {3, 5}, {4, 4}, {4, 5}, {5, 5}};
        double out[6][6];
        columnPairSums(J, n, n4, first, out);
        columnPairSums(J, n, n4, second, out);
        for (int a = 0; a < 6; a++)
            for (int b = a; b < 6; b++)
            {
                double tail = 0;
                for (Index i = n4; i < n; i++)
                    tail += J[a * n + i] * J[b * n + i];
                dst(a, b) = dst(b, a) = out[a][b] + tail;
            }
    }
};

}}  // namespace Eigen::internal
#endif

// GCC 12 cannot see that TinySolver::Update sets cost_ whenever the functor succeeds (ours always
// does) and warns inside tiny_solver.h
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <ceres/tiny_solver.h>
#pragma GCC diagnostic pop

#ifndef POLY4_REFINE_TINY_NAME
#error "define POLY4_REFINE_TINY_NAME before including refine_tiny.impl.hpp"
#endif

namespace cv { namespace poly4 { namespace detail {

namespace {

#if CV_SIMD && CV_SIMD_64F  // (double lanes: not on 32-bit ARM NEON)
using namespace cv::POLY4_SIMD_NAMESPACE;
typedef v_float64 VD;
constexpr int kPointLanes = CV_SIMD_WIDTH / 8;

// The functor's per-point part for an undistorted camera, kPointLanes points at a time: the
// residuals, and with `jacobian` its rows (layout of PoseReprojection::operator()). Returns how many
// points it did (a multiple of the lane count; the caller does the rest).
int projectPointLanes(const Vec3d* P, const Vec2d* p, int n, const double R[3][3], const double t[3],
                      const double Jl[3][3], double fx, double fy, double cx, double cy, double* residuals,
                      double* jacobian)
{
    const int rows = 2 * n;
    VD Rv[3][3], Jv[3][3];
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++)
        {
            Rv[a][b] = vx_setall_f64(R[a][b]);
            Jv[a][b] = vx_setall_f64(Jl[a][b]);
        }
    const VD t0 = vx_setall_f64(t[0]), t1 = vx_setall_f64(t[1]), t2 = vx_setall_f64(t[2]);
    const VD vfx = vx_setall_f64(fx), vfy = vx_setall_f64(fy), vcx = vx_setall_f64(cx), vcy = vx_setall_f64(cy);
    const VD one = vx_setall_f64(1.0), zero = vx_setzero_f64();
    int i = 0;
    for (; i + kPointLanes <= n; i += kPointLanes)
    {
        VD Px, Py, Pz, ux, uy;
        v_load_deinterleave(P[i].val, Px, Py, Pz);
        v_load_deinterleave(p[i].val, ux, uy);
        VD RP[3];
        for (int a = 0; a < 3; a++)
            RP[a] = v_fma(Rv[a][0], Px, v_fma(Rv[a][1], Py, v_mul(Rv[a][2], Pz)));
        const VD iz = v_div(one, v_add(RP[2], t2));
        const VD xn = v_mul(v_add(RP[0], t0), iz), yn = v_mul(v_add(RP[1], t1), iz);
        v_store_interleave(residuals + 2 * i, v_sub(v_fma(vfx, xn, vcx), ux), v_sub(v_fma(vfy, yn, vcy), uy));
        if (!jacobian)
            continue;
        // d(pixel)/dY rows (gx, 0, gxz) and (0, gy, gyz); rotation rows (RP x dY)^T J_l
        const VD gx = v_mul(vfx, iz), gy = v_mul(vfy, iz);
        const VD gxz = v_sub(zero, v_mul(gx, xn)), gyz = v_sub(zero, v_mul(gy, yn));
        const VD ux0 = v_mul(RP[1], gxz), ux1 = v_sub(v_mul(RP[2], gx), v_mul(RP[0], gxz)),
                 ux2 = v_sub(zero, v_mul(RP[1], gx));
        const VD uy0 = v_sub(v_mul(RP[1], gyz), v_mul(RP[2], gy)), uy1 = v_sub(zero, v_mul(RP[0], gyz)),
                 uy2 = v_mul(RP[0], gy);
        for (int c = 0; c < 3; c++)
            v_store_interleave(jacobian + c * rows + 2 * i,
                               v_fma(ux0, Jv[0][c], v_fma(ux1, Jv[1][c], v_mul(ux2, Jv[2][c]))),
                               v_fma(uy0, Jv[0][c], v_fma(uy1, Jv[1][c], v_mul(uy2, Jv[2][c]))));
        v_store_interleave(jacobian + 3 * rows + 2 * i, gx, zero);
        v_store_interleave(jacobian + 4 * rows + 2 * i, zero, gy);
        v_store_interleave(jacobian + 5 * rows + 2 * i, gxz, gyz);
    }
    return i;
}
#endif

// All points in one functor with an analytic Jacobian, for ceres::TinySolver. The parameters are
// x = (w, t) with R = cay(w) R0 about the starting rotation R0, cay the Cayley map of the rotation
// vector's rational form (no trigonometry: the exponential map needs a sincos per evaluation), so the rotation Jacobian is -[R P]_x J(w) with J the Cayley map's left Jacobian;
// the distortion's 2x2 Jacobian comes from a Jet<double, 2> pass through the same camera model the
// residual uses.
template <int NR>
struct PoseReprojection
{
    enum { NUM_RESIDUALS = NR, NUM_PARAMETERS = 6 };
    typedef double Scalar;
    // with 4 points (NR == 8, the only size of that instance), R0 P once per refinement, so that an
    // evaluation applies cay(w) alone to them instead of forming cay(w) R0 first
    static constexpr bool prerotated = NR == 8;

    PoseReprojection(const Vec3d* P_, const Vec2d* p_, int n_, const CameraModel* cam_, const Matx33d& R0_)
        : P(P_), p(p_), n(n_), cam(cam_), R0(R0_)
    {
        if constexpr (prerotated)
            for (int i = 0; i < 4; i++)
                for (int a = 0; a < 3; a++)
                    rotatedCoordinates[3 * i + a] = R0(a, 0) * P[i][0] + R0(a, 1) * P[i][1] + R0(a, 2) * P[i][2];
    }

    const Vec3d* P;
    const Vec2d* p;
    int n;
    const CameraModel* cam;
    Matx33d R0;
    // R0 P (prerotated): plain doubles, which the constructor writes once (Vec3d members would be
    // cleared first, a block store that showed in the 4-point call's profile)
    alignas(Vec3d) double rotatedCoordinates[prerotated ? 12 : 3];
    const Vec3d* rotated() const { return reinterpret_cast<const Vec3d*>(rotatedCoordinates); }
    // Two stops TinySolver does not have, made through its options (the functor holds pointers to them):
    // - a cost change below relativeCostTolerance of the cost before the step (ceres::Solve's
    //   function_tolerance; TinySolver's is absolute): each evaluation with a Jacobian, which TinySolver
    //   makes at every point it moves to before the next step, sets the tolerance from that point's cost;
    // - RefineSettings::stopAt, checked at the start and at each trial point that lowers the cost (one
    //   TinySolver accepts): an infinite cost threshold ends the run right after the first evaluation,
    //   an infinite function tolerance right after a trial's (before the Jacobian there).
    double relativeCostTolerance = 0;
    double* functionTolerance = nullptr;  // null: neither stop
    double* costThreshold = nullptr;
    const std::function<bool(const Matx33d&, const Vec3d&, double)>* stopAt = nullptr;
    bool* stopped = nullptr;
    mutable double currentCost = std::numeric_limits<double>::quiet_NaN();  // |r|^2 where TinySolver is

    int NumResiduals() const { return 2 * n; }

    bool operator()(const double* x, double* residuals, double* jacobian) const
    {
        double E[3][3];
        evaluate(x, residuals, jacobian, E);
        if (!functionTolerance)
            return true;
        double r2x = 0, r2y = 0;  // (two sums: half the chain)
        for (int i = 0; i < 2 * n; i += 2)
        {
            r2x += residuals[i] * residuals[i];
            r2y += residuals[i + 1] * residuals[i + 1];
        }
        const double r2 = r2x + r2y;
        // (the first evaluation is the start: no cost yet)
        const bool check = stopAt && (std::isnan(currentCost) ? true : !jacobian && r2 < currentCost);
        if (jacobian)
        {
            currentCost = r2;
            const double tolerance = relativeCostTolerance * r2;
            // (a start with a point on the camera plane has no finite cost to be relative to)
            *functionTolerance = std::isfinite(tolerance) ? tolerance : 0;
        }
        if (check && (*stopAt)(Matx33d(&E[0][0]) * R0, Vec3d(x[3], x[4], x[5]), r2))
        {
            *functionTolerance = *costThreshold = std::numeric_limits<double>::infinity();
            *stopped = true;
        }
        return true;
    }

private:
    //! the residuals, the Jacobian if asked for, and E = cay(w) at x (the rotation is E R0)
    void evaluate(const double* x, double* residuals, double* jacobian, double E[3][3]) const
    {
        const double w0 = x[0], w1 = x[1], w2 = x[2];
        const double s = cayley(x, E), h = 0.5 * s;
        // RP = E (R0 P): E on the rotated points, or E R0 on the points
        double ER0[3][3];
        if (!prerotated)
            for (int i = 0; i < 3; i++)
                for (int j = 0; j < 3; j++)
                    ER0[i][j] = E[i][0] * R0(0, j) + E[i][1] * R0(1, j) + E[i][2] * R0(2, j);
        const double(*R)[3] = prerotated ? E : ER0;
        const Vec3d* Q = prerotated ? rotated() : P;
        // the angular velocity of R is J dw with J = (I + W / 2) / (1 + |w|^2 / 4), W = [w]_x
        const double Jl[3][3] = {{s, -h * w2, h * w1}, {h * w2, s, -h * w0}, {-h * w1, h * w0, s}};
        const double t0 = x[3], t1 = x[4], t2 = x[5];
        const int rows = 2 * n;
        // the camera's scalars in locals: the stores into `jacobian` could otherwise alias them
        const double fx = cam->fx, fy = cam->fy, cx = cam->cx, cy = cam->cy;
        const bool distorted = cam->distorted;
        int first = 0;
#if CV_SIMD && CV_SIMD_64F
        // (4 points too: the lanes pay off from one block of points on)
        if (!distorted)
        {
            const double tv[3] = {t0, t1, t2};
            first = projectPointLanes(Q, p, n, R, tv, Jl, fx, fy, cx, cy, residuals, jacobian);
        }
#endif
        for (int i = first; i < n; i++)
        {
            const double P0 = Q[i][0], P1 = Q[i][1], P2 = Q[i][2];
            const double RP0 = R[0][0] * P0 + R[0][1] * P1 + R[0][2] * P2;
            const double RP1 = R[1][0] * P0 + R[1][1] * P1 + R[1][2] * P2;
            const double RP2 = R[2][0] * P0 + R[2][1] * P1 + R[2][2] * P2;
            const double iz = 1.0 / (RP2 + t2), xn = (RP0 + t0) * iz, yn = (RP1 + t1) * iz;
            double xd = xn, yd = yn, D[2][2] = {{1, 0}, {0, 1}};
            if (distorted)
            {
                typedef ceres::Jet<double, 2> J2;
                J2 xj(xn, 0), yj(yn, 1), xdj, ydj;
                distortNormalized(*cam, xj, yj, xdj, ydj);
                xd = xdj.a;
                yd = ydj.a;
                D[0][0] = xdj.v[0];
                D[0][1] = xdj.v[1];
                D[1][0] = ydj.v[0];
                D[1][1] = ydj.v[1];
            }
            residuals[2 * i] = fx * xd + cx - p[i][0];
            residuals[2 * i + 1] = fy * yd + cy - p[i][1];
            if (!jacobian)
                continue;
            // d(pixel_r)/dY = f_r (D_r0 dn_0 + D_r1 dn_1) with d(normalized)/dY rows dn_0 = iz (1, 0, -xn),
            // dn_1 = iz (0, 1, -yn)
            for (int r = 0; r < 2; r++)
            {
                const double f = r == 0 ? fx : fy, g0 = f * D[r][0] * iz, g1 = f * D[r][1] * iz;
                const double g2 = -(g0 * xn + g1 * yn);
                // row r of dY/dw = -dY_r [RP]_x J_l = (RP x dY_r)^T J_l
                const double u0 = RP1 * g2 - RP2 * g1, u1 = RP2 * g0 - RP0 * g2, u2 = RP0 * g1 - RP1 * g0;
                double* col = jacobian + 2 * i + r;  // column-major: entry (row, c) at c * rows + row
                for (int c3 = 0; c3 < 3; c3++)
                    col[c3 * rows] = u0 * Jl[0][c3] + u1 * Jl[1][c3] + u2 * Jl[2][c3];
                col[3 * rows] = g0;
                col[4 * rows] = g1;
                col[5 * rows] = g2;
            }
        }
    }

public:
    //! the Cayley map of the rotation vector w = x[0..2]: ((1 - |w|^2/4) I + W + w w^T / 2) / (1 + |w|^2/4)
    //! with W = [w]_x, the rotation by 2 atan(|w| / 2) about w (plain doubles: Matx temporaries made
    //! this functor twice as long)
    //! Returns 1 / (1 + |w|^2/4), which the left Jacobian shares.
    static double cayley(const double* x, double M[3][3])
    {
        const double w0 = x[0], w1 = x[1], w2 = x[2];
        const double th2 = w0 * w0 + w1 * w1 + w2 * w2;
        const double f = 1 / (1 + 0.25 * th2), g = 0.5 * f;
        const double e = 1 - g * th2;
        M[0][0] = e + g * w0 * w0;
        M[1][1] = e + g * w1 * w1;
        M[2][2] = e + g * w2 * w2;
        const double g01 = g * w0 * w1, g02 = g * w0 * w2, g12 = g * w1 * w2;
        M[0][1] = g01 - f * w2;
        M[1][0] = g01 + f * w2;
        M[0][2] = g02 + f * w1;
        M[2][0] = g02 - f * w1;
        M[1][2] = g12 - f * w0;
        M[2][1] = g12 + f * w0;
        return f;
    }
};

// TinySolver's linear solver for its damped 6x6 normal equations N = [A B; B^T C] (A the rotation
// block, C the translation block), which are symmetric positive definite: block elimination with the
// Schur complement S = C - B^T A^-1 B, each 3x3 inverse by its adjugate. Its two divisions are a short
// chain where the six pivots of an LDL^T are a long one (pivot, division, next column), and a 4-point
// solvePnP makes two to five solves; the inverses are scaled late, so that the products after each
// adjugate do not wait for its division. A matrix that is not positive definite (a non-positive leading minor of A or of S)
// gives a NaN step, which TinySolver rejects, raising the damping. (Eigen's LDLT with pivoting, and LLT,
// cost more again.)
class NormalEquationsSchur
{
public:
    typedef Eigen::Matrix<double, 6, 6> Matrix;
    typedef Eigen::Matrix<double, 6, 1> Vector;
    // The inverses are kept as adjugate and 1 / determinant, multiplied in late: the products that
    // follow each adjugate do not wait for its division (two division latencies fewer on the chain)
    void compute(const Matrix& N)
    {
        const double detA = adjugateSPD3(N(0, 0), N(0, 1), N(0, 2), N(1, 1), N(1, 2), N(2, 2), adjA_);
        for (int k = 0; k < 3; k++)
            for (int r = 0; r < 3; r++)
                B_[k][r] = N(k, 3 + r);
        sA_ = 1.0 / detA;
        // M = B^T adj(A) (translation rows, rotation columns), so that B^T A^-1 = sA M
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                M_[r][c] = B_[0][r] * adjA_[0][c] + B_[1][r] * adjA_[1][c] + B_[2][r] * adjA_[2][c];
        double S[3][3];
        for (int r = 0; r < 3; r++)
            for (int c = r; c < 3; c++)
                S[r][c] = N(3 + r, 3 + c) - sA_ * (M_[r][0] * B_[0][c] + M_[r][1] * B_[1][c] + M_[r][2] * B_[2][c]);
        const double detS = adjugateSPD3(S[0][0], S[0][1], S[0][2], S[1][1], S[1][2], S[2][2], adjS_);
        sS_ = 1.0 / detS;
        ok_ = detA > 0 && detS > 0 && std::isfinite(sA_) && std::isfinite(sS_);
    }
    Vector solve(const Vector& g) const
    {
        Vector x;
        if (!ok_)
        {
            x.setConstant(std::numeric_limits<double>::quiet_NaN());
            return x;
        }
        // x_t = S^-1 (g_t - B^T A^-1 g_w), then x_w = A^-1 (g_w - B x_t)
        double h[3], e[3];
        for (int r = 0; r < 3; r++)
            h[r] = g[3 + r] - sA_ * (M_[r][0] * g[0] + M_[r][1] * g[1] + M_[r][2] * g[2]);
        for (int r = 0; r < 3; r++)
            x[3 + r] = sS_ * (adjS_[r][0] * h[0] + adjS_[r][1] * h[1] + adjS_[r][2] * h[2]);
        for (int k = 0; k < 3; k++)
            e[k] = g[k] - (B_[k][0] * x[3] + B_[k][1] * x[4] + B_[k][2] * x[5]);
        for (int k = 0; k < 3; k++)
            x[k] = sA_ * (adjA_[k][0] * e[0] + adjA_[k][1] * e[1] + adjA_[k][2] * e[2]);
        return x;
    }

private:
    //! the adjugate of the symmetric 3x3 (m00 m01 m02; . m11 m12; . . m22) and its determinant, or 0
    //! unless it is positive definite (its leading minors m00 and m00 m11 - m01^2 positive too)
    static double adjugateSPD3(double m00, double m01, double m02, double m11, double m12, double m22, double adj[3][3])
    {
        adj[0][0] = m11 * m22 - m12 * m12;
        adj[0][1] = adj[1][0] = m02 * m12 - m01 * m22;
        adj[0][2] = adj[2][0] = m01 * m12 - m02 * m11;
        adj[1][1] = m00 * m22 - m02 * m02;
        adj[1][2] = adj[2][1] = m01 * m02 - m00 * m12;
        adj[2][2] = m00 * m11 - m01 * m01;
        const double det = m00 * adj[0][0] + m01 * adj[0][1] + m02 * adj[0][2];
        return m00 > 0 && adj[2][2] > 0 && det > 0 ? det : 0.0;
    }

    double adjA_[3][3], adjS_[3][3], B_[3][3], M_[3][3];
    double sA_ = 0, sS_ = 0;
    bool ok_ = false;
};

template <int NR>
using PoseSolver = ceres::TinySolver<PoseReprojection<NR>, NormalEquationsSchur>;

// Up to this many points, a thread keeps its TinySolver for variable sizes between calls: its
// buffers (the 2n x 6 Jacobian among them) are reused instead of allocated, and freed memory that
// malloc hands back to the system no longer page-faults in again on every call (the RANSAC's final
// refinement on thousands of inliers among them).
// They take 128 bytes a point (the Jacobian and two residual vectors): at most 2 MB per thread.
// Beyond that, a solver per call.
const int kPooledSolverPoints = 16384;

// RefineSettings::continueShortStops: the gain that marks a stop as short, and the iterations after it
const double kShortStop = 1e-3;
const int kContinuationIterations = 100;
// (on the accuracy families of test_peer_accuracy.cpp every run the check continued had taken 10
// iterations or more, of 30 000 checked)
const int kConvergedIterations = 7;

// The decrease of the squared error that a Gauss-Newton step from x predicts: g^T (J^T J)^-1 g with
// g = J^T r (0 where J^T J is singular)
template <int NR>
double gaussNewtonDecrement(const PoseReprojection<NR>& f, const Eigen::Matrix<double, 6, 1>& x)
{
    Eigen::Matrix<double, NR, 1> r(f.NumResiduals());
    Eigen::Matrix<double, NR, 6> J(f.NumResiduals(), 6);
    f(x.data(), r.data(), J.data());
    const Eigen::Matrix<double, 6, 6> N = J.transpose() * J;
    const Eigen::Matrix<double, 6, 1> g = J.transpose() * r;
    NormalEquationsSchur solver;
    solver.compute(N);
    const double d = g.dot(solver.solve(g));
    return std::isfinite(d) ? d : 0.0;
}

template <int NR>
int refineTiny(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, Matx33d& R, Vec3d& t, const RefineSettings& s,
               double* squaredError, bool* stopped)
{
    PoseReprojection<NR> f(P, p, n, &cam, R);
    PoseSolver<NR> local;
    PoseSolver<NR>* pooled = nullptr;
    if constexpr (NR == Eigen::Dynamic)
    {
        thread_local PoseSolver<NR> perThread;
        if (n <= kPooledSolverPoints)
            pooled = &perThread;
    }
    PoseSolver<NR>& solver = pooled ? *pooled : local;
    // scale-free stopping: the relative step size, the cost change relative to the cost before the
    // step, and the iteration count end the run (the absolute cost and gradient thresholds of
    // TinySolver would stop early at tiny focal lengths)
    // TinySolver counts from 1 (without overflow for a count of INT_MAX)
    solver.options.max_num_iterations = s.maxIterations < INT_MAX ? s.maxIterations + 1 : INT_MAX;
    solver.options.parameter_tolerance = s.parameterTolerance;
    solver.options.gradient_tolerance = 0;
    solver.options.cost_threshold = 0;
    Eigen::Matrix<double, 6, 1> x;
    x << 0, 0, 0, t[0], t[1], t[2];
    solver.options.function_tolerance = 0;
    bool stoppedAt = false;
    if (s.relativeCostTolerance > 0 || s.stopAt)
    {
        f.relativeCostTolerance = s.relativeCostTolerance;
        f.functionTolerance = &solver.options.function_tolerance;
        f.costThreshold = &solver.options.cost_threshold;
        if (s.stopAt)
            f.stopAt = &s.stopAt;
        f.stopped = &stoppedAt;
    }
    solver.Solve(f, &x);
    int iterations = solver.summary.iterations;
    // a stop by the relative cost change or the iteration count where a Gauss-Newton step would still
    // gain more than kShortStop of the cost: the run crawled along a narrow valley (nearly collinear
    // points); it goes on without the cost stop (TinySolver starts again with a fresh trust region).
    // A run that stopped within kConvergedIterations converged (the crawl takes many steps by its
    // nature), and is not checked: the check costs an evaluation with the Jacobian.
    const bool shortStop = (solver.summary.status == PoseSolver<NR>::COST_CHANGE_TOO_SMALL ||
                            solver.summary.status == PoseSolver<NR>::HIT_MAX_ITERATIONS) &&
                           iterations > kConvergedIterations;
    if (s.continueShortStops && !stoppedAt && shortStop && x.allFinite() &&
        gaussNewtonDecrement(f, x) > kShortStop * 2 * solver.summary.final_cost)
    {
        f.relativeCostTolerance = 0;
        solver.options.function_tolerance = 0;
        solver.options.max_num_iterations = kContinuationIterations + 1;
        solver.Solve(f, &x);
        iterations += solver.summary.iterations;
    }
    if (stopped)
        *stopped = stoppedAt;
    if (squaredError)  // TinySolver's cost is half the squared residual norm, at the x it returns
        *squaredError = x.allFinite() ? 2 * solver.summary.final_cost : std::numeric_limits<double>::quiet_NaN();
    if (!x.allFinite())
        return iterations;
    double C[3][3];
    PoseReprojection<NR>::cayley(x.data(), C);
    const Matx33d E(&C[0][0]);
    R = E * f.R0;
    t = Vec3d(x[3], x[4], x[5]);
    return iterations;
}

}  // namespace

int POLY4_REFINE_TINY_NAME(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, Matx33d& R, Vec3d& t,
                           const RefineSettings& s, double* squaredError, bool* stopped)
{
    // a fixed-size problem for 4 points: no allocation inside the solver
    return n == 4 ? refineTiny<8>(P, p, n, cam, R, t, s, squaredError, stopped)
                  : refineTiny<Eigen::Dynamic>(P, p, n, cam, R, t, s, squaredError, stopped);
}

}}}  // namespace cv::poly4::detail
