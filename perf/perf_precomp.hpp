// Shared set-up of the benchmarks: the data of OpenCV's calib3d perf_pnp.cpp (random points, a
// random pose, the same camera), Google Benchmark in place of OpenCV's perf framework.
#ifndef OPENCV_POLY4_PERF_PRECOMP_HPP
#define OPENCV_POLY4_PERF_PRECOMP_HPP

#include <benchmark/benchmark.h>

#include <opencv2/poly4.hpp>
#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/core.hpp>

#include "random_quads.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace opencv_perf {

using namespace cv;

//! Repetitions of every benchmark; the median of them is what the table reports.
constexpr int kRepetitions = 9;

//! One pose problem: n object points in [-1,1]^3 (z = 0 for planar), seen by an 800 px camera from 4-8 units.
struct PnPData
{
    std::vector<Point3d> objectPoints;
    std::vector<Point2d> imagePoints;
    Matx33d cameraMatrix;
    Mat distCoeffs = Mat::zeros(5, 1, CV_64F);
};

PnPData makePnPData(int n, bool planar, double noise, uint64 seed);

//! N 4-tuples for solveP4PBatch, 1 px of noise (the generator of the batch tests).
inline void makeQuads(int n, uint64 seed, Mat& objectQuads, Mat& rayQuads)
{
    poly4_data::randomQuads(n, 1.0, seed, objectQuads, rayQuads);
}

//! The repetitions' aggregates only: Google Benchmark's mean, median, stddev and cv, and the least
//! repetition (on a busy machine the slower ones measure the neighbours). The table reports the median.
inline benchmark::internal::Benchmark* asMedian(benchmark::internal::Benchmark* b)
{
    return b->Repetitions(kRepetitions)->ReportAggregatesOnly(true)->ComputeStatistics(
        "min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

}  // namespace opencv_perf

#endif
