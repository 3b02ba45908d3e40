// Internal: Gauss-Jordan elimination of E3Q3's matrix A (Eq. 4) to one of the eight canonical forms (5).
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_CANONICAL_FORM_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_CANONICAL_FORM_HPP

#include "solvers/e3q3/hidden_matrix.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

/** An entry of A counts as zero below this fraction of A's largest entry (of the system with each
quadric scaled to a largest coefficient of 1): a system that close to a degenerate form is solved by
that form's solver, and the solutions are then polished on the system as given. */
const double kZeroPivot = 1e-10;

/** A system whose form has a pivot (or case VI's bullet, or case VII's 1 - alpha beta) below this
fraction is solved twice: as given, and with those entries taken as zero. The first finds the
solutions near infinity that the small entry brings, the second the others accurately (see design.md). */
const double kNearlyZeroPivot = 1e-4;

//! the three quadrics, each [x^2, y^2, z^2, xy, xz, yz, x, y, z, 1] (Eq. 1)
struct Quadrics
{
    double c[3][10];
};

//! each quadric divided by its largest coefficient; false where one is all zero or not finite
bool normalizedQuadrics(const double coefficients[30], Quadrics& q);

//! the quadrics with y and z interchanged
Quadrics swappedYZ(const Quadrics& q);

/** The system in canonical form: row reduction of [A | P] (Eq. 3) with row interchanges, the pivots
scaled to 1 and cleared above and below. Case VI with a zero bullet is case IV with y and z interchanged:
then `swapped` is set and the form is that of the interchanged quadrics. Returns the smallest pivot of
the form, relative to A's largest entry (with case VI's |alpha| and case VII's |1 - alpha beta|; 1
for case I). */
double canonicalForm(const Quadrics& q, ReducedSystem<double>& s, bool& swapped, double zeroPivot = kZeroPivot);

}}}}  // namespace cv::poly4::e3q3::detail

#endif
