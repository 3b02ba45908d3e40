// SOLVEPNP_POLY4 on n >= 4 correspondences, free of InputArray: seeds, ranking, refinement, selection.
#ifndef OPENCV_POLY4_PNP_POLY4_HPP
#define OPENCV_POLY4_PNP_POLY4_HPP

#include "input_checks.hpp"

namespace cv { namespace poly4 { namespace detail {

struct Poly4Solution
{
    Matx33d R;
    Vec3d t;
    double params[6];  //!< rvec, tvec (the same pose as R, t)
    double rms;        //!< RMS pixel reprojection error (per coordinate, as cv::solvePnPGeneric reports it)
};

typedef std::pmr::vector<Poly4Solution> Poly4Solutions;

/** Solves the checked input. Returns up to maxSolutions distinct solutions, best first (see the
solvePnPGeneric documentation for which are kept), or none for degenerate data. With `guess`
(rvec, tvec) the pose is refined from the guess instead of solved. The solutions draw from `memory`
(a caller's stack arena spares a call its one heap allocation). */
Poly4Solutions solvePoly4(const PnPInput& input, int maxSolutions, const double* guess,
                          std::pmr::memory_resource* memory);

}}}  // namespace cv::poly4::detail

#endif
