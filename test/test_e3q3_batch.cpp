// solve3Q3Batch and solveP3PBatch: row for row the scalar solvers' results, on every instruction-set
// path the machine runs (the case VIII elimination and P3P are the dispatch table's kernels), with bad
// input named.
#include "test_precomp.hpp"
#include "e3q3_systems.hpp"
#include "p4pf_scenes.hpp"
#include "random_quads.hpp"

namespace opencv_test { namespace {

using namespace e3q3_systems;

const int kPaths[] = {poly4::P4P_BATCH_SCALAR, poly4::P4P_BATCH_SIMD128, poly4::P4P_BATCH_AVX2,
                      poly4::P4P_BATCH_AVX512, poly4::P4P_BATCH_AVX512_256};

// systems of every case and random ones, interleaved
Mat mixedSystems(int n)
{
    RNG rng(77);
    Mat c(n, 30, CV_64F);
    for (int r = 0; r < n; r++)
    {
        double* row = c.ptr<double>(r);
        const int k = r % 9;
        if (k == 0)
            for (int j = 0; j < 30; j++)
                row[j] = rng.uniform(-1.0, 1.0);
        else
            plantedSystem(rng, canonicalForm(k, 0.8, -1.2), randomPoints(rng, 1 + r % 3, 2.0), row);
    }
    return c;
}

struct RestorePath
{
    ~RestorePath() { poly4::setP4PBatchPath(poly4::P4P_BATCH_AUTO); }
};

TEST(Poly4_E3Q3_Batch, solve3Q3Batch_is_solve3Q3_row_for_row_on_every_path)
{
    RestorePath restore;
    const Mat c = mixedSystems(301);  // (not a multiple of any lane count: the tails)
    for (int path : kPaths)
    {
        if (!poly4::isP4PBatchPathSupported(path))
            continue;
        poly4::setP4PBatchPath(path);
        Mat solutions, counts;
        const int total = poly4::solve3Q3Batch(c, solutions, counts);
        ASSERT_EQ(solutions.size(), Size(24, c.rows));
        ASSERT_EQ(counts.type(), CV_32S);
        int sum = 0;
        for (int r = 0; r < c.rows; r++)
        {
            double s[24];
            const int k = poly4::e3q3::solve(c.ptr<double>(r), s);
            ASSERT_EQ(counts.at<int>(r), k) << "row " << r << " on " << poly4::p4pBatchPathName(path);
            sum += k;
            for (int i = 0; i < 3 * k; i++)
                EXPECT_NEAR(solutions.at<double>(r, i), s[i], 1e-9 * std::max(1.0, std::abs(s[i]))) << r;
            for (int i = 3 * k; i < 24; i++)
                EXPECT_EQ(solutions.at<double>(r, i), 0.0);
        }
        EXPECT_EQ(total, sum);
    }
}

// random scenes (rays of any length), and degenerate triples (rows the vector kernels leave to the
// scalar solver). (Nearly parallel rays are left out: there both find the pose only to the rounding of
// the ill-conditioned quartic, and the scalar solver misses some that a kernel finds.)
Mat p3pTriples(int n, Mat& L)
{
    RNG rng(78);
    Mat X(n, 9, CV_64F);
    L.create(n, 9, CV_64F);
    for (int r = 0; r < n; r++)
    {
        Matx33d R;
        Vec3d t;
        poly4_data::randomPose(rng, R, t);
        for (int i = 0; i < 3; i++)
        {
            const Vec3d p = poly4_data::randomPoint(rng), c = R * p + t;
            for (int k = 0; k < 3; k++)
            {
                X.at<double>(r, 3 * i + k) = p[k];
                L.at<double>(r, 3 * i + k) = (r % 5 == 1 ? 3.0 : 1.0) * c[k] / c[2];  // (rays of any length)
            }
        }
        if (r % 23 == 5)  // two coincident points
            for (int k = 0; k < 3; k++)
                X.at<double>(r, 3 + k) = X.at<double>(r, k);
        if (r % 29 == 7)  // a zero ray
            for (int k = 0; k < 3; k++)
                L.at<double>(r, 6 + k) = 0;
    }
    return X;
}

TEST(Poly4_E3Q3_Batch, solveP3PBatch_is_solveP3P_row_for_row_on_every_path)
{
    RestorePath restore;
    const int n = 403;  // (not a multiple of any lane count or of the kernel's chunk: the tails)
    Mat L;
    const Mat X = p3pTriples(n, L);
    for (int path : kPaths)
    {
        if (!poly4::isP4PBatchPathSupported(path))
            continue;
        poly4::setP4PBatchPath(path);
        Mat poses, counts;
        const int total = poly4::solveP3PBatch(X, L, poses, counts);
        ASSERT_EQ(poses.size(), Size(48, n));
        int sum = 0;
        for (int r = 0; r < n; r++)
        {
            Matx33d R[4];
            Vec3d t[4];
            const Vec3d Xr[3] = {Vec3d(X.ptr<double>(r)), Vec3d(X.ptr<double>(r) + 3), Vec3d(X.ptr<double>(r) + 6)};
            const Vec3d Lr[3] = {Vec3d(L.ptr<double>(r)), Vec3d(L.ptr<double>(r) + 3), Vec3d(L.ptr<double>(r) + 6)};
            const int k = poly4::e3q3::solveP3P(Xr, Lr, R, t);
            ASSERT_EQ(counts.at<int>(r), k) << "row " << r << " on " << poly4::p4pBatchPathName(path);
            sum += k;
            // the same poses in the same order, to rounding (the kernels' arithmetic is not the scalar
            // solver's operation for operation); zeros past the count
            const double scale = std::max(1.0, cv::norm(t[0]));
            for (int s = 0; s < k; s++)
            {
                for (int i = 0; i < 9; i++)
                    EXPECT_NEAR(poses.at<double>(r, 12 * s + i), R[s].val[i], 1e-9) << "row " << r;
                for (int i = 0; i < 3; i++)
                    EXPECT_NEAR(poses.at<double>(r, 12 * s + 9 + i), t[s][i], 1e-9 * scale) << "row " << r;
            }
            for (int i = 12 * k; i < 48; i++)
                EXPECT_EQ(poses.at<double>(r, i), 0.0);
        }
        EXPECT_EQ(total, sum);
    }
    // float input, and a 3-channel layout
    Mat Xf, Lf, poses, counts;
    X.convertTo(Xf, CV_32F);
    L.convertTo(Lf, CV_32F);
    EXPECT_GT(poly4::solveP3PBatch(Xf.reshape(3, n * 3), Lf, poses, counts), 0);
}

TEST(Poly4_E3Q3_Batch, bad_input_is_named)
{
    Mat poses, counts, solutions;
    expectCvError([&] { poly4::solve3Q3Batch(Mat(2, 29, CV_64F, Scalar(1)), solutions, counts); }, "30 numbers per row");
    Mat c = mixedSystems(3);
    c.at<double>(2, 5) = std::numeric_limits<double>::quiet_NaN();
    expectCvError([&] { poly4::solve3Q3Batch(c, solutions, counts); }, "NaN or Inf in row 2 of coefficients");
    expectCvError([&] { poly4::solveP3PBatch(Mat(3, 9, CV_64F, Scalar(1)), Mat(2, 9, CV_64F, Scalar(1)), poses, counts); },
                  "3 object triples but 2 ray triples");
    expectCvError([&] { poly4::solveP3PBatch(Mat(3, 9, CV_32S, Scalar(1)), Mat(3, 9, CV_64F, Scalar(1)), poses, counts); },
                  "objectTriples must be CV_64F or CV_32F");
    // empty batches are empty, not errors
    EXPECT_EQ(poly4::solve3Q3Batch(Mat(), solutions, counts), 0);
    EXPECT_EQ(solutions.rows, 0);
}

TEST(Poly4_E3Q3_Batch, solveP4PfBatch_is_solveP4Pf_row_for_row_on_every_path)
{
    RestorePath restore;
    RNG rng(78);
    const int n = 203;
    Mat X(n, 12, CV_64F), u(n, 8, CV_64F);
    for (int r = 0; r < n; r++)
    {
        // noisy, noise-free and coplanar rows: every branch (the fallback triples, the homography)
        const poly4_data::FocalScene s = poly4_data::randomFocalScene(rng, 4, r % 3 == 0 ? 0.0 : 1.0, r % 7 == 0);
        for (int i = 0; i < 4; i++)
        {
            for (int k = 0; k < 3; k++)
                X.at<double>(r, 3 * i + k) = s.X[i][k];
            u.at<double>(r, 2 * i) = s.u[i][0];
            u.at<double>(r, 2 * i + 1) = s.u[i][1];
        }
    }
    for (int path : kPaths)
    {
        if (!poly4::isP4PBatchPathSupported(path))
            continue;
        poly4::setP4PBatchPath(path);
        Mat poses, counts;
        const int total = poly4::solveP4PfBatch(X, u, poses, counts);
        ASSERT_EQ(poses.size(), Size(104, n));
        int sum = 0;
        for (int r = 0; r < n; r++)
        {
            Vec3d Xr[4];
            Vec2d ur[4];
            for (int i = 0; i < 4; i++)
            {
                Xr[i] = Vec3d(X.ptr<double>(r) + 3 * i);
                ur[i] = Vec2d(u.ptr<double>(r) + 2 * i);
            }
            Matx33d R[8];
            Vec3d t[8];
            double f[8];
            const int k = poly4::e3q3::solveP4Pf(Xr, ur, R, t, f);
            ASSERT_EQ(counts.at<int>(r), k) << "row " << r << " on " << poly4::p4pBatchPathName(path);
            sum += k;
            for (int s = 0; s < k; s++)
            {
                const double* row = poses.ptr<double>(r) + 13 * s;
                for (int j = 0; j < 9; j++)
                    EXPECT_NEAR(row[j], R[s].val[j], 1e-9) << r;
                for (int j = 0; j < 3; j++)
                    EXPECT_NEAR(row[9 + j], t[s][j], 1e-9 * (1 + cv::norm(t[s]))) << r;
                EXPECT_NEAR(row[12], f[s], 1e-9 * f[s]) << r;
            }
            for (int j = 13 * k; j < 104; j++)
                EXPECT_EQ(poses.at<double>(r, j), 0.0);
        }
        EXPECT_EQ(total, sum);
    }
    Mat poses, counts;
    Mat bad = X.clone();
    bad.at<double>(5, 7) = NAN;
    EXPECT_THROW(poly4::solveP4PfBatch(bad, u, poses, counts), cv::Exception);
    EXPECT_THROW(poly4::solveP4PfBatch(X, u.rowRange(0, 10), poses, counts), cv::Exception);
}

}}  // namespace opencv_test
