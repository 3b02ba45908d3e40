// The Gao-Tang formula (gao_tang.hpp) and SOLVEPNP_GAO_TANG: the parameters against system (2), the
// paper's first experiment, the generated subresultant against its pivoted evaluation, the failure
// on the five-solution configuration of Table 1, and the solvePnP family with the flag.
#include "test_precomp.hpp"
#include "p4p_configurations.hpp"

namespace opencv_test { namespace {

namespace gt = cv::poly4::gao_tang;

// the paper's experiments: four points in the 60 x 60 x 60 cube centred at (0, 0, 50), camera at the
// origin (K = I), the camera frame as the object frame
void paperTuple(RNG& rng, Vec3d P[4], Vec3d rays[4], double distances[4])
{
    for (int i = 0; i < 4; i++)
    {
        P[i] = Vec3d(rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0), rng.uniform(20.0, 80.0));
        distances[i] = std::sqrt(P[i].dot(P[i]));
        rays[i] = P[i] / P[i][2];
    }
}

double maxAbs(const double* v, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++)
        m = std::max(m, std::abs(v[i]));
    return m;
}

TEST(Poly4_GaoTang, parameters_satisfy_system_2_at_the_true_ratios)
{
    // checks the typo corrections: s = 2cos(APD), t = 2cos(CPD), a..e over |AC|^2
    RNG rng(11);
    for (int trial = 0; trial < 200; trial++)
    {
        Vec3d P[4], rays[4];
        double D[4];
        paperTuple(rng, P, rays, D);
        gt::Parameters g;
        ASSERT_TRUE(gt::computeParameters(P, rays, g));
        const double truth[4] = {D[0] / D[2], D[1] / D[2], D[3] / D[2], (P[0] - P[2]).dot(P[0] - P[2]) / (D[2] * D[2])};
        double res[6];
        gt::systemResiduals(g, truth, res);
        EXPECT_LT(maxAbs(res, 6), 1e-12) << trial;
        EXPECT_LT(gt::systemResidual(g, truth), 1e-12) << trial;
    }
}

// Experiment 1 of §3.2: 1000 random parameter sets, the largest residual of (2) at the formula's
// solution (the paper: 1e-10, with Maple)
TEST(Poly4_GaoTang, experiment_1_residual_of_system_2)
{
    RNG rng(1);
    double worst = 0, worstDistance = 0;
    int solved = 0;
    vector<double> residuals;
    for (int trial = 0; trial < 1000; trial++)
    {
        Vec3d P[4], rays[4];
        double D[4], v[4];
        paperTuple(rng, P, rays, D);
        gt::Parameters g;
        ASSERT_TRUE(gt::computeParameters(P, rays, g));
        if (!gt::solveRatios(g, v))
            continue;
        solved++;
        double res[6];
        gt::systemResiduals(g, v, res);
        worst = std::max(worst, maxAbs(res, 6));
        residuals.push_back(maxAbs(res, 6));
        double dist[4];
        ASSERT_TRUE(gt::solveDistances(P, rays, dist));
        for (int i = 0; i < 4; i++)
            worstDistance = std::max(worstDistance, std::abs(dist[i] - D[i]) / D[i]);
    }
    std::sort(residuals.begin(), residuals.end());
    std::cout << "solved " << solved << " of 1000; residual of (2): median " << residuals[residuals.size() / 2]
              << ", 99th percentile " << residuals[residuals.size() * 99 / 100] << ", largest " << worst
              << "; largest relative distance error " << worstDistance << std::endl;
    EXPECT_EQ(solved, 1000);
    // the paper's 1e-10 at the median (measured: 1.2e-13) but not everywhere: the sets near those where
    // the solution is not unique (f2 and f4 with a second nearly common root) lose digits in any
    // evaluation of f5 (measured: 4.9e-9 at the 99th percentile, 2.1e-6 the largest)
    EXPECT_LT(residuals[residuals.size() / 2], 1e-10);
    EXPECT_LT(residuals[residuals.size() * 99 / 100], 1e-8);
    EXPECT_LT(worst, 1e-5);
    EXPECT_LT(worstDistance, 1e-5);
}

