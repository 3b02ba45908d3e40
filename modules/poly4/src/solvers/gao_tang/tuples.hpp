// Internal: the Gao-Tang formula over 4-tuples laid out as for the batch core (core/p4p_tuples.hpp),
// so that the estimator seeds SOLVEPNP_GAO_TANG the way it seeds SOLVEPNP_POLY4.
#ifndef OPENCV_POLY4_SOLVERS_GAO_TANG_TUPLES_HPP
#define OPENCV_POLY4_SOLVERS_GAO_TANG_TUPLES_HPP

#include "core/p4p_tuples.hpp"

namespace cv { namespace poly4 { namespace detail {

/** For each tuple (points P0..P3, rays L0..L3) the formula with A = P0, B = P1, D = P2 and C = P3
(the correspondence that plays L_3 for the batch core: the one whose distance L normalizes the
others), scalar: the camera-frame points, the residual of (1) (gao_tang::systemResidual) and
validity, in the outputs' layout of the batch core. args.solutions must be 1 (the formula has one
solution); polishIterations and minCosine are not used. */
void solveGaoTangTuples(const P4PBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
