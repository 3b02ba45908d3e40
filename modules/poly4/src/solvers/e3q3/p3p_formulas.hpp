// Internal: what the scalar P3P on E3Q3 (solvers/e3q3/p3p.cpp) and its batch kernel
// (batch/p3p_kernel.simd.hpp) share: the tolerances, and the quartic in closed form, written once for
// any arithmetic type so that both run the same formula term for term.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_P3P_FORMULAS_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_P3P_FORMULAS_HPP

#include <cmath>

#include "solvers/e3q3/x_polynomial.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

const double kP3PAccepted = 1e-9;      //!< the relative residual of a returned solution
const int kP3PNewtonSteps = 6;         //!< Newton steps on the three equations, at most
const double kP3PNearlyReal = 1e-8;    //!< a discriminant this short of zero (relative) is a double root
const double kP3PCandidate = 1e-3;     //!< the third equation's residual (relative) of a candidate worth polishing
const double kP3PSmallLead = 1e-6;     //!< a quartic leading coefficient below this (relative) goes to Sturm

/** Whether two solutions' depths are one solution: their differences within 1e-6 of the depths' sum.
Near a double root (two solutions merging, as for nearly parallel rays) Newton's steps converge
linearly, and two candidates of the one solution stop apart by up to the square root of the residual
they reach; distinct solutions lie much further apart. */
inline bool p3pSameDepths(const double a[3], const double b[3])
{
    return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 1e-6 * (b[0] + b[1] + b[2]);
}

/** det M(x) of case VIII for the form (106) has only even powers (107): a quartic Q in w = x^2, x the
hidden depth of point a. With y = cos_ab x + r1, z = cos_ac x + r2 from the first two equations
(r1^2 = R1(w), r2^2 = R2(w)), the third reads A + B r1 + C r2 + D r1 r2 = 0 with A, B^2, C^2, BC
polynomials in w and D = -2 cos_bc. Squaring it twice to eliminate r1 and r2: E^2 = 4 R1 R2 G^2, where
E = A^2 + D^2 R1 R2 - B^2 R1 - C^2 R2 and G = BC - AD. No division: it holds for any cos_bc, 0 included.

Everything is written in u = w / w0 - 1, w0 near the roots: they cluster near the squared distance
of the object, and in w itself the coefficients would cancel to the last digits there (a root near
the one that squaring mirrors, where R1 or R2 is near 0, would then turn complex). cosAB, cosAC, cosBC
are the cosines between the unit rays; dAB, dAC, dBC the squared distances. Writes Q(u)'s
coefficients, q[k] multiplying u^k. */
template <class T>
void p3pDepthQuartic(const T& cosAB, const T& cosAC, const T& cosBC, const T& dAB, const T& dAC, const T& dBC,
                     const T& w0, T q[5])
{
    typedef XPoly<T, 1> Lin;
    const T& a = cosAB;
    const T& b = cosAC;
    const T& c = cosBC;
    const T one(1.0), two(2.0), four(4.0);
    const T a1 = two * (a * a + b * b - a * b * c - one);
    const Lin w = {{w0, w0}};
    const Lin A = {{dAB + dAC - dBC + a1 * w0, a1 * w0}};
    const Lin R1 = {{dAB + (a * a - one) * w0, (a * a - one) * w0}}, R2 = {{dAC + (b * b - one) * w0, (b * b - one) * w0}};
    const T p = a - c * b, r = b - c * a;
    const XPoly<T, 2> R12 = R1 * R2;
    const XPoly<T, 2> E = A * A + (four * c * c) * R12 - (four * p * p) * (w * R1) - (four * r * r) * (w * R2);
    const Lin G = (four * p * r) * w + (two * c) * A;
    const XPoly<T, 4> Q = E * E - four * (R12 * (G * G));
    for (int k = 0; k <= 4; k++)
        q[k] = Q.c[k];
}

}}}}  // namespace cv::poly4::e3q3::detail

#endif
