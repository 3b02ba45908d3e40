// solvePnPRefineCeres against cv::solvePnPRefineLM, the distortion models, the robust losses.
#include "test_precomp.hpp"
#include "fuzz/pose_layouts.hpp"

namespace opencv_test { namespace {

struct NoisyScene
{
    vector<Point3d> obj;
    vector<Point2d> img;
    Matx33d K = Matx33d(700, 0, 330, 0, 710, 250, 0, 0, 1);
    Vec3d rvec = Vec3d(-0.3, 0.4, 0.2), tvec = Vec3d(0.2, 0.1, 7);
    NoisyScene(int n, const vector<double>& dist, double noise, unsigned seed)
    {
        RNG rng(seed);
        for (int i = 0; i < n; i++)
            obj.push_back(Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
        projectPoints(obj, rvec, tvec, K, dist, img);
        for (Point2d& p : img)
            p += Point2d(rng.gaussian(noise), rng.gaussian(noise));
    }
};

double rmsError(const NoisyScene& s, const vector<double>& dist, InputArray r, InputArray t)
{
    vector<Point2d> proj;
    projectPoints(s.obj, r, t, s.K, dist, proj);
    return cv::norm(proj, s.img, NORM_L2) / std::sqrt(2.0 * s.obj.size());
}

TEST(Poly4_RefineCeres, agrees_with_solvePnPRefineLM)
{
    const vector<vector<double>> models = {
        {}, {-0.1, 0.02, 0.001, -0.001}, {-0.1, 0.02, 0.001, -0.001, 0.01},
        {-0.1, 0.02, 0.001, -0.001, 0.01, 0.01, 0.001, 0.002},
        {-0.1, 0.02, 0.001, -0.001, 0.01, 0.01, 0.001, 0.002, 0.001, 0.0005, -0.001, 0.0002},
        {-0.1, 0.02, 0.001, -0.001, 0.01, 0.01, 0.001, 0.002, 0.001, 0.0005, -0.001, 0.0002, 0.02, -0.01},
    };
    for (int n : {4, 12, 100})
        for (const vector<double>& d : models)
        {
            const NoisyScene s(n, d, 0.7, 100 + n);
            Mat r0 = Mat(Vec3d(-0.25, 0.45, 0.15)), t0 = Mat(Vec3d(0.3, 0.0, 6.5));
            Mat rC = r0.clone(), tC = t0.clone(), rL = r0.clone(), tL = t0.clone();
            const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-12);
            poly4::solvePnPRefineCeres(s.obj, s.img, s.K, d, rC, tC, crit);
            solvePnPRefineLM(s.obj, s.img, s.K, d, rL, tL, crit);
            const std::string what = format("n = %d, %d coefficients", n, int(d.size()));
            // the same least-squares minimum
            EXPECT_LT(cv::norm(rC, rL), 1e-6) << what;
            EXPECT_LT(cv::norm(tC, tL), 1e-6 * cv::norm(tL)) << what;
            EXPECT_LE(rmsError(s, d, rC, tC), rmsError(s, d, rL, tL) + 1e-9) << what;
            EXPECT_LT(rmsError(s, d, rC, tC), rmsError(s, d, r0, t0)) << what;
        }
}

TEST(Poly4_RefineCeres, keeps_the_callers_layout_and_depth)
{
    const NoisyScene s(8, {}, 0.5, 1);
    Mat r = Mat(Matx13f(-0.25f, 0.45f, 0.15f)), t = Mat(Matx13f(0.3f, 0.f, 6.5f));
    const float* rData = r.ptr<float>();
    poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r, t);
    EXPECT_EQ(r.type(), CV_32FC1);
    EXPECT_EQ(r.size(), Size(3, 1));
    EXPECT_EQ(r.ptr<float>(), rData) << "refined in place";
    EXPECT_LT(cv::norm(Vec3d(r.at<float>(0), r.at<float>(1), r.at<float>(2)) - s.rvec), 0.02);
}

TEST(Poly4_RefineCeres, robust_losses_resist_outliers)
{
    NoisyScene s(30, {}, 0.5, 2);
    for (int i = 0; i < 5; i++)  // one point in six moved by 40-80 px
        s.img[6 * i] += Point2d(40 + 8 * i, -60 + 4 * i);
    double errTrivial = 0;
    for (int loss : {poly4::REFINE_LOSS_TRIVIAL, poly4::REFINE_LOSS_HUBER, poly4::REFINE_LOSS_CAUCHY})
    {
        Mat r = Mat(Vec3d(-0.25, 0.45, 0.15)), t = Mat(Vec3d(0.3, 0.0, 6.5));
        poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r, t,
                                   TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-10), loss, 2.0);
        const double err = cv::norm(r, Mat(s.rvec)) + cv::norm(t, Mat(s.tvec)) / cv::norm(s.tvec);
        if (loss == poly4::REFINE_LOSS_TRIVIAL)
            errTrivial = err;
        else
            EXPECT_LT(err, 0.5 * errTrivial) << "loss " << loss;
    }
}

}}  // namespace opencv_test

