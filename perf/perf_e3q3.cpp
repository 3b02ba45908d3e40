// E3Q3 and its P3P per call, beside the peers on the same data: OpenCV's P3P and AP3P through
// cv::solveP3P, and (built with -DPOLY4_POSELIB_SOURCE_DIR=<a PoseLib checkout>) PoseLib's re3q3,
// p3p (Ding et al. 2023) and p3p_lambdatwist. Names follow OpenCV's perf layout:
//   E3Q3/solve3Q3/<systems>/algo:<solver>, P3P/<entry>/algo:<solver>.
#include "perf_precomp.hpp"
#include "e3q3_systems.hpp"

#ifdef POLY4_HAVE_POSELIB
#include <PoseLib/misc/re3q3.h>
#include <PoseLib/solvers/p3p.h>
#include <PoseLib/solvers/p3p_lambdatwist.h>
#endif

namespace opencv_perf { namespace {

const int kProblems = 256;  // cycled through, so that no branch predictor learns one problem

// systems of case k (planted solutions, as the tests build them), or random coefficients (k = 0)
std::vector<std::array<double, 30>> systemsOfCase(int k)
{
    RNG rng(300 + k);
    std::vector<std::array<double, 30>> systems(kProblems);
    for (auto& c : systems)
    {
        if (k == 0)
            for (double& v : c)
                v = rng.uniform(-1.0, 1.0);
        else
            e3q3_systems::plantedSystem(rng, e3q3_systems::canonicalForm(k, 0.7, -1.3),
                                        e3q3_systems::randomPoints(rng, 3, 2.0), c.data());
    }
    return systems;
}

void solve3Q3Rows(benchmark::State& state, int k)
{
    const auto systems = systemsOfCase(k);
    double s[24];
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::e3q3::solve(systems[i].data(), s));
        i = (i + 1) % systems.size();
    }
}

struct P3PData
{
    std::vector<std::array<Vec3d, 3>> X, rays;
    std::vector<std::vector<Point3d>> object;
    std::vector<std::vector<Point2d>> image;
    Matx33d K = Matx33d(800, 0, 320, 0, 800, 240, 0, 0, 1);
};

// the scenes of the P3P tests: points in [-1, 1]^3 at a random pose 4-8 units away, no noise
P3PData p3pData()
{
    P3PData d;
    RNG rng(42);
    for (int n = 0; n < kProblems; n++)
    {
        Matx33d R;
        Vec3d t;
        poly4_data::randomPose(rng, R, t);
        std::array<Vec3d, 3> X, rays;
        std::vector<Point3d> object;
        std::vector<Point2d> image;
        for (int i = 0; i < 3; i++)
        {
            X[i] = poly4_data::randomPoint(rng);
            const Vec3d c = R * X[i] + t;
            rays[i] = c / c[2];
            object.push_back(Point3d(X[i]));
            image.push_back(Point2d(800 * rays[i][0] + 320, 800 * rays[i][1] + 240));
        }
        d.X.push_back(X);
        d.rays.push_back(rays);
        d.object.push_back(object);
        d.image.push_back(image);
    }
    return d;
}

const P3PData& sharedP3PData()
{
    static const P3PData d = p3pData();
    return d;
}

// cv::solveP3P's signature: pixels, K, rvecs and tvecs as std::vector<Mat>
void solveP3PRows(benchmark::State& state, int flag)
{
    const P3PData& d = sharedP3PData();
    auto solve = flag == poly4::SOLVEPNP_P3P_E3Q3 ? &poly4::solveP3P : &cv::solveP3P;
    std::vector<Mat> rvecs, tvecs;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(solve(d.object[i], d.image[i], d.K, noArray(), rvecs, tvecs, flag));
        i = (i + 1) % d.object.size();
    }
}

// the minimal solver alone: object points and rays in, poses out
void minimalP3PRows(benchmark::State& state)
{
    const P3PData& d = sharedP3PData();
    Matx33d R[4];
    Vec3d t[4];
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::e3q3::solveP3P(d.X[i].data(), d.rays[i].data(), R, t));
        i = (i + 1) % d.X.size();
    }
}

