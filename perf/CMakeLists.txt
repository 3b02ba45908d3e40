# Benchmarks (Google Benchmark from Debian's libbenchmark-dev): bash scripts/perf.sh runs them.
find_package(benchmark REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_executable(opencv_poly4_perf ${POLY4_PERF_SOURCES})
target_link_libraries(opencv_poly4_perf PRIVATE opencv_poly4 opencv_imgproc benchmark::benchmark)  # (imgproc: tags rendered)
target_include_directories(opencv_poly4_perf PRIVATE ${PROJECT_SOURCE_DIR}/test)  # random_quads.hpp, ransac_scenes.hpp, rendered_tags.hpp

# PoseLib as a peer in the same run, where its sources are given: -DPOLY4_POSELIB_SOURCE_DIR=<checkout>
# (the directory holding PoseLib/). Only the minimal solvers the rows time are compiled, with
# PoseLib's own flags for a release build (-O3) and this machine's instruction set.
set(POLY4_POSELIB_SOURCE_DIR "" CACHE PATH "a PoseLib checkout, for the peer rows of opencv_poly4_perf")
if(POLY4_POSELIB_SOURCE_DIR)
  find_package(Eigen3 REQUIRED NO_MODULE)
  set(poselib_src ${POLY4_POSELIB_SOURCE_DIR}/PoseLib)
  add_library(poly4_poselib_peer STATIC ${poselib_src}/misc/re3q3.cc ${poselib_src}/misc/univariate.cc
              ${poselib_src}/solvers/p3p.cc ${poselib_src}/solvers/p3p_lambdatwist.cc ${poselib_src}/solvers/p4pf.cc
              ${poselib_src}/misc/camera_models.cc)
  target_include_directories(poly4_poselib_peer PUBLIC ${POLY4_POSELIB_SOURCE_DIR})
  target_link_libraries(poly4_poselib_peer PUBLIC Eigen3::Eigen)
  target_compile_options(poly4_poselib_peer PRIVATE -O3 -march=native)
  target_link_libraries(opencv_poly4_perf PRIVATE poly4_poselib_peer)
  target_compile_definitions(opencv_poly4_perf PRIVATE POLY4_HAVE_POSELIB)
endif()
