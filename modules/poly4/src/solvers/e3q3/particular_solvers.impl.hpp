// Internal: the eight particular solvers of A.1, from the canonical form to M(x) and det M(x).
// Templated on the scalar: solve3q3.cpp instantiates them for double, the operation-count study for a
// counting type. In the notation of hidden_matrix.hpp, row i of the reduced system is
// A'_i [y^2, z^2, yz] + L_i = 0, and R_i = -L_i is what the pivot monomial of a quadratic row equals.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_PARTICULAR_SOLVERS_IMPL_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_PARTICULAR_SOLVERS_IMPL_HPP

#include "solvers/e3q3/hidden_matrix.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

template <class T>
LinRow<T, 1> negated(const LinRow<T, 1>& r)
{
    return {-r.y, -r.z, -r.one};
}

//! Case I (A.1.1): the three rows are linear already, M = P.
template <class T>
void caseI(const ReducedSystem<T>& s, HiddenMatrix<T>& m)
{
    for (int i = 0; i < 3; i++)
        storeRow(s.L[i], m.entry[i]);
    storePoly(det3(s.L[0], s.L[1], s.L[2]), m.det);
}

/** Cases II, III, V (A.1.2, A.1.3, A.1.5): one quadratic row a y^2 + b z^2 + c yz + L_0 = 0, two
linear rows. From the linear rows D y = N_y and D z = N_z (Cramer, D = s_1 of Eq. 25 up to sign); the
quadratic row times D, with D y^2 = N_y y, D z^2 = N_z z, D yz = N_y z, is the third linear row (17,
30, 55). The three cases differ in which of a, b, c are zero; the flags skip those terms. */
template <class T, bool HasY2, bool HasZ2>
void rankOneCase(const ReducedSystem<T>& s, HiddenMatrix<T>& m, const T& zz, const T& yz)
{
    const LinRow<T, 1>&r2 = s.L[1], &r3 = s.L[2];
    const XPoly<T, 2> D = r2.y * r3.z - r2.z * r3.y;
    const XPoly<T, 3> Ny = r3.one * r2.z - r2.one * r3.z;
    LinRow<T, 3> third = D * s.L[0];
    if (HasY2)
        third = plusY(third, Ny);
    if (HasZ2)
        third = plusZ(third, zz * (r3.y * r2.one - r2.y * r3.one) + yz * Ny);
    else
        third = plusZ(third, yz * Ny);
    storeRow(r2, m.entry[0]);
    storeRow(r3, m.entry[1]);
    storeRow(third, m.entry[2]);
    storePoly(det3(r2, r3, third), m.det);
}

/** Case IV (A.1.4): z^2 = R_0, yz = R_1 and the linear row r. z r with both substituted is Eq. 36; the
identity r_y (yz) z = r_y (z^2) y (38), with r_y y^2 = -r_z yz - r_1 y from y r (37), is Eq. 41. */
template <class T>
void caseIV(const ReducedSystem<T>& s, HiddenMatrix<T>& m)
{
    const LinRow<T, 1> R0 = negated(s.L[0]), R1 = negated(s.L[1]);
    const LinRow<T, 1>& r = s.L[2];
    const LinRow<T, 2> zr = plusZ(r.y * R1 + r.z * R0, r.one);
    const LinRow<T, 3> zyz = plusZ((r.y * R1.y) * R1 + (r.y * R1.z) * R0, r.y * R1.one);
    const LinRow<T, 3> yzz = plusY((r.y * R0.z - R0.y * r.z) * R1, r.y * R0.one - R0.y * r.one);
    const LinRow<T, 3> identity = zyz - yzz;
    storeRow(r, m.entry[0]);
    storeRow(zr, m.entry[1]);
    storeRow(identity, m.entry[2]);
    storePoly(det3(r, zr, identity), m.det);
}

//! M'(x) = [n r; y r; z r; r] over [n, y, z, 1] (Eqs. 70 and 91) and its determinant
template <class T, int NE, int DE, int NY, int DY, int NZ, int DZ>
void storeFourByFour(const NRow<T, NE, DE>& nr, const NRow<T, NY, DY>& yr, const NRow<T, NZ, DZ>& zr,
                     const LinRow<T, 1>& r, HiddenMatrix<T>& m)
{
    storeRow(nr, m.entry[0]);
    storeRow(yr, m.entry[1]);
    storeRow(zr, m.entry[2]);
    storePoly(XPoly<T, 0>{{T(0.0)}}, m.entry[3][0]);
    storeRow(r, m.entry[3] + 1);
    m.size = 4;
    storePoly(det4(nr, yr, zr, r), m.det);
}

