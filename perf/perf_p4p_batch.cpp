// The batch core (solveP4PBatch, p4pBatchPoses) and the Gao-Tang formula per 4-tuple, per instruction-set path (perf_pnp.cpp style: one benchmark per
// function, parameters for the path and the batch size N). Counter ns_per_tuple is the figure.
#include "perf_precomp.hpp"

namespace opencv_perf { namespace {

void P4PBatch_solveP4PBatch(benchmark::State& state, int path, int n, int polish)
{
    Mat P, L, X, E, ok;
    makeQuads(n, 20261213, P, L);
    const int saved = poly4::getRequestedP4PBatchPath();
    poly4::setP4PBatchPath(path);
    X.create(n, 12, CV_64F);
    E.create(n, 1, CV_64F);
    for (auto _ : state)
    {
        poly4::solveP4PBatch(P, L, X, E, ok, 1, polish);
        benchmark::DoNotOptimize(E.data);
    }
    poly4::setP4PBatchPath(saved);
    state.counters["ns_per_tuple"] =
        benchmark::Counter(static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Horn's poses of the batch core's solutions, per pose: the scalar absoluteOrientationHorn one pair
// at a time (path scalar) against the vectorized kernels, on the same camera points
void P4PBatch_p4pBatchPoses(benchmark::State& state, int path, int n)
{
    Mat P, L, X, E, ok, poses;
    makeQuads(n, 20261214, P, L);
    poly4::solveP4PBatch(P, L, X, E, ok);
    const int saved = poly4::getRequestedP4PBatchPath();
    poly4::setP4PBatchPath(path);
    for (auto _ : state)
    {
        const int found = poly4::p4pBatchPoses(P, X, poses);
        benchmark::DoNotOptimize(found);
    }
    poly4::setP4PBatchPath(saved);
    state.counters["ns_per_tuple"] =
        benchmark::Counter(static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The Gao-Tang formula per 4-tuple (scalar: gao_tang::solveDistances, the parameters, the quartics,
// the pivoted subresultant and (8)), and with the paper's expanded i5, u5, on the batch core's tuples;
// beside it the batch core's rows above
void P4PBatch_gaoTang(benchmark::State& state, int evaluation, int n)
{
    Mat P, L;
    makeQuads(n, 20261213, P, L);
    std::vector<double> distances(4 * n);
    for (auto _ : state)
    {
        int solved = 0;
        for (int t = 0; t < n; t++)
        {
            const Vec3d* o = P.ptr<Vec3d>(t);
            const Vec3d* r = L.ptr<Vec3d>(t);
            solved += poly4::gao_tang::solveDistances(o, r, &distances[4 * t], evaluation) ? 1 : 0;
        }
        benchmark::DoNotOptimize(solved);
    }
    state.counters["ns_per_tuple"] =
        benchmark::Counter(static_cast<double>(n) * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

const int registered = [] {
    for (int path : {poly4::P4P_BATCH_SCALAR, poly4::P4P_BATCH_SIMD128, poly4::P4P_BATCH_AVX2, poly4::P4P_BATCH_AVX512,
                     poly4::P4P_BATCH_AVX512_256, poly4::P4P_BATCH_AUTO})
    {
        if (!poly4::isP4PBatchPathSupported(path))
            continue;
        for (int n : {1, 16, 1024, 65536})
        {
            const std::string name = std::string("P4PBatch/solveP4PBatch/path:") + poly4::p4pBatchPathName(path) +
                                     "/N:" + std::to_string(n);
            asMedian(benchmark::RegisterBenchmark(name.c_str(), P4PBatch_solveP4PBatch, path, n, 4))->Unit(benchmark::kMicrosecond);
        }
    }
    for (int path : {poly4::P4P_BATCH_SCALAR, poly4::P4P_BATCH_SIMD128, poly4::P4P_BATCH_AVX2, poly4::P4P_BATCH_AVX512,
                     poly4::P4P_BATCH_AVX512_256, poly4::P4P_BATCH_AUTO})
        if (poly4::isP4PBatchPathSupported(path))
        {
            const std::string name = std::string("P4PBatch/p4pBatchPoses/path:") + poly4::p4pBatchPathName(path) + "/N:1024";
            asMedian(benchmark::RegisterBenchmark(name.c_str(), P4PBatch_p4pBatchPoses, path, 1024))->Unit(benchmark::kMicrosecond);
        }
    for (int evaluation : {poly4::gao_tang::SUBRESULTANT_PIVOTED, poly4::gao_tang::SUBRESULTANT_EXPANDED})
    {
        const std::string name = std::string("P4PBatch/gaoTangDistances/") +
                                 (evaluation == poly4::gao_tang::SUBRESULTANT_PIVOTED ? "pivoted" : "expanded") + "/N:1024";
        asMedian(benchmark::RegisterBenchmark(name.c_str(), P4PBatch_gaoTang, evaluation, 1024))->Unit(benchmark::kMicrosecond);
    }
    // the cost of the polish: the dispatched path with 0, 1 and 2 Gauss-Newton steps instead of 4
    for (int polish : {0, 1, 2})
    {
        const std::string name = "P4PBatch/solveP4PBatch_polish/path:auto/N:1024/polish:" + std::to_string(polish);
        asMedian(benchmark::RegisterBenchmark(name.c_str(), P4PBatch_solveP4PBatch, poly4::P4P_BATCH_AUTO, 1024, polish))
            ->Unit(benchmark::kMicrosecond);
    }
    return 0;
}();

}}  // namespace opencv_perf
