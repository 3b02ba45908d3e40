// POLY4 against OpenCV's solvers on the same noisy 4-point cases (the study printed by
// poly4_accuracy_table): no worse than the best of them in RMS reprojection error at the median and
// the 90th percentile, and in median rotation error within the 2% a median of 1000 cases resolves.
#include "test_precomp.hpp"
#include "noise_study.hpp"

namespace opencv_test { namespace {

using namespace poly4_study;

typedef testing::TestWithParam<std::tuple<int, double>> Poly4_NoiseComparison;

TEST_P(Poly4_NoiseComparison, no_worse_than_the_best_peer)
{
    const Scene scene = static_cast<Scene>(std::get<0>(GetParam()));
    const double noise = std::get<1>(GetParam());
    const std::vector<MethodStats> stats = runNoiseStudy(scene, noise, 1000, 20261213);
    ASSERT_EQ(stats[0].name, "POLY4");
    const MethodStats& poly4 = stats[0];
    // a failure counts as an infinite error, so the share of failures shows in the percentiles
    const double med = percentile(poly4.rms, 0.5), p90 = percentile(poly4.rms, 0.9);
    const double rot = percentile(poly4.rotation, 0.5);
    double bestMed = DBL_MAX, bestP90 = DBL_MAX, bestRot = DBL_MAX;
    for (size_t m = 1; m < stats.size(); m++)
    {
        if (stats[m].flag == poly4::SOLVEPNP_GAO_TANG)
            continue;  // the module's second solver, not a peer (poly4_accuracy_table prints it)
        bestMed = std::min(bestMed, percentile(stats[m].rms, 0.5));
        bestP90 = std::min(bestP90, percentile(stats[m].rms, 0.9));
        bestRot = std::min(bestRot, percentile(stats[m].rotation, 0.5));
    }
    // at 0 px every error is rounding noise (1e-13 px): compare above a floor of 1e-9 px, 1e-6 deg
    EXPECT_LE(med, bestMed + 1e-9) << sceneName(scene) << " at " << noise << " px";
    EXPECT_LE(p90, bestP90 + 1e-9) << sceneName(scene) << " at " << noise << " px";
    EXPECT_LE(rot, 1.02 * bestRot + 1e-6) << sceneName(scene) << " at " << noise << " px";
    int failures = 0;
    for (double v : poly4.rms)
        failures += std::isinf(v) ? 1 : 0;
    EXPECT_EQ(failures, 0);
}

INSTANTIATE_TEST_CASE_P(Poly4, Poly4_NoiseComparison,
                        testing::Combine(testing::Values(int(SCENE_NONPLANAR), int(SCENE_PLANAR), int(SCENE_TAG)),
                                         testing::Values(0.0, 0.5, 1.0, 2.0)));

}}  // namespace opencv_test
