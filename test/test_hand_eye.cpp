// Hand-eye calibration with known translation on E3Q3 (e3q3::handEyeKnownTranslation): the true X
// among the solutions of two motions, rotations by pi, degenerate motions.
#include "test_precomp.hpp"
#include "p4pf_scenes.hpp"
#include "opencv2/poly4/e3q3.hpp"

namespace opencv_test { namespace {

using poly4_data::HandEyeScene;
using poly4_data::randomHandEyeScene;

double handEyeError(const Matx33d& R, const Vec3d& t, const HandEyeScene& s)
{
    return std::max(cv::norm(R - s.RX, NORM_INF), cv::norm(t - s.tX) / cv::norm(s.tX));
}

// the smallest error of the two-motion solutions (infinite for none)
double bestHandEyeError(const HandEyeScene& s, int* count = nullptr)
{
    Matx33d R[poly4::e3q3::kMaxSolutions];
    Vec3d t[poly4::e3q3::kMaxSolutions];
    const int n = poly4::e3q3::handEyeKnownTranslation(s.RA.data(), s.tA.data(), s.tB.data(), R, t);
    if (count)
        *count = n;
    double best = HUGE_VAL;
    for (int i = 0; i < n; i++)
    {
        EXPECT_NEAR(determinant(R[i]), 1, 1e-9);
        EXPECT_LT(cv::norm(R[i] * R[i].t() - Matx33d::eye(), NORM_INF), 1e-9);
        // every solution satisfies both motions' translation equations (119)
        for (int m = 0; m < 2; m++)
            EXPECT_LT(cv::norm(s.RA[m] * t[i] + s.tA[m] - R[i] * s.tB[m] - t[i]), 1e-7);
        best = std::min(best, handEyeError(R[i], t[i], s));
    }
    return best;
}

TEST(Poly4_HandEye, the_true_transformation_is_among_the_solutions_of_two_motions)
{
    RNG rng(11);
    int found = 0;
    const int scenes = 2000;
    for (int k = 0; k < scenes; k++)
        found += bestHandEyeError(randomHandEyeScene(rng)) < 1e-6;
    // issue 32's target: 99.9%
    EXPECT_GE(found, scenes * 999 / 1000);
}

TEST(Poly4_HandEye, rotations_by_pi_and_near_it_are_found)
{
    RNG rng(12);
    const Vec3d axes[] = {Vec3d(1, 0, 0), Vec3d(0, 1, 0), Vec3d(0, 0, 1), Vec3d(1, 1, 0) / std::sqrt(2.0)};
    for (const Vec3d& axis : axes)
        for (double angle : {CV_PI, CV_PI - 1e-6, CV_PI - 1e-3, CV_PI / 2})
        {
            Matx33d RX;
            Rodrigues(axis * angle, RX);
            for (int k = 0; k < 5; k++)
                EXPECT_LT(bestHandEyeError(randomHandEyeScene(rng, 2, &RX)), 1e-6) << angle;
        }
}

TEST(Poly4_HandEye, parallel_axes_and_no_rotation_give_no_solution)
{
    RNG rng(13);
    HandEyeScene s = randomHandEyeScene(rng);
    HandEyeScene same = s;
    same.RA[1] = s.RA[0];  // the same rotation axis twice
    same.tA[1] = s.tA[0] * 0.5;
    int n = -1;
    bestHandEyeError(same, &n);
    EXPECT_EQ(n, 0);
    HandEyeScene still = s;
    still.RA[1] = Matx33d::eye();
    bestHandEyeError(still, &n);
    EXPECT_EQ(n, 0);
    s.tA[0][1] = std::numeric_limits<double>::infinity();
    bestHandEyeError(s, &n);
    EXPECT_EQ(n, 0);
}

}}  // namespace opencv_test

