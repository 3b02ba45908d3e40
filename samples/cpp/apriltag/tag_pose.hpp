// The sample's view of a tag's pose: the tag frame (AprilTag's corner order), AprilTag's pixel
// convention, and the measures the comparison uses. The pose itself comes from
// cv::poly4::estimateSquareTagPose (apriltag_pose.cpp, tag_compare.cpp).
#ifndef POLY4_SAMPLES_TAG_POSE_HPP
#define POLY4_SAMPLES_TAG_POSE_HPP

#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace tag_samples {

//! One pose of the tag frame in the camera frame, with the RMS reprojection error of the corners.
struct TagSolution
{
    cv::Vec3d rvec, tvec;
    double rms = 0;
};

//! Corners in AprilTag's order (p[0..3]: left-bottom, right-bottom, right-top, left-top), in
//! OpenCV's pixel convention (the centre of the first pixel is (0, 0)).
typedef std::array<cv::Point2d, 4> TagCorners;

//! The tag's corners in its own frame, in AprilTag's order, which is also cv::SOLVEPNP_IPPE_SQUARE's:
//! (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0), (-s/2, -s/2, 0). With R = I the tag faces the
//! camera upright: x to the right, y down, z away from the camera (AprilTag's estimate_tag_pose frame).
std::vector<cv::Point3d> tagObjectPoints(double tagSize);

//! AprilTag 3.3 puts (0, 0) at the top-left corner of the first pixel, OpenCV at its centre (measured
//! on the renders of samples/data: AprilTag's corners sit 0.49 / 0.51 px right / below the truth).
cv::Point2d aprilTagToOpenCVPixel(const double p[2]);

//! The angle of R_a^T R_b, in degrees.
double rotationAngleDeg(const cv::Vec3d& rvecA, const cv::Vec3d& rvecB);

//! The tag's width in pixels: the mean of the four sides of its detected quad.
double tagWidthPx(const TagCorners& corners);

}  // namespace tag_samples

#endif
