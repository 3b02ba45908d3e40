// Prints what the parts of the SOLVEPNP_POLY4 RANSAC earn, on fixed scenes (test/ransac_scenes.hpp):
// each configuration (the default; no seed rejection; no local optimisation; families of seeds that
// share a triple, united or not) with its success rate (rotation < 1 deg, translation < 1 %), median
// rotation error, mean time per call and the work counted by RansacStats.
//
//   poly4_ransac_study [--threshold=3] [scenes=200] [N=1000] [outlier rates...=0.5 0.7]
#include "ransac_scenes.hpp"

#include <opencv2/poly4.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace opencv_test;

namespace {

struct Config
{
    const char* name;
    double rejection, uniting;
    bool lo;
    int seedsPerFamily;
};

void runConfig(const Config& c, const std::vector<RansacScene>& scenes, double threshold)
{
    int ok = 0;
    double seconds = 0;
    long poses = 0, scored = 0, rejected = 0, seeds = 0, united = 0;
    std::vector<double> rot;
    for (size_t k = 0; k < scenes.size(); k++)
    {
        const RansacScene& s = scenes[k];
        cv::poly4::RansacParams p;
        p.threshold = threshold;
        p.confidence = 0.999;
        p.maxIterations = 100000;
        p.randomSeed = static_cast<int>(k);
        p.seedRejection = c.rejection;
        p.unitingTolerance = c.uniting;
        p.localOptimization = c.lo;
        p.seedsPerFamily = c.seedsPerFamily;
        cv::poly4::RansacStats st;
        cv::Vec3d r, t;
        std::vector<int> inliers;
        const auto t0 = std::chrono::steady_clock::now();
        const bool found = cv::poly4::solvePnPRansac(s.objectPoints, s.imagePoints, s.K, cv::noArray(), r, t, inliers, p, &st);
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double re = 180, te = 1;
        if (found)
            ransacPoseErrors(s, r, t, re, te);
        ok += re < 1 && te < 0.01;
        rot.push_back(re);
        poses += st.poses;
        scored += st.posesScored;
        rejected += st.seedsRejected;
        seeds += st.seedsDrawn;
        united += st.seedsUnited;
    }
    std::nth_element(rot.begin(), rot.begin() + rot.size() / 2, rot.end());
    const double m = static_cast<double>(scenes.size());
    std::printf("| %s | %.1f | %.4f | %.3f | %.0f | %.0f%% | %.1f | %.1f | %.1f |\n", c.name, 100.0 * ok / m,
                rot[rot.size() / 2], seconds / m * 1e3, seeds / m, seeds ? 100.0 * rejected / seeds : 0.0,
                united / m, poses / m, scored / m);
}

}  // namespace

int main(int argc, char** argv)
{
    double threshold = 3;
    if (argc > 1 && std::string(argv[1]).rfind("--threshold=", 0) == 0)
    {
        threshold = std::atof(argv[1] + 12);
        argv++;
        argc--;
    }
    const int count = argc > 1 ? std::atoi(argv[1]) : 200;
    const int n = argc > 2 ? std::atoi(argv[2]) : 1000;
    std::vector<double> rates;
    for (int a = 3; a < argc; a++)
        rates.push_back(std::atof(argv[a]));
    if (rates.empty())
        rates = {0.5, 0.7};
    const Config configs[] = {
        {"default: independent seeds, rejection, LO", 3, 3, true, 1}, {"no seed rejection", 0, 3, true, 1},
        {"no LO", 3, 3, false, 1},
        {"families of 2, uniting", 3, 3, true, 2},
        {"families of 4, uniting", 3, 3, true, 4},
        {"families of 4, no uniting", 3, 0, true, 4},
        {"families of 8, uniting", 3, 3, true, 8}};
    for (bool planar : {false, true})
        for (double rate : rates)
        {
            cv::RNG rng(20261217);
            std::vector<RansacScene> scenes;
            for (int k = 0; k < count; k++)
                scenes.push_back(makeRansacScene(rng, n, rate, 1.0, planar));
            std::printf("\n### %s, N = %d, %.0f%% outliers, 1 px, threshold %g px, confidence 0.999, %d scenes\n\n",
                        planar ? "planar" : "non-planar", n, rate * 100, threshold, count);
            std::printf("| configuration | success %% | rotation median deg | ms per call | seeds | rejected | united | poses | scored in full |\n|---|---|---|---|---|---|---|---|---|\n");
            for (const Config& c : configs)
                runConfig(c, scenes, threshold);
        }
    return 0;
}
