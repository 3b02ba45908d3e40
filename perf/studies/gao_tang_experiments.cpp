// The experiments of §3.2 of Gao & Tang, reproduced for both P4P solvers of the module.
//
// The paper's setting: the camera at the origin, K = I, four control points drawn in the 60 x 60 x 60
// cube centred at (0, 0, 50) (the camera frame is the object frame: only distances and angles matter).
//  - Experiment 1: 1000 random parameter sets; the largest residual of system (2) at the formula's
//    solution (the paper: 1e-10, computed in Maple). Beside it, the residual of Lehavi-Osserman's
//    equations (4) at the batch core's best solution for the same tuples.
//  - Table 2: 100 trials of 100 parameter sets per noise level. The image (the rays) stays that of the
//    original points; the control points given to the solver are perturbed (here: each coordinate by
//    a uniform random number in [-level, level], the paper does not say which distribution). A result
//    is the same solution when all four distances are within 1.5 of the true ones; per trial n_i
//    counts them, the absolute error is |100 - mean n_i| / 100 and the relative error the mean over
//    trials of the largest max(|X - X'| / X, |Y - Y'| / Y, |Z - Z'| / Z) of the trial. A method that
//    returns nothing counts as not the same and is left out of the relative error. Beside the paper's
//    measures, the median over all sets of the same relative error shows the typical set.
//
//   poly4_gao_tang_experiments [trials=100]
#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/poly4.hpp>

#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace cv;

struct Tuple
{
    Vec3d P[4];     //!< control points, the camera frame
    Vec3d rays[4];  //!< (x, y, 1)
    double distances[4];
};

Tuple randomTuple(RNG& rng)
{
    Tuple t;
    for (int i = 0; i < 4; i++)
    {
        t.P[i] = Vec3d(rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0), rng.uniform(20.0, 80.0));
        t.rays[i] = t.P[i] / t.P[i][2];
        t.distances[i] = norm(t.P[i]);
    }
    return t;
}

// the batch core's best depth solution over the four choices of L_3: its camera-frame distances and
// its residual of (4)
bool poly4Raw(const Vec3d P[4], const Vec3d rays[4], int polish, double distances[4], double* residual = nullptr)
{
    Mat quads(4, 12, CV_64F), rayQuads(4, 12, CV_64F), X, res, valid;
    for (int axis = 0; axis < 4; axis++)
        for (int i = 0; i < 4; i++)
        {
            const int src = (axis + 1 + i) % 4;
            for (int k = 0; k < 3; k++)
            {
                quads.at<double>(axis, 3 * i + k) = P[src][k];
                rayQuads.at<double>(axis, 3 * i + k) = rays[src][k];
            }
        }
    poly4::solveP4PBatch(quads, rayQuads, X, res, valid, 1, polish);
    int best = -1;
    for (int axis = 0; axis < 4; axis++)
        if (valid.at<uchar>(axis) && (best < 0 || res.at<double>(axis) < res.at<double>(best)))
            best = axis;
    if (best < 0)
        return false;
    for (int i = 0; i < 4; i++)
        distances[(best + 1 + i) % 4] = norm(Vec3d(X.ptr<double>(best) + 3 * i));
    if (residual)
        *residual = res.at<double>(best);
    return true;
}

bool viaSolvePnP(int flag, const Vec3d P[4], const Vec3d rays[4], double distances[4])
{
    std::vector<Point3d> object(P, P + 4);
    std::vector<Point2d> image;
    for (int i = 0; i < 4; i++)
        image.push_back(Point2d(rays[i][0], rays[i][1]));
    Mat rvec, tvec;
    if (!poly4::solvePnP(object, image, Matx33d::eye(), noArray(), rvec, tvec, false, flag))
        return false;
    Matx33d R;
    Rodrigues(rvec, R);
    for (int i = 0; i < 4; i++)
        distances[i] = norm(R * P[i] + Vec3d(tvec));
    return true;
}

typedef std::function<bool(const Vec3d P[4], const Vec3d rays[4], double distances[4])> Method;

void experiment1(int sets)
{
    RNG rng(1);
    double worstPivoted = 0, worstExpanded = 0, worstEq4 = 0, worstEq4Unpolished = 0;
    int failedPivoted = 0, failedExpanded = 0;
    for (int s = 0; s < sets; s++)
    {
        const Tuple t = randomTuple(rng);
        poly4::gao_tang::Parameters g;
        poly4::gao_tang::computeParameters(t.P, t.rays, g);
        for (int evaluation : {poly4::gao_tang::SUBRESULTANT_PIVOTED, poly4::gao_tang::SUBRESULTANT_EXPANDED})
        {
            double v[4], res[6];
            const bool ok = poly4::gao_tang::solveRatios(g, v, evaluation);
            double worst = 0;
            if (ok)
            {
                poly4::gao_tang::systemResiduals(g, v, res);
                for (double r : res)
                    worst = std::max(worst, std::abs(r));
            }
            if (evaluation == poly4::gao_tang::SUBRESULTANT_PIVOTED)
            {
                failedPivoted += ok ? 0 : 1;
                worstPivoted = std::max(worstPivoted, worst);
            }
            else
            {
                failedExpanded += ok ? 0 : 1;
                worstExpanded = std::max(worstExpanded, worst);
            }
        }
        double d[4], r4 = 0;
        if (poly4Raw(t.P, t.rays, 4, d, &r4))
            worstEq4 = std::max(worstEq4, r4);
        if (poly4Raw(t.P, t.rays, 0, d, &r4))
            worstEq4Unpolished = std::max(worstEq4Unpolished, r4);
    }
    std::printf("### Experiment 1: %d random parameter sets\n\n", sets);
    std::printf("| | largest residual | formula failed |\n|---|---|---|\n");
    std::printf("| the paper: Gao-Tang, system (2) (Maple) | 1e-10 | |\n");
    std::printf("| Gao-Tang, system (2), pivoted subresultant | %.3g | %d |\n", worstPivoted, failedPivoted);
    std::printf("| Gao-Tang, system (2), expanded i5, u5 | %.3g | %d |\n", worstExpanded, failedExpanded);
    std::printf("| Lehavi-Osserman, equations (4), batch core, no polish | %.3g | |\n", worstEq4Unpolished);
    std::printf("| Lehavi-Osserman, equations (4), batch core, 4 Gauss-Newton steps | %.3g | |\n\n", worstEq4);
}

