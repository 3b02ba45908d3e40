// Prints POLY4 beside OpenCV's solvers: method x noise x median / p90 / p99 of the RMS reprojection
// error (px) and of the rotation error (degrees), on the same random 4-point cases, and the mean time
// per call (POLY4's grows with the noise: its staged search retries where the fit is poor).
//
//   poly4_accuracy_table [cases=1000]
#include "noise_study.hpp"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv)
{
    using namespace poly4_study;
    const int cases = argc > 1 ? std::atoi(argv[1]) : 1000;
    const double noises[] = {0.0, 0.5, 1.0, 2.0};
    std::printf("%d cases per row; f = 800 px, object of size 2 at depth 4-8, Gaussian pixel noise\n\n", cases);
    for (Scene scene : {SCENE_NONPLANAR, SCENE_PLANAR, SCENE_TAG, SCENE_FAR_TAG})
    {
        std::printf("### %s\n\n", sceneName(scene));
        std::printf("| method | noise px | rms median | rms p90 | rms p99 | rot median deg | rot p90 deg | rot p99 deg | us per call |\n");
        std::printf("|---|---|---|---|---|---|---|---|---|\n");
        for (double noise : noises)
            for (const MethodStats& m : runNoiseStudy(scene, noise, cases, 20261213))
                std::printf("| %s | %.1f | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g | %.1f |\n", m.name.c_str(), noise,
                            percentile(m.rms, 0.5), percentile(m.rms, 0.9), percentile(m.rms, 0.99),
                            percentile(m.rotation, 0.5), percentile(m.rotation, 0.9), percentile(m.rotation, 0.99),
                            1e6 * m.seconds / cases);
        std::printf("\n");
    }
    return 0;
}