namespace opencv_test { namespace {

// Each thread keeps its refinement buffers between calls (refine/refine_tiny.impl.hpp): a call's result must not
// depend on the sizes solved before it on the same thread, nor on other threads solving at once
TEST(Poly4_RefineCeres, results_do_not_depend_on_earlier_calls_or_other_threads)
{
    const vector<double> noDist;
    const int sizes[] = {300, 12, 2500, 40};
    vector<NoisyScene> scenes;
    for (int k = 0; k < 4; k++)
        scenes.emplace_back(sizes[k], noDist, 1.0, 40 + k);
    scenes.push_back(scenes[0]);
    auto solveAll = [&](vector<Mat>& out) {
        out.clear();
        for (const NoisyScene& s : scenes)
        {
            Mat r, t;
            ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), r, t, false, poly4::SOLVEPNP_POLY4));
            Mat rt;
            vconcat(r, t, rt);
            out.push_back(rt);
        }
    };
    // scenes 0 and 4 are the same problem, solved before and after other sizes
    vector<Mat> first;
    solveAll(first);
    EXPECT_EQ(cv::norm(first[0], first[4], NORM_INF), 0);
    vector<Mat> perThread[4];
    std::vector<std::thread> threads;
    for (int k = 0; k < 4; k++)
        threads.emplace_back([&, k] { solveAll(perThread[k]); });
    for (std::thread& th : threads)
        th.join();
    for (int k = 0; k < 4; k++)
    {
        ASSERT_EQ(perThread[k].size(), first.size());
        for (size_t i = 0; i < first.size(); i++)
            EXPECT_EQ(cv::norm(first[i], perThread[k][i], NORM_INF), 0) << "thread " << k << ", scene " << i;
    }
}

// The refinement is compiled twice, for the baseline and for AVX2 + FMA (refine_tiny_avx2.cpp);
// forcing the batch path to scalar forces the baseline build. Both must reach the same minimum.
// Measured: up to 1.8e-10 for 4 points (a shallow minimum: the stopping rule ends within it), 4e-13 and
// less from 12 points on.
TEST(Poly4_RefineCeres, baseline_and_avx2_builds_reach_the_same_minimum)
{
    if (!poly4::isP4PBatchPathSupported(poly4::P4P_BATCH_AVX2))
        GTEST_SKIP() << "no AVX2 + FMA on this CPU or build";
    const int saved = poly4::getRequestedP4PBatchPath();
    const vector<double> dist = {-0.1, 0.02, 0.001, -0.001, 0.01};
    const TermCriteria criteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-12);
    double worst = 0;
    for (int n : {4, 7, 12, 100, 1000})
        for (const vector<double>& d : {vector<double>(), dist})
        {
            const NoisyScene s(n, d, 1.0, 70 + n);
            Mat out[2][2];
            for (int build = 0; build < 2; build++)
            {
                poly4::setP4PBatchPath(build == 0 ? poly4::P4P_BATCH_SCALAR : poly4::P4P_BATCH_AUTO);
                Mat r = Mat(s.rvec + Vec3d(0.05, -0.04, 0.03)), t = Mat(s.tvec + Vec3d(0.1, -0.1, 0.3));
                poly4::solvePnPRefineCeres(s.obj, s.img, s.K, d, r, t, criteria);
                out[build][0] = r;
                out[build][1] = t;
            }
            const double dr = cv::norm(out[0][0], out[1][0], NORM_INF), dt = cv::norm(out[0][1], out[1][1], NORM_INF) / cv::norm(s.tvec);
            worst = std::max(worst, std::max(dr, dt));
            EXPECT_LT(dr, 1e-9) << "n = " << n << ", distortion " << d.size();
            EXPECT_LT(dt, 1e-9) << "n = " << n << ", distortion " << d.size();
        }
    poly4::setP4PBatchPath(saved);
    std::cout << "largest difference between the two builds: " << worst << std::endl;
}