// one cell of Table 2: `trials` trials of 100 parameter sets at one noise level, printed as absolute
// error / mean worst relative error / median relative error
void table2Cell(const Method& method, double level, int trials)
{
    RNG rng(2006);  // the same data for every method
    double sameSum = 0, relativeSum = 0;
    int relativeTrials = 0;
    std::vector<double> all;
    for (int trial = 0; trial < trials; trial++)
    {
        int same = 0;
        double worst = -1;
        for (int s = 0; s < 100; s++)
        {
            const Tuple t = randomTuple(rng);
            Vec3d noisy[4];
            for (int i = 0; i < 4; i++)
                noisy[i] = t.P[i] + Vec3d(rng.uniform(-level, level), rng.uniform(-level, level), rng.uniform(-level, level));
            double d[4];
            if (!method(noisy, t.rays, d))
                continue;
            double diff = 0, rel = 0;
            for (int i = 0; i < 4; i++)
            {
                diff = std::max(diff, std::abs(d[i] - t.distances[i]));
                if (i != 2)  // X, Y, Z: the paper leaves L out of the relative error
                    rel = std::max(rel, std::abs(d[i] - t.distances[i]) / t.distances[i]);
            }
            same += diff < 1.5 ? 1 : 0;
            worst = std::max(worst, rel);
            all.push_back(rel);
        }
        sameSum += same;
        if (worst >= 0)
        {
            relativeSum += worst;
            relativeTrials++;
        }
    }
    const double mean = sameSum / trials;
    std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
    std::printf(" %.2g / %.2g / %.2g |", std::abs(100 - mean) / 100, relativeSum / std::max(relativeTrials, 1),
                all.empty() ? 0.0 : all[all.size() / 2]);
}

void table2(int trials)
{
    const double levels[] = {0.001, 0.01, 0.1, 0.5, 1.0, 2.0, 3.0, 4.0};
    const char* paperAbsolute[] = {"0", "0", "0", "0", "0.09", "0.55", "0.81", "0.91"};
    const char* paperRelative[] = {"1.2e-5", "1.2e-4", "0.0012", "0.0061", "0.012", "0.025", "0.035", "0.046"};
    const struct
    {
        const char* name;
        Method method;
    } methods[] = {
        {"Gao-Tang raw (gao_tang::solveDistances)",
         [](const Vec3d P[4], const Vec3d r[4], double d[4]) { return poly4::gao_tang::solveDistances(P, r, d); }},
        {"Gao-Tang refined (solvePnP GAO_TANG)",
         [](const Vec3d P[4], const Vec3d r[4], double d[4]) { return viaSolvePnP(poly4::SOLVEPNP_GAO_TANG, P, r, d); }},
        {"POLY4 raw (batch core, best of 4 L_3)",
         [](const Vec3d P[4], const Vec3d r[4], double d[4]) { return poly4Raw(P, r, 4, d); }},
        {"POLY4 (solvePnP POLY4)",
         [](const Vec3d P[4], const Vec3d r[4], double d[4]) { return viaSolvePnP(poly4::SOLVEPNP_POLY4, P, r, d); }},
    };
    std::printf("### Table 2: %d trials of 100 parameter sets per noise level (absolute error / relative error / "
                "median relative error)\n\n",
                trials);
    std::printf("| method |");
    for (double l : levels)
        std::printf(" %g |", l);
    std::printf("\n|---|");
    for (size_t k = 0; k < sizeof(levels) / sizeof(levels[0]); k++)
        std::printf("---|");
    std::printf("\n| the paper (Table 2) |");
    for (size_t k = 0; k < sizeof(levels) / sizeof(levels[0]); k++)
        std::printf(" %s / %s |", paperAbsolute[k], paperRelative[k]);
    std::printf("\n");
    for (const auto& m : methods)
    {
        std::printf("| %s |", m.name);
        for (double level : levels)
            table2Cell(m.method, level, trials);
        std::printf("\n");
    }
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv)
{
    const int trials = argc > 1 ? std::atoi(argv[1]) : 100;
    experiment1(1000);
    table2(trials);
    return 0;
}
