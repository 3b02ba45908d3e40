// Internal: SOLVEPNP_POLY4 and SOLVEPNP_GAO_TANG on n >= 4 correspondences without outliers (solvePnP,
// solvePnPGeneric): the staged seed search over the estimator, then the minima to report.
#ifndef OPENCV_POLY4_ESTIMATOR_SEED_SEARCH_HPP
#define OPENCV_POLY4_ESTIMATOR_SEED_SEARCH_HPP

#include "core/pnp_input.hpp"
#include "estimator/minima.hpp"
#include "estimator/solver_family.hpp"

namespace cv { namespace poly4 { namespace detail {

//! The most solutions solvePnPGeneric reports.
const int kMaxGenericSolutions = 4;

/** The staged search, so that easy cases stop early:
 - stage 1: the best root combination per 4-tuple and choice of L_3; the depth solutions of least
   residual of (4) become poses (all of them for planar objects of more than 4 points and for
   solvePnPGeneric), and the best of those by reprojection error is refined;
 - stage 2, for few points and distant objects while the noise the best refined pose implies (its
   RMS error over the 2n - 6 degrees of freedom left) is high, and for nearly collinear points: the
   other seeds of stage 1 are refined;
 - stage 3, at a higher implied noise and for nearly collinear points: more root combinations per
   tuple (more local minima of the 4-point problem) are polished and their best seeds refined;
 - stage 4, four points: the P3P solutions of the subset's triangles, every plausible one in
   solvePnPGeneric (non-planar objects), where the fit is poor and for nearly collinear points; where
   it is fair, those that already fit better than the best minimum; every one where the family's
   seeds found no pose.
In solvePnP on four points whose first minimum fits poorly, stage 4's plausible seeds come before
stages 2 and 3, which then run only while the fit stays poor. Seeds close to a minimum already found
are skipped, and a refinement that heads for one (a mirror, a P3P seed that is not exact) stops there;
for a planar object each refined minimum also seeds its mirror image (the two-fold ambiguity).

Solves the checked input with seeds from `family`. Returns up to maxSolutions distinct solutions, best first (see the
solvePnPGeneric documentation for which are kept), or none for degenerate data. With `guess`
(rvec, tvec) the pose is refined from the guess instead of solved. The solutions draw from `memory`
(a caller's stack arena spares a call its one heap allocation). */
Poly4Solutions solveSeedSearch(const PnPInput& input, SolverFamily family, int maxSolutions, const double* guess,
                               std::pmr::memory_resource* memory);

}}}  // namespace cv::poly4::detail

#endif