// The analytic Jacobian (the functor's scalar loop, and its vectorized loop for undistorted cameras
// with any point count around the lane widths): Levenberg-Marquardt from a start near the minimum of a
// noise-free scene converges quadratically with the right Jacobian, so 4 iterations reach the
// rounding floor (measured: 2.0-2.5 px -> 3e-14 px or less). One entry per point 20% off in the
// vectorized loop left 6e-6 to 1e-4 px.
TEST(Poly4_RefineCeres, jacobian_gives_quadratic_convergence)
{
    const TermCriteria criteria(TermCriteria::COUNT, 4, 0);
    for (int n : {4, 5, 6, 7, 8, 9, 12, 101})
        for (const vector<double>& d : {vector<double>(), vector<double>{-0.1, 0.02, 0.001, -0.001, 0.01}})
        {
            const NoisyScene s(n, d, 0.0, 90 + n);
            Mat r = Mat(s.rvec + Vec3d(0.01, -0.008, 0.006)), t = Mat(s.tvec + Vec3d(0.02, -0.02, 0.05));
            const double before = rmsError(s, d, r, t);
            poly4::solvePnPRefineCeres(s.obj, s.img, s.K, d, r, t, criteria);
            const double after = rmsError(s, d, r, t);
            EXPECT_GT(before, 1.0);
            EXPECT_LT(after, 1e-8) << "n = " << n << ", distortion " << d.size() << ": " << before << " px -> " << after;
        }
}

}}  // namespace opencv_test

namespace opencv_test { namespace {

// Regressions of the hardening issue's probe: a maxCount of INT_MAX (its "+ 1" overflowed and the run
// made no iteration), 1x1 3-channel poses (never written back), an rvec so large that the rotation
// overflows (a NaN rvec came back).
TEST(Poly4_RefineCeres, int_max_iterations_still_refine)
{
    const vector<double> noDist;
    const NoisyScene s(10, noDist, 0.5, 31);
    Mat r = Mat(Vec3d(-0.25, 0.45, 0.15)), t = Mat(Vec3d(0.25, 0.05, 7.3));
    const double before = rmsError(s, noDist, r, t);
    poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r, t,
                               TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, INT_MAX, 1e-12));
    EXPECT_LT(rmsError(s, noDist, r, t), 0.1 * before);
}

TEST(Poly4_RefineCeres, one_by_one_three_channel_poses_are_written_back)
{
    const vector<double> noDist;
    const NoisyScene s(10, noDist, 0.5, 32);
    Mat r(1, 1, CV_64FC3, Scalar(-0.25, 0.45, 0.15)), t(1, 1, CV_64FC3, Scalar(0.25, 0.05, 7.3));
    vector<Point3d> tv = {Point3d(0.25, 0.05, 7.3)};
    Mat r2 = r.clone();
    const double before = rmsError(s, noDist, Vec3d(-0.25, 0.45, 0.15), Vec3d(0.25, 0.05, 7.3));
    poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r, t);
    poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r2, tv);
    const Vec3d rv = r.at<Vec3d>(0), tvec = t.at<Vec3d>(0);
    EXPECT_LT(rmsError(s, noDist, rv, tvec), 0.1 * before);
    EXPECT_LT(cv::norm(Vec3d(tv[0]) - tvec), 1e-9);  // the vector<Point3d> layout too
    EXPECT_LT(cv::norm(r2.at<Vec3d>(0) - rv), 1e-9);
}

// Every pair of the layouts a pose may have (test/fuzz/pose_layouts.hpp: Mat 3x1, 1x3, 1x1 three-channel,
// a non-continuous column, CV_64F or CV_32F, vectors of double / float / one Point3, Vec3d / Vec3f,
// Matx31d) gives what 3x1 CV_64F gives from the values they hold: the same doubles, or their float
// rounding. Among the problems: the held-out fuzz run's configuration (4 points, 14 distortion
// coefficients, COUNT 300, an rvec of floats and a 1x1 CV_64FC3 tvec), whose refinement diverges.
TEST(Poly4_RefineCeres, every_pair_of_pose_layouts_gives_the_3x1_result)
{
    using poly4_fuzz::PoseVector;
    vector<double> wild(14);
    RNG rng(29);
    for (double& d : wild)
        d = rng.uniform(-0.5, 0.5);
    const NoisyScene four(4, wild, 3.0, 33), ten(10, vector<double>(), 0.5, 34);
    const Vec3d r0(0.0479227, -0.0569726, 0.122444), t0(0.24, 0.16, 5.17);
    int pairs = 0;
    for (const NoisyScene* s : {&four, &ten})
        for (const TermCriteria& criteria : {TermCriteria(TermCriteria::COUNT, 300, 0),
                                             TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 20, 1e-9)})
            for (int rl = 0; rl < PoseVector::kLayouts; rl++)
                for (int tl = 0; tl < PoseVector::kLayouts; tl++)
                {
                    const vector<double>& dist = s == &four ? wild : vector<double>();
                    PoseVector r(rl, r0), t(tl, t0);
                    Mat r3(r.values()), t3(t.values());
                    poly4::solvePnPRefineCeres(s->obj, s->img, s->K, dist, r3, t3, criteria);
                    poly4::solvePnPRefineCeres(s->obj, s->img, s->K, dist, r.arg(), t.arg(), criteria);
                    const Vec3d rExpected(r3.ptr<double>()), tExpected(t3.ptr<double>());
                    ASSERT_EQ(r.values(), r.isFloat() ? poly4_fuzz::roundedToFloat(rExpected) : rExpected)
                        << "rvec layout " << rl << ", tvec layout " << tl;
                    ASSERT_EQ(t.values(), t.isFloat() ? poly4_fuzz::roundedToFloat(tExpected) : tExpected)
                        << "rvec layout " << rl << ", tvec layout " << tl;
                    ASSERT_NE(r.values(), r.isFloat() ? poly4_fuzz::roundedToFloat(r0) : r0);  // it was refined
                    pairs++;
                }
    EXPECT_EQ(pairs, 4 * PoseVector::kLayouts * PoseVector::kLayouts);
}

