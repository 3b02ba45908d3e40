// Internal: the local minima a search found, and which of them solvePnPGeneric reports.
#ifndef OPENCV_POLY4_ESTIMATOR_MINIMA_HPP
#define OPENCV_POLY4_ESTIMATOR_MINIMA_HPP

#include "estimator/pnp_estimator.hpp"

namespace cv { namespace poly4 { namespace detail {

struct Poly4Solution
{
    Matx33d R;
    Vec3d t;
    double params[6];  //!< rvec, tvec (the same pose as R, t)
    double rms;        //!< RMS pixel reprojection error (per coordinate, as cv::solvePnPGeneric reports it)
};

typedef std::pmr::vector<Poly4Solution> Poly4Solutions;

//! Seeds closer than this (rotation entries, translation / object size) lead to one minimum.
const double kSeedTolerance = 3e-2;

//! Whether two poses agree to `tolerance` (rotation entries; translation relative to `scale`).
bool samePose(const Matx33d& Ra, const Vec3d& ta, const Matx33d& Rb, const Vec3d& tb, double scale,
              double tolerance = 1e-6);

/** Where the cost is flat (a planar target seen head-on, along its tilt), refinements from different
starts stop apart, each where a step gained less than the stop rule: ~1e-4 apart, which samePose's
1e-6 keeps as distinct minima. Two of them are one minimum when they are within kSeedTolerance and
the pose halfway between them costs no more than the higher of the two (by 1%): distinct minima have
a ridge between them. The lower is kept. `solutions` must be sorted by rms. */
void mergeFlatValleys(const PnPEstimator& problem, Poly4Solutions& solutions, std::pmr::memory_resource* arena);

/** Every point in front of the camera by more than kPolicy.minRelativeDepth of the deepest one, and by
more than kPolicy.roundingDepth of its depth's own terms (|P| + |t|): a pose returned in float, or
through rvec's Rodrigues round trip, keeps every point in front. */
bool clearlyInFront(const Matx33d& R, const Vec3d& t, const Vec3d* P, int n);

/** solvePnPGeneric's rule: the best, and at most maxSolutions - 1 others whose RMS error is at most
twice the best plus 0.1% of the mean focal length (pixels). `solutions` must be sorted by rms. */
void keepPlausible(Poly4Solutions& solutions, int maxSolutions, const CameraModel& camera);

}}}  // namespace cv::poly4::detail

#endif