namespace opencv_test { namespace {

using poly4_data::HandEyeScene;
using poly4_data::randomHandEyeScene;

// rotations as cv::calibrateHandEye takes them (OpenCV 5's InputArrayOfArrays has no vector<Matx33d>)
std::vector<Mat> asMats(const std::vector<Matx33d>& rotations)
{
    std::vector<Mat> m;
    for (const Matx33d& R : rotations)
        m.push_back(Mat(R, true));
    return m;
}

TEST(Poly4_HandEye_API, two_motions_as_matrices_or_rodrigues_vectors)
{
    RNG rng(14);
    for (int k = 0; k < 20; k++)
    {
        const HandEyeScene s = randomHandEyeScene(rng);
        std::vector<Mat> RA, rA, tA, tB;
        for (int i = 0; i < 2; i++)
        {
            RA.push_back(Mat(s.RA[i]));
            Vec3d r;
            Rodrigues(s.RA[i], r);
            rA.push_back(Mat(r));
            tA.push_back(Mat(s.tA[i]));
            tB.push_back(Mat(s.tB[i]).t());  // 1x3 as well as 3x1
        }
        for (const auto* rotations : {&RA, &rA})
        {
            std::vector<Mat> RX, tX;
            const int n = poly4::calibrateHandEyeKnownTranslation(*rotations, tA, tB, RX, tX);
            ASSERT_GE(n, 1);
            double best = HUGE_VAL;
            for (int i = 0; i < n; i++)
            {
                ASSERT_EQ(RX[i].size(), Size(3, 3));
                ASSERT_EQ(tX[i].size(), Size(1, 3));
                best = std::min(best, std::max(cv::norm(Matx33d(RX[i]) - s.RX, NORM_INF),
                                               cv::norm(Vec3d(tX[i]) - s.tX) / cv::norm(s.tX)));
            }
            EXPECT_LT(best, 1e-6);
        }
    }
}

TEST(Poly4_HandEye_API, more_motions_give_one_least_squares_solution)
{
    RNG rng(15);
    std::vector<double> errors;
    for (int k = 0; k < 50; k++)
    {
        HandEyeScene s = randomHandEyeScene(rng, 8);
        std::vector<Matx33d> RA;
        std::vector<Vec3d> tA, tB;
        for (int i = 0; i < 8; i++)
        {
            // 1 mm and 0.05 degrees of noise on the camera's motions, 1 mm on the gripper's
            RA.push_back(poly4_data::randomRotation(rng, 0, 0.05 * CV_PI / 180) * s.RA[i]);
            tA.push_back(s.tA[i] + Vec3d(rng.gaussian(1e-3), rng.gaussian(1e-3), rng.gaussian(1e-3)));
            tB.push_back(s.tB[i] + Vec3d(rng.gaussian(1e-3), rng.gaussian(1e-3), rng.gaussian(1e-3)));
        }
        std::vector<Mat> RX;
        std::vector<Vec3d> tX;
        ASSERT_EQ(poly4::calibrateHandEyeKnownTranslation(asMats(RA), tA, tB, RX, tX), 1);
        Vec3d r;
        Rodrigues(Matx33d(RX[0]) * s.RX.t(), r);
        errors.push_back(cv::norm(r) * 180 / CV_PI);
    }
    std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
    // millimetres of noise on motions of decimetres: a rotation within a degree
    EXPECT_LT(errors[errors.size() / 2], 1.0);
}

TEST(Poly4_HandEye_API, nearly_parallel_axes_under_noise_still_give_an_estimate)
{
    // rotation axes 5-10 degrees apart: the true solution has a close neighbour, and noise often turns
    // the two into a complex pair (no exact solution); the least-squares fallback gives an estimate
    RNG rng(17);
    int exact = 0;
    for (int k = 0; k < 200; k++)
    {
        HandEyeScene s = randomHandEyeScene(rng, 2);
        Vec3d a(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
        a = normalize(a);
        const Vec3d b = normalize(a.cross(Vec3d(1, 0, 0)));
        const double apart = rng.uniform(5.0, 10.0) * CV_PI / 180;
        const Vec3d axes[2] = {a, std::cos(apart) * a + std::sin(apart) * b};
        std::vector<Matx33d> RA(2);
        std::vector<Vec3d> tA(2);
        for (int i = 0; i < 2; i++)
        {
            Matx33d RB;
            Rodrigues(axes[i] * rng.uniform(0.5, 1.5), RB);
            RA[i] = s.RX * RB * s.RX.t();
            tA[i] = s.RX * s.tB[i] + s.tX - RA[i] * s.tX + Vec3d(rng.gaussian(1e-3), rng.gaussian(1e-3), rng.gaussian(1e-3));
        }
        std::vector<Mat> RX, tX;
        const int n = poly4::calibrateHandEyeKnownTranslation(asMats(RA), tA, s.tB, RX, tX);
        ASSERT_GE(n, 1);
        double best = HUGE_VAL;
        for (int i = 0; i < n; i++)
        {
            Vec3d r;
            Rodrigues(Matx33d(RX[i]) * s.RX.t(), r);
            best = std::min(best, cv::norm(r) * 180 / CV_PI);
        }
        exact += best < 10;
    }
    // 1 mm of noise with axes this close: most estimates within 10 degrees (measured: 188 of 200)
    EXPECT_GE(exact, 180);
}

TEST(Poly4_HandEye_API, bad_input_is_named)
{
    RNG rng(16);
    const HandEyeScene s = randomHandEyeScene(rng, 3);
    std::vector<Mat> RX;
    std::vector<Vec3d> tX;
    const auto message = [&](std::vector<Matx33d> RA, std::vector<Vec3d> tA, std::vector<Vec3d> tB) {
        try
        {
            poly4::calibrateHandEyeKnownTranslation(asMats(RA), tA, tB, RX, tX);
        }
        catch (const cv::Exception& e)
        {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    const std::vector<Matx33d> one(s.RA.begin(), s.RA.begin() + 1);
    const std::vector<Vec3d> tA1(s.tA.begin(), s.tA.begin() + 1), tB1(s.tB.begin(), s.tB.begin() + 1);
    EXPECT_NE(message(one, tA1, tB1).find("at least 2 motions"), std::string::npos);
    EXPECT_NE(message(s.RA, s.tA, tB1).find("one entry per motion"), std::string::npos);
    std::vector<Matx33d> scaled = s.RA;
    scaled[1] = 2 * scaled[1];
    EXPECT_NE(message(scaled, s.tA, s.tB).find("R_A[1] is not a rotation"), std::string::npos);
    std::vector<Vec3d> nan = s.tB;
    nan[2][0] = NAN;
    EXPECT_NE(message(s.RA, s.tA, nan).find("t_B[2] contains NaN"), std::string::npos);
    // parallel axes: valid, degenerate, no solution
    std::vector<Matx33d> parallel(2, s.RA[0]);
    std::vector<Vec3d> tA2(s.tA.begin(), s.tA.begin() + 2), tB2(s.tB.begin(), s.tB.begin() + 2);
    EXPECT_EQ(message(parallel, tA2, tB2), "no exception");
    EXPECT_EQ(RX.size(), 0u);
}

}}  // namespace opencv_test