TEST(Poly4_RefineCeres, overflowing_rotation_leaves_the_pose_unchanged)
{
    const vector<double> noDist;
    const NoisyScene s(10, noDist, 0.5, 33);
    Mat r = Mat(Vec3d(1e155, 0, 0)), t = Mat(Vec3d(0.2, 0.1, 7));
    const Mat r0 = r.clone(), t0 = t.clone();
    poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r, t);
    EXPECT_TRUE(checkRange(r) && checkRange(t));
    EXPECT_EQ(cv::norm(r, r0, NORM_INF), 0);
    EXPECT_EQ(cv::norm(t, t0, NORM_INF), 0);
}

}}  // namespace opencv_test

namespace opencv_test { namespace {

// Regressions: criteria with a negative epsilon or maxCount were passed to Ceres, which refused them
// on stderr and left the pose unrefined; a pose that overflows a float output came back as inf.
TEST(Poly4_RefineCeres, negative_criteria_parts_raise)
{
    const vector<double> noDist;
    const NoisyScene s(10, noDist, 0.5, 34);
    Mat r(s.rvec), t(s.tvec);
    for (int loss : {int(poly4::REFINE_LOSS_TRIVIAL), int(poly4::REFINE_LOSS_HUBER), int(poly4::REFINE_LOSS_CAUCHY)})
    {
        expectCvError([&] {
            poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r, t,
                                       TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 20, -1.0), loss);
        }, "epsilon");
        expectCvError([&] {
            poly4::solvePnPRefineCeres(s.obj, s.img, s.K, noArray(), r, t,
                                       TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, -3, 1e-6), loss);
        }, "maxCount");
    }
}

// Regression: a robust-loss refinement whose start puts a point at the camera centre (a non-finite
// residual) made Ceres log the residual block to stderr through glog, 31 lines per call.
TEST(Poly4_RefineCeres, writes_nothing_to_stderr_on_non_finite_residuals)
{
    const vector<Point3d> obj = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5}, {0.3, 0.2, 0.1}};
    const vector<Point2d> img = {{320, 240}, {400, 240}, {320, 300}, {390, 310}, {340, 250}};
    const Matx33d K(500, 0, 320, 0, 500, 240, 0, 0, 1);
    for (int loss : {int(poly4::REFINE_LOSS_HUBER), int(poly4::REFINE_LOSS_CAUCHY)})
    {
        Vec3d r(0, 0, 0), t(0, 0, 0);  // the first point at the camera centre
        testing::internal::CaptureStderr();
        poly4::solvePnPRefineCeres(obj, img, K, noArray(), r, t, TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 20, 1e-9),
                                   loss, 1.0);
        const std::string written = testing::internal::GetCapturedStderr();
        EXPECT_EQ(written, "") << "loss " << loss;
        EXPECT_TRUE(checkRange(r) && checkRange(t));
    }
}

TEST(Poly4_SolvePnP, float_outputs_that_overflow_raise)
{
    const vector<double> noDist;
    const NoisyScene s(10, noDist, 0.5, 35);
    const Mat guessR(Vec3d(0.1, 0.2, 0.3)), guessT(Vec3d(0, 0, 1e300));
    vector<Vec3f> rvecs, tvecs;
    vector<float> errors;
    try
    {
        const int n = poly4::solvePnPGeneric(s.obj, s.img, s.K, noArray(), rvecs, tvecs, true, poly4::SOLVEPNP_POLY4,
                                             guessR, guessT, errors);
        for (int k = 0; k < n; k++)  // (a refined pose that fits is fine; it must be finite)
            EXPECT_TRUE(std::isfinite(tvecs[k][2]) && std::isfinite(errors[k]));
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("CV_32F"), std::string::npos) << e.what();
    }
}

}}  // namespace opencv_test
