# Benchmarks (Google Benchmark from Debian's libbenchmark-dev): bash scripts/perf.sh runs them.
find_package(benchmark REQUIRED)
add_executable(opencv_poly4_perf perf_main.cpp perf_p4p_batch.cpp perf_pnp.cpp perf_pnp_ransac.cpp)
target_link_libraries(opencv_poly4_perf PRIVATE opencv_poly4 benchmark::benchmark)
target_include_directories(opencv_poly4_perf PRIVATE ${PROJECT_SOURCE_DIR}/test)  # random_quads.hpp, ransac_scenes.hpp
