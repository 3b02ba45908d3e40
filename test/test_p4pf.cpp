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
