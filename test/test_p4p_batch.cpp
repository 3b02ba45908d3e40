// The batch core: every instruction-set path against the scalar reference, odd sizes, threads,
// Example 3.8, and bad arguments.
#include "test_precomp.hpp"
#include "random_quads.hpp"

namespace opencv_test { namespace {

using poly4_data::randomQuads;

std::vector<int> supportedSimdPaths()
{
    std::vector<int> paths;
    for (int p : {poly4::P4P_BATCH_SIMD128, poly4::P4P_BATCH_AVX2, poly4::P4P_BATCH_AVX512, poly4::P4P_BATCH_AVX512_256})
        if (poly4::isP4PBatchPathSupported(p))
            paths.push_back(p);
    return paths;
}

struct PathGuard
{
    int saved = poly4::getRequestedP4PBatchPath();
    ~PathGuard() { poly4::setP4PBatchPath(saved); }
};

struct BatchResult
{
    Mat X, E, ok;
    int count = 0;
};

BatchResult runBatch(int path, const Mat& P, const Mat& L, int solutions = 1, int polish = 4)
{
    PathGuard guard;
    poly4::setP4PBatchPath(path);
    BatchResult r;
    r.count = poly4::solveP4PBatch(P, L, r.X, r.E, r.ok, solutions, polish);
    return r;
}

// Every path agrees with the scalar reference to `tol`, relative to the size of the points, on the
// tuples whose reference residual is below `consistent` (all of them by default).
void expectSameAsScalar(const BatchResult& ref, const BatchResult& got, const std::string& what, double tol = 1e-12,
                        double consistent = HUGE_VAL)
{
    ASSERT_EQ(got.X.size(), ref.X.size()) << what;
    int mismatches = 0, compared = 0;
    double worst = 0;
    const int S = ref.E.cols;
    for (int t = 0; t < ref.X.rows; t++)
        for (int s = 0; s < S; s++)
        {
            if (!(ref.E.at<double>(t, s) < consistent))
                continue;
            compared++;
            if (ref.ok.at<uchar>(t, s) != got.ok.at<uchar>(t, s))
            {
                mismatches++;
                continue;
            }
            if (!ref.ok.at<uchar>(t, s))
                continue;
            const Mat a = ref.X.row(t).colRange(12 * s, 12 * s + 12), b = got.X.row(t).colRange(12 * s, 12 * s + 12);
            worst = std::max(worst, cv::norm(a, b, NORM_INF) / cv::norm(a, NORM_INF));
            worst = std::max(worst, std::abs(ref.E.at<double>(t, s) - got.E.at<double>(t, s)));
        }
    if (consistent == HUGE_VAL)
    {
        EXPECT_EQ(got.count, ref.count) << what;
    }
    EXPECT_GT(compared, ref.X.rows * S / 2) << what;
    EXPECT_EQ(mismatches, 0) << what;
    EXPECT_LE(worst, tol) << what;
}

BatchResult firstSolution(const BatchResult& r)
{
    BatchResult f;
    f.X = r.X.colRange(0, 12).clone();
    f.E = r.E.col(0).clone();
    f.ok = r.ok.col(0).clone();
    f.count = countNonZero(f.ok);
    return f;
}

TEST(Poly4_Batch, every_path_matches_the_scalar_reference)
{
    const std::vector<int> paths = supportedSimdPaths();
    ASSERT_FALSE(paths.empty()) << "no SIMD path: this build runs the scalar reference only";
    Mat P, L;
    randomQuads(2000, 0.0, 7, P, L);
    const BatchResult ref = runBatch(poly4::P4P_BATCH_SCALAR, P, L);
    EXPECT_GT(ref.count, 1990);
    for (int path : paths)
        expectSameAsScalar(ref, runBatch(path, P, L), poly4::p4pBatchPathName(path));
}

// Under noise the coefficients of Appendix A (sums of up to 88 monomials of degree 7) amplify the
// rounding differences of fused against separate multiply-adds to ~1e-9 in the raw roots (up to 1e-4
// on ill-conditioned tuples); the polish pulls consistent tuples back together, but a flat direction
// of the least-squares problem lets a few of them stop apart.
TEST(Poly4_Batch, every_path_matches_the_scalar_reference_under_noise)
{
    Mat P, L;
    randomQuads(2000, 1.0, 8, P, L);
    const BatchResult ref = runBatch(poly4::P4P_BATCH_SCALAR, P, L);
    for (int path : supportedSimdPaths())
    {
        const BatchResult got = runBatch(path, P, L);
        std::vector<double> diff;
        for (int t = 0; t < P.rows; t++)
            if (ref.E.at<double>(t) < 0.01)  // consistent: relative distance errors below ~0.5%
            {
                ASSERT_EQ(ref.ok.at<uchar>(t), got.ok.at<uchar>(t)) << "tuple " << t;
                if (ref.ok.at<uchar>(t))
                    diff.push_back(cv::norm(ref.X.row(t), got.X.row(t), NORM_INF) / cv::norm(ref.X.row(t), NORM_INF));
            }
        ASSERT_GT(diff.size(), 1000u);
        std::sort(diff.begin(), diff.end());
        EXPECT_LE(diff[diff.size() / 2], 1e-12) << poly4::p4pBatchPathName(path) << " median";
        // measured: median 0 to 1e-15, p99 1.1e-9, max 2.1e-6 (AVX2 and AVX-512 against the scalar path)
        EXPECT_LE(diff[diff.size() * 99 / 100], 1e-8) << poly4::p4pBatchPathName(path) << " p99";
        EXPECT_LE(diff.back(), 1e-5) << poly4::p4pBatchPathName(path) << " max";
    }
}

// Noise-free, the polish ends converged: on the ill-conditioned tuples whose formula roots start
// ~1e-3 off, four steps alone end near 1e-9 (tuple 1984 of this set), and the finishing steps of
// polish_rules.hpp complete them. Four steps then agree with eight on every path.
TEST(Poly4_Batch, the_polish_finishes_noise_free_tuples)
{
    Mat P, L;
    randomQuads(4000, 0.0, 7, P, L);
    std::vector<int> paths = supportedSimdPaths();
    paths.push_back(poly4::P4P_BATCH_SCALAR);
    for (int path : paths)
    {
        const BatchResult four = runBatch(path, P, L, 1, 4), eight = runBatch(path, P, L, 1, 8);
        double worst = 0;
        for (int t = 0; t < P.rows; t++)
            if (four.ok.at<uchar>(t) && eight.ok.at<uchar>(t))
                worst = std::max(worst, cv::norm(four.X.row(t), eight.X.row(t), NORM_INF) / cv::norm(eight.X.row(t), NORM_INF));
        EXPECT_EQ(four.count, eight.count) << poly4::p4pBatchPathName(path);
        EXPECT_LE(worst, 1e-12) << poly4::p4pBatchPathName(path);
    }
}

TEST(Poly4_Batch, several_solutions_per_tuple_match_the_scalar_reference)
{
    Mat P, L;
    randomQuads(300, 0.0, 11, P, L);
    for (int S : {2, 4, 16})
    {
        const BatchResult ref = runBatch(poly4::P4P_BATCH_SCALAR, P, L, S);
        for (int t = 0; t < P.rows; t++)
            for (int s = 1; s < S; s++)
                ASSERT_LE(ref.E.at<double>(t, s - 1), ref.E.at<double>(t, s)) << "not sorted, tuple " << t;
        // the best solution is the true one and agrees; the others are polished wrong combinations,
        // as ill-conditioned as the roots they start from
        for (int path : supportedSimdPaths())
        {
            const BatchResult got = runBatch(path, P, L, S);
            EXPECT_EQ(got.count, ref.count);
            expectSameAsScalar(firstSolution(ref), firstSolution(got), std::string(poly4::p4pBatchPathName(path)) + " S=" + std::to_string(S));
        }
    }
}

TEST(Poly4_Batch, sizes_around_the_lane_count)
{
    Mat P, L;
    randomQuads(40, 0.0, 5, P, L);
    const int lanes[] = {0, 1, 2, 4, 8, 4};  // by path
    for (int path : supportedSimdPaths())
    {
        const int w = lanes[path];
        for (int n : {0, 1, w - 1, w, w + 1, 2 * w + 3, 37})
        {
            if (n < 0)
                continue;
            const Mat Pn = P.rowRange(0, n), Ln = L.rowRange(0, n);
            const BatchResult ref = runBatch(poly4::P4P_BATCH_SCALAR, Pn, Ln), got = runBatch(path, Pn, Ln);
            EXPECT_EQ(got.X.rows, n);
            EXPECT_EQ(got.count, n) << poly4::p4pBatchPathName(path) << " n=" << n;
            if (n > 0)
                expectSameAsScalar(ref, got, std::string(poly4::p4pBatchPathName(path)) + " n=" + std::to_string(n));
        }
    }
}

TEST(Poly4_Batch, threads_do_not_change_the_result)
{
    Mat P, L;
    randomQuads(20000, 1.0, 3, P, L);
    const int threads = getNumThreads();
    setNumThreads(1);
    const BatchResult one = runBatch(poly4::P4P_BATCH_AUTO, P, L);
    setNumThreads(4);
    const BatchResult many = runBatch(poly4::P4P_BATCH_AUTO, P, L);
    setNumThreads(threads);
    EXPECT_EQ(one.count, many.count);
    EXPECT_EQ(cv::norm(one.X, many.X, NORM_INF), 0);
    EXPECT_EQ(cv::norm(one.ok, many.ok, NORM_INF), 0);
    // +inf residuals compare equal to themselves
    EXPECT_TRUE(std::equal(one.E.begin<double>(), one.E.end<double>(), many.E.begin<double>()));
}

TEST(Poly4_Batch, example38_on_every_path)
{
    // P = (0,0,0) (1,0,0) (1,1,0) (0,0,3); the paper's depths along L_3 are 1, 5/3, 4/3, 3
    const double P[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 3};
    const double L[12] = {2, 1, 1, 17, 9, 13, 11, 12, 15, 8, -11, 16};
    const Vec3d l3(8, -11, 16), u3 = l3 / cv::norm(l3);
    const double z[4] = {1, 5.0 / 3, 4.0 / 3, 3};
    std::vector<int> paths = supportedSimdPaths();
    paths.push_back(poly4::P4P_BATCH_SCALAR);
    for (int path : paths)
    {
        const BatchResult r = runBatch(path, Mat(1, 12, CV_64F, (void*)P), Mat(1, 12, CV_64F, (void*)L));
        ASSERT_EQ(r.count, 1) << poly4::p4pBatchPathName(path);
        for (int i = 0; i < 4; i++)
        {
            const Vec3d X(r.X.ptr<double>(0) + 3 * i);
            EXPECT_NEAR(X.dot(u3), z[i], 1e-12) << poly4::p4pBatchPathName(path) << " point " << i;
            const Vec3d l(L + 3 * i);
            EXPECT_NEAR(cv::norm(X.cross(l)) / cv::norm(l), 0, 1e-12) << "point " << i << " is off its ray";
        }
        EXPECT_LT(r.E.at<double>(0), 1e-14);
    }
}

TEST(Poly4_Batch, layouts_and_float_input)
{
    Mat P, L;
    randomQuads(10, 0.0, 9, P, L);
    Mat X0, E0;
    ASSERT_EQ(poly4::solveP4PBatch(P, L, X0, E0), 10);
    // N x 4 3-channel, and vector<Point3d> of 4N points
    Mat X1, E1;
    poly4::solveP4PBatch(P.reshape(3, 10), L.reshape(3, 10), X1, E1);
    EXPECT_EQ(cv::norm(X0, X1, NORM_INF), 0);
    const Mat P3 = P.reshape(3, 40), L3 = L.reshape(3, 40);
    std::vector<Point3d> Pv(P3.begin<Point3d>(), P3.end<Point3d>()), Lv(L3.begin<Point3d>(), L3.end<Point3d>());
    Mat X2, E2;
    poly4::solveP4PBatch(Pv, Lv, X2, E2);
    EXPECT_EQ(cv::norm(X0, X2, NORM_INF), 0);
    // float input is converted: the points still agree to float precision
    Mat Pf, Lf, X3, E3;
    P.convertTo(Pf, CV_32F);
    L.convertTo(Lf, CV_32F);
    EXPECT_EQ(poly4::solveP4PBatch(Pf, Lf, X3, E3), 10);
    EXPECT_LT(cv::norm(X0, X3, NORM_INF), 1e-3);
}

TEST(Poly4_Batch, degenerate_tuples_are_invalid)
{
    Mat P, L;
    randomQuads(3, 0.0, 13, P, L);
    P.row(0).colRange(3, 6).copyTo(P.row(0).colRange(0, 3));
    P.row(0).colRange(3, 6).copyTo(P.row(0).colRange(6, 9));
    P.row(0).colRange(3, 6).copyTo(P.row(0).colRange(9, 12));  // all four object points equal
    L.row(1).colRange(0, 3) = Scalar(0);                          // a zero ray
    std::vector<int> paths = supportedSimdPaths();
    paths.push_back(poly4::P4P_BATCH_SCALAR);
    for (int path : paths)
    {
        const BatchResult r = runBatch(path, P, L);
        EXPECT_EQ(r.count, 1) << poly4::p4pBatchPathName(path);
        EXPECT_EQ(r.ok.at<uchar>(0), 0);
        EXPECT_EQ(r.ok.at<uchar>(1), 0);
        EXPECT_EQ(r.ok.at<uchar>(2), 1);
        EXPECT_TRUE(std::isinf(r.E.at<double>(0)) && std::isinf(r.E.at<double>(1)));
        EXPECT_EQ(cv::norm(r.X.row(0), NORM_INF), 0);
    }
}

// The kernels have no separate finiteness check: a NaN or an infinity in any of the 24 inputs of a
// tuple has to fail the invariants' own checks, on every path, for solveP4PBatch to name that tuple.
TEST(Poly4_Batch, every_non_finite_coordinate_is_named)
{
    Mat P, L;
    randomQuads(11, 0.0, 21, P, L);  // 11 tuples: a full block and a tail on every path
    std::vector<int> paths = supportedSimdPaths();
    paths.push_back(poly4::P4P_BATCH_SCALAR);
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), HUGE_VAL, -HUGE_VAL};
    const int saved = poly4::getRequestedP4PBatchPath();
    for (int path : paths)
    {
        poly4::setP4PBatchPath(path);
        for (int coordinate = 0; coordinate < 24; coordinate++)
            for (double value : bad)
                for (int tuple : {2, 10})
                {
                    Mat Pb = P.clone(), Lb = L.clone(), X, E;
                    (coordinate < 12 ? Pb : Lb).at<double>(tuple, coordinate % 12) = value;
                    const std::string expected = "NaN or Inf in 4-tuple " + std::to_string(tuple);
                    SCOPED_TRACE(std::string(poly4::p4pBatchPathName(path)) + " coordinate " + std::to_string(coordinate) +
                                 " value " + std::to_string(value));
                    expectCvError([&] { poly4::solveP4PBatch(Pb, Lb, X, E); }, expected.c_str());
                }
    }
    poly4::setP4PBatchPath(saved);
}

