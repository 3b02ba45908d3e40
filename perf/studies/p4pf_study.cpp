// P4Pf on random scenes: how often each solver returns the true pose and focal length, the log10
// histogram of its best solution's error (noise-free), and its focal length error under image noise,
// side by side on the same scenes: E3Q3's P4Pf (poly4::e3q3::solveP4Pf) and, built with
// -DPOLY4_POSELIB_SOURCE_DIR, PoseLib's p4pf (its averaged-focal wrapper, filter_solutions = true).
//
// Scenes (test/p4pf_scenes.hpp): four points in [-1, 1]^3 at a random pose 4-8 units away, f uniform in
// [200, 3000] px. The error of a solution is max(max |R - R_true|, |t - t_true| / |t_true|,
// |f - f_true| / f_true); "found" means below 1e-6. Under noise, each solver's first solution is taken
// (PoseLib's wrapper returns one), and a scene without solution counts as a focal error of 1.
//
//   poly4_p4pf_study [scenes=10000]
#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/poly4.hpp>

#include "p4pf_scenes.hpp"

#ifdef POLY4_HAVE_POSELIB
#include <PoseLib/solvers/p4pf.h>
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace cv;
using poly4_data::FocalScene;

struct Solution
{
    Matx33d R;
    Vec3d t;
    double f;
};
typedef std::function<std::vector<Solution>(const FocalScene&)> Solver;

std::vector<Solution> e3q3(const FocalScene& s)
{
    Matx33d R[8];
    Vec3d t[8];
    double f[8];
    const int k = poly4::e3q3::solveP4Pf(s.X.data(), s.u.data(), R, t, f);
    std::vector<Solution> out;
    for (int i = 0; i < k; i++)
        out.push_back({R[i], t[i], f[i]});
    return out;
}

#ifdef POLY4_HAVE_POSELIB
std::vector<Solution> poselibP4Pf(const FocalScene& s)
{
    std::vector<Eigen::Vector2d> x;
    std::vector<Eigen::Vector3d> X;
    for (int i = 0; i < 4; i++)
    {
        x.emplace_back(s.u[i][0], s.u[i][1]);
        X.emplace_back(s.X[i][0], s.X[i][1], s.X[i][2]);
    }
    std::vector<poselib::CameraPose> poses;
    std::vector<double> focals;
    poselib::p4pf(x, X, &poses, &focals, true);
    std::vector<Solution> out;
    for (size_t i = 0; i < poses.size(); i++)
    {
        const Eigen::Matrix3d R = poses[i].R();
        out.push_back({Matx33d(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                       Vec3d(poses[i].t(0), poses[i].t(1), poses[i].t(2)), focals[i]});
    }
    return out;
}
#endif

double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
}

void noiseFree(const std::vector<std::pair<std::string, Solver>>& solvers, int scenes)
{
    std::vector<int> found(solvers.size(), 0);
    std::vector<std::vector<int>> histogram(solvers.size(), std::vector<int>(18, 0));  // <= -16 .. >= 0
    std::vector<double> perScene(solvers.size(), 0);
    RNG rng(1234);
    for (int k = 0; k < scenes; k++)
    {
        const FocalScene s = poly4_data::randomFocalScene(rng);
        for (size_t m = 0; m < solvers.size(); m++)
        {
            double best = HUGE_VAL;
            const std::vector<Solution> sol = solvers[m].second(s);
            perScene[m] += sol.size();
            for (const Solution& x : sol)
                best = std::min(best, poly4_data::focalPoseError(x.R, x.t, x.f, s));
            found[m] += best < 1e-6;
            const int bin = best > 0 ? static_cast<int>(std::floor(std::log10(best))) : -16;
            histogram[m][std::min(16, std::max(0, bin + 16))]++;
        }
    }
    std::printf("### Noise-free, %d scenes\n\n| solver | true pose and focal found (error <= 1e-6) | solutions per scene |\n|---|---|---|\n",
                scenes);
    for (size_t m = 0; m < solvers.size(); m++)
        std::printf("| %s | %.4f%% (%d missed) | %.3f |\n", solvers[m].first.c_str(), 100.0 * found[m] / scenes,
                    scenes - found[m], perScene[m] / scenes);
    std::printf("\n| log10 of the best solution's error |");
    for (const auto& s : solvers)
        std::printf(" %s |", s.first.c_str());
    std::printf("\n|---|");
    for (size_t m = 0; m < solvers.size(); m++)
        std::printf("---|");
    std::printf("\n");
    for (int b = 0; b <= 16; b++)
    {
        if (b == 0)
            std::printf("| <= -16 |");
        else if (b == 16)
            std::printf("| >= 0 (or none) |");
        else
            std::printf("| %d |", b - 16);
        for (size_t m = 0; m < solvers.size(); m++)
            std::printf(" %d |", histogram[m][b]);
        std::printf("\n");
    }
}

void underNoise(const std::vector<std::pair<std::string, Solver>>& solvers, int scenes)
{
    std::printf("\n### Under noise, %d scenes per level: the first solution's relative focal error\n\n"
                "| noise, px | solver | no solution | median | p75 | p90 | median where every solver has one |\n"
                "|---|---|---|---|---|---|---|\n", scenes);
    for (double noise : {0.5, 1.0, 2.0})
    {
        std::vector<std::vector<double>> errors(solvers.size()), common(solvers.size());
        std::vector<int> none(solvers.size(), 0);
        RNG rng(99);
        for (int k = 0; k < scenes; k++)
        {
            const FocalScene s = poly4_data::randomFocalScene(rng, 4, noise);
            bool all = true;
            for (size_t m = 0; m < solvers.size(); m++)
            {
                const std::vector<Solution> sol = solvers[m].second(s);
                none[m] += sol.empty();
                all = all && !sol.empty();
                errors[m].push_back(sol.empty() ? 1.0 : std::abs(sol[0].f - s.f) / s.f);
            }
            for (size_t m = 0; all && m < solvers.size(); m++)
                common[m].push_back(errors[m].back());
        }
        for (size_t m = 0; m < solvers.size(); m++)
            std::printf("| %.1f | %s | %d | %.4f | %.4f | %.4f | %.4f |\n", noise, solvers[m].first.c_str(), none[m],
                        percentile(errors[m], 0.5), percentile(errors[m], 0.75), percentile(errors[m], 0.9),
                        common[m].empty() ? 1.0 : percentile(common[m], 0.5));
    }
}

}  // namespace

int main(int argc, char** argv)
{
    const int scenes = argc > 1 ? std::atoi(argv[1]) : 10000;
    std::vector<std::pair<std::string, Solver>> solvers = {{"E3Q3 P4Pf", e3q3}};
#ifdef POLY4_HAVE_POSELIB
    solvers.push_back({"PoseLib p4pf", poselibP4Pf});
#endif
    noiseFree(solvers, scenes);
    underNoise(solvers, scenes);
    return 0;
}
