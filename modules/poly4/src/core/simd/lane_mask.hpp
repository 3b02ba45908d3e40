// Per-lane masks of v_float64 for the batch kernels: compares that return a LaneMask, and v_and /
// v_or / v_select / v_check_any on it. Universal intrinsics keep masks in vectors (all-ones lanes), which is what
// LaneMask is on SSE, NEON and AVX2. OpenCV's AVX-512 backend does the same, so each compare there is
// a compare into a mask register plus a widening (vpmovm2q), and each select a compare back plus the
// blend; with AVX-512 LaneMask is the mask register itself, and both cost one instruction.
// Include after core/simd/intrin_isa.hpp, in the kernel's POLY4_SIMD_NAMESPACE.
#ifndef OPENCV_POLY4_SIMD_LANE_MASK_HPP
#define OPENCV_POLY4_SIMD_LANE_MASK_HPP

namespace cv { namespace POLY4_SIMD_NAMESPACE {

#if CV_SIMD_WIDTH == 64 && CV_AVX_512F

struct LaneMask
{
    __mmask8 k;
};

// the predicates of OpenCV's AVX-512 operators (ordered, quiet: a NaN lane compares false, != too)
#define POLY4_LANE_COMPARE(name, predicate) \
    inline LaneMask name(const v_float64& a, const v_float64& b) { return LaneMask{_mm512_cmp_pd_mask(a.val, b.val, predicate)}; }
POLY4_LANE_COMPARE(lanes_lt, _CMP_LT_OQ)
POLY4_LANE_COMPARE(lanes_le, _CMP_LE_OQ)
POLY4_LANE_COMPARE(lanes_gt, _CMP_GT_OQ)
POLY4_LANE_COMPARE(lanes_ge, _CMP_GE_OQ)
POLY4_LANE_COMPARE(lanes_eq, _CMP_EQ_OQ)
POLY4_LANE_COMPARE(lanes_ne, _CMP_NEQ_OQ)
#undef POLY4_LANE_COMPARE

inline LaneMask lanes_all() { return LaneMask{0xFF}; }
inline LaneMask v_and(LaneMask a, LaneMask b) { return LaneMask{static_cast<__mmask8>(a.k & b.k)}; }
inline LaneMask v_or(LaneMask a, LaneMask b) { return LaneMask{static_cast<__mmask8>(a.k | b.k)}; }
inline v_float64 v_select(LaneMask m, const v_float64& a, const v_float64& b)
{
    return v_float64(_mm512_mask_blend_pd(m.k, b.val, a.val));
}
inline bool v_check_any(LaneMask m) { return m.k != 0; }
//! bit l set where lane l is
inline unsigned laneBits(LaneMask m) { return m.k; }

#else

typedef v_float64 LaneMask;

inline LaneMask lanes_lt(const v_float64& a, const v_float64& b) { return v_lt(a, b); }
inline LaneMask lanes_le(const v_float64& a, const v_float64& b) { return v_le(a, b); }
inline LaneMask lanes_gt(const v_float64& a, const v_float64& b) { return v_gt(a, b); }
inline LaneMask lanes_ge(const v_float64& a, const v_float64& b) { return v_ge(a, b); }
inline LaneMask lanes_eq(const v_float64& a, const v_float64& b) { return v_eq(a, b); }
inline LaneMask lanes_ne(const v_float64& a, const v_float64& b) { return v_ne(a, b); }
inline LaneMask lanes_all() { const v_float64 zero = vx_setzero_f64(); return v_eq(zero, zero); }
//! bit l set where lane l is
inline unsigned laneBits(LaneMask m) { return static_cast<unsigned>(v_signmask(m)); }

#endif

}}  // namespace cv::POLY4_SIMD_NAMESPACE

#endif