// The generated expansion of i5, u5 is the determinant the pivoted elimination evaluates: on random
// coefficients (well conditioned, no common root) both give the same root of f5.
TEST(Poly4_GaoTang, generated_subresultant_is_the_pivoted_determinant)
{
    RNG rng(5);
    int agree = 0, compared = 0;
    for (int trial = 0; trial < 2000; trial++)
    {
        gt::Parameters g;
        g.a = rng.uniform(0.2, 3.0);
        g.b = rng.uniform(0.2, 3.0);
        g.c = rng.uniform(0.2, 3.0);
        g.d = rng.uniform(0.2, 3.0);
        g.e = rng.uniform(0.2, 3.0);
        g.p = rng.uniform(-1.9, 1.9);
        g.q = rng.uniform(-1.9, 1.9);
        g.r = rng.uniform(-1.9, 1.9);
        g.s = rng.uniform(-1.9, 1.9);
        g.t = rng.uniform(-1.9, 1.9);
        g.u = rng.uniform(-1.9, 1.9);
        g.AC2 = 1;
        double vp[4], ve[4];
        const bool okP = gt::solveRatios(g, vp, gt::SUBRESULTANT_PIVOTED);
        const bool okE = gt::solveRatios(g, ve, gt::SUBRESULTANT_EXPANDED);
        if (!okP || !okE)
            continue;
        compared++;
        agree += std::abs(vp[0] - ve[0]) <= 1e-8 * std::abs(vp[0]) ? 1 : 0;
    }
    std::cout << compared << " compared, " << agree << " agree to 1e-8" << std::endl;
    EXPECT_GE(compared, 200);
    EXPECT_GE(agree, 0.99 * compared);
}

TEST(Poly4_GaoTang, expanded_formula_loses_digits_where_the_pivoted_keeps_them)
{
    // the reason the solver uses the pivoted evaluation: on the paper's data the expansion's
    // monomials cancel
    RNG rng(1);
    int pivotedWorse = 0, expandedOff = 0;
    for (int trial = 0; trial < 1000; trial++)
    {
        Vec3d P[4], rays[4];
        double D[4], dp[4], de[4];
        paperTuple(rng, P, rays, D);
        const bool okP = gt::solveDistances(P, rays, dp, gt::SUBRESULTANT_PIVOTED);
        const bool okE = gt::solveDistances(P, rays, de, gt::SUBRESULTANT_EXPANDED);
        const double errP = okP ? std::abs(dp[0] - D[0]) / D[0] : 1.0;
        const double errE = okE ? std::abs(de[0] - D[0]) / D[0] : 1.0;
        pivotedWorse += errP > std::max(errE, 1e-9) ? 1 : 0;
        expandedOff += errE > 1e-6 ? 1 : 0;
    }
    std::cout << "expanded off by more than 1e-6: " << expandedOff << " of 1000; pivoted worse: " << pivotedWorse
              << std::endl;
    EXPECT_LE(pivotedWorse, 2);
    EXPECT_GT(expandedOff, 10);
}

TEST(Poly4_GaoTang, fails_on_table_1_for_every_choice_of_C)
{
    const p4p_configurations::Table1 t1 = p4p_configurations::table1();
    for (int shift = 0; shift < 4; shift++)
    {
        Vec3d P[4], rays[4];
        for (int i = 0; i < 4; i++)
        {
            P[i] = t1.objectPoints[(i + shift) % 4];
            rays[i] = t1.rays[(i + shift) % 4];
        }
        double dist[4];
        EXPECT_FALSE(gt::solveDistances(P, rays, dist)) << "C = point " << (2 + shift) % 4;
    }
}

TEST(Poly4_GaoTang, solvePnP_on_table_1_is_false_or_an_exact_pose)
{
    const p4p_configurations::Table1 t1 = p4p_configurations::table1();
    Mat rvec, tvec;
    const bool found = poly4::solvePnP(t1.object(), t1.image(), Matx33d::eye(), noArray(), rvec, tvec, false,
                                       poly4::SOLVEPNP_GAO_TANG);
    if (found)
    {
        vector<Point2d> projected;
        projectPoints(t1.object(), rvec, tvec, Matx33d::eye(), noArray(), projected);
        EXPECT_LT(cv::norm(projected, t1.image(), NORM_L2) / 2, 1e-9);
    }
    std::cout << (found ? "an exact pose" : "false") << std::endl;
}

TEST(Poly4_GaoTang, computation_fails_for_degenerate_tuples)
{
    Vec3d P[4] = {Vec3d(0, 0, 0), Vec3d(1, 0, 0), Vec3d(0, 0, 0), Vec3d(0, 1, 1)};  // A = C
    Vec3d rays[4] = {Vec3d(0, 0, 1), Vec3d(0.1, 0, 1), Vec3d(0, 0.1, 1), Vec3d(0.1, 0.1, 1)};
    double dist[4];
    EXPECT_FALSE(gt::solveDistances(P, rays, dist));
    P[2] = Vec3d(0, 1, 0);
    rays[1] = Vec3d(0, 0, 0);  // a zero ray
    EXPECT_FALSE(gt::solveDistances(P, rays, dist));
    EXPECT_ANY_THROW({
        gt::Parameters g{};
        double v[4];
        gt::solveRatios(g, v, 7);
    });
}

// solvePnP with the flag, exact data: the formula, then the refinement; non-planar and planar objects
typedef testing::TestWithParam<bool> Poly4_GaoTang_Exact;

