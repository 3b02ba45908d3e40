# The benchmarks' sources, relative to perf/: one list for both builds (this directory's
# CMakeLists.txt, and modules/poly4/cmake/inside_opencv_tests.cmake inside OpenCV's CMake)
set(POLY4_PERF_SOURCES perf_main.cpp perf_p4p_batch.cpp perf_pnp.cpp perf_pnp_ransac.cpp perf_e3q3.cpp
  perf_e3q3_applications.cpp perf_square_tag.cpp)
