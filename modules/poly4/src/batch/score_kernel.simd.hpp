// The MSAC score kernel (score_kernel.hpp), lane-wise over points: one pose, kLanes points per
// vector, masks where the scalar code branches. Included by batch/kernels_<isa>.cpp after
// batch/p4p_kernel.simd.hpp, whose lane helpers (V, vset, reciprocal) it uses; that file defines
// POLY4_SCORE_KERNEL_NAME.
#include "batch/score_kernel.hpp"
#include "core/simd/lane_mask.hpp"

namespace cv { namespace poly4 { namespace detail {

void POLY4_SCORE_KERNEL_NAME(MsacKernelArgs& a)
{
    const V zero = vx_setzero_f64(), one = vset(1.0), thr2 = vset(a.threshold2), fx = vset(a.fx), fy = vset(a.fy);
    V R[9], t[3];
    for (int k = 0; k < 9; k++)
        R[k] = vset(a.R[k]);
    for (int k = 0; k < 3; k++)
        t[k] = vset(a.t[k]);
    const V inf = vset(HUGE_VAL);
    V sum = zero, count = zero;
    int i = a.begin;
    for (; i + kLanes <= a.end; i += kLanes)
    {
        const V X = vx_load(a.X + i), Y = vx_load(a.Y + i), Z = vx_load(a.Z + i);
        const V x = v_fma(R[0], X, v_fma(R[1], Y, v_fma(R[2], Z, t[0])));
        const V y = v_fma(R[3], X, v_fma(R[4], Y, v_fma(R[5], Z, t[1])));
        const V z = v_fma(R[6], X, v_fma(R[7], Y, v_fma(R[8], Z, t[2])));
        const V iz = reciprocal(z);
        const V dx = v_mul(fx, v_sub(v_mul(x, iz), vx_load(a.u + i)));
        const V dy = v_mul(fy, v_sub(v_mul(y, iz), vx_load(a.v + i)));
        const V e2 = v_fma(dx, dx, v_mul(dy, dy));
        const LaneMask front = lanes_gt(z, zero), below = v_and(front, lanes_lt(e2, thr2));
        if (a.errors2)
            v_store(a.errors2 + (i - a.begin), v_select(front, e2, inf));
        sum = v_add(sum, v_select(below, e2, thr2));
        count = v_add(count, v_select(below, one, zero));
    }
    alignas(64) double s[kLanes], c[kLanes];
    v_store(s, sum);
    v_store(c, count);
    double cost = 0, inliers = 0;
    for (int l = 0; l < kLanes; l++)
    {
        cost += s[l];
        inliers += c[l];
    }
    a.cost = cost;
    a.inliers = static_cast<int>(inliers);
    if (i < a.end)  // the tail, by the scalar kernel
    {
        MsacKernelArgs tail = a;
        tail.begin = i;
        tail.errors2 = a.errors2 ? a.errors2 + (i - a.begin) : nullptr;
        msacKernelScalar(tail);
        a.cost += tail.cost;
        a.inliers += tail.inliers;
    }
}

}}}  // namespace cv::poly4::detail
