// Lanes: kLanes doubles with the arithmetic operators, so that a formula templated on its scalar type
// (solvers/e3q3/) runs on this instruction set's v_float64 term for term. Included by the batch
// kernels after batch/p4p_kernel.simd.hpp (V, vset, kLanes), once per kernels_<isa>.cpp unit.
#ifndef OPENCV_POLY4_BATCH_LANES_SIMD_HPP
#define OPENCV_POLY4_BATCH_LANES_SIMD_HPP

namespace cv { namespace poly4 { namespace detail {

namespace {

//! kLanes doubles at once, with the arithmetic the case templates use
struct Lanes
{
    V v;
    Lanes() : v(vx_setzero_f64()) {}
    explicit Lanes(double x) : v(vset(x)) {}
    explicit Lanes(const V& x) : v(x) {}
};

inline Lanes operator+(const Lanes& a, const Lanes& b) { return Lanes(v_add(a.v, b.v)); }
inline Lanes operator-(const Lanes& a, const Lanes& b) { return Lanes(v_sub(a.v, b.v)); }
inline Lanes operator-(const Lanes& a) { return Lanes(v_sub(vx_setzero_f64(), a.v)); }
inline Lanes operator*(const Lanes& a, const Lanes& b) { return Lanes(v_mul(a.v, b.v)); }

}  // namespace

}}}  // namespace cv::poly4::detail

#endif
