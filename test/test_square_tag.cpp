// refineSquareTagPose: a rendered tag's pose from a perturbed start, its errors and its refusals;
// estimateSquareTagPose: the detectors' conventions, the pick, the border, the errors.
#include "test_precomp.hpp"

#include <opencv2/imgproc.hpp>

#include "rendered_tags.hpp"

namespace opencv_test { namespace {

using poly4_data::renderTag;

double angleDeg(const Vec3d& a, const Vec3d& b)
{
    Matx33d Ra, Rb;
    Rodrigues(a, Ra);
    Rodrigues(b, Rb);
    Vec3d d;
    Rodrigues(Ra.t() * Rb, d);
    return cv::norm(d) * 180 / CV_PI;
}

TEST(Poly4_SquareTag, refines_a_rendered_tag_from_a_perturbed_pose)
{
    RNG rng(20261218);
    const Matx33d K(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    const double size = 0.16;
    int refined = 0;
    for (int trial = 0; trial < 20; trial++)
    {
        const Vec3d rvec(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-3.0, 3.0));
        const Vec3d tvec(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(0.5, 0.9));
        const Mat image = renderTag(size, K, rvec, tvec, rng, 2.0);
        // a start 0.5 degrees and 0.5 % off, about what the corners give
        Vec3d r = rvec + Vec3d(0.005, -0.006, 0.004), t = tvec * 1.005;
        ASSERT_TRUE(poly4::refineSquareTagPose(image, size, 8, K, noArray(), r, t)) << "trial " << trial;
        refined++;
        EXPECT_LT(angleDeg(r, rvec), 0.1) << "trial " << trial;
        EXPECT_LT(cv::norm(t - tvec) / cv::norm(tvec), 5e-4) << "trial " << trial;
    }
    EXPECT_EQ(refined, 20);
}

TEST(Poly4_SquareTag, keeps_the_callers_layout_and_depth)
{
    RNG rng(7);
    const Matx33d K(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    const Vec3d rvec(0.3, -0.2, 0.5), tvec(0.02, -0.01, 0.7);
    const Mat image = renderTag(0.16, K, rvec, tvec, rng, 1.0);
    Mat r(1, 3, CV_32F), t(1, 3, CV_32F);
    Mat(Vec3d(rvec + Vec3d(0.004, 0, 0))).reshape(1, 1).convertTo(r, CV_32F);
    Mat(Vec3d(tvec)).reshape(1, 1).convertTo(t, CV_32F);
    const float* rData = r.ptr<float>();
    ASSERT_TRUE(poly4::refineSquareTagPose(image, 0.16, 8, K, noArray(), r, t));
    EXPECT_EQ(r.ptr<float>(), rData);
    EXPECT_EQ(r.type(), CV_32F);
    EXPECT_EQ(r.size(), Size(3, 1));
    EXPECT_LT(angleDeg(Vec3d(r.at<float>(0), r.at<float>(1), r.at<float>(2)), rvec), 0.1);
}

TEST(Poly4_SquareTag, returns_false_and_keeps_the_pose_without_a_border_in_view)
{
    RNG rng(3);
    const Matx33d K(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    const Mat image = renderTag(0.16, K, Vec3d(0.1, 0.2, 0.3), Vec3d(0, 0, 0.8), rng, 1.0);
    // the pose puts the tag outside the image, then behind the camera, then 2 px wide
    for (const Vec3d& start : {Vec3d(5, 0, 1), Vec3d(0, 0, -1), Vec3d(0, 0, 50)})
    {
        Vec3d r(0.1, 0.2, 0.3), t = start;
        EXPECT_FALSE(poly4::refineSquareTagPose(image, 0.16, 8, K, noArray(), r, t)) << start;
        EXPECT_EQ(r, Vec3d(0.1, 0.2, 0.3));
        EXPECT_EQ(t, start);
    }
    // a blank image: no step anywhere
    Vec3d r(0.1, 0.2, 0.3), t(0, 0, 0.8);
    EXPECT_FALSE(poly4::refineSquareTagPose(Mat(480, 640, CV_8U, Scalar(128)), 0.16, 8, K, noArray(), r, t));
    EXPECT_EQ(t, Vec3d(0, 0, 0.8));
}

TEST(Poly4_SquareTag, bad_input_names_what_is_wrong)
{
    const Matx33d K(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    const Mat gray(480, 640, CV_8U, Scalar(128));
    Vec3d r(0.1, 0.2, 0.3), t(0, 0, 0.8);
    const auto refine = [&](InputArray image, double size, int cells, InputArray cam, InputArray dist, InputOutputArray rv,
                            InputOutputArray tv) { poly4::refineSquareTagPose(image, size, cells, cam, dist, rv, tv); };
    expectCvError([&] { refine(Mat(), 0.16, 8, K, noArray(), r, t); }, "image must be");
    expectCvError([&] { refine(Mat(480, 640, CV_32F), 0.16, 8, K, noArray(), r, t); }, "8-bit grayscale");
    expectCvError([&] { refine(Mat(480, 640, CV_8UC3), 0.16, 8, K, noArray(), r, t); }, "8-bit grayscale");
    expectCvError([&] { refine(gray, -0.16, 8, K, noArray(), r, t); }, "tagSize");
    expectCvError([&] { refine(gray, NAN, 8, K, noArray(), r, t); }, "tagSize");
    expectCvError([&] { refine(gray, 0.16, 2, K, noArray(), r, t); }, "borderCells");
    expectCvError([&] { refine(gray, 0.16, 8, Matx22d(), noArray(), r, t); }, "cameraMatrix");
    expectCvError([&] { refine(gray, 0.16, 8, K, Matx13d(), r, t); }, "distCoeffs");
    Vec3d bad(NAN, 0, 0);
    expectCvError([&] { refine(gray, 0.16, 8, K, noArray(), bad, t); }, "rvec");
    Mat two(2, 1, CV_64F, Scalar(0));
    expectCvError([&] { refine(gray, 0.16, 8, K, noArray(), r, two); }, "tvec");
}

// The corners of a tag at (rvec, tvec), exactly, as `detector` reports them
std::vector<Point2d> detectorCorners(int detector, double size, const Matx33d& K, InputArray dist, const Vec3d& rvec,
                                     const Vec3d& tvec)
{
    const double h = size / 2;
    const std::vector<Point3d> square = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    std::vector<Point2d> corners;
    projectPoints(square, rvec, tvec, K, dist, corners);
    if (detector == poly4::TAG_DETECTOR_APRILTAG)
        for (Point2d& c : corners)
            c += Point2d(0.5, 0.5);  // AprilTag 3's pixel convention
    return corners;
}

TEST(Poly4_SquareTagPose, exact_corners_of_either_detector_give_the_true_pose)
{
    RNG rng(1217);
    const Matx33d K(600, 0, 322.5, 0, 600, 236.5, 0, 0, 1);
    const Matx<double, 1, 5> dist(-0.12, 0.035, 0.001, -0.0005, 0);
    for (const int detector : {poly4::TAG_DETECTOR_APRILTAG, poly4::TAG_DETECTOR_ARUCO})
        for (int trial = 0; trial < 100; trial++)
        {
            const Vec3d rvec(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-3.0, 3.0));
            const Vec3d tvec(rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), rng.uniform(0.4, 2.5));
            const std::vector<Point2d> corners = detectorCorners(detector, 0.16, K, dist, rvec, tvec);
            poly4::SquareTagPose pose;
            ASSERT_TRUE(poly4::estimateSquareTagPose(corners, 0.16, K, dist, pose, noArray(), detector,
                                                     detector == poly4::TAG_DETECTOR_ARUCO ? "DICT_6X6_250" : "tag36h11"))
                << trial;
            EXPECT_LT(angleDeg(pose.rvec, rvec), 1e-7) << trial;
            EXPECT_LT(cv::norm(pose.tvec - tvec) / cv::norm(tvec), 1e-9) << trial;
            EXPECT_LT(pose.rms, 1e-9);
            EXPECT_FALSE(pose.refinedOnBorder);
            ASSERT_GE(pose.picked, 0);
            EXPECT_EQ(pose.rvec, pose.solutionRvecs[pose.picked]);
            EXPECT_TRUE(std::is_sorted(pose.solutionErrors.begin(), pose.solutionErrors.end()));
        }
}

TEST(Poly4_SquareTagPose, a_previous_rotation_picks_the_closest_plausible_solution)
{
    // near fronto-parallel tags with noisy corners: two planar solutions of similar error
    RNG rng(31);
    const Matx33d K(600, 0, 320, 0, 600, 240, 0, 0, 1);
    int ambiguous = 0;
    for (int trial = 0; trial < 200 && ambiguous < 10; trial++)
    {
        const Vec3d rvec(rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(-3.0, 3.0));
        std::vector<Point2d> corners =
            detectorCorners(poly4::TAG_DETECTOR_ARUCO, 0.1, K, noArray(), rvec, Vec3d(0, 0, rng.uniform(1.5, 3.0)));
        for (Point2d& c : corners)
            c += Point2d(rng.gaussian(0.3), rng.gaussian(0.3));
        poly4::SquareTagPose pose, withPrevious;
        ASSERT_TRUE(poly4::estimateSquareTagPose(corners, 0.1, K, noArray(), pose, noArray(), poly4::TAG_DETECTOR_ARUCO,
                                                 "DICT_4X4_50"));
        EXPECT_EQ(pose.picked, 0);  // without a previous pose: the lower error
        if (pose.solutionRvecs.size() < 2)
            continue;
        const Vec3d second = pose.solutionRvecs[1];
        ASSERT_TRUE(poly4::estimateSquareTagPose(corners, 0.1, K, noArray(), withPrevious, noArray(),
                                                 poly4::TAG_DETECTOR_ARUCO, "DICT_4X4_50", second));
        const bool plausible = pose.solutionErrors[1] <= 2 * pose.solutionErrors[0];
        EXPECT_EQ(withPrevious.picked, plausible ? 1 : 0) << trial;
        EXPECT_EQ(withPrevious.rvec, pose.solutionRvecs[withPrevious.picked]);
        ambiguous += plausible;
    }
    EXPECT_GE(ambiguous, 5);
}

TEST(Poly4_SquareTagPose, the_image_refines_the_pose_of_noisy_corners)
{
    RNG rng(20261224);
    const Matx33d K(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    double cornerRot = 0, borderRot = 0;
    int refined = 0;
    for (int trial = 0; trial < 20; trial++)
    {
        const Vec3d rvec(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-3.0, 3.0));
        const Vec3d tvec(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(0.5, 0.9));
        const Mat image = renderTag(0.16, K, rvec, tvec, rng, 2.0);
        std::vector<Point2d> corners = detectorCorners(poly4::TAG_DETECTOR_APRILTAG, 0.16, K, noArray(), rvec, tvec);
        for (Point2d& c : corners)
            c += Point2d(rng.gaussian(0.4), rng.gaussian(0.4));  // a detector's corner error
        poly4::SquareTagPose fromCorners, fromBorder;
        ASSERT_TRUE(poly4::estimateSquareTagPose(corners, 0.16, K, noArray(), fromCorners));
        ASSERT_TRUE(poly4::estimateSquareTagPose(corners, 0.16, K, noArray(), fromBorder, image));
        refined += fromBorder.refinedOnBorder;
        cornerRot += angleDeg(fromCorners.rvec, rvec);
        borderRot += angleDeg(fromBorder.rvec, rvec);
        // (from up to 2 degrees off: within a fifth of a degree)
        EXPECT_LT(angleDeg(fromBorder.rvec, rvec), 0.2) << trial << " from " << angleDeg(fromCorners.rvec, rvec);
    }
    EXPECT_EQ(refined, 20);
    EXPECT_LT(borderRot, 0.5 * cornerRot) << borderRot << " " << cornerRot;
    // a reversed-border family is not refined
    const Vec3d rvec(0.2, 0.1, 0.3), tvec(0, 0, 0.7);
    const Mat image = renderTag(0.16, K, rvec, tvec, rng, 1.0);
    poly4::SquareTagPose pose;
    ASSERT_TRUE(poly4::estimateSquareTagPose(detectorCorners(poly4::TAG_DETECTOR_APRILTAG, 0.16, K, noArray(), rvec, tvec),
                                             0.16, K, noArray(), pose, image, poly4::TAG_DETECTOR_APRILTAG,
                                             "tagStandard41h12"));
    EXPECT_FALSE(pose.refinedOnBorder);
}

TEST(Poly4_SquareTagPose, bad_input_names_what_is_wrong)
{
    const Matx33d K(600, 0, 319.5, 0, 600, 239.5, 0, 0, 1);
    const std::vector<Point2d> corners = detectorCorners(poly4::TAG_DETECTOR_ARUCO, 0.16, K, noArray(), Vec3d(0.1, 0, 0),
                                                         Vec3d(0, 0, 1));
    poly4::SquareTagPose pose;
    const auto estimate = [&](InputArray c, double size, InputArray image, int detector, const String& family,
                              InputArray previous) {
        poly4::estimateSquareTagPose(c, size, K, noArray(), pose, image, detector, family, previous);
    };
    const int april = poly4::TAG_DETECTOR_APRILTAG;
    expectCvError([&] { estimate(std::vector<Point2d>(corners.begin(), corners.begin() + 3), 0.16, noArray(), april,
                                 "tag36h11", noArray()); }, "corners must hold the tag's 4 corners");
    expectCvError([&] { estimate(corners, 0, noArray(), april, "tag36h11", noArray()); }, "tagSize");
    expectCvError([&] { estimate(corners, 0.16, noArray(), 7, "tag36h11", noArray()); }, "detector must be");
    expectCvError([&] { estimate(corners, 0.16, noArray(), april, "DICT_4X4_50", noArray()); }, "unknown AprilTag family");
    expectCvError([&] { estimate(corners, 0.16, noArray(), poly4::TAG_DETECTOR_ARUCO, "DICT_4X4_51", noArray()); },
                  "unknown ArUco family");
    expectCvError([&] { estimate(corners, 0.16, Mat(480, 640, CV_8UC3), april, "tag36h11", noArray()); }, "image must");
    expectCvError([&] { estimate(corners, 0.16, noArray(), april, "tag36h11", Vec2d(0, 0)); }, "previousRvec");
    std::vector<Point2d> nan = corners;
    nan[2].x = NAN;
    expectCvError([&] { estimate(nan, 0.16, noArray(), april, "tag36h11", noArray()); }, "corners contains NaN");
}

}}  // namespace opencv_test