TEST(Poly4_Batch, bad_arguments)
{
    Mat P, L, X, E;
    randomQuads(4, 0.0, 1, P, L);
    expectCvError([&] { poly4::solveP4PBatch(P, L.rowRange(0, 3), X, E); }, "4 object 4-tuples but 3 ray 4-tuples");
    expectCvError([&] { poly4::solveP4PBatch(P.colRange(0, 10), L, X, E); }, "12 numbers per 4-tuple");
    Mat Pi;
    P.convertTo(Pi, CV_32S);
    expectCvError([&] { poly4::solveP4PBatch(Pi, L, X, E); }, "must be CV_64F or CV_32F");
    Mat Pn = P.clone();
    Pn.at<double>(2, 5) = std::numeric_limits<double>::quiet_NaN();
    expectCvError([&] { poly4::solveP4PBatch(Pn, L, X, E); }, "NaN or Inf in 4-tuple 2");
    expectCvError([&] { poly4::solveP4PBatch(P, L, X, E, noArray(), 0); }, "solutionsPerTuple must be in 1..16");
    expectCvError([&] { poly4::solveP4PBatch(P, L, noArray(), E); }, "required outputs");
    Mat wide(4, 24, CV_64F), roi = wide.colRange(0, 12);  // preallocated but not continuous
    expectCvError([&] { poly4::solveP4PBatch(P, L, roi, E); }, "must be continuous");
    expectCvError([&] { poly4::setP4PBatchPath(17); }, "unknown path 17");
    for (int p = poly4::P4P_BATCH_SCALAR; p <= poly4::P4P_BATCH_AVX512_256; p++)
        if (!poly4::isP4PBatchPathSupported(p))
            expectCvError([&] { poly4::setP4PBatchPath(p); }, "not supported");
}

