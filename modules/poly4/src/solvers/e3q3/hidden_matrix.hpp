// Internal: E3Q3's two data structures between Gauss-Jordan and the roots: the system in one of the
// canonical forms (5), and the polynomial matrix M(x) of Eq. 6 with its determinant.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_HIDDEN_MATRIX_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_HIDDEN_MATRIX_HPP

#include "solvers/e3q3/x_polynomial.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

/** Eq. 3 after Gauss-Jordan: row i reads A'_i [y^2, z^2, yz] + L_i = 0, with A' in the canonical form of
caseId (the quadratic rows first, in pivot order, then the linear ones) and alpha, beta its entries
marked by a bullet in (5): III [0 1 a], V [1 a b], VI [1 a 0; 0 0 1], VII [1 0 a; 0 1 b]. */
template <class T>
struct ReducedSystem
{
    int caseId = 0;  //!< 1..8 for the cases I..VIII
    T alpha = T(0.0), beta = T(0.0);
    LinRow<T, 1> L[3];
};

/** M(x) of Eq. 6, each entry's coefficients in ascending powers of x up to x^8, and det M(x). For
cases VI and VII it is the 4 x 4 matrix M'(x) of Eqs. 70 and 91 over [n, y, z, 1], n the quadratic
monomial that Gauss-Jordan left without a pivot (z^2 for VI, yz for VII); otherwise 3 x 3 over
[y, z, 1]. */
template <class T>
struct HiddenMatrix
{
    int size = 3;
    T entry[4][4][9];
    T det[9];
};

template <class T, int D>
void storePoly(const XPoly<T, D>& p, T out[9])
{
    static_assert(D <= 8, "E3Q3's polynomials have degree 8 at most");
    for (int k = 0; k < 9; k++)
        out[k] = k <= D ? p.c[k] : T(0.0);
}

template <class T, int D>
void storeRow(const LinRow<T, D>& r, T out[][9])
{
    storePoly(r.y, out[0]);
    storePoly(r.z, out[1]);
    storePoly(r.one, out[2]);
}

template <class T, int N, int D>
void storeRow(const NRow<T, N, D>& r, T out[][9])
{
    storePoly(r.n, out[0]);
    storeRow(r.lin, out + 1);
}

//! the number of each case's solutions by the degree of det M(x): cases I..VIII
constexpr int kDeterminantDegree[9] = {0, 4, 6, 6, 7, 6, 8, 8, 8};

}}}}  // namespace cv::poly4::e3q3::detail

#endif