TEST_P(Poly4_GaoTang_Exact, solvePnP_recovers_exact_poses)
{
    const bool planar = GetParam();
    RNG rng(3);
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    for (int n : {4, 5, 8, 20})
        for (int trial = 0; trial < 100; trial++)
        {
            vector<Point3d> object(n);
            for (Point3d& p : object)
                p = Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), planar ? 0.0 : rng.uniform(-1.0, 1.0));
            // every point in front: depth 4..8 for points within sqrt(3) of the origin
            // (one draw per declarator: in this order)
            const double r0 = rng.uniform(-2.0, 2.0), r1 = rng.uniform(-2.0, 2.0), r2 = rng.uniform(-2.0, 2.0);
            const double t0 = rng.uniform(-1.0, 1.0), t1 = rng.uniform(-1.0, 1.0), t2 = rng.uniform(4.0, 8.0);
            Mat rvecTrue = Mat(Vec3d(r0, r1, r2)), tvecTrue = Mat(Vec3d(t0, t1, t2));
            vector<Point2d> image;
            projectPoints(object, rvecTrue, tvecTrue, K, noArray(), image);
            Mat rvec, tvec;
            EXPECT_TRUE(poly4::solvePnP(object, image, K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_GAO_TANG))
                << n << " " << trial;
            Matx33d R, Rtrue;
            Rodrigues(rvec, R);
            Rodrigues(rvecTrue, Rtrue);
            EXPECT_LT(cv::norm(R - Rtrue), 1e-8) << n << " " << trial;
            EXPECT_LT(cv::norm(tvec, tvecTrue), 1e-8 * cv::norm(tvecTrue)) << n << " " << trial;
        }
}

INSTANTIATE_TEST_CASE_P(Poly4, Poly4_GaoTang_Exact, testing::Values(false, true));

TEST(Poly4_GaoTang, ransac_with_the_flag_and_with_params)
{
    RNG rng(8);
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    const int n = 300;
    vector<Point3d> object(n);
    for (Point3d& p : object)
        p = Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const Vec3d rvecTrue(0.3, -0.2, 0.5), tvecTrue(0.1, 0.2, 6.0);
    vector<Point2d> image;
    projectPoints(object, rvecTrue, tvecTrue, K, noArray(), image);
    for (int i = 0; i < n; i++)
        if (i % 2)
            image[i] = Point2d(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));  // 50% outliers
        else
            image[i] += Point2d(rng.gaussian(0.5), rng.gaussian(0.5));
    Vec3d rvec, tvec;
    vector<int> inliers;
    ASSERT_TRUE(poly4::solvePnPRansac(object, image, K, noArray(), rvec, tvec, false, 10000, 3.0f, 0.999, inliers,
                                      poly4::SOLVEPNP_GAO_TANG));
    EXPECT_LT(cv::norm(rvec - rvecTrue), 0.01);
    EXPECT_GE(inliers.size(), 0.9 * n / 2);
    poly4::RansacParams params;
    params.solver = poly4::SOLVEPNP_GAO_TANG;
    params.threshold = 3;
    poly4::RansacStats stats;
    ASSERT_TRUE(poly4::solvePnPRansac(object, image, K, noArray(), rvec, tvec, inliers, params, &stats));
    EXPECT_GT(stats.seedsDrawn, 0);
    EXPECT_LT(cv::norm(rvec - rvecTrue), 0.01);
    params.solver = cv::SOLVEPNP_AP3P;
    expectCvError([&] { poly4::solvePnPRansac(object, image, K, noArray(), rvec, tvec, inliers, params); },
                  "solver must be SOLVEPNP_POLY4, SOLVEPNP_GAO_TANG or SOLVEPNP_P3P_E3Q3");
}

TEST(Poly4_GaoTang, bad_input_raises_as_for_poly4)
{
    const vector<Point3d> object = {Point3d(0, 0, 0), Point3d(1, 0, 0), Point3d(0, 1, 0), Point3d(0, 0, 1)};
    const vector<Point2d> image = {Point2d(1, 1), Point2d(2, 1), Point2d(1, 2)};
    Mat rvec, tvec;
    for (int flag : {int(poly4::SOLVEPNP_POLY4), int(poly4::SOLVEPNP_GAO_TANG)})
    {
        expectCvError([&] { poly4::solvePnP(object, image, Matx33d::eye(), noArray(), rvec, tvec, false, flag); },
                      "poly4::solvePnP");
        vector<Mat> rvecs, tvecs;
        expectCvError([&] {
            poly4::solvePnPGeneric(object, image, Matx33d::eye(), noArray(), rvecs, tvecs, false, flag);
        }, "poly4::solvePnPGeneric");
    }
}

}}  // namespace opencv_test