TEST(Poly4_Batch, auto_picks_the_widest_supported_path)
{
    PathGuard guard;
    poly4::setP4PBatchPath(poly4::P4P_BATCH_AUTO);
    const int chosen = poly4::getP4PBatchPath();
    EXPECT_NE(chosen, poly4::P4P_BATCH_AUTO);
    for (int p = chosen + 1; p <= poly4::P4P_BATCH_AVX512; p++)
        EXPECT_FALSE(poly4::isP4PBatchPathSupported(p)) << poly4::p4pBatchPathName(p);
    if (checkHardwareSupport(CV_CPU_AVX512_SKX))
    {
        EXPECT_EQ(chosen, poly4::P4P_BATCH_AVX512);
    }
    else if (checkHardwareSupport(CV_CPU_AVX2) && checkHardwareSupport(CV_CPU_FMA3))
    {
        EXPECT_EQ(chosen, poly4::P4P_BATCH_AVX2);
    }
}

// up to 4 tuples (solvePnP's 4 choices of L_3) AUTO runs a 4-lane path: on an AVX-512 CPU the
// avx512_256 build, on an AVX2 one AVX2; and it gives that path's results
TEST(Poly4_Batch, auto_takes_the_4_lane_path_for_up_to_4_tuples)
{
    PathGuard guard;
    poly4::setP4PBatchPath(poly4::P4P_BATCH_AUTO);
    const bool avx512 = poly4::isP4PBatchPathSupported(poly4::P4P_BATCH_AVX512);
    if (avx512)
    {
        EXPECT_EQ(poly4::getP4PBatchPath(1), poly4::P4P_BATCH_AVX512_256);
        EXPECT_EQ(poly4::getP4PBatchPath(4), poly4::P4P_BATCH_AVX512_256);
        EXPECT_EQ(poly4::getP4PBatchPath(5), poly4::P4P_BATCH_AVX512);
    }
    else if (poly4::isP4PBatchPathSupported(poly4::P4P_BATCH_AVX2))
    {
        EXPECT_EQ(poly4::getP4PBatchPath(4), poly4::P4P_BATCH_AVX2);
    }
    EXPECT_EQ(poly4::getP4PBatchPath(), poly4::getP4PBatchPath(1 << 20));
    expectCvError([] { poly4::getP4PBatchPath(-1); }, "batchSize must be >= 0");
    // a forced path is every size's
    poly4::setP4PBatchPath(poly4::P4P_BATCH_SCALAR);
    EXPECT_EQ(poly4::getP4PBatchPath(4), poly4::P4P_BATCH_SCALAR);
    if (!avx512)
        GTEST_SKIP() << "no AVX-512 on this CPU or build: the path choice of small batches is AVX2's or baseline's";
    Mat P, L;
    randomQuads(40, 1.0, 9, P, L);
    for (int n : {1, 3, 4, 5})
    {
        const Mat Pn = P.rowRange(0, n), Ln = L.rowRange(0, n);
        const BatchResult automatic = runBatch(poly4::P4P_BATCH_AUTO, Pn, Ln);
        const int expected = n <= 4 ? poly4::P4P_BATCH_AVX512_256 : poly4::P4P_BATCH_AVX512;
        const BatchResult forced = runBatch(expected, Pn, Ln);
        EXPECT_EQ(cv::norm(automatic.X, forced.X, NORM_INF), 0) << "n = " << n;
        EXPECT_EQ(cv::norm(automatic.E, forced.E, NORM_INF), 0) << "n = " << n;
    }
}

