// Internal: polynomials in E3Q3's hidden variable x, with their degrees known at compile time, and the
// rows of the appendix's eliminations (A.1): equations linear in [y, z, 1] (and in one quadratic
// monomial n, for cases VI and VII) whose coefficients are polynomials in x.
//
// The degrees in the types are the appendix's upper indices [.]: LinRow<T, 1> is a row of Eq. 3
// (p^[1] y + p^[1] z + p^[2]), LinRow<T, 3> a row such as Eq. 17 (s^[3], s^[3], s^[4]). Everything is
// templated on the scalar so that a counting type can tally the additions and multiplications of each
// case (perf/studies/e3q3_operation_counts.cpp); zero terms known from the degrees cost nothing.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_X_POLYNOMIAL_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_X_POLYNOMIAL_HPP

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

constexpr int maxDegree(int a, int b) { return a > b ? a : b; }

//! c[k] multiplies x^k
template <class T, int D>
struct XPoly
{
    T c[D + 1];
};

template <class T, int D>
XPoly<T, D> constantPoly(const T& v)
{
    XPoly<T, D> p{};
    for (int k = 0; k <= D; k++)
        p.c[k] = T(0.0);
    p.c[0] = v;
    return p;
}

template <class T, int A, int B>
XPoly<T, maxDegree(A, B)> operator+(const XPoly<T, A>& a, const XPoly<T, B>& b)
{
    XPoly<T, maxDegree(A, B)> r;
    for (int k = 0; k <= maxDegree(A, B); k++)
        r.c[k] = k <= A && k <= B ? a.c[k] + b.c[k] : (k <= A ? a.c[k] : b.c[k]);
    return r;
}

template <class T, int D>
XPoly<T, D> operator-(const XPoly<T, D>& a)
{
    XPoly<T, D> r;
    for (int k = 0; k <= D; k++)
        r.c[k] = -a.c[k];
    return r;
}

template <class T, int A, int B>
XPoly<T, maxDegree(A, B)> operator-(const XPoly<T, A>& a, const XPoly<T, B>& b)
{
    XPoly<T, maxDegree(A, B)> r;
    for (int k = 0; k <= maxDegree(A, B); k++)
        r.c[k] = k <= A && k <= B ? a.c[k] - b.c[k] : (k <= A ? a.c[k] : -b.c[k]);
    return r;
}

//! the product, by convolution: (A + 1)(B + 1) multiplications, A B additions
template <class T, int A, int B>
XPoly<T, A + B> operator*(const XPoly<T, A>& a, const XPoly<T, B>& b)
{
    XPoly<T, A + B> r;
    for (int k = 0; k <= A + B; k++)
    {
        const int first = k > B ? k - B : 0, last = k < A ? k : A;
        r.c[k] = a.c[first] * b.c[k - first];
        for (int i = first + 1; i <= last; i++)
            r.c[k] = r.c[k] + a.c[i] * b.c[k - i];
    }
    return r;
}

template <class T, int D>
XPoly<T, D> operator*(const T& s, const XPoly<T, D>& a)
{
    XPoly<T, D> r;
    for (int k = 0; k <= D; k++)
        r.c[k] = s * a.c[k];
    return r;
}

template <int D>
double evaluate(const XPoly<double, D>& p, double x)
{
    double v = p.c[D];
    for (int k = D - 1; k >= 0; k--)
        v = v * x + p.c[k];
    return v;
}

//! y * p^[D] + z * p^[D] + p^[D+1]: an equation linear in y and z
template <class T, int D>
struct LinRow
{
    XPoly<T, D> y, z;
    XPoly<T, D + 1> one;
};

template <class T, int A, int B>
LinRow<T, maxDegree(A, B)> operator+(const LinRow<T, A>& a, const LinRow<T, B>& b)
{
    return {a.y + b.y, a.z + b.z, a.one + b.one};
}

template <class T, int A, int B>
LinRow<T, maxDegree(A, B)> operator-(const LinRow<T, A>& a, const LinRow<T, B>& b)
{
    return {a.y - b.y, a.z - b.z, a.one - b.one};
}

template <class T, int A, int B>
LinRow<T, A + B> operator*(const XPoly<T, A>& p, const LinRow<T, B>& r)
{
    return {p * r.y, p * r.z, p * r.one};
}

template <class T, int D>
LinRow<T, D> operator*(const T& s, const LinRow<T, D>& r)
{
    return {s * r.y, s * r.z, s * r.one};
}

//! the row r with p added to its y (or z) coefficient: r + p y (p of degree at most D)
template <class T, int D, int P>
LinRow<T, D> plusY(const LinRow<T, D>& r, const XPoly<T, P>& p)
{
    static_assert(P <= D, "degree");
    return {r.y + p, r.z, r.one};
}

template <class T, int D, int P>
LinRow<T, D> plusZ(const LinRow<T, D>& r, const XPoly<T, P>& p)
{
    static_assert(P <= D, "degree");
    return {r.y, r.z + p, r.one};
}

//! the determinant of the 3 x 3 polynomial matrix with rows a, b, c (columns y, z, 1)
template <class T, int A, int B, int C>
XPoly<T, A + B + C + 1> det3(const LinRow<T, A>& a, const LinRow<T, B>& b, const LinRow<T, C>& c)
{
    return a.y * (b.z * c.one - b.one * c.z) - a.z * (b.y * c.one - b.one * c.y) + a.one * (b.y * c.z - b.z * c.y);
}

//! n * p^[N] + (a row linear in y and z): cases VI and VII keep one quadratic monomial n
template <class T, int N, int D>
struct NRow
{
    XPoly<T, N> n;
    LinRow<T, D> lin;
};

template <class T, int N1, int D1, int N2, int D2>
NRow<T, maxDegree(N1, N2), maxDegree(D1, D2)> operator+(const NRow<T, N1, D1>& a, const NRow<T, N2, D2>& b)
{
    return {a.n + b.n, a.lin + b.lin};
}

template <class T, int A, int N, int D>
NRow<T, A + N, A + D> operator*(const XPoly<T, A>& p, const NRow<T, N, D>& r)
{
    return {p * r.n, p * r.lin};
}

/** The determinant of the 4 x 4 matrix [e; f; g; r] with columns [n, y, z, 1], where the last row has no
n: expanded along the n column. */
template <class T, int NE, int DE, int NF, int DF, int NG, int DG, int R>
auto det4(const NRow<T, NE, DE>& e, const NRow<T, NF, DF>& f, const NRow<T, NG, DG>& g, const LinRow<T, R>& r)
{
    return e.n * det3(f.lin, g.lin, r) - f.n * det3(e.lin, g.lin, r) + g.n * det3(e.lin, f.lin, r);
}

}}}}  // namespace cv::poly4::e3q3::detail

#endif
