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

/** Solves the checked input with seeds from `family`. Returns up to maxSolutions distinct solutions, best first (see the
solvePnPGeneric documentation for which are kept), or none for degenerate data. With `guess`
(rvec, tvec) the pose is refined from the guess instead of solved. The solutions draw from `memory`
(a caller's stack arena spares a call its one heap allocation). */
Poly4Solutions solveSeedSearch(const PnPInput& input, SolverFamily family, int maxSolutions, const double* guess,
                               std::pmr::memory_resource* memory);

}}}  // namespace cv::poly4::detail

#endif
