// Poses of one 4-tuple: the formula for each choice of L_3, then Horn.
#ifndef OPENCV_POLY4_P4P_POSE_HPP
#define OPENCV_POLY4_P4P_POSE_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace detail {

struct PoseCandidate
{
    Matx33d R;
    Vec3d t;
};

/** Appends the candidate poses of one 4-tuple (object points P, viewing rays of any length) to `out`:
each correspondence plays L_3 in turn (the invariants are then conditioned differently: the best
choice depends on the data), the best `combosPerChoice` polished depth solutions of each give
camera-frame points, and Horn's method gives R, t. Returns the number appended (0 to 16). */
int p4pPoseCandidates(const Vec3d P[4], const Vec3d rays[4], std::vector<PoseCandidate>& out,
                      int combosPerChoice = 8, int polishIterations = 4);

}}}  // namespace cv::poly4::detail

#endif
