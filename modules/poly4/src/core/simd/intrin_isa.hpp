// Universal intrinsics for one instruction set, outside an OpenCV source tree.
//
// Include this first in a kernel translation unit, after defining POLY4_SIMD_NAMESPACE (a name unique
// to that unit, e.g. hal_poly4_avx2). OpenCV's installed headers only turn on SSE2 by themselves
// (cv_cpu_dispatch.h's "compatibility" branch); the CV_* feature macros below come from what the
// compiler was told for this file (-mavx2 -mfma, -mavx512f ...), so <opencv2/core/hal/intrin.hpp>
// then provides v_float64 at the widest width of this file. Each unit puts the intrinsics in its
// own namespace, so inline functions compiled for AVX-512 cannot be linked into the SSE path.
#ifndef OPENCV_POLY4_SIMD_INTRIN_ISA_HPP
#define OPENCV_POLY4_SIMD_INTRIN_ISA_HPP

#ifndef POLY4_SIMD_NAMESPACE
#error "define POLY4_SIMD_NAMESPACE before including intrin_isa.hpp"
#endif
#ifdef OPENCV_CORE_HAL_INTRIN_HPP
#error "intrin_isa.hpp must come before any OpenCV header in a kernel translation unit"
#endif

#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#  include <immintrin.h>
#  if defined(__SSE3__)
#    define CV_SSE3 1
#  endif
#  if defined(__SSSE3__)
#    define CV_SSSE3 1
#  endif
#  if defined(__SSE4_1__)
#    define CV_SSE4_1 1
#  endif
#  if defined(__SSE4_2__)
#    define CV_SSE4_2 1
#  endif
#  if defined(__POPCNT__)
#    define CV_POPCNT 1
#    define CV_POPCNT_U32 __builtin_popcount
#    define CV_POPCNT_U64 __builtin_popcountll
#  endif
#  if defined(__AVX__)
#    define CV_AVX 1
#  endif
#  if defined(__AVX2__)
#    define CV_AVX2 1
#  endif
#  if defined(__FMA__)
#    define CV_FMA3 1
#  endif
// (POLY4_SIMD_256: a unit compiled for AVX-512 that keeps v_float64 at 256 bits)
#  if !defined(POLY4_SIMD_256) && defined(__AVX512F__) && defined(__AVX512CD__) && defined(__AVX512BW__) && \
      defined(__AVX512DQ__) && defined(__AVX512VL__)
#    define CV_AVX_512F 1
#    define CV_AVX_512CD 1
#    define CV_AVX_512BW 1
#    define CV_AVX_512DQ 1
#    define CV_AVX_512VL 1
#    define CV_AVX512_SKX 1
#  endif
#endif

#define CV_CPU_OPTIMIZATION_HAL_NAMESPACE POLY4_SIMD_NAMESPACE
#define CV_CPU_OPTIMIZATION_HAL_NAMESPACE_BEGIN namespace POLY4_SIMD_NAMESPACE {
#define CV_CPU_OPTIMIZATION_HAL_NAMESPACE_END }

#include <opencv2/core/version.hpp>
#include <opencv2/core/hal/intrin.hpp>

// The function style of OpenCV >= 4.7 (v_add, v_mul, v_lt, ...; 4.11 dropped the operators) on top
// of 4.6's operators, so that one kernel source builds on both.
namespace cv { namespace POLY4_SIMD_NAMESPACE {
#if CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR < 7
template <typename V> inline V v_add(const V& a, const V& b) { return a + b; }
template <typename V> inline V v_sub(const V& a, const V& b) { return a - b; }
template <typename V> inline V v_mul(const V& a, const V& b) { return a * b; }
template <typename V> inline V v_div(const V& a, const V& b) { return a / b; }
template <typename V> inline V v_and(const V& a, const V& b) { return a & b; }
template <typename V> inline V v_or(const V& a, const V& b) { return a | b; }
template <typename V> inline V v_not(const V& a) { return ~a; }
template <typename V> inline V v_lt(const V& a, const V& b) { return a < b; }
template <typename V> inline V v_le(const V& a, const V& b) { return a <= b; }
template <typename V> inline V v_gt(const V& a, const V& b) { return a > b; }
template <typename V> inline V v_ge(const V& a, const V& b) { return a >= b; }
template <typename V> inline V v_ne(const V& a, const V& b) { return a != b; }
template <typename V> inline V v_eq(const V& a, const V& b) { return a == b; }
#endif
}}  // namespace cv::POLY4_SIMD_NAMESPACE

#endif