/** Case VI (A.1.6): y^2 = -alpha n + R_0, yz = R_1, with n = z^2, and the linear row r. M'(x) of Eq. 70
holds the products of r with 1, y, z and n, reduced to [n, y, z, 1]: with n y = z R_1, and alpha n z =
z R_0 - y R_1 from the identity y (yz) = z y^2, its rows are alpha n r, y r, z r and r. */
template <class T>
void caseVI(const ReducedSystem<T>& s, HiddenMatrix<T>& m)
{
    const T& a = s.alpha;
    const LinRow<T, 1> R0 = negated(s.L[0]), R1 = negated(s.L[1]);
    const LinRow<T, 1>& r = s.L[2];
    const NRow<T, 1, 2> yr = {-a * r.y, plusY(r.y * R0 + r.z * R1, r.one)};
    const NRow<T, 1, 2> zr = {r.z, plusZ(r.y * R1, r.one)};
    const NRow<T, 1, 2> ny = {R1.z, plusZ(R1.y * R1, R1.one)};  // y z^2 = z (yz)
    const NRow<T, 1, 2> nz = {R0.z + a * R1.y,                  // alpha z^3
                              plusY(plusZ(R0.y * R1 - R1.y * R0 - R1.z * R1, R0.one), -R1.one)};
    NRow<T, 2, 3> nr = (a * r.y) * ny + r.z * nz;
    nr.n = nr.n + a * r.one;
    storeFourByFour(nr, yr, zr, r, m);
}

/** Case VII (A.1.7): y^2 = -alpha n + R_0, z^2 = -beta n + R_1, with n = yz, and the linear row r. The
cubic identities z P_1 and y P_2 give kappa y^2 z = z R_0 - alpha y R_1 and kappa y z^2 = y R_1 -
beta z R_0 (kappa = 1 - alpha beta, nonzero here); M'(x) of Eq. 91 has the rows kappa n r, y r, z r, r. */
template <class T>
void caseVII(const ReducedSystem<T>& s, HiddenMatrix<T>& m)
{
    const T &a = s.alpha, &b = s.beta;
    const LinRow<T, 1> R0 = negated(s.L[0]), R1 = negated(s.L[1]);
    const LinRow<T, 1>& r = s.L[2];
    const NRow<T, 1, 2> yr = {r.z - a * r.y, plusY(r.y * R0, r.one)};
    const NRow<T, 1, 2> zr = {r.y - b * r.z, plusZ(r.z * R1, r.one)};
    const NRow<T, 1, 2> zR0 = {R0.y - b * R0.z, plusZ(R0.z * R1, R0.one)};
    const NRow<T, 1, 2> yR1 = {R1.z - a * R1.y, plusY(R1.y * R0, R1.one)};
    NRow<T, 2, 3> nr = zr.n * zR0 + yr.n * yR1;
    nr.n = nr.n + (T(1.0) - a * b) * r.one;
    storeFourByFour(nr, yr, zr, r, m);
}

//! a b reduced by y^2 = R_0, z^2 = R_1, yz = R_2: a row linear in y and z
template <class T, int A, int B>
LinRow<T, A + B + 1> reducedProduct(const LinRow<T, A>& a, const LinRow<T, B>& b, const LinRow<T, 1> R[3])
{
    const LinRow<T, A + B + 1> quadratic = (a.y * b.y) * R[0] + (a.z * b.z) * R[1] + (a.y * b.z + a.z * b.y) * R[2];
    return {quadratic.y + (a.y * b.one + a.one * b.y), quadratic.z + (a.z * b.one + a.one * b.z),
            quadratic.one + a.one * b.one};
}

/** Case VIII (A.1.8, the main paper's general case): A' = I, y^2 = R_0, z^2 = R_1, yz = R_2. The
identities y^2 z = yz y (96), yz z = z^2 y (97) and yz yz = y^2 z^2 (98), substituted twice, are the
rows of Eq. 102. */
template <class T>
void caseVIII(const ReducedSystem<T>& s, HiddenMatrix<T>& m)
{
    const LinRow<T, 1> R[3] = {negated(s.L[0]), negated(s.L[1]), negated(s.L[2])};
    // z R_0 - y R_2 and z R_2 - y R_1, each with its quadratic monomials substituted
    const LinRow<T, 2> row96 =
        plusY(plusZ(R[0].y * R[2] + R[0].z * R[1] - R[2].y * R[0] - R[2].z * R[2], R[0].one), -R[2].one);
    const LinRow<T, 2> row97 =
        plusY(plusZ(R[2].y * R[2] + R[2].z * R[1] - R[1].y * R[0] - R[1].z * R[2], R[2].one), -R[1].one);
    const LinRow<T, 3> row98 = reducedProduct(R[2], R[2], R) - reducedProduct(R[0], R[1], R);
    storeRow(row96, m.entry[0]);
    storeRow(row97, m.entry[1]);
    storeRow(row98, m.entry[2]);
    storePoly(det3(row96, row97, row98), m.det);
}

//! M(x) and det M(x) for the system's case
template <class T>
void buildHiddenMatrix(const ReducedSystem<T>& s, HiddenMatrix<T>& m)
{
    m.size = 3;
    switch (s.caseId)
    {
    case 1: caseI(s, m); break;
    case 2: rankOneCase<T, false, false>(s, m, T(0.0), T(1.0)); break;
    case 3: rankOneCase<T, false, true>(s, m, T(1.0), s.alpha); break;
    case 4: caseIV(s, m); break;
    case 5: rankOneCase<T, true, true>(s, m, s.alpha, s.beta); break;
    case 6: caseVI(s, m); break;
    case 7: caseVII(s, m); break;
    default: caseVIII(s, m); break;
    }
}

}}}}  // namespace cv::poly4::e3q3::detail

#endif