// the requested path is what a caller saves and restores: AUTO stays AUTO (restoring the resolved path
// would force it on every batch size)
TEST(Poly4_Batch, requested_path_round_trips_auto)
{
    PathGuard guard;
    poly4::setP4PBatchPath(poly4::P4P_BATCH_AUTO);
    EXPECT_EQ(poly4::getRequestedP4PBatchPath(), poly4::P4P_BATCH_AUTO);
    const int resolved = poly4::getP4PBatchPath();
    const int saved = poly4::getRequestedP4PBatchPath();
    poly4::setP4PBatchPath(poly4::P4P_BATCH_SCALAR);
    EXPECT_EQ(poly4::getRequestedP4PBatchPath(), poly4::P4P_BATCH_SCALAR);
    EXPECT_EQ(poly4::getP4PBatchPath(), poly4::P4P_BATCH_SCALAR);
    poly4::setP4PBatchPath(saved);
    EXPECT_EQ(poly4::getRequestedP4PBatchPath(), poly4::P4P_BATCH_AUTO);
    EXPECT_EQ(poly4::getP4PBatchPath(), resolved);
}

// CTest runs this with POLY4_BATCH_PATH set (test/CMakeLists.txt); alone it has nothing to check
TEST(Poly4_Batch, environment_variable_chooses_the_path)
{
    const char* env = std::getenv("POLY4_BATCH_PATH");
    if (!env)
        GTEST_SKIP() << "POLY4_BATCH_PATH is not set";
    int expected = -1;
    for (int p = poly4::P4P_BATCH_SCALAR; p <= poly4::P4P_BATCH_AVX512_256; p++)
        if (std::string(env) == poly4::p4pBatchPathName(p))
            expected = p;
    ASSERT_GE(expected, 0) << env;
    if (!poly4::isP4PBatchPathSupported(expected))
    {
        expectCvError([] { poly4::getP4PBatchPath(); }, "not supported by this CPU or build");
        return;
    }
    EXPECT_EQ(poly4::getP4PBatchPath(), expected);
    EXPECT_EQ(poly4::getRequestedP4PBatchPath(), expected);
    Mat P, L, X, E;
    randomQuads(50, 0.0, 21, P, L);
    EXPECT_EQ(poly4::solveP4PBatch(P, L, X, E), 50);
}

}}  // namespace opencv_test
