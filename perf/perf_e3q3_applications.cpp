// P4Pf and hand-eye calibration with known translation on E3Q3, per call, beside the peers on the same
// data: PoseLib's p4pf (built with -DPOLY4_POSELIB_SOURCE_DIR=<a PoseLib checkout>), and
// cv::calibrateHandEye (TSAI, PARK), which needs the gripper rotations as well (OpenCV 4's calib3d; in
// OpenCV 5 it is the calib module's, which poly4 does not depend on). Names follow OpenCV's
// perf layout: P4Pf/<entry>/algo:<solver>, PnPf/<entry>/..., HandEye/<entry>/motions:<m>/algo:<solver>.
#include "perf_precomp.hpp"
#include "hand_eye_stations.hpp"

#include <map>

#ifdef POLY4_HAVE_POSELIB
#include <PoseLib/solvers/p4pf.h>
#endif

namespace opencv_perf { namespace {

const int kProblems = 256;  // cycled through, so that no branch predictor learns one problem

const std::vector<poly4_data::FocalScene>& focalScenes(int points, double noise)
{
    static std::map<std::pair<int, double>, std::vector<poly4_data::FocalScene>> all;
    auto& scenes = all[{points, noise}];
    if (scenes.empty())
    {
        RNG rng(400 + points);
        for (int k = 0; k < kProblems; k++)
            scenes.push_back(poly4_data::randomFocalScene(rng, points, noise));
    }
    return scenes;
}

// the minimal solver alone: object points and pixels (relative to the principal point) in
void minimalP4PfRows(benchmark::State& state)
{
    const auto& scenes = focalScenes(4, 0.5);
    Matx33d R[8];
    Vec3d t[8];
    double f[8];
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::e3q3::solveP4Pf(scenes[i].X.data(), scenes[i].u.data(), R, t, f));
        i = (i + 1) % scenes.size();
    }
}

// solveP4Pf's InputArray entry, rvecs and tvecs as std::vector<Mat>
void solveP4PfRows(benchmark::State& state)
{
    const auto& scenes = focalScenes(4, 0.5);
    std::vector<Mat> rvecs, tvecs;
    Mat focals;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::solveP4Pf(scenes[i].X, scenes[i].u, rvecs, tvecs, focals));
        i = (i + 1) % scenes.size();
    }
}

// the batch, per problem
void solveP4PfBatchRows(benchmark::State& state)
{
    const auto& scenes = focalScenes(4, 0.5);
    const int n = static_cast<int>(scenes.size());
    Mat X(n, 12, CV_64F), u(n, 8, CV_64F);
    for (int r = 0; r < n; r++)
        for (int i = 0; i < 4; i++)
        {
            for (int k = 0; k < 3; k++)
                X.at<double>(r, 3 * i + k) = scenes[r].X[i][k];
            u.at<double>(r, 2 * i) = scenes[r].u[i][0];
            u.at<double>(r, 2 * i + 1) = scenes[r].u[i][1];
        }
    Mat poses, counts;
    for (auto _ : state)
        benchmark::DoNotOptimize(poly4::solveP4PfBatch(X, u, poses, counts));
    state.counters["ns_per_problem"] =
        benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void solvePnPfRows(benchmark::State& state)
{
    const auto& scenes = focalScenes(static_cast<int>(state.range(0)), 0.5);
    Mat rvec, tvec;
    double f = 0;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::solvePnPf(scenes[i].X, scenes[i].u, Point2d(), rvec, tvec, f));
        i = (i + 1) % scenes.size();
    }
}

// N points, 30% of them moved 20-200 px
void solvePnPfRansacRows(benchmark::State& state)
{
    const int n = static_cast<int>(state.range(0));
    std::vector<poly4_data::FocalScene> scenes = focalScenes(n, 0.5);
    RNG rng(5);
    for (auto& s : scenes)
        for (int k = 0; k < 3 * n / 10; k++)
            s.u[k] += Vec2d(rng.uniform(20.0, 200.0), rng.uniform(-200.0, -20.0));
    poly4::RansacParams params;
    params.threshold = 3;
    params.maxIterations = 1000;
    Mat rvec, tvec, inliers;
    double f = 0;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::solvePnPfRansac(scenes[i].X, scenes[i].u, Point2d(), rvec, tvec, f, inliers, params));
        i = (i + 1) % scenes.size();
    }
}

#ifdef POLY4_HAVE_POSELIB
void poselibP4PfRows(benchmark::State& state)
{
    const auto& scenes = focalScenes(4, 0.5);
    std::vector<std::vector<Eigen::Vector2d>> x(scenes.size());
    std::vector<std::vector<Eigen::Vector3d>> X(scenes.size());
    for (size_t s = 0; s < scenes.size(); s++)
        for (int k = 0; k < 4; k++)
        {
            x[s].emplace_back(scenes[s].u[k][0], scenes[s].u[k][1]);
            X[s].emplace_back(scenes[s].X[k][0], scenes[s].X[k][1], scenes[s].X[k][2]);
        }
    std::vector<poselib::CameraPose> poses;
    std::vector<double> focals;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poselib::p4pf(x[i], X[i], &poses, &focals, true));
        i = (i + 1) % x.size();
    }
}
#endif

