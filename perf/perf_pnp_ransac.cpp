// solvePnPRansac per call: POLY4 beside cv::solvePnPRansac's default kernel, SOLVEPNP_AP3P,
// USAC_DEFAULT, USAC_MAGSAC and USAC_ACCURATE, on the same scenes (the layout of OpenCV's
// modules/calib3d/perf/perf_pnp.cpp: a method and the problem as parameters). Scenes of
// test/ransac_scenes.hpp (non-planar, 1 px noise), N = 100, 1000, 10000, 30 / 50 / 70% outliers,
// threshold 3 px, confidence 0.999; each iteration solves the next of kScenes scenes.
#include "perf_precomp.hpp"

#include "ransac_scenes.hpp"

namespace opencv_perf { namespace {

using opencv_test::RansacScene;

constexpr int kScenes = 16;
constexpr double kThreshold = 3.0, kConfidence = 0.999;
constexpr int kMaxIterations = 100000;

enum RansacMethod { POLY4, RANSAC_DEFAULT, RANSAC_AP3P, USAC_DEFAULT_, USAC_MAGSAC_, USAC_ACCURATE_ };
const char* const kRansacNames[] = {"POLY4", "RANSAC", "RANSAC_AP3P", "USAC_DEFAULT", "USAC_MAGSAC", "USAC_ACCURATE"};

UsacParams usacParams(RansacMethod m)
{
    UsacParams p;
    p.threshold = kThreshold;
    p.confidence = kConfidence;
    p.maxIterations = kMaxIterations;
    p.sampler = SAMPLING_UNIFORM;
    p.score = SCORE_METHOD_MSAC;
    p.loMethod = LOCAL_OPTIM_INNER_LO;
    if (m == USAC_MAGSAC_)
    {
        p.score = SCORE_METHOD_MAGSAC;
        p.loMethod = LOCAL_OPTIM_SIGMA;
    }
    if (m == USAC_ACCURATE_)
        p.loMethod = LOCAL_OPTIM_GC;
    return p;
}

bool solveOnce(RansacMethod m, const RansacScene& s, Mat& rvec, Mat& tvec, Mat& inliers)
{
    switch (m)
    {
    case POLY4:
        return poly4::solvePnPRansac(s.objectPoints, s.imagePoints, s.K, noArray(), rvec, tvec, false, kMaxIterations,
                                     static_cast<float>(kThreshold), kConfidence, inliers, poly4::SOLVEPNP_POLY4);
    case RANSAC_DEFAULT:
    case RANSAC_AP3P:
        return cv::solvePnPRansac(s.objectPoints, s.imagePoints, s.K, noArray(), rvec, tvec, false, kMaxIterations,
                                  static_cast<float>(kThreshold), kConfidence, inliers,
                                  m == RANSAC_AP3P ? SOLVEPNP_AP3P : SOLVEPNP_ITERATIVE);
    default:
    {
        Mat K(s.K);
        return cv::solvePnPRansac(s.objectPoints, s.imagePoints, K, noArray(), rvec, tvec, inliers, usacParams(m));
    }
    }
}

void PnPRansac(benchmark::State& state, RansacMethod m, int n, double outliers)
{
    RNG rng(4242 + n + static_cast<int>(outliers * 100));
    std::vector<RansacScene> scenes;
    for (int k = 0; k < kScenes; k++)
        scenes.push_back(opencv_test::makeRansacScene(rng, n, outliers, 1.0, false));
    Mat rvec, tvec, inliers;
    int k = 0, succeeded = 0, calls = 0;
    for (auto _ : state)
    {
        const RansacScene& s = scenes[k];
        k = (k + 1) % kScenes;
        bool ok = solveOnce(m, s, rvec, tvec, inliers);
        if (ok)
        {
            double rot, trans;
            opencv_test::ransacPoseErrors(s, Vec3d(rvec), Vec3d(tvec), rot, trans);
            ok = rot < 1 && trans < 0.01;
        }
        succeeded += ok;
        calls++;
    }
    state.counters["success"] = calls ? static_cast<double>(succeeded) / calls : 0;
}

const int registered = [] {
    for (int n : {100, 1000, 10000})
        for (double outliers : {0.3, 0.5, 0.7})
            for (int m = POLY4; m <= USAC_ACCURATE_; m++)
            {
                // OpenCV's RANSAC with its default kernel takes seconds a call at 70% outliers
                if (m == RANSAC_DEFAULT && outliers > 0.6 && n >= 1000)
                    continue;
                const std::string name = "PnPRansac/solvePnPRansac/n:" + std::to_string(n) + "/outliers:" +
                                         std::to_string(static_cast<int>(outliers * 100)) + "/algo:" + kRansacNames[m];
                asMedian(benchmark::RegisterBenchmark(name.c_str(), PnPRansac, RansacMethod(m), n, outliers))
                    ->Unit(benchmark::kMillisecond)->MinTime(0.2);
            }
    return 0;
}();

}}  // namespace opencv_perf
