// The AprilTag sample's core (samples/cpp/apriltag): its frame and pixel conventions against exact
// corners, and AprilTag's own estimate_tag_pose in the same frame (the pick: test_square_tag.cpp).
#include "apriltag/tag_compare.hpp"
#include "apriltag/tag_pose.hpp"

#include <apriltag/apriltag.h>
#include <gtest/gtest.h>
#include <opencv2/poly4.hpp>
#include <opencv2/poly4/pose_module.hpp>

namespace {

using namespace tag_samples;

struct ExactTag
{
    cv::Vec3d rvec, tvec;
    TagCorners corners;  // OpenCV's convention
};

ExactTag exactTag(cv::RNG& rng, const Camera& camera, double size, double maxTiltRad)
{
    ExactTag tag;
    const double tilt = rng.uniform(0.0, maxTiltRad), axis = rng.uniform(0.0, 2 * CV_PI);
    cv::Matx33d Rtilt, Rspin;
    cv::Rodrigues(cv::Vec3d(tilt * std::cos(axis), tilt * std::sin(axis), 0), Rtilt);
    cv::Rodrigues(cv::Vec3d(0, 0, rng.uniform(-CV_PI, CV_PI)), Rspin);
    cv::Rodrigues(Rtilt * Rspin, tag.rvec);
    tag.tvec = cv::Vec3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), rng.uniform(0.4, 2.5));
    std::vector<cv::Point2d> p;
    cv::projectPoints(tagObjectPoints(size), tag.rvec, tag.tvec, camera.matrix, camera.distortion, p);
    for (int i = 0; i < 4; i++)
        tag.corners[i] = p[i];
    return tag;
}

Camera testCamera(bool distorted)
{
    Camera c;
    c.matrix = cv::Matx33d(600, 0, 322.5, 0, 600, 236.5, 0, 0, 1);
    if (distorted)
        c.distortion = (cv::Mat_<double>(1, 5) << -0.12, 0.035, 0.001, -0.0005, 0.0);
    return c;
}

TEST(Poly4_AprilTagSample, exact_corners_give_the_true_pose_in_apriltags_frame)
{
    cv::RNG rng(1217);
    const double size = 0.16;
    for (bool distorted : {false, true})
        for (int trial = 0; trial < 200; trial++)
        {
            const Camera camera = testCamera(distorted);
            const ExactTag tag = exactTag(rng, camera, size, trial % 4 == 0 ? 0.08 : 1.05);  // some near fronto-parallel
            // the corners as AprilTag reports them: (0, 0) at the first pixel's top-left corner
            TagCorners corners;
            for (int i = 0; i < 4; i++)
            {
                const double p[2] = {tag.corners[i].x + 0.5, tag.corners[i].y + 0.5};
                corners[i] = aprilTagToOpenCVPixel(p);
            }
            // the sample's path: AprilTag's corners to estimateSquareTagPose
            std::vector<cv::Point2d> raw;
            for (int i = 0; i < 4; i++)
                raw.push_back(tag.corners[i] + cv::Point2d(0.5, 0.5));
            cv::poly4::SquareTagPose pose;
            ASSERT_TRUE(cv::poly4::estimateSquareTagPose(raw, size, camera.matrix, camera.distortion, pose));
            EXPECT_LT(rotationAngleDeg(pose.rvec, tag.rvec) * CV_PI / 180, 1e-9) << trial;
            EXPECT_LT(cv::norm(pose.tvec - tag.tvec) / cv::norm(tag.tvec), 1e-9) << trial;
            EXPECT_LT(pose.rms, 1e-9);
            for (int i = 0; i < 4; i++)
                EXPECT_LT(cv::norm(corners[i] - tag.corners[i]), 1e-12);  // the sample's shift of its corners
        }
}

TEST(Poly4_AprilTagSample, apriltags_estimate_tag_pose_agrees_on_the_frame)
{
    cv::RNG rng(5);
    const double size = 0.16;
    const Camera camera = testCamera(false);
    apriltag_detection detection = {};
    for (int trial = 0; trial < 50; trial++)
    {
        const ExactTag tag = exactTag(rng, camera, size, 1.0);
        TagDetection d;
        d.corners = tag.corners;
        const std::vector<MethodPose> poses = estimateWithAllMethods(cv::Mat(), &detection, d, size, "tag36h11", camera);
        const size_t april = std::find(comparedMethods().begin(), comparedMethods().end(), "AprilTag") - comparedMethods().begin();
        ASSERT_LT(april, poses.size());
        ASSERT_TRUE(poses[april].ok);
        // orthogonal iteration stops short of machine precision: a frame mix-up would be degrees off
        EXPECT_LT(rotationAngleDeg(poses[april].rvec, tag.rvec), 0.05) << trial;
        EXPECT_LT(cv::norm(poses[april].tvec - tag.tvec) / cv::norm(tag.tvec), 1e-3) << trial;
    }
}

}  // namespace
