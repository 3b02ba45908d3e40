// solvePnPRansac with SOLVEPNP_POLY4: OpenCV's RANSAC accuracy protocol, harder outlier rates, what
// seed rejection and uniting earn, bad input, threads, and the drop-in conventions.
#include "opencv_protocol.hpp"
#include "ransac_scenes.hpp"

namespace opencv_test { namespace {

struct RansacProtocolResult
{
    int passed = 0, cases = 0, behindCamera = 0;
};

// OpenCV's test: 5% of the image points replaced by the projection of another point (not for the
// 4-point tag), float image points, iterationsCount = the number of points, 0.5 px, confidence 0.99,
// success when every true inlier is an inlier and rvec, tvec are within 1e-2 (L2) of the truth
RansacProtocolResult runRansacProtocol(int kind, bool distortion, int flag, int cases)
{
    RNG rng(0x5678 + kind);
    const vector<Point3f> points = protocolPoints(kind, rng);
    const int n = static_cast<int>(points.size());
    RansacProtocolResult res;
    for (int c = 0; c < cases; c++)
    {
        const ProtocolCase pc = protocolCase(points, distortion, rng);
        vector<Point2f> projected(pc.projected.begin(), pc.projected.end());
        int outliers = 0;
        for (int i = 0; i < n; i++)
            if (kind != PLANAR_TAG && rng.uniform(0., 1.) > 0.95)
            {
                projected[i] = projected[rng.uniform(0, n - 1)];
                outliers++;
            }
        if (!pc.inFront)  // (the true pose puts points behind the camera: counted apart)
        {
            res.behindCamera++;
            continue;
        }
        res.cases++;
        Mat rvec, tvec;
        vector<int> inliers;
        if (!poly4::solvePnPRansac(points, projected, pc.K, pc.dist, rvec, tvec, false, n, 0.5f, 0.99, inliers, flag))
            continue;
        const bool allInliers = static_cast<int>(inliers.size()) + outliers >= n;
        res.passed += allInliers && cv::norm(rvec, pc.rvecTrue, NORM_L2) < 1e-2 && cv::norm(tvec, pc.tvecTrue, NORM_L2) < 1e-2;
    }
    return res;
}

typedef testing::TestWithParam<std::tuple<int, bool>> Poly4_SolvePnPRansac_Protocol;

TEST_P(Poly4_SolvePnPRansac_Protocol, opencv_protocol)
{
    const int kind = std::get<0>(GetParam());
    const bool distortion = std::get<1>(GetParam());
    const RansacProtocolResult poly4 = runRansacProtocol(kind, distortion, poly4::SOLVEPNP_POLY4, 1000);
    const RansacProtocolResult opencv = runRansacProtocol(kind, distortion, SOLVEPNP_ITERATIVE, 1000);
    std::cout << "POLY4 " << 100.0 * poly4.passed / poly4.cases << "% of " << poly4.cases << "; cv::solvePnPRansac "
              << "(ITERATIVE) " << 100.0 * opencv.passed / opencv.cases << "%; " << poly4.behindCamera
              << " cases with points behind the camera left out" << std::endl;
    EXPECT_GE(poly4.cases, 700);
    EXPECT_GE(poly4.passed, 0.99 * poly4.cases);  // OpenCV's own file asks 70% of its methods
}

INSTANTIATE_TEST_CASE_P(Poly4, Poly4_SolvePnPRansac_Protocol,
                        testing::Combine(testing::Values(int(NONPLANAR), int(PLANAR), int(PLANAR_TAG)), testing::Bool()));

poly4::RansacParams hardParams(int seed)
{
    poly4::RansacParams p;
    p.threshold = 3;
    p.confidence = 0.999;
    p.maxIterations = 100000;
    p.randomSeed = seed;
    return p;
}

// success rate (rotation < 1 deg, translation < 1 %) over `count` scenes of ransac_scenes.hpp
double successRate(int n, double outlierRate, bool planar, int count, const poly4::RansacParams& base,
                   long* poses = nullptr)
{
    RNG rng(977 + n + static_cast<int>(outlierRate * 100) + (planar ? 1 : 0));
    int ok = 0;
    for (int k = 0; k < count; k++)
    {
        const RansacScene s = makeRansacScene(rng, n, outlierRate, 1.0, planar);
        poly4::RansacParams p = base;
        p.randomSeed = k;
        poly4::RansacStats stats;
        Vec3d r, t;
        vector<int> inliers;
        double rot = 180, trans = 1;
        if (poly4::solvePnPRansac(s.objectPoints, s.imagePoints, s.K, noArray(), r, t, inliers, p, &stats))
            ransacPoseErrors(s, r, t, rot, trans);
        ok += rot < 1 && trans < 0.01;
        if (poses)
            *poses += stats.poses;
    }
    return static_cast<double>(ok) / count;
}

// (planar, N, outlier rate)
typedef testing::TestWithParam<std::tuple<bool, int, double>> Poly4_SolvePnPRansac_Outliers;

TEST_P(Poly4_SolvePnPRansac_Outliers, success_rate)
{
    const bool planar = std::get<0>(GetParam());
    const int n = std::get<1>(GetParam());
    const double rate = std::get<2>(GetParam());
    const int count = n >= 10000 ? 100 : 200;
    const double success = successRate(n, rate, planar, count, hardParams(0));
    std::cout << (planar ? "planar" : "non-planar") << " N = " << n << ", " << rate * 100 << "% outliers: success "
              << success * 100 << "% of " << count << std::endl;
    RecordProperty("success_percent", std::to_string(success * 100));
    if (rate <= 0.5)
        EXPECT_GE(success, 0.99);
    else if (rate <= 0.7)
    {
        // N = 50 at 70% leaves about 15 inliers; 1.1% of them fall beyond the 3 px threshold at 1 px of
        // noise, and even the true inliers alone, refined from the true pose, miss the 1 degree in
        // 1-2% of the planar scenes (a limit of the data)
        EXPECT_GE(success, 0.97);
    }
    // 80%: the rate is stated, not asserted (N = 50 leaves about 10 inliers)
}

INSTANTIATE_TEST_CASE_P(Poly4, Poly4_SolvePnPRansac_Outliers,
                        testing::Combine(testing::Bool(), testing::Values(50, 1000, 10000),
                                         testing::Values(0.3, 0.5, 0.7, 0.8)));

// Rejecting seeds by the residual of (4) before any pose must save most of the poses (Horn and
// scoring) at no loss of success, on the same scenes and seeds.
TEST(Poly4_SolvePnPRansac, seed_rejection_saves_poses)
{
    for (double rate : {0.5, 0.7})
    {
        poly4::RansacParams with = hardParams(0), without = hardParams(0);
        without.seedRejection = 0;
        long posesWith = 0, posesWithout = 0;
        const double successWith = successRate(1000, rate, false, 50, with, &posesWith);
        const double successWithout = successRate(1000, rate, false, 50, without, &posesWithout);
        std::cout << rate * 100 << "% outliers: " << posesWith << " poses with rejection, " << posesWithout
                  << " without; success " << successWith * 100 << "% / " << successWithout * 100 << "%" << std::endl;
        EXPECT_LT(posesWith * 4, posesWithout);
        EXPECT_GE(successWith, successWithout);
    }
}

// Within families of seeds that share a triple, uniting the seeds that agree must save poses (one
// pose for the agreeing seeds instead of one each) at no loss of success, on the same scenes and
// seeds. (doc/benchmarks_archive.md: 5-60% fewer poses, 1-4% less time in 18 of 22 sets.)
TEST(Poly4_SolvePnPRansac, uniting_saves_poses_within_families)
{
    for (double rate : {0.5, 0.7})
    {
        poly4::RansacParams with = hardParams(0), without = hardParams(0);
        with.seedsPerFamily = without.seedsPerFamily = 4;
        without.unitingTolerance = 0;
        long posesWith = 0, posesWithout = 0;
        const double successWith = successRate(1000, rate, false, 50, with, &posesWith);
        const double successWithout = successRate(1000, rate, false, 50, without, &posesWithout);
        std::cout << rate * 100 << "% outliers, families of 4: " << posesWith << " poses with uniting, "
                  << posesWithout << " without; success " << successWith * 100 << "% / " << successWithout * 100
                  << "%" << std::endl;
        EXPECT_LT(posesWith * 10, posesWithout * 9);
        EXPECT_GE(successWith, successWithout);
    }
}

struct Problem
{
    vector<Point3d> obj;
    vector<Point2d> img;
    Matx33d K = Matx33d(800, 0, 320, 0, 800, 240, 0, 0, 1);
};

Problem someProblem(int n = 100, double outliers = 0.3, int seed = 3)
{
    RNG rng(seed);
    const RansacScene s = makeRansacScene(rng, n, outliers, 0.5, false);
    Problem p;
    p.obj = s.objectPoints;
    p.img = s.imagePoints;
    return p;
}

TEST(Poly4_SolvePnPRansac, bad_input)
{
    const Problem p = someProblem();
    Mat rvec, tvec, inliers;
    auto call = [&](int iterations, float threshold, double confidence) {
        poly4::solvePnPRansac(p.obj, p.img, p.K, noArray(), rvec, tvec, false, iterations, threshold, confidence, inliers,
                              poly4::SOLVEPNP_POLY4);
    };
    expectCvError([&] { call(0, 8, 0.99); }, "iterationsCount");
    expectCvError([&] { call(-5, 8, 0.99); }, "iterationsCount");
    expectCvError([&] { call(100, 0, 0.99); }, "reprojectionError");
    expectCvError([&] { call(100, -1, 0.99); }, "reprojectionError");
    expectCvError([&] { call(100, std::numeric_limits<float>::quiet_NaN(), 0.99); }, "reprojectionError");
    expectCvError([&] { call(100, 8, 0); }, "confidence");
    expectCvError([&] { call(100, 8, 1); }, "confidence");
    expectCvError([&] { call(100, 8, 1.5); }, "confidence");
    vector<float> floatInliers;
    expectCvError([&] {
        poly4::solvePnPRansac(p.obj, p.img, p.K, noArray(), rvec, tvec, false, 100, 8, 0.99, floatInliers,
                              poly4::SOLVEPNP_POLY4);
    }, "inliers");
    expectCvError([&] {
        poly4::solvePnPRansac(vector<Point3d>(p.obj.begin(), p.obj.begin() + 3), vector<Point2d>(p.img.begin(), p.img.begin() + 3),
                              p.K, noArray(), rvec, tvec, false, 100, 8, 0.99, inliers, poly4::SOLVEPNP_POLY4);
    }, "at least 4");
    vector<Point2d> nan = p.img;
    nan[7].x = std::numeric_limits<double>::quiet_NaN();
    expectCvError([&] {
        poly4::solvePnPRansac(p.obj, nan, p.K, noArray(), rvec, tvec, false, 100, 8, 0.99, inliers, poly4::SOLVEPNP_POLY4);
    }, "NaN or Inf");
    poly4::RansacParams bad;
    bad.seedsPerFamily = 0;
    expectCvError([&] { poly4::solvePnPRansac(p.obj, p.img, p.K, noArray(), rvec, tvec, inliers, bad); }, "seedsPerFamily");
}

TEST(Poly4_SolvePnPRansac, all_outliers_return_false)
{
    RNG rng(11);
    vector<Point3d> obj;
    vector<Point2d> img;
    for (int i = 0; i < 200; i++)
    {
        obj.push_back(Point3d(rng.uniform(-1., 1.), rng.uniform(-1., 1.), rng.uniform(4., 6.)));
        img.push_back(Point2d(rng.uniform(0., 640.), rng.uniform(0., 480.)));
    }
    Mat rvec = Mat::ones(3, 1, CV_64F), tvec = Mat::ones(3, 1, CV_64F);
    vector<int> inliers = {1, 2, 3};
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    EXPECT_FALSE(poly4::solvePnPRansac(obj, img, K, noArray(), rvec, tvec, false, 1000, 0.05f, 0.99, inliers,
                                       poly4::SOLVEPNP_POLY4));
    EXPECT_TRUE(inliers.empty());
    // written as cv::solvePnPRansac writes a failure (3x1, the guess or, without one, values it leaves
    // undefined): zeros here
    ASSERT_EQ(rvec.size(), Size(1, 3));
    ASSERT_EQ(tvec.size(), Size(1, 3));
    EXPECT_EQ(cv::norm(rvec, NORM_INF) + cv::norm(tvec, NORM_INF), 0.0);
    const Mat guessR(Matx31d(0.1, 0.2, 0.3)), guessT(Matx31d(0, 0, 5));
    guessR.copyTo(rvec);
    guessT.copyTo(tvec);
    EXPECT_FALSE(poly4::solvePnPRansac(obj, img, K, noArray(), rvec, tvec, true, 1000, 0.05f, 0.99, inliers,
                                       poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(cv::norm(rvec, guessR, NORM_INF) + cv::norm(tvec, guessT, NORM_INF), 0.0);
}

TEST(Poly4_SolvePnPRansac, collinear_points_return_false)
{
    vector<Point3d> obj;
    for (int i = 0; i < 50; i++)
        obj.push_back(Point3d(0.1 * i, 0.2 * i, 0.05 * i));
    vector<Point2d> img;
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    projectPoints(obj, Vec3d(0.1, 0.2, 0.3), Vec3d(0, 0, 5), K, noArray(), img);
    Mat rvec, tvec;
    vector<int> inliers;
    EXPECT_FALSE(poly4::solvePnPRansac(obj, img, K, noArray(), rvec, tvec, false, 100, 3, 0.99, inliers,
                                       poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(rvec.size(), Size(1, 3));  // a failure's output, as cv::solvePnPRansac's
    EXPECT_EQ(cv::norm(rvec, NORM_INF), 0.0);
}

TEST(Poly4_SolvePnPRansac, outputs_follow_opencv)
{
    const Problem p = someProblem();
    Mat rvec, tvec, inliers;
    ASSERT_TRUE(poly4::solvePnPRansac(p.obj, p.img, p.K, noArray(), rvec, tvec, false, 100, 3, 0.99, inliers,
                                      poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(rvec.type(), CV_64FC1);
    EXPECT_EQ(rvec.size(), Size(1, 3));
    EXPECT_EQ(inliers.type(), CV_32SC1);
    EXPECT_EQ(inliers.cols, 1);
    EXPECT_GE(inliers.rows, 60);
    // the inliers are exactly the points under the threshold at the returned pose
    vector<Point2d> reproj;
    projectPoints(p.obj, rvec, tvec, p.K, noArray(), reproj);
    int below = 0;
    for (size_t i = 0; i < reproj.size(); i++)
        below += cv::norm(reproj[i] - p.img[i]) < 3;
    EXPECT_EQ(below, inliers.rows);
    // preallocated float outputs keep their type; vector<int> inliers
    Mat rf(3, 1, CV_32F), tf(3, 1, CV_32F);
    vector<int> v;
    ASSERT_TRUE(poly4::solvePnPRansac(p.obj, p.img, p.K, noArray(), rf, tf, false, 100, 3, 0.99, v, poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(rf.type(), CV_32FC1);
    EXPECT_EQ(static_cast<int>(v.size()), inliers.rows);
}

TEST(Poly4_SolvePnPRansac, other_flags_and_usac_reach_opencv)
{
    const Problem p = someProblem(200, 0.3, 5);
    for (int flag : {int(SOLVEPNP_ITERATIVE), int(SOLVEPNP_AP3P), int(SOLVEPNP_EPNP)})
    {
        Mat r1, t1, i1, r2, t2, i2;
        theRNG().state = 42;
        const bool a = poly4::solvePnPRansac(p.obj, p.img, p.K, noArray(), r1, t1, false, 100, 3, 0.99, i1, flag);
        theRNG().state = 42;
        const bool b = cv::solvePnPRansac(p.obj, p.img, p.K, noArray(), r2, t2, false, 100, 3, 0.99, i2, flag);
        EXPECT_EQ(a, b);
        EXPECT_EQ(cv::norm(r1, r2), 0);
        EXPECT_EQ(cv::norm(t1, t2), 0);
    }
    UsacParams usac;
    usac.threshold = 3;
    Mat K1(p.K), K2(p.K), r1, t1, i1, r2, t2, i2;
    const bool a = poly4::solvePnPRansac(p.obj, p.img, K1, noArray(), r1, t1, i1, usac);
    const bool b = cv::solvePnPRansac(p.obj, p.img, K2, noArray(), r2, t2, i2, usac);
    EXPECT_EQ(a, b);
    EXPECT_EQ(cv::norm(r1, r2), 0);
}

TEST(Poly4_SolvePnPRansac, extrinsic_guess_is_a_hypothesis)
{
    RNG rng(21);
    const RansacScene s = makeRansacScene(rng, 500, 0.7, 0.5, false);
    Mat rvec(s.rvec), tvec(s.tvec);
    rvec = rvec.clone();
    tvec = tvec.clone();
    vector<int> inliers;
    // one family only: the guess (the truth) must carry the result
    ASSERT_TRUE(poly4::solvePnPRansac(s.objectPoints, s.imagePoints, s.K, noArray(), rvec, tvec, true, 1, 3, 0.99,
                                      inliers, poly4::SOLVEPNP_POLY4));
    double rot, trans;
    ransacPoseErrors(s, Vec3d(rvec), Vec3d(tvec), rot, trans);
    EXPECT_LT(rot, 0.5);
    EXPECT_LT(trans, 0.005);
}

TEST(Poly4_SolvePnPRansac, deterministic_and_thread_safe)
{
    const Problem p = someProblem(300, 0.5, 9);
    const int calls = 200;
    auto solve = [&](int seed, Vec3d& r, Vec3d& t, vector<int>& inliers) {
        poly4::RansacParams params = hardParams(seed);
        poly4::solvePnPRansac(p.obj, p.img, p.K, noArray(), r, t, inliers, params);
    };
    vector<Vec3d> rs(calls), ts(calls);
    vector<vector<int>> is(calls);
    for (int c = 0; c < calls; c++)
        solve(c, rs[c], ts[c], is[c]);
    std::atomic<int> mismatches(0);
    vector<std::thread> threads;
    for (int k = 0; k < 4; k++)
        threads.emplace_back([&, k] {
            for (int c = 0; c < calls; c++)
            {
                const int seed = (c + 50 * k) % calls;
                Vec3d r, t;
                vector<int> inliers;
                solve(seed, r, t, inliers);
                if (r != rs[seed] || t != ts[seed] || inliers != is[seed])
                    mismatches++;
            }
        });
    for (std::thread& th : threads)
        th.join();
    EXPECT_EQ(mismatches.load(), 0);
    // another seed may draw other samples, the same seed the same ones
    Vec3d r, t;
    vector<int> inliers;
    solve(7, r, t, inliers);
    EXPECT_EQ(r, rs[7]);
}

}}  // namespace opencv_test
