// A square tag's pose per call (estimateSquareTagPose with and without the image), beside OpenCV's
// IPPE_SQUARE on the same corners: tags of 36 to 200 px rendered under random poses (the tests'
// renderer, 640 x 480, blur and noise), corners projected with 0.3 px noise. Names follow OpenCV's
// perf layout: SquareTag/<entry>/<input>/algo:<solver>.
#include "perf_precomp.hpp"
#include "rendered_tags.hpp"

namespace opencv_perf { namespace {

struct TagData
{
    std::vector<Mat> images;
    std::vector<std::vector<Point2d>> corners;  // OpenCV's pixel convention, IPPE_SQUARE's order
    Matx33d K = Matx33d(800, 0, 320, 0, 800, 240, 0, 0, 1);
    double size = 0.16;
    std::vector<Point3d> object;  // the corners' tag points, IPPE_SQUARE's
};

const TagData& tagData()
{
    static const TagData d = [] {
        TagData d;
        RNG rng(34);
        const double h = d.size / 2;
        d.object = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
        for (int i = 0; i < 4; i++)
        {
            const double z = rng.uniform(0.65, 3.5);  // (the border about 200 to 36 px wide)
            const Vec3d rvec(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-3.0, 3.0));
            const Vec3d tvec(rng.uniform(-0.15, 0.15) * z, rng.uniform(-0.1, 0.1) * z, z);
            d.images.push_back(poly4_data::renderTag(d.size, d.K, rvec, tvec, rng, 2.0));
            std::vector<Point2d> c;
            projectPoints(d.object, rvec, tvec, d.K, noArray(), c);
            for (Point2d& p : c)
                p += Point2d(rng.gaussian(0.3), rng.gaussian(0.3));
            d.corners.push_back(c);
        }
        return d;
    }();
    return d;
}

void estimateRows(benchmark::State& state, bool withImage)
{
    const TagData& d = tagData();
    poly4::SquareTagPose pose;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(poly4::estimateSquareTagPose(d.corners[i], d.size, d.K, noArray(), pose,
                                                              withImage ? d.images[i] : Mat(), poly4::TAG_DETECTOR_ARUCO,
                                                              "DICT_APRILTAG_36h11"));
        i = (i + 1) % d.images.size();
    }
}

void ippeSquareRows(benchmark::State& state)
{
    const TagData& d = tagData();
    Vec3d rvec, tvec;
    size_t i = 0;
    for (auto _ : state)
    {
        benchmark::DoNotOptimize(solvePnP(d.object, d.corners[i], d.K, noArray(), rvec, tvec, false, SOLVEPNP_IPPE_SQUARE));
        i = (i + 1) % d.images.size();
    }
}

const int registered = [] {
    asMedian(benchmark::RegisterBenchmark("SquareTag/estimateSquareTagPose/image/algo:POLY4", estimateRows, true));
    asMedian(benchmark::RegisterBenchmark("SquareTag/estimateSquareTagPose/corners/algo:POLY4", estimateRows, false));
    asMedian(benchmark::RegisterBenchmark("SquareTag/solvePnP/corners/algo:IPPE_SQUARE", ippeSquareRows));
    return 0;
}();

}}  // namespace opencv_perf
