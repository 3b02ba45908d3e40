// The benchmark binary: single-threaded OpenCV (as OpenCV's perf tests run by default here), then
// Google Benchmark's own main.
#include "perf_precomp.hpp"

namespace opencv_perf {

PnPData makePnPData(int n, bool planar, double noise, uint64 seed)
{
    RNG rng(seed);
    PnPData d;
    d.cameraMatrix = Matx33d(800, 0, 320, 0, 800, 240, 0, 0, 1);
    for (int i = 0; i < n; i++)
        d.objectPoints.emplace_back(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), planar ? 0.0 : rng.uniform(-1.0, 1.0));
    const Vec3d rvec(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    const Vec3d tvec(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(4.0, 8.0));
    projectPoints(d.objectPoints, rvec, tvec, d.cameraMatrix, d.distCoeffs, d.imagePoints);
    for (Point2d& p : d.imagePoints)
        p += Point2d(rng.gaussian(noise), rng.gaussian(noise));
    return d;
}

}  // namespace opencv_perf

int main(int argc, char** argv)
{
    cv::setNumThreads(1);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
