// p4pBatchPoses: every path against the known pose of noise-free camera points and against the
// scalar path (absoluteOrientationHorn one pair at a time) on the batch core's noisy solutions; odd
// sizes, threads, invalid and degenerate rows, bad arguments.
#include "test_precomp.hpp"
#include "random_quads.hpp"

namespace opencv_test { namespace {

using poly4_data::randomQuads;

struct PathGuard
{
    int saved = poly4::getRequestedP4PBatchPath();
    ~PathGuard() { poly4::setP4PBatchPath(saved); }
};

struct PoseResult
{
    Mat poses, valid;
    int count = 0;
};

PoseResult posesOn(int path, const Mat& P, const Mat& X)
{
    PathGuard guard;
    poly4::setP4PBatchPath(path);
    PoseResult r;
    r.count = poly4::p4pBatchPoses(P, X, r.poses, r.valid);
    return r;
}

// noise-free tuples of known pose: the camera points are R P + t exactly
void knownPoses(int n, uint64 seed, Mat& P, Mat& X, Mat& truth)
{
    RNG rng(seed);
    P.create(n, 12, CV_64F);
    X.create(n, 12, CV_64F);
    truth.create(n, 12, CV_64F);
    for (int t = 0; t < n; t++)
    {
        Matx33d R;
        Vec3d T;
        poly4_data::randomPose(rng, R, T);
        for (int i = 0; i < 4; i++)
        {
            const Vec3d p = poly4_data::randomPoint(rng), x = R * p + T;
            for (int k = 0; k < 3; k++)
            {
                P.at<double>(t, 3 * i + k) = p[k];
                X.at<double>(t, 3 * i + k) = x[k];
            }
        }
        for (int k = 0; k < 9; k++)
            truth.at<double>(t, k) = R.val[k];
        for (int k = 0; k < 3; k++)
            truth.at<double>(t, 9 + k) = T[k];
    }
}

std::vector<int> allSupportedPaths()
{
    std::vector<int> paths;
    for (int p : {poly4::P4P_BATCH_SCALAR, poly4::P4P_BATCH_SIMD128, poly4::P4P_BATCH_AVX2, poly4::P4P_BATCH_AVX512,
                  poly4::P4P_BATCH_AVX512_256})
        if (poly4::isP4PBatchPathSupported(p))
            paths.push_back(p);
    return paths;
}

TEST(Poly4_BatchPoses, noise_free_camera_points_give_the_true_pose_on_every_path)
{
    Mat P, X, truth;
    knownPoses(203, 11, P, X, truth);  // not a multiple of any lane count
    for (int path : allSupportedPaths())
    {
        const PoseResult r = posesOn(path, P, X);
        EXPECT_EQ(r.count, P.rows) << poly4::p4pBatchPathName(path);
        ASSERT_EQ(r.poses.size(), Size(12, P.rows));
        EXPECT_LT(cv::norm(r.poses, truth, NORM_INF), 1e-12) << poly4::p4pBatchPathName(path);
    }
}

// On the batch core's own (noisy) solutions, several per tuple, every SIMD path gives the scalar
// path's poses, and those are the least-squares fits: rotations, and no better fit nearby
TEST(Poly4_BatchPoses, every_path_matches_the_scalar_path_on_noisy_solutions)
{
    Mat P, L, X, E, ok;
    randomQuads(301, 2.0, 12, P, L);
    poly4::solveP4PBatch(P, L, X, E, ok, 3);
    const PoseResult ref = posesOn(poly4::P4P_BATCH_SCALAR, P, X);
    EXPECT_EQ(ref.count, countNonZero(ok));
    EXPECT_EQ(cv::norm(ref.valid, ok, NORM_INF), 0);
    for (int t = 0; t < P.rows; t++)
        for (int s = 0; s < 3; s++)
        {
            if (!ref.valid.at<uchar>(t, s))
                continue;
            const Matx33d R(ref.poses.ptr<double>(t) + 12 * s);
            EXPECT_LT(cv::norm(R * R.t() - Matx33d::eye(), NORM_INF), 1e-12);
            EXPECT_NEAR(determinant(R), 1.0, 1e-12);
        }
    // as in the batch tests: most rows agree to rounding; the few where the largest eigenvalue of
    // Horn's matrix is nearly double (poor solutions of a noisy tuple) amplify the rounding of FMA
    // contraction and of the Newton iterations' last step
    for (int path : allSupportedPaths())
    {
        const PoseResult r = posesOn(path, P, X);
        const std::string name = poly4::p4pBatchPathName(path);
        EXPECT_EQ(r.count, ref.count) << name;
        EXPECT_EQ(cv::norm(r.valid, ref.valid, NORM_INF), 0) << name;
        std::vector<double> diff;
        for (int t = 0; t < P.rows; t++)
            for (int s = 0; s < 3; s++)
                if (ref.valid.at<uchar>(t, s))
                    diff.push_back(cv::norm(r.poses.row(t).colRange(12 * s, 12 * s + 12),
                                        ref.poses.row(t).colRange(12 * s, 12 * s + 12), NORM_INF));
        ASSERT_GT(diff.size(), 600u) << name;
        std::sort(diff.begin(), diff.end());
        EXPECT_LE(diff[diff.size() / 2], 1e-13) << name << " median";
        EXPECT_LE(diff[diff.size() * 99 / 100], 1e-11) << name << " p99";
        EXPECT_LE(diff.back(), 1e-9) << name << " max";
        std::cout << name << ": median " << diff[diff.size() / 2] << ", p99 " << diff[diff.size() * 99 / 100]
                  << ", max " << diff.back() << " over " << diff.size() << " poses" << std::endl;
    }
}

TEST(Poly4_BatchPoses, sizes_around_the_lane_counts_and_threads)
{
    Mat P, X, truth;
    knownPoses(5000, 13, P, X, truth);  // above the parallel split
    for (int n : {0, 1, 2, 3, 4, 5, 7, 8, 9, 17, 5000})
        for (int path : allSupportedPaths())
        {
            const PoseResult r = posesOn(path, P.rowRange(0, n), X.rowRange(0, n));
            EXPECT_EQ(r.count, n);
            if (n > 0)
            {
                EXPECT_LT(cv::norm(r.poses, truth.rowRange(0, n), NORM_INF), 1e-12) << n << " " << poly4::p4pBatchPathName(path);
            }
        }
    const int threads = getNumThreads();
    Mat one, many;
    setNumThreads(1);
    poly4::p4pBatchPoses(P, X, one);
    setNumThreads(std::max(2, threads));
    poly4::p4pBatchPoses(P, X, many);
    setNumThreads(threads);
    EXPECT_EQ(cv::norm(one, many, NORM_INF), 0);
}

TEST(Poly4_BatchPoses, invalid_and_degenerate_rows)
{
    Mat P, X, truth;
    knownPoses(6, 14, P, X, truth);
    X.row(1).setTo(0);                       // solveP4PBatch's invalid solution
    for (int i = 0; i < 4; i++)              // all four camera points equal: no rotation
        X.row(3).colRange(3 * i, 3 * i + 3) = Mat(Vec3d(1, 2, 3)).t();
    Mat Pf;
    P.convertTo(Pf, CV_32F);
    for (int path : allSupportedPaths())
    {
        const PoseResult r = posesOn(path, P, X);
        EXPECT_EQ(r.count, 4) << poly4::p4pBatchPathName(path);
        for (int t : {1, 3})
        {
            EXPECT_EQ(r.valid.at<uchar>(t), 0) << t;
            EXPECT_EQ(countNonZero(r.poses.row(t)), 0) << t;
        }
        for (int t : {0, 2, 4, 5})
            EXPECT_LT(cv::norm(r.poses.row(t), truth.row(t), NORM_INF), 1e-12) << t;
        // float object points are converted; the poses are then exact to float precision
        const PoseResult f = posesOn(path, Pf, X);
        EXPECT_EQ(f.count, 4);
        EXPECT_LT(cv::norm(f.poses.row(0), truth.row(0), NORM_INF), 1e-5);
    }
}

TEST(Poly4_BatchPoses, bad_arguments)
{
    Mat P, X, truth, poses;
    knownPoses(3, 15, P, X, truth);
    expectCvError([&] { poly4::p4pBatchPoses(P, X.rowRange(0, 2), poses); }, "cameraPoints must be N x 12S");
    expectCvError([&] { poly4::p4pBatchPoses(P, X.colRange(0, 10), poses); }, "cameraPoints must be N x 12S");
    Mat Xi;
    X.convertTo(Xi, CV_32S);
    expectCvError([&] { poly4::p4pBatchPoses(P, Xi, poses); }, "cameraPoints must be CV_64F or CV_32F");
    expectCvError([&] { poly4::p4pBatchPoses(P.colRange(0, 10), X, poses); }, "objectQuads must hold 12 numbers");
    expectCvError([&] { poly4::p4pBatchPoses(P, X, noArray()); }, "poses is a required output");
    Mat Xn = X.clone();
    Xn.at<double>(2, 4) = std::numeric_limits<double>::quiet_NaN();
    expectCvError([&] { poly4::p4pBatchPoses(P, Xn, poses); }, "NaN or Inf in 4-tuple 2");
}

}}  // namespace opencv_test
