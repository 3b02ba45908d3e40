// The hand-eye experiments of the E3Q3 appendix (A.3, Figs. 1-2), reproduced: a camera on a simulated
// arm looks at a 16 x 16 planar grid from three stations (two motions); the camera's poses come from
// the grid's image by solvePnP, the gripper's translations from the arm, its rotations not at all.
// E3Q3-HEC (poly4::calibrateHandEyeKnownTranslation) recovers X; beside it, cv::calibrateHandEye (TSAI,
// PARK) given the true gripper rotations it does not need here: what measured rotations would buy
// (with OpenCV 4, whose calib3d has it).
//
// Errors, as the appendix measures them: the relative translation error |t_X - t_true| / |t_true| and
// the rotation angle of R_X R_true^T. With two motions E3Q3-HEC returns every solution (up to 8); the
// tables take the one nearest the truth, and say how many there were.
//
//   poly4_hand_eye_study [noise-free scenes=10000] [noisy scenes per level=1000]
#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/poly4.hpp>

#include "hand_eye_stations.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

using namespace cv;
using poly4_data::Rigid;
using poly4_data::Stations;

struct Errors
{
    double translation = HUGE_VAL;  // relative
    double rotation = HUGE_VAL;     // radians
    int solutions = 0;
};

Errors errorsOf(const Matx33d& R, const Vec3d& t, const Rigid& truth)
{
    Vec3d r;
    Rodrigues(R * truth.R.t(), r);
    return {norm(t - truth.t) / norm(truth.t), norm(r), 1};
}

Errors e3q3(const Stations& s, const std::vector<Rigid>& targets)
{
    std::vector<Matx33d> RA;
    std::vector<Vec3d> tA, tB;
    poly4_data::motionsFrom(s, targets, RA, tA, tB);
    std::vector<Mat> RX, tX;
    const int n = poly4::calibrateHandEyeKnownTranslation(RA, tA, tB, RX, tX);
    Errors best;
    for (int i = 0; i < n; i++)
    {
        const Errors e = errorsOf(Matx33d(RX[i]), Vec3d(tX[i]), s.X);
        if (std::max(e.translation, e.rotation) < std::max(best.translation, best.rotation))
            best = e;
    }
    best.solutions = n;
    return best;
}

#if CV_VERSION_MAJOR < 5
Errors opencv(const Stations& s, const std::vector<Rigid>& targets, HandEyeCalibrationMethod method)
{
    std::vector<Mat> Rg, tg, Rt, tt;
    for (size_t k = 0; k < targets.size(); k++)
    {
        Rg.push_back(Mat(s.gripperToBase[k].R));
        tg.push_back(Mat(s.gripperToBase[k].t));
        Rt.push_back(Mat(targets[k].R));
        tt.push_back(Mat(targets[k].t));
    }
    Mat R, t;
    calibrateHandEye(Rg, tg, Rt, tt, R, t, method);
    // cv::calibrateHandEye gives camera to gripper: X^-1
    const Rigid camToGripper{Matx33d(R), Vec3d(t)};
    const Rigid X = camToGripper.inv();
    return errorsOf(X.R, X.t, s.X);
}
#endif

const char* kMethods[] = {"E3Q3-HEC (no gripper rotations)", "cv TSAI (with them)", "cv PARK (with them)"};

std::vector<Errors> runAll(const Stations& s, const std::vector<Rigid>& targets)
{
#if CV_VERSION_MAJOR < 5
    return {e3q3(s, targets), opencv(s, targets, CALIB_HAND_EYE_TSAI), opencv(s, targets, CALIB_HAND_EYE_PARK)};
#else
    return {e3q3(s, targets), Errors(), Errors()};  // (cv::calibrateHandEye: the calib module of OpenCV 5)
#endif
}

int bin(double e)
{
    if (!std::isfinite(e))
        return 16;
    const int b = e > 0 ? static_cast<int>(std::floor(std::log10(e))) : -16;
    return std::min(16, std::max(0, b + 16));
}

void noiseFree(int scenes)
{
    RNG rng(2016);
    int histogram[3][2][17] = {};
    int found[3] = {}, solutions = 0;
    for (int k = 0; k < scenes; k++)
    {
        const Stations s = poly4_data::randomStations(rng, 3);
        const std::vector<Errors> e = runAll(s, poly4_data::observedTargets(rng, s, 0));
        solutions += e[0].solutions;
        for (int m = 0; m < 3; m++)
        {
            histogram[m][0][bin(e[m].translation)]++;
            histogram[m][1][bin(e[m].rotation)]++;
            found[m] += std::max(e[m].translation, e[m].rotation) < 1e-6;
        }
    }
    std::printf("### Noise-free, %d scenes (E3Q3-HEC: %.2f solutions per scene)\n\n"
                "| method | X found (both errors <= 1e-6) |\n|---|---|\n", scenes, double(solutions) / scenes);
    for (int m = 0; m < 3; m++)
        std::printf("| %s | %.2f%% (%d missed) |\n", kMethods[m], 100.0 * found[m] / scenes, scenes - found[m]);
    std::printf("\n| log10 error | E3Q3-HEC translation | E3Q3-HEC rotation | TSAI translation | TSAI rotation | "
                "PARK translation | PARK rotation |\n|---|---|---|---|---|---|---|\n");
    for (int b = 0; b <= 16; b++)
    {
        std::printf(b == 0 ? "| <= -16 |" : b == 16 ? "| >= 0 (or none) |" : "| %d |", b - 16);
        for (int m = 0; m < 3; m++)
            std::printf(" %d | %d |", histogram[m][0][b], histogram[m][1][b]);
        std::printf("\n");
    }
}

double quantile(std::vector<double> v, double q)
{
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

void underNoise(int scenes)
{
    std::printf("\n### Image noise, %d scenes per level: quartiles (25%% / median / 75%%) of the errors\n\n"
                "| noise, px | method | estimates | relative translation error | rotation error, degrees |\n"
                "|---|---|---|---|---|\n", scenes);
    for (double noise : {0.1, 0.5, 1.0, 2.0})
    {
        RNG rng(117);
        std::vector<double> t[3], r[3];
        int estimates[3] = {};
        for (int k = 0; k < scenes; k++)
        {
            const Stations s = poly4_data::randomStations(rng, 3);
            const std::vector<Errors> e = runAll(s, poly4_data::observedTargets(rng, s, noise));
            for (int m = 0; m < 3; m++)
            {
                if (!std::isfinite(e[m].translation))
                    continue;
                estimates[m]++;
                t[m].push_back(e[m].translation);
                r[m].push_back(e[m].rotation * 180 / CV_PI);
            }
        }
        for (int m = 0; m < 3; m++)
            std::printf("| %.1f | %s | %d / %d | %.4f / %.4f / %.4f | %.3f / %.3f / %.3f |\n", noise, kMethods[m],
                        estimates[m], scenes, quantile(t[m], 0.25), quantile(t[m], 0.5), quantile(t[m], 0.75),
                        quantile(r[m], 0.25), quantile(r[m], 0.5), quantile(r[m], 0.75));
    }
}

}  // namespace

int main(int argc, char** argv)
{
    const int scenes = argc > 1 ? std::atoi(argv[1]) : 10000;
    const int noisy = argc > 2 ? std::atoi(argv[2]) : 1000;
    noiseFree(scenes);
    underNoise(noisy);
    return 0;
}
