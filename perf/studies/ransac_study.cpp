// Prints what the parts of the SOLVEPNP_POLY4 RANSAC earn, on fixed scenes (test/ransac_scenes.hpp):
// each configuration (the default; no seed rejection; no local optimisation; families of seeds that
// share a triple, united or not; 3-point seeds by E3Q3's P3P) with its success rate (rotation < 1 deg, translation < 1 %), median
// rotation error, mean time per call and the work counted by RansacStats. The configurations run
// in turn on each scene, after an untimed call, in an order that rotates from scene to scene.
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
    int solver = cv::poly4::SOLVEPNP_POLY4;  // the seeds' solver (RansacParams::solver)
};

struct Tally
{
    int ok = 0;
    double seconds = 0;
    long poses = 0, scored = 0, rejected = 0, seeds = 0, united = 0;
    std::vector<double> rot;
};

// one call of configuration c on scene k, added to its tally
void runOnce(const Config& c, const RansacScene& s, int k, double threshold, Tally& tally)
{
    cv::poly4::RansacParams p;
    p.threshold = threshold;
    p.confidence = 0.999;
    p.maxIterations = 100000;
    p.randomSeed = k;
    p.seedRejection = c.rejection;
    p.unitingTolerance = c.uniting;
    p.localOptimization = c.lo;
    p.seedsPerFamily = c.seedsPerFamily;
    p.solver = c.solver;
    cv::poly4::RansacStats st;
    cv::Vec3d r, t;
    std::vector<int> inliers;
    const auto t0 = std::chrono::steady_clock::now();
    const bool found = cv::poly4::solvePnPRansac(s.objectPoints, s.imagePoints, s.K, cv::noArray(), r, t, inliers, p, &st);
    tally.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double re = 180, te = 1;
    if (found)
        ransacPoseErrors(s, r, t, re, te);
    tally.ok += re < 1 && te < 0.01;
    tally.rot.push_back(re);
    tally.poses += st.poses;
    tally.scored += st.posesScored;
    tally.rejected += st.seedsRejected;
    tally.seeds += st.seedsDrawn;
    tally.united += st.seedsUnited;
}

void printRow(const Config& c, Tally& tally, int scenes)
{
    std::vector<double>& rot = tally.rot;
    std::nth_element(rot.begin(), rot.begin() + rot.size() / 2, rot.end());
    const double m = scenes;
    std::printf("| %s | %.1f | %.4f | %.3f | %.0f | %.0f%% | %.1f | %.1f | %.1f |\n", c.name, 100.0 * tally.ok / m,
                rot[rot.size() / 2], tally.seconds / m * 1e3, tally.seeds / m,
                tally.seeds ? 100.0 * tally.rejected / tally.seeds : 0.0, tally.united / m, tally.poses / m,
                tally.scored / m);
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
        {"families of 8, uniting", 3, 3, true, 8},
        {"P3P seeds (SOLVEPNP_P3P_E3Q3), rejection, LO", 3, 3, true, 1, cv::poly4::SOLVEPNP_P3P_E3Q3}};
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
            // every configuration on one scene before the next scene, so that the machine's drift in
            // speed falls on all of them alike; an untimed call first brings the scene into the caches
            // (the first configuration would otherwise pay for that alone), and the order rotates
            const int nConfigs = static_cast<int>(sizeof(configs) / sizeof(configs[0]));
            std::vector<Tally> tallies(nConfigs);
            for (int k = 0; k < count; k++)
            {
                Tally warmUp;
                runOnce(configs[0], scenes[k], k, threshold, warmUp);
                for (int j = 0; j < nConfigs; j++)
                {
                    const int c = (j + k) % nConfigs;
                    runOnce(configs[c], scenes[k], k, threshold, tallies[c]);
                }
            }
            for (int c = 0; c < nConfigs; c++)
                printRow(configs[c], tallies[c], count);
        }
    return 0;
}
