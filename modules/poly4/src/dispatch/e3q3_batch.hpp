// Internal: E3Q3 and its P3P for many problems at once: the elimination of case VIII rows through the
// dispatch table's kernel, everything else (the canonical form, the other cases, the roots, y and z,
// the polish) row by row with the scalar solver's own steps.
#ifndef OPENCV_POLY4_DISPATCH_E3Q3_BATCH_HPP
#define OPENCV_POLY4_DISPATCH_E3Q3_BATCH_HPP

namespace cv { namespace poly4 { namespace detail {

/** n systems of 30 coefficients (rows of `coefficients`); row r's solutions into solutions[24 r ..]
(zeros past its count), counts[r]. Exactly e3q3::solve's results, row for row. Returns the total. */
int solve3Q3Rows(const double* coefficients, int n, double* solutions, int* counts);

/** n triples (objectTriples, rayTriples: 9 doubles a row); poses[48 r ..]: up to 4 x (R row-major, t),
zeros past counts[r]. e3q3::solveP3P's poses, row for row (to rounding: the kernel of the current path,
batch/p3p_kernel.hpp). Returns the total. */
int solveP3PRows(const double* objectTriples, const double* rayTriples, int n, double* poses, int* counts);

/** n P4Pf problems (objectQuads: 12 doubles a row, imageQuads: 8, pixels relative to the principal
point); poses[104 r ..]: up to 8 x (R row-major, t, f), zeros past counts[r]. The orthogonality triples
of the non-coplanar rows go to solve3Q3Rows together; exactly e3q3::solveP4Pf's solutions, row for
row. Returns the total. */
int solveP4PfRows(const double* objectQuads, const double* imageQuads, int n, double* poses, int* counts);

}}}  // namespace cv::poly4::detail

#endif
