// Internal: the sum of squares of equations (4), shared by the public residual and the depth polish.
#ifndef OPENCV_POLY4_LEHAVI_OSSERMAN_EQUATIONS4_HPP
#define OPENCV_POLY4_LEHAVI_OSSERMAN_EQUATIONS4_HPP

#include "opencv2/poly4/lehavi_osserman.hpp"

namespace cv { namespace poly4 { namespace lehavi_osserman {

double equationsSumOfSquares(const Invariants& inv, const double z[4]);

}}}  // namespace cv::poly4::lehavi_osserman

#endif
