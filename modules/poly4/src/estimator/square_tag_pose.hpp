// Internal: a square tag's pose from its four corners (the work of estimateSquareTagPose, whose
// detector conventions, checks and outputs are api/square_tag.cpp's): both planar solutions by the
// seed search, the pick, and the refinement on the border.
#ifndef OPENCV_POLY4_ESTIMATOR_SQUARE_TAG_POSE_HPP
#define OPENCV_POLY4_ESTIMATOR_SQUARE_TAG_POSE_HPP

#include "core/pnp_input.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace cv { namespace poly4 { namespace detail {

//! Solutions within this factor of the lowest corner error may be picked for their closeness to the
//! previous rotation (the two planar poses of a small or distant tag differ little in error).
constexpr double kTagAmbiguityFactor = 2.0;

struct SquareTagEstimate
{
    std::vector<Vec3d> rvecs, tvecs;  //!< the planar solutions, the lower error first
    std::vector<double> errors;       //!< their RMS corner errors (per coordinate, as solvePnPGeneric's)
    int picked = -1;
    Vec3d rvec, tvec;                 //!< the pick, refined when refinedOnBorder
    double rms = 0;
    bool refinedOnBorder = false;
};

//! `corners` holds the four corners (in OpenCV's pixel convention) as image points and the square's
//! object points in their order; `gray` may be empty (no refinement), borderCells 0 likewise;
//! previousRvec may be null. False when no solution was found.
bool estimateSquareTag(const PnPInput& corners, const Mat& gray, double tagSize, int borderCells,
                       const double* previousRvec, SquareTagEstimate& out);

}}}  // namespace cv::poly4::detail

#endif
