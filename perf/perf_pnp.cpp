// solvePnP per call: POLY4 and OpenCV's solvers side by side on the same points (the layout of
// OpenCV's modules/calib3d/perf/perf_pnp.cpp: PointsNum_Algo/solvePnP with the point count and the
// method as parameters). Non-planar data for every method that takes it, planar data for IPPE too.
#include "perf_precomp.hpp"

namespace opencv_perf { namespace {

struct Method
{
    const char* name;
    int flag;
    int minPoints;
    bool planarOnly;
};

bool isModuleFlag(int flag)
{
    return flag == poly4::SOLVEPNP_POLY4 || flag == poly4::SOLVEPNP_GAO_TANG;
}

const Method kMethods[] = {
    {"POLY4", poly4::SOLVEPNP_POLY4, 4, false}, {"GAO_TANG", poly4::SOLVEPNP_GAO_TANG, 4, false},
    {"P3P", SOLVEPNP_P3P, 4, false},
    {"AP3P", SOLVEPNP_AP3P, 4, false},         {"EPNP", SOLVEPNP_EPNP, 4, false},
    {"SQPNP", SOLVEPNP_SQPNP, 3, false},        {"ITERATIVE", SOLVEPNP_ITERATIVE, 6, false},
    {"IPPE", SOLVEPNP_IPPE, 4, true},           {"IPPE_SQUARE", SOLVEPNP_IPPE_SQUARE, 4, true},
};

// poly4::solvePnP hands every flag but POLY4 to cv::solvePnP unchanged; the peers are timed through
// cv::solvePnP itself, the call their users make
void PointsNum_Algo_solvePnP(benchmark::State& state, Method m, int n, bool planar)
{
    const PnPData d = makePnPData(n, planar, 0.5, 1000 + n);
    auto solve = isModuleFlag(m.flag) ? &poly4::solvePnP : &cv::solvePnP;
    Mat rvec, tvec;
    for (auto _ : state)
    {
        const bool ok = solve(d.objectPoints, d.imagePoints, d.cameraMatrix, d.distCoeffs, rvec, tvec, false, m.flag);
        benchmark::DoNotOptimize(ok);
    }
}

const int registered = [] {
    for (bool planar : {false, true})
        for (int n : {4, 10, 100, 1000})
            for (const Method& m : kMethods)
            {
                if (n < m.minPoints || (m.planarOnly && !planar) || (m.flag == SOLVEPNP_IPPE_SQUARE) || ((m.flag == SOLVEPNP_P3P || m.flag == SOLVEPNP_AP3P) && n != 4))
                    continue;
                const std::string name = std::string("PointsNum_Algo/solvePnP/") + (planar ? "planar" : "nonplanar") +
                                         "/n:" + std::to_string(n) + "/algo:" + m.name;
                asMedian(benchmark::RegisterBenchmark(name.c_str(), PointsNum_Algo_solvePnP, m, n, planar));
            }
    return 0;
}();

// IPPE_SQUARE needs the 4 corners of a square in its own order: the AprilTag case
void TagCorners_solvePnP(benchmark::State& state, Method m)
{
    const double s = 0.5;
    const std::vector<Point3d> obj = {{-s, s, 0}, {s, s, 0}, {s, -s, 0}, {-s, -s, 0}};
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    std::vector<Point2d> img;
    projectPoints(obj, Vec3d(0.3, -0.2, 0.1), Vec3d(0.1, -0.1, 3.0), K, noArray(), img);
    RNG rng(5);
    for (Point2d& p : img)
        p += Point2d(rng.gaussian(0.5), rng.gaussian(0.5));
    Mat rvec, tvec;
    for (auto _ : state)
    {
        const bool ok = isModuleFlag(m.flag) ? poly4::solvePnP(obj, img, K, noArray(), rvec, tvec, false, m.flag)
                                             : cv::solvePnP(obj, img, K, noArray(), rvec, tvec, false, m.flag);
        benchmark::DoNotOptimize(ok);
    }
}

const int registeredTag = [] {
    for (const Method& m : kMethods)
    {
        if (m.flag == SOLVEPNP_ITERATIVE)
            continue;
        const std::string name = std::string("PointsNum_Algo/solvePnP/tag/n:4/algo:") + m.name;
        asMedian(benchmark::RegisterBenchmark(name.c_str(), TagCorners_solvePnP, m));
    }
    return 0;
}();

// The mean per call over kCases random problems at a given pixel noise, cycled through: the one
// problem above shows the fast path, these show what the staged search costs on average (POLY4
// retries where the refined pose leaves more error than the noise level allows; see estimator/seed_search.cpp)
constexpr int kCases = 64;

void PointsNum_Algo_solvePnP_cases(benchmark::State& state, Method m, int n, bool planar, double noise)
{
    std::vector<PnPData> cases;
    for (int c = 0; c < kCases; c++)
        cases.push_back(makePnPData(n, planar, noise, 5000 + 97 * c + n));
    auto solve = isModuleFlag(m.flag) ? &poly4::solvePnP : &cv::solvePnP;
    Mat rvec, tvec;
    int c = 0;
    for (auto _ : state)
    {
        const PnPData& d = cases[c];
        c = (c + 1) % kCases;
        const bool ok = solve(d.objectPoints, d.imagePoints, d.cameraMatrix, d.distCoeffs, rvec, tvec, false, m.flag);
        benchmark::DoNotOptimize(ok);
    }
}

const int registeredCases = [] {
    for (bool planar : {false, true})
        for (int n : {4, 10})
            for (double noise : {0.5, 1.0, 2.0})
                for (const Method& m : kMethods)
                {
                    if (n < m.minPoints || (m.planarOnly && !planar) || m.flag == SOLVEPNP_IPPE_SQUARE ||
                        m.flag == SOLVEPNP_P3P || (m.flag == SOLVEPNP_AP3P && n != 4) || m.flag == SOLVEPNP_ITERATIVE)
                        continue;
                    const std::string name = std::string("PointsNum_Algo/solvePnP_cases/") + (planar ? "planar" : "nonplanar") +
                                             "/n:" + std::to_string(n) + "/noise:" + std::to_string(noise).substr(0, 3) +
                                             "/algo:" + m.name;
                    asMedian(benchmark::RegisterBenchmark(name.c_str(), PointsNum_Algo_solvePnP_cases, m, n, planar, noise));
                }
    return 0;
}();

// solvePnPGeneric per call, the mean over kCases random problems: the search for every plausible pose
// (for the module's flags: the staged seeds, then the P3P solutions of each subset's triangles)
void PointsNum_Algo_solvePnPGeneric_cases(benchmark::State& state, Method m, int n, bool planar, double noise)
{
    std::vector<PnPData> cases;
    for (int c = 0; c < kCases; c++)
        cases.push_back(makePnPData(n, planar, noise, 7000 + 97 * c + n));
    std::vector<Mat> rvecs, tvecs;
    int c = 0;
    for (auto _ : state)
    {
        const PnPData& d = cases[c];
        c = (c + 1) % kCases;
        const int found =
            isModuleFlag(m.flag)
                ? poly4::solvePnPGeneric(d.objectPoints, d.imagePoints, d.cameraMatrix, d.distCoeffs, rvecs, tvecs, false, m.flag)
                : cv::solvePnPGeneric(d.objectPoints, d.imagePoints, d.cameraMatrix, d.distCoeffs, rvecs, tvecs, false,
                                      static_cast<SolvePnPMethod>(m.flag));
        benchmark::DoNotOptimize(found);
    }
}

const int registeredGeneric = [] {
    for (bool planar : {false, true})
        for (int n : {4, 6, 10})
            for (const Method& m : kMethods)
            {
                if ((m.planarOnly && !planar) || m.flag == SOLVEPNP_IPPE_SQUARE || m.flag == SOLVEPNP_P3P ||
                    ((m.flag == SOLVEPNP_AP3P) && n != 4) || n < m.minPoints)
                    continue;
                const std::string name = std::string("PointsNum_Algo/solvePnPGeneric_cases/") +
                                         (planar ? "planar" : "nonplanar") + "/n:" + std::to_string(n) +
                                         "/noise:0.5/algo:" + m.name;
                asMedian(benchmark::RegisterBenchmark(name.c_str(), PointsNum_Algo_solvePnPGeneric_cases, m, n, planar, 0.5));
            }
    return 0;
}();

}}  // namespace opencv_perf
