// Internal: a second "generate" for solvePnPGeneric. Where P4P has several exact poses, the quadrics
// of Lehavi-Osserman (Lemma 3.3) carry only one of them: their second roots are not the other
// poses' depths (doc/design.md). Every exact pose of four points is a P3P solution of each of their
// triangles, so the P3P solutions of a subset's triangles are seeds that contain them all.
#ifndef OPENCV_POLY4_ESTIMATOR_P3P_SEEDS_HPP
#define OPENCV_POLY4_ESTIMATOR_P3P_SEEDS_HPP

#include "estimator/pnp_estimator.hpp"

namespace cv { namespace poly4 { namespace detail {

/** Appends the poses (the triad's, from the three camera-frame points) of the P3P solutions
(gao_tang::solveP3PDistances, up to four each) of `triangles` of the four triangles of `subset`, the
largest in the image first, on the estimator's rays, leaving out those whose cost on the four points
(PnPEstimator::scorePoses') is above maxCost. A P3P pose fits its triangle's three points, so its cost
is the fourth point's error, which comes from the camera-frame triangle before any pose is computed:
the poses of the others are never formed. */
void p3pSeeds(const PnPEstimator& problem, const Vec4i& subset, int triangles, double maxCost,
              Scratch<PoseCandidate>& out);

}}}  // namespace cv::poly4::detail

#endif
