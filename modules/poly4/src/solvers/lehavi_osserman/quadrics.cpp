// The quadrics Q_0..Q_3 of Lemma 3.3 from the generated Appendix A coefficients.
#include "precomp.hpp"
#include "solvers/lehavi_osserman/scalar_ops.hpp"
#include "solvers/lehavi_osserman/quadric_coeffs.generated.hpp"

namespace cv { namespace poly4 { namespace lehavi_osserman {

void computeQuadrics(const Invariants& v, double X[4][3])
{
    // Q_1 = tau01(Q_0), Q_2 = tau02(Q_0) (Definition 3.5) share their sub-polynomials with Q_0 there
    detail::quadricCoefficients(v.a, v.b, v.c, v.d, X);
}

}}}  // namespace cv::poly4::lehavi_osserman
