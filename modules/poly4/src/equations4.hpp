// Internal: the sum of squares of equations (4), shared by the public residual and the depth polish.
#ifndef OPENCV_POLY4_EQUATIONS4_HPP
#define OPENCV_POLY4_EQUATIONS4_HPP

#include "opencv2/poly4/p4p.hpp"

namespace cv { namespace poly4 { namespace detail {

double equations4SumSquares(const P4PInvariants& inv, const double z[4]);

}}}  // namespace cv::poly4::detail

#endif
