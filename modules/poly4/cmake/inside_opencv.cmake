# The poly4 module inside OpenCV's own CMake, as an opencv_contrib module:
#   cmake <opencv> -DOPENCV_EXTRA_MODULES_PATH=<this repository>/modules [-DBUILD_LIST=...,poly4]
# (scripts/contrib_build.sh does it for OpenCV 5.1, 4.14 and Debian's 4.6). Included by
# ../CMakeLists.txt, which has set POLY4_SOURCES and the per-instruction-set compile options.
#
# This is ocv_define_module spelled out: ocv_define_module globs every src/**/*.cpp, and the kernel
# units of another architecture (batch/kernels_avx2.cpp on ARM) must not be compiled. The kernels
# keep this project's own dispatch (dispatch/kernel_table.cpp, one table of every instruction set,
# POLY4_BATCH_PATH to force a path) rather than ocv_add_dispatched_file: the same units build
# standalone against OpenCV versions whose CMake machinery is not installed (Debian's 4.6), and the
# table also holds the AVX-512 at 256 bits path that OpenCV's dispatcher has no target for.
#
# Python: WRAP python gives cv2.poly4 through OpenCV's binding generator (the CV_EXPORTS_W functions,
# RansacParams and RansacStats, the SOLVEPNP_* constants). The batch API (opencv2/poly4/batch.hpp) is
# CV_EXPORTS only and stays in the standalone pybind11 package, as do patch_cv2 and the type stubs.

set(the_description "Polynomial pose solvers: SOLVEPNP_POLY4 (Lehavi-Osserman P4P), SOLVEPNP_GAO_TANG, E3Q3 and P3P")

if(OPENCV_VERSION_MAJOR GREATER_EQUAL 5)
  set(POLY4_POSE_MODULE opencv_geometry)
else()
  set(POLY4_POSE_MODULE opencv_calib3d)
endif()

# Ceres (the refinement; it brings Eigen along): without it OpenCV's configure lists poly4 as disabled
find_package(Ceres 2 QUIET)
if(NOT Ceres_FOUND)
  message(STATUS "poly4: Ceres 2 not found (libceres-dev): the module is not built")
  ocv_module_disable(poly4)  # (returns)
endif()

ocv_add_module(poly4 opencv_core opencv_imgproc ${POLY4_POSE_MODULE} WRAP python)  # (the first pass returns here)

file(GLOB POLY4_PUBLIC_HEADERS "${CMAKE_CURRENT_SOURCE_DIR}/include/opencv2/*.hpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/include/opencv2/poly4/*.hpp")
ocv_set_module_sources(HEADERS ${POLY4_PUBLIC_HEADERS} SOURCES ${POLY4_SOURCES})
ocv_module_include_directories()
ocv_target_include_directories(${the_module} "${CMAKE_CURRENT_SOURCE_DIR}/src")
ocv_create_module()
ocv_target_link_libraries(${the_module} PRIVATE Ceres::ceres)
target_compile_definitions(${the_module} PRIVATE ${POLY4_SIMD_DEFINITIONS})
# the sources are C++17 (std::pmr, if constexpr); OpenCV 4's default is C++11. The public headers stay C++11.
set_target_properties(${the_module} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

include(${CMAKE_CURRENT_LIST_DIR}/inside_opencv_tests.cmake)
