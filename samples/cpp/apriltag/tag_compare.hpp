// --compare: every detected tag's pose by POLY4, AprilTag's own estimate_tag_pose and cv::solvePnP
// (IPPE_SQUARE, SQPNP, ITERATIVE) on the same corners, against the renders' ground truth.
#ifndef POLY4_SAMPLES_TAG_COMPARE_HPP
#define POLY4_SAMPLES_TAG_COMPARE_HPP

#include "tag_io.hpp"

#include <iosfwd>
#include <string>
#include <vector>

struct apriltag_detection;

namespace tag_samples {

//! The compared methods, in the table's column order. POLY4 is the sample's own pose (the pick of
//! solvePnPGeneric's solutions, refined on the tag's border); "POLY4 corners" the pick alone.
const std::vector<std::string>& comparedMethods();

//! One method's pose of one tag; `ok` false when it found none.
struct MethodPose
{
    bool ok = false;
    cv::Vec3d rvec, tvec;
    double seconds = 0;
};

//! Every compared method on one detection: POLY4 (cv::poly4::estimateSquareTagPose, refined on the
//! border of `family` in `gray`, which may be empty), POLY4 on the corners alone, AprilTag's
//! estimate_tag_pose and cv::solvePnP's planar methods. AprilTag's estimate_tag_pose has no
//! distortion model: it gets the undistorted corners (and their homography); the others get the
//! corners and the distortion, as the sample's POLY4 does.
std::vector<MethodPose> estimateWithAllMethods(const cv::Mat& gray, const apriltag_detection* detection,
                                               const TagDetection& tag, double tagSize, const std::string& family,
                                               const Camera& camera);

//! A pose against the truth: rotation error (degrees), translation error (% of the distance), and
//! whether it is the wrong one of the two planar solutions: its normal lies closer to the truth's
//! normal mirrored about the line of sight (the planar ambiguity's two normals) than to the truth's.
struct PoseError
{
    double rotationDeg, translationPct;
    bool flipped;
};
PoseError poseError(const cv::Vec3d& rvec, const cv::Vec3d& tvec, const TruthTag& truth);

//! The errors of every method, grouped by tag width; prints the table and draws it as a PNG.
class ComparisonTable
{
public:
    void add(double widthPx, const std::vector<MethodPose>& poses, const TruthTag& truth);
    void print(std::ostream& out) const;
    void savePng(const std::string& path) const;

    //! One tag: its width, every method's pose and error.
    struct Row
    {
        double widthPx;
        std::vector<MethodPose> poses;
        std::vector<PoseError> errors;
    };

private:
    std::vector<Row> rows_;
};

}  // namespace tag_samples

#endif