// the batch, per system (state's range: the number of systems per call)
void solve3Q3BatchRows(benchmark::State& state)
{
    const auto systems = systemsOfCase(0);
    Mat c(static_cast<int>(systems.size()), 30, CV_64F);
    for (int r = 0; r < c.rows; r++)
        std::copy(systems[r].begin(), systems[r].end(), c.ptr<double>(r));
    Mat solutions, counts;
    for (auto _ : state)
        benchmark::DoNotOptimize(poly4::solve3Q3Batch(c, solutions, counts));
    state.counters["ns_per_system"] =
        benchmark::Counter(static_cast<double>(c.rows), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// solveP3PBatch per triple on a batch path (P4P_BATCH_AUTO: the one the CPU picks)
void solveP3PBatchRows(benchmark::State& state, int path)
{
    const int saved = poly4::getRequestedP4PBatchPath();
    poly4::setP4PBatchPath(path);
    const P3PData& d = sharedP3PData();
    const int n = static_cast<int>(d.X.size());
    Mat X(n, 9, CV_64F), L(n, 9, CV_64F);
    for (int r = 0; r < n; r++)
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 3; k++)
            {
                X.at<double>(r, 3 * i + k) = d.X[r][i][k];
                L.at<double>(r, 3 * i + k) = d.rays[r][i][k];
            }
    Mat poses, counts;
    for (auto _ : state)
        benchmark::DoNotOptimize(poly4::solveP3PBatch(X, L, poses, counts));
    poly4::setP4PBatchPath(saved);
    state.counters["ns_per_triple"] =
        benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

#ifdef POLY4_HAVE_POSELIB
// PoseLib's coefficient order: x^2, xy, xz, y^2, yz, z^2, x, y, z, 1
void re3q3Rows(benchmark::State& state, int k)
{
    const auto systems = systemsOfCase(k);
    std::vector<Eigen::Matrix<double, 3, 10>> coeffs(systems.size());
    const int order[10] = {0, 3, 4, 1, 5, 2, 6, 7, 8, 9};
    for (size_t s = 0; s < systems.size(); s++)
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 10; j++)
                coeffs[s](i, j) = systems[s][10 * i + order[j]];
    Eigen::Matrix<double, 3, 8> solutions;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poselib::re3q3::re3q3(coeffs[i], &solutions));
        i = (i + 1) % coeffs.size();
    }
}

template <int (*Solver)(const std::vector<Eigen::Vector3d>&, const std::vector<Eigen::Vector3d>&,
                        std::vector<poselib::CameraPose>*)>
void poselibP3PRows(benchmark::State& state)
{
    const P3PData& d = sharedP3PData();
    std::vector<std::vector<Eigen::Vector3d>> x(d.X.size()), X(d.X.size());
    for (size_t s = 0; s < d.X.size(); s++)
        for (int i = 0; i < 3; i++)
        {
            x[s].push_back(Eigen::Vector3d(d.rays[s][i][0], d.rays[s][i][1], 1).normalized());
            X[s].push_back(Eigen::Vector3d(d.X[s][i][0], d.X[s][i][1], d.X[s][i][2]));
        }
    std::vector<poselib::CameraPose> poses;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(Solver(x[i], X[i], &poses));
        i = (i + 1) % x.size();
    }
}
#endif

const int registered = [] {
    const char* cases[9] = {"random", "I", "II", "III", "IV", "V", "VI", "VII", "VIII"};
    for (int k = 0; k <= 8; k++)
    {
        const std::string base = std::string("E3Q3/solve3Q3/") + (k == 0 ? "random" : std::string("case:") + cases[k]);
        asMedian(benchmark::RegisterBenchmark((base + "/algo:E3Q3").c_str(), solve3Q3Rows, k));
#ifdef POLY4_HAVE_POSELIB
        asMedian(benchmark::RegisterBenchmark((base + "/algo:PoseLib_re3q3").c_str(), re3q3Rows, k));
#endif
    }
    asMedian(benchmark::RegisterBenchmark("E3Q3/solve3Q3Batch/random:256/algo:E3Q3", solve3Q3BatchRows));
    asMedian(benchmark::RegisterBenchmark("P3P/solveP3PBatch/triples:256/algo:E3Q3", solveP3PBatchRows, int(poly4::P4P_BATCH_AUTO)));
    for (int path : {poly4::P4P_BATCH_SCALAR, poly4::P4P_BATCH_SIMD128, poly4::P4P_BATCH_AVX2, poly4::P4P_BATCH_AVX512,
                     poly4::P4P_BATCH_AVX512_256})
        if (poly4::isP4PBatchPathSupported(path))
        {
            const std::string name = std::string("P3P/solveP3PBatch_path/path:") + poly4::p4pBatchPathName(path) +
                                     "/triples:256/algo:E3Q3";
            asMedian(benchmark::RegisterBenchmark(name.c_str(), solveP3PBatchRows, path));
        }
    asMedian(benchmark::RegisterBenchmark("P3P/solveP3P/algo:E3Q3", solveP3PRows, int(poly4::SOLVEPNP_P3P_E3Q3)));
    asMedian(benchmark::RegisterBenchmark("P3P/solveP3P/algo:AP3P", solveP3PRows, int(SOLVEPNP_AP3P)));
    asMedian(benchmark::RegisterBenchmark("P3P/solveP3P/algo:P3P", solveP3PRows, int(SOLVEPNP_P3P)));
    asMedian(benchmark::RegisterBenchmark("P3P/minimal/algo:E3Q3", minimalP3PRows));
#ifdef POLY4_HAVE_POSELIB
    asMedian(benchmark::RegisterBenchmark("P3P/minimal/algo:PoseLib_p3p", poselibP3PRows<poselib::p3p>));
    asMedian(benchmark::RegisterBenchmark("P3P/minimal/algo:PoseLib_lambdatwist", poselibP3PRows<poselib::p3p_lambdatwist>));
#endif
    return 0;
}();

}}  // namespace opencv_perf
