// The quadrics Q_0..Q_3 of Lemma 3.3 from the generated Appendix A coefficients.
#include "precomp.hpp"
#include "scalar_ops.hpp"
#include "quadric_coeffs.generated.hpp"

namespace cv { namespace poly4 {

void computeP4PQuadrics(const P4PInvariants& v, double X[4][3])
{
    const double *a = v.a, *b = v.b, *c = v.c, *d = v.d;
    detail::quadricQ0Coefficients(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2], X[0]);
    // Q_1 = tau01(Q_0), Q_2 = tau02(Q_0): the same polynomial with the indices swapped (Definition 3.5)
    detail::quadricQ0Coefficients(a[1], a[0], a[2], b[1], b[0], b[2], c[1], c[0], c[2], d[1], d[0], d[2], X[1]);
    detail::quadricQ0Coefficients(a[2], a[1], a[0], b[2], b[1], b[0], c[2], c[1], c[0], d[2], d[1], d[0], X[2]);
    detail::quadricQ3Coefficients(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2], X[3]);
}

}}  // namespace cv::poly4
