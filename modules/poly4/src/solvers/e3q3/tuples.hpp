// Internal: E3Q3's P3P over 4-tuples laid out as for the batch core (core/p4p_tuples.hpp), so that the
// estimator seeds SOLVEPNP_P3P_E3Q3 the way it seeds SOLVEPNP_POLY4.
#ifndef OPENCV_POLY4_SOLVERS_E3Q3_TUPLES_HPP
#define OPENCV_POLY4_SOLVERS_E3Q3_TUPLES_HPP

#include "core/p4p_tuples.hpp"

namespace cv { namespace poly4 { namespace detail {

/** For each tuple, the P3P solutions of P0, P1, P2 (e3q3::solveP3P's depths), with P3's depth the
projection of its point under that pose onto its ray: up to 4 per tuple, the best `solutions` kept by
the residual of the six distance equations (the RMS of |X_i - X_j|^2 - |P_i - P_j|^2 over the mean
squared distance between the object points: the scale of equations (4)'s residual). Outputs in the
batch core's layout; polishIterations and minCosine are not used. */
void solveE3Q3Tuples(const P4PBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
