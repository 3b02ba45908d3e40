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
