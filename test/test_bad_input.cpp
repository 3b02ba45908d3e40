// Bad input raises cv::Exception with a message naming what is wrong.
#include "test_precomp.hpp"

namespace opencv_test { namespace {

struct Good
{
    vector<Point3d> obj = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    vector<Point2d> img;
    Matx33d K = Matx33d(500, 0, 320, 0, 500, 240, 0, 0, 1);
    Good() { projectPoints(obj, Vec3d(0.1, 0.2, 0.3), Vec3d(0, 0, 5), K, noArray(), img); }
};

bool solve(InputArray obj, InputArray img, InputArray K, InputArray dist)
{
    Mat r, t;
    return poly4::solvePnP(obj, img, K, dist, r, t, false, poly4::SOLVEPNP_POLY4);
}

TEST(Poly4_BadInput, too_few_points)
{
    Good g;
    g.obj.resize(3);
    g.img.resize(3);
    expectCvError([&] { solve(g.obj, g.img, g.K, noArray()); }, "at least 4 point correspondences (got 3)");
}

TEST(Poly4_BadInput, counts_differ)
{
    Good g;
    g.img.pop_back();
    expectCvError([&] { solve(g.obj, g.img, g.K, noArray()); }, "same number of points (got 5 and 4)");
}

TEST(Poly4_BadInput, nan_or_inf)
{
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    {
        Good g;
        g.obj[2].y = nan;
        expectCvError([&] { solve(g.obj, g.img, g.K, noArray()); }, "objectPoints contains NaN or Inf (point 2)");
    }
    {
        Good g;
        g.img[4].x = inf;
        expectCvError([&] { solve(g.obj, g.img, g.K, noArray()); }, "imagePoints contains NaN or Inf (point 4)");
    }
    {
        Good g;
        g.K(0, 2) = nan;
        expectCvError([&] { solve(g.obj, g.img, g.K, noArray()); }, "cameraMatrix contains NaN or Inf");
    }
    {
        Good g;
        expectCvError([&] { solve(g.obj, g.img, g.K, vector<double>{0.1, inf, 0, 0}); }, "distCoeffs contains NaN or Inf");
    }
}

// cv::solvePnP reads an integer camera matrix (Mat_<double> of it): so does poly4::solvePnP, with the result
// of the same matrix in CV_64F
TEST(Poly4_BadInput, integer_camera_matrix_reads_as_cv_solvePnP_reads_it)
{
    Good g;
    Mat Ki;
    Mat(g.K).convertTo(Ki, CV_32S);
    Vec3d r64, t64, r32, t32;
    ASSERT_TRUE(poly4::solvePnP(g.obj, g.img, g.K, noArray(), r64, t64, false, poly4::SOLVEPNP_POLY4));
    ASSERT_TRUE(poly4::solvePnP(g.obj, g.img, Ki, noArray(), r32, t32, false, poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(r64, r32);
    EXPECT_EQ(t64, t32);
    EXPECT_LT(cv::norm(r64 - Vec3d(0.1, 0.2, 0.3)), 1e-9);
}

// ... and so the distortion, and CV_16F ones: the same pose as from the same numbers in CV_64F
TEST(Poly4_BadInput, integer_and_half_float_camera_and_distortion_read_as_cv_solvePnP_reads_them)
{
    Good g;
    for (const int depth : {CV_8U, CV_16S, CV_32S, CV_16F})
    {
        // numbers each depth holds exactly (k3 = 1 bends the image little at these angles)
        const Matx<double, 1, 5> dist64 = depth == CV_16F ? Matx<double, 1, 5>(-0.125, 0.0625, 0, 0, 1)
                                                          : Matx<double, 1, 5>(0, 0, 0, 0, 1);
        Mat K, dist;
        Mat(g.K).convertTo(K, depth == CV_8U ? CV_16S : depth);  // (500 does not fit CV_8U)
        Mat(dist64).convertTo(dist, depth);
        Vec3d r, t, rRef, tRef, rCv, tCv;
        ASSERT_TRUE(poly4::solvePnP(g.obj, g.img, g.K, dist64, rRef, tRef, false, poly4::SOLVEPNP_POLY4)) << depth;
        ASSERT_TRUE(poly4::solvePnP(g.obj, g.img, K, dist, r, t, false, poly4::SOLVEPNP_POLY4)) << depth;
        EXPECT_EQ(r, rRef) << depth;
        EXPECT_EQ(t, tRef) << depth;
        EXPECT_NO_THROW(cv::solvePnP(g.obj, g.img, K, dist, rCv, tCv, false, SOLVEPNP_EPNP)) << depth;
    }
    expectCvError([&] { solve(g.obj, g.img, g.K, Mat(1, 5, CV_64FC2, Scalar(0))); }, "distCoeffs must be");
}

TEST(Poly4_BadInput, invalid_camera_matrix)
{
    Good g;
    expectCvError([&] { solve(g.obj, g.img, Mat::eye(2, 3, CV_64F), noArray()); }, "cameraMatrix must be a 3x3");
    expectCvError([&] { solve(g.obj, g.img, Mat::eye(3, 3, CV_64FC2), noArray()); }, "cameraMatrix must be a 3x3");
    expectCvError([&] { solve(g.obj, g.img, noArray(), noArray()); }, "cameraMatrix is empty");
    Matx33d K = g.K;
    K(0, 0) = 0;
    expectCvError([&] { solve(g.obj, g.img, K, noArray()); }, "fx > 0 and fy > 0");
    K = g.K;
    K(1, 1) = -500;
    expectCvError([&] { solve(g.obj, g.img, K, noArray()); }, "fx > 0 and fy > 0");
}

TEST(Poly4_BadInput, invalid_distortion)
{
    Good g;
    expectCvError([&] { solve(g.obj, g.img, g.K, vector<double>{0.1, 0.2, 0.3}); }, "4, 5, 8, 12 or 14");
    expectCvError([&] { solve(g.obj, g.img, g.K, Mat::zeros(3, 3, CV_64F)); }, "4, 5, 8, 12 or 14");
}

TEST(Poly4_BadInput, wrong_types_and_shapes)
{
    Good g;
    Mat objInt = Mat(g.obj).reshape(1, 5);
    objInt.convertTo(objInt, CV_32S);
    expectCvError([&] { solve(objInt, g.img, g.K, noArray()); }, "objectPoints must be of type CV_32F or CV_64F");
    expectCvError([&] { solve(Mat::zeros(5, 2, CV_64F), g.img, g.K, noArray()); }, "objectPoints must be an Nx3");
    expectCvError([&] { solve(g.obj, Mat::zeros(5, 3, CV_64F), g.K, noArray()); }, "imagePoints must be an Nx2");
    expectCvError([&] { solve(Mat(), g.img, g.K, noArray()); }, "objectPoints is empty");
    expectCvError([&] { solve(g.obj, noArray(), g.K, noArray()); }, "imagePoints is empty");
}

TEST(Poly4_BadInput, extrinsic_guess_missing_or_malformed)
{
    Good g;
    Mat r, t;
    expectCvError([&] { poly4::solvePnP(g.obj, g.img, g.K, noArray(), r, t, true, poly4::SOLVEPNP_POLY4); },
                  "rvec is empty");
    r = Mat::zeros(2, 1, CV_64F);
    t = Mat::zeros(3, 1, CV_64F);
    expectCvError([&] { poly4::solvePnP(g.obj, g.img, g.K, noArray(), r, t, true, poly4::SOLVEPNP_POLY4); },
                  "rvec must be a 3x1 or 1x3");
}

TEST(Poly4_BadInput, refine_arguments)
{
    Good g;
    Mat r = Mat::zeros(3, 1, CV_64F), t = Mat(Vec3d(0, 0, 5));
    expectCvError([&] { poly4::solvePnPRefineCeres(g.obj, g.img, g.K, noArray(), r, t, TermCriteria(), 7); },
                  "loss must be");
    expectCvError([&] {
        poly4::solvePnPRefineCeres(g.obj, g.img, g.K, noArray(), r, t, TermCriteria(TermCriteria::COUNT, 10, 0),
                                   poly4::REFINE_LOSS_HUBER, -1);
    }, "lossScale must be a positive");
    Mat empty;
    expectCvError([&] { poly4::solvePnPRefineCeres(g.obj, g.img, g.K, noArray(), empty, t); }, "rvec is empty");
}

}}  // namespace opencv_test
