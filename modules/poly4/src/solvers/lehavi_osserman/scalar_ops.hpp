// Scalar (double) overloads of the arithmetic calls the generated coefficient code is written in.
// The batch path provides the same names for v_float64 (see quadric_coeffs.generated.hpp).
#ifndef OPENCV_POLY4_SCALAR_OPS_HPP
#define OPENCV_POLY4_SCALAR_OPS_HPP

namespace cv { namespace poly4 { namespace detail {

template <typename T> inline T constant(double v);
template <> inline double constant<double>(double v) { return v; }
// a*b + c, not std::fma: without hardware FMA std::fma is a slow library call; the compiler
// contracts this into one instruction where the target has it.
inline double fma(double a, double b, double c) { return a * b + c; }
inline double fms(double a, double b, double c) { return a * b - c; }
inline double fnma(double a, double b, double c) { return c - a * b; }
inline double twice(double a) { return a + a; }
inline double mul(double a, double b) { return a * b; }
inline double add(double a, double b) { return a + b; }
inline double sub(double a, double b) { return a - b; }
inline double neg(double a) { return -a; }

}}}  // namespace cv::poly4::detail

#endif
