// The rules of the Gauss-Newton polish on equations (4), shared by the scalar reference (depths.cpp)
// and the batch kernel (batch/p4p_kernel.simd.hpp), which must take the same steps.
#ifndef OPENCV_POLY4_LEHAVI_OSSERMAN_POLISH_RULES_HPP
#define OPENCV_POLY4_LEHAVI_OSSERMAN_POLISH_RULES_HPP

namespace cv { namespace poly4 { namespace lehavi_osserman {

// A step whose 2-norm is at most this, relative to the depths', is taken even when the cost does not
// fall: near a minimum the cost cannot tell steps below ~1e-8 apart, and the polish converges to the
// stationary point instead of stopping on rounding noise.
constexpr double kTinyStep = 1e-6;

// After the requested steps, a solution that is consistent (its sum of squares of (4) below
// kFinishCost, a residual of 1e-6: noise-free data, where Gauss-Newton converges quadratically) but
// whose last step still moved it by more than kFinishStep (relative) takes up to kFinishSteps more.
// That happens on ill-conditioned tuples, where the formula's roots start ~1e-3 off and four steps
// end near 1e-9; under noise the residual stays far above kFinishCost and no step is added.
constexpr double kFinishCost = 6e-12;
constexpr double kFinishStep = 1e-12;
constexpr int kFinishSteps = 2;

}}}  // namespace cv::poly4::lehavi_osserman

#endif