// stations of the simulated arm (three for two motions), their motions, and cv::calibrateHandEye's inputs
struct HandEyeData
{
    std::vector<std::vector<Matx33d>> RA;
    std::vector<std::vector<Vec3d>> tA, tB;
    std::vector<std::vector<Mat>> Rg, tg, Rt, tt;
};

const HandEyeData& handEyeData(int motions)
{
    static std::map<int, HandEyeData> all;
    HandEyeData& d = all[motions];
    if (!d.RA.empty())
        return d;
    RNG rng(500 + motions);
    for (int k = 0; k < kProblems; k++)
    {
        const poly4_data::Stations s = poly4_data::randomStations(rng, motions + 1);
        std::vector<Matx33d> RA;
        std::vector<Vec3d> tA, tB;
        poly4_data::motionsFrom(s, s.targetToCamera, RA, tA, tB);
        d.RA.push_back(RA);
        d.tA.push_back(tA);
        d.tB.push_back(tB);
        std::vector<Mat> Rg, tg, Rt, tt;
        for (size_t j = 0; j < s.gripperToBase.size(); j++)
        {
            Rg.push_back(Mat(s.gripperToBase[j].R, true));
            tg.push_back(Mat(s.gripperToBase[j].t, true));
            Rt.push_back(Mat(s.targetToCamera[j].R, true));
            tt.push_back(Mat(s.targetToCamera[j].t, true));
        }
        d.Rg.push_back(Rg);
        d.tg.push_back(tg);
        d.Rt.push_back(Rt);
        d.tt.push_back(tt);
    }
    return d;
}

void minimalHandEyeRows(benchmark::State& state)
{
    const HandEyeData& d = handEyeData(2);
    Matx33d R[8];
    Vec3d t[8];
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::e3q3::handEyeKnownTranslation(d.RA[i].data(), d.tA[i].data(), d.tB[i].data(), R, t));
        i = (i + 1) % d.RA.size();
    }
}

void calibrateHandEyeKnownTranslationRows(benchmark::State& state)
{
    const HandEyeData& d = handEyeData(static_cast<int>(state.range(0)));
    std::vector<Mat> R, t;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::calibrateHandEyeKnownTranslation(d.RA[i], d.tA[i], d.tB[i], R, t));
        i = (i + 1) % d.RA.size();
    }
}

#if CV_VERSION_MAJOR < 5
void calibrateHandEyeRows(benchmark::State& state, HandEyeCalibrationMethod method)
{
    const HandEyeData& d = handEyeData(static_cast<int>(state.range(0)));
    Mat R, t;
    size_t i = 0;
    for (auto _ : state)
    {
        calibrateHandEye(d.Rg[i], d.tg[i], d.Rt[i], d.tt[i], R, t, method);
        benchmark::DoNotOptimize(R.data);
        i = (i + 1) % d.RA.size();
    }
}
#endif

const int registered = [] {
    asMedian(benchmark::RegisterBenchmark("P4Pf/minimal/algo:E3Q3", minimalP4PfRows));
#ifdef POLY4_HAVE_POSELIB
    asMedian(benchmark::RegisterBenchmark("P4Pf/minimal/algo:PoseLib_p4pf", poselibP4PfRows));
#endif
    asMedian(benchmark::RegisterBenchmark("P4Pf/solveP4Pf/algo:E3Q3", solveP4PfRows));
    asMedian(benchmark::RegisterBenchmark("P4Pf/solveP4PfBatch/problems:256/algo:E3Q3", solveP4PfBatchRows));
    asMedian(benchmark::RegisterBenchmark("PnPf/solvePnPf/algo:E3Q3", solvePnPfRows)->ArgName("n")->Arg(20)->Arg(100));
    asMedian(benchmark::RegisterBenchmark("PnPf/solvePnPfRansac/outliers:30/algo:E3Q3", solvePnPfRansacRows)
                 ->ArgName("n")->Arg(100)->Arg(1000));
    asMedian(benchmark::RegisterBenchmark("HandEye/minimal/motions:2/algo:E3Q3", minimalHandEyeRows));
    asMedian(benchmark::RegisterBenchmark("HandEye/calibrateHandEyeKnownTranslation/algo:E3Q3",
                                          calibrateHandEyeKnownTranslationRows)->ArgName("motions")->Arg(2)->Arg(8));
#if CV_VERSION_MAJOR < 5
    asMedian(benchmark::RegisterBenchmark("HandEye/calibrateHandEye/algo:TSAI", calibrateHandEyeRows, CALIB_HAND_EYE_TSAI)
                 ->ArgName("motions")->Arg(2)->Arg(8));
    asMedian(benchmark::RegisterBenchmark("HandEye/calibrateHandEye/algo:PARK", calibrateHandEyeRows, CALIB_HAND_EYE_PARK)
                 ->ArgName("motions")->Arg(2)->Arg(8));
#endif
    return 0;
}();

}}  // namespace opencv_perf
