// P4Pf on E3Q3 (e3q3::solveP4Pf): the true pose and focal length among the solutions on noise-free
// random and coplanar scenes, invariance to the units, degenerate input.
#include "test_precomp.hpp"
#include "p4pf_scenes.hpp"
#include "opencv2/poly4/e3q3.hpp"

namespace opencv_test { namespace {

using poly4_data::FocalScene;
using poly4_data::focalPoseError;
using poly4_data::randomFocalScene;

// the smallest error of the solutions against the scene (infinite for none)
double bestError(const FocalScene& s, int* count = nullptr)
{
    Matx33d R[poly4::e3q3::kMaxSolutions];
    Vec3d t[poly4::e3q3::kMaxSolutions];
    double f[poly4::e3q3::kMaxSolutions];
    const int n = poly4::e3q3::solveP4Pf(s.X.data(), s.u.data(), R, t, f);
    if (count)
        *count = n;
    double best = HUGE_VAL;
    for (int i = 0; i < n; i++)
    {
        EXPECT_NEAR(determinant(R[i]), 1, 1e-12);
        EXPECT_GT(f[i], 0);
        best = std::min(best, focalPoseError(R[i], t[i], f[i], s));
    }
    return best;
}

TEST(Poly4_P4Pf, the_true_pose_and_focal_length_are_found_on_noise_free_scenes)
{
    RNG rng(4);
    int found = 0, first = 0;
    const int scenes = 2000;
    for (int k = 0; k < scenes; k++)
    {
        const FocalScene s = randomFocalScene(rng);
        Matx33d R[poly4::e3q3::kMaxSolutions];
        Vec3d t[poly4::e3q3::kMaxSolutions];
        double f[poly4::e3q3::kMaxSolutions];
        const int n = poly4::e3q3::solveP4Pf(s.X.data(), s.u.data(), R, t, f);
        double best = HUGE_VAL;
        for (int i = 0; i < n; i++)
            best = std::min(best, focalPoseError(R[i], t[i], f[i], s));
        found += best < 1e-6;
        first += n > 0 && focalPoseError(R[0], t[0], f[0], s) < 1e-6;
    }
    // issue 32's target: 99.9%; the first solution is the true one whenever it is found
    EXPECT_GE(found, scenes * 999 / 1000);
    EXPECT_EQ(first, found);
}

TEST(Poly4_P4Pf, coplanar_points_are_solved_through_their_homography)
{
    RNG rng(5);
    int found = 0;
    const int scenes = 500;
    for (int k = 0; k < scenes; k++)
    {
        int n = 0;
        found += bestError(randomFocalScene(rng, 4, 0, true), &n) < 1e-6;
        EXPECT_LE(n, 1);
    }
    EXPECT_GE(found, scenes * 99 / 100);
}

TEST(Poly4_P4Pf, the_units_of_the_object_and_the_image_do_not_matter)
{
    RNG rng(6);
    for (int k = 0; k < 50; k++)
    {
        FocalScene s = randomFocalScene(rng);
        ASSERT_LT(bestError(s), 1e-6);
        // the object in millimetres and moved far from its origin: the same pose and focal length
        for (auto& X : s.X)
            X = 1000 * X + Vec3d(5e4, -2e4, 1e4);
        s.t = 1000 * s.t - s.R * Vec3d(5e4, -2e4, 1e4);
        EXPECT_LT(bestError(s), 1e-6);
    }
}

TEST(Poly4_P4Pf, under_noise_the_first_solution_fits_the_points)
{
    RNG rng(7);
    std::vector<double> focalErrors, rms;
    const int scenes = 1000;
    for (int k = 0; k < scenes; k++)
    {
        const FocalScene s = randomFocalScene(rng, 4, 0.5);
        Matx33d R[poly4::e3q3::kMaxSolutions];
        Vec3d t[poly4::e3q3::kMaxSolutions];
        double f[poly4::e3q3::kMaxSolutions];
        if (poly4::e3q3::solveP4Pf(s.X.data(), s.u.data(), R, t, f) == 0)
            continue;
        focalErrors.push_back(std::abs(f[0] - s.f) / s.f);
        double e = 0;
        for (int i = 0; i < 4; i++)
        {
            const Vec3d c = R[0] * s.X[i] + t[0];
            e += cv::norm(Vec2d(f[0] * c[0] / c[2], f[0] * c[1] / c[2]) - s.u[i], NORM_L2SQR);
        }
        rms.push_back(std::sqrt(e / 4));
    }
    // a solution in 99.1% of these scenes (PoseLib's p4pf: 91.7%, its three orthogonality constraints only)
    EXPECT_GE(focalErrors.size(), scenes * 98u / 100);
    const auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    // 7 unknowns fitted to 8 coordinates: the points reproject well within the noise
    EXPECT_LT(median(rms), 0.25);
    // scenes 4-8 sizes away: f trades against depth. Measured 0.040 (PoseLib's p4pf on the same
    // scenes: 0.069, counting a scene without solution as an error of 1)
    EXPECT_LT(median(focalErrors), 0.06);
}

// Two algebraic solutions of a nearly double root polish to one minimum, returned once: no two
// solutions agree in R, t and f to 1e-6 (RNG 78, 1 px: its scene 137 had such a pair).
TEST(Poly4_P4Pf, a_minimum_is_returned_once)
{
    RNG rng(78);
    int pairs = 0, solutions = 0;
    for (int k = 0; k < 400; k++)
    {
        const FocalScene s = randomFocalScene(rng, 4, k % 3 == 0 ? 0.0 : 1.0, k % 7 == 0);
        Matx33d R[poly4::e3q3::kMaxSolutions];
        Vec3d t[poly4::e3q3::kMaxSolutions];
        double f[poly4::e3q3::kMaxSolutions];
        const int n = poly4::e3q3::solveP4Pf(s.X.data(), s.u.data(), R, t, f);
        solutions += n;
        for (int i = 0; i < n; i++)
            for (int j = 0; j < i; j++)
            {
                const double scale = 1 + std::max(cv::norm(t[i]), cv::norm(t[j]));
                const bool same = cv::norm(R[i] - R[j], NORM_INF) <= 1e-6 && cv::norm(t[i] - t[j], NORM_INF) <= 1e-6 * scale &&
                                  std::abs(f[i] - f[j]) <= 1e-6 * std::max(f[i], f[j]);
                pairs += same ? 1 : 0;
                EXPECT_FALSE(same) << "scene " << k << ": solutions " << j << " and " << i << ", f " << f[j] << " and " << f[i];
            }
    }
    EXPECT_EQ(pairs, 0);
    EXPECT_GT(solutions, 400);  // (several solutions per scene: the pairs were there to compare)
}

TEST(Poly4_P4Pf, degenerate_input_gives_no_solution)
{
    RNG rng(8);
    const FocalScene s = randomFocalScene(rng);
    Matx33d R[poly4::e3q3::kMaxSolutions];
    Vec3d t[poly4::e3q3::kMaxSolutions];
    double f[poly4::e3q3::kMaxSolutions];
    Vec3d X[4] = {s.X[0], s.X[1], s.X[2], s.X[3]};
    Vec2d u[4] = {s.u[0], s.u[1], s.u[2], s.u[3]};
    Vec3d same[4] = {X[0], X[0], X[0], X[0]};
    EXPECT_EQ(poly4::e3q3::solveP4Pf(same, u, R, t, f), 0);
    Vec2d centre[4];
    EXPECT_EQ(poly4::e3q3::solveP4Pf(X, centre, R, t, f), 0);
    Vec3d line[4] = {Vec3d(0, 0, 0), Vec3d(1, 1, 1), Vec3d(2, 2, 2), Vec3d(3, 3, 3)};
    EXPECT_EQ(poly4::e3q3::solveP4Pf(line, u, R, t, f), 0);
    u[2][1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(poly4::e3q3::solveP4Pf(X, u, R, t, f), 0);
    // a plane seen head-on: f is not determined
    Vec3d square[4] = {Vec3d(-1, -1, 5), Vec3d(1, -1, 5), Vec3d(1, 1, 5), Vec3d(-1, 1, 5)};
    Vec2d image[4] = {Vec2d(-100, -100), Vec2d(100, -100), Vec2d(100, 100), Vec2d(-100, 100)};
    EXPECT_EQ(poly4::e3q3::solveP4Pf(square, image, R, t, f), 0);
}

}}  // namespace opencv_test

namespace opencv_test { namespace {

using poly4_data::FocalScene;
using poly4_data::focalPoseError;
using poly4_data::randomFocalScene;

// the scene in pixels with a principal point, as the InputArray entries take it
struct PixelScene
{
    FocalScene s;
    std::vector<Point3f> X;
    std::vector<Point2d> x;
    Point2d pp{320.5, 240.25};
};

PixelScene pixelScene(RNG& rng, int n, double noise)
{
    PixelScene p;
    p.s = randomFocalScene(rng, n, 0);
    for (int i = 0; i < n; i++)
    {
        p.X.push_back(Point3f(Vec3f(p.s.X[i])));
        p.s.X[i] = Vec3d(Vec3f(p.s.X[i]));  // the float points are the scene
        const Vec3d c = p.s.R * p.s.X[i] + p.s.t;
        p.s.u[i] = Vec2d(p.s.f * c[0] / c[2] + rng.gaussian(noise), p.s.f * c[1] / c[2] + rng.gaussian(noise));
        p.x.push_back(Point2d(p.s.u[i][0] + p.pp.x, p.s.u[i][1] + p.pp.y));
    }
    return p;
}

double errorOf(const Mat& rvec, const Mat& tvec, double f, const FocalScene& s)
{
    Matx33d R;
    Rodrigues(rvec, R);
    return focalPoseError(R, Vec3d(tvec.reshape(1, 3)), f, s);
}

TEST(Poly4_P4Pf_API, solveP4Pf_takes_solvePnPs_layouts_and_the_principal_point)
{
    RNG rng(9);
    for (int k = 0; k < 20; k++)
    {
        PixelScene p = pixelScene(rng, 4, 0);
        // the object points as float Point3f, the image points as a 1x4 two-channel Mat
        std::vector<Mat> rvecs, tvecs;
        Mat focals;
        const int n = poly4::solveP4Pf(p.X, Mat(p.x).reshape(2, 1), rvecs, tvecs, focals, p.pp);
        ASSERT_GE(n, 1);
        ASSERT_EQ(focals.rows, n);
        EXPECT_EQ(rvecs[0].size(), Size(1, 3));
        EXPECT_EQ(focals.type(), CV_64FC1);
        EXPECT_LT(errorOf(rvecs[0], tvecs[0], focals.at<double>(0), p.s), 1e-6);
    }
}

TEST(Poly4_P4Pf_API, solvePnPf_uses_every_point)
{
    RNG rng(10);
    std::vector<double> minimalErrors, allErrors;
    for (int k = 0; k < 200; k++)
    {
        PixelScene p = pixelScene(rng, 20, 1.0);
        Mat rvec, tvec;
        double f = 0;
        ASSERT_TRUE(poly4::solvePnPf(p.X, p.x, p.pp, rvec, tvec, f));
        allErrors.push_back(std::abs(f - p.s.f) / p.s.f);
        std::vector<Mat> rvecs, tvecs;
        Mat focals;
        std::vector<Point3f> X4(p.X.begin(), p.X.begin() + 4);
        std::vector<Point2d> x4(p.x.begin(), p.x.begin() + 4);
        if (poly4::solveP4Pf(X4, x4, rvecs, tvecs, focals, p.pp) > 0)
            minimalErrors.push_back(std::abs(focals.at<double>(0) - p.s.f) / p.s.f);
    }
    const auto median = [](std::vector<double> v) {
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        return v[v.size() / 2];
    };
    // 20 points at 1 px: the focal length to about a per cent, several times better than from 4
    EXPECT_LT(median(allErrors), 0.02);
    EXPECT_LT(3 * median(allErrors), median(minimalErrors));
    // noise-free: exact
    PixelScene exact = pixelScene(rng, 10, 0);
    Mat rvec, tvec;
    double f = 0;
    ASSERT_TRUE(poly4::solvePnPf(exact.X, exact.x, exact.pp, rvec, tvec, f));
    EXPECT_LT(errorOf(rvec, tvec, f, exact.s), 1e-6);
}

TEST(Poly4_P4Pf_API, solvePnPfRansac_finds_the_inliers)
{
    RNG rng(11);
    for (int k = 0; k < 10; k++)
    {
        PixelScene p = pixelScene(rng, 100, 0.5);
        std::vector<bool> outlier(100, false);
        for (int i = 0; i < 40; i++)  // 40% outliers, 20-200 px off
        {
            const int j = rng.uniform(0, 100);
            outlier[j] = true;
            p.x[j] += Point2d(rng.uniform(20.0, 200.0), rng.uniform(-200.0, -20.0));
        }
        poly4::RansacParams params;
        params.threshold = 3;
        params.maxIterations = 1000;
        Mat rvec, tvec, inliers;
        double f = 0;
        ASSERT_TRUE(poly4::solvePnPfRansac(p.X, p.x, p.pp, rvec, tvec, f, inliers, params));
        EXPECT_LT(std::abs(f - p.s.f) / p.s.f, 0.05);
        EXPECT_EQ(inliers.type(), CV_32SC1);
        int wrong = 0;
        for (int i = 0; i < inliers.rows; i++)
            wrong += outlier[inliers.at<int>(i)];
        EXPECT_EQ(wrong, 0);
        // and every true inlier: 3 px is 6 sigma of the noise
        EXPECT_EQ(inliers.rows, static_cast<int>(std::count(outlier.begin(), outlier.end(), false)));
    }
}

TEST(Poly4_P4Pf_API, bad_input_names_the_argument)
{
    RNG rng(12);
    PixelScene p = pixelScene(rng, 5, 0);
    std::vector<Mat> rvecs, tvecs;
    Mat focals, rvec, tvec, inliers;
    double f = 0;
    EXPECT_THROW(poly4::solveP4Pf(p.X, p.x, rvecs, tvecs, focals, p.pp), cv::Exception);  // 5 points
    std::vector<Point3f> X3(p.X.begin(), p.X.begin() + 3);
    std::vector<Point2d> x3(p.x.begin(), p.x.begin() + 3);
    EXPECT_THROW(poly4::solvePnPf(X3, x3, p.pp, rvec, tvec, f), cv::Exception);
    EXPECT_THROW(poly4::solvePnPf(p.X, x3, p.pp, rvec, tvec, f), cv::Exception);
    EXPECT_THROW(poly4::solvePnPf(p.X, p.x, Point2d(NAN, 0), rvec, tvec, f), cv::Exception);
    std::vector<Point2d> bad = p.x;
    bad[2].y = std::numeric_limits<double>::infinity();
    try
    {
        poly4::solvePnPf(p.X, bad, p.pp, rvec, tvec, f);
        ADD_FAILURE() << "no exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("imagePoints"), std::string::npos) << e.what();
    }
    poly4::RansacParams params;
    params.threshold = -1;
    EXPECT_THROW(poly4::solvePnPfRansac(p.X, p.x, p.pp, rvec, tvec, f, inliers, params), cv::Exception);
}

}}  // namespace opencv_test
