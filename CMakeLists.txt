# opencv_poly4: standalone build against an installed OpenCV 4 or 5 (Debian 12: OpenCV 4.6, Eigen 3.4,
# Ceres 2.1). For the build inside OpenCV's own CMake, see modules/poly4/cmake/inside_opencv.cmake.
cmake_minimum_required(VERSION 3.18)  # (3.18: gtest_discover_tests DISCOVERY_MODE)
project(opencv_poly4 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(POLY4_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POLY4_BUILD_SAMPLES "Build the samples" ON)
option(POLY4_BUILD_PERF "Build the benchmarks (perf/)" ON)
option(POLY4_BUILD_PYTHON "Build the Python package (python/)" ON)

include(GNUInstallDirs)
# solvePnP and its kin live in calib3d in OpenCV 4 and in geometry in OpenCV 5
# (opencv2/poly4/pose_module.hpp has the C++ side of the move)
find_package(OpenCV REQUIRED COMPONENTS core)
if(OpenCV_VERSION VERSION_LESS 4)
  message(FATAL_ERROR "opencv_poly4 needs OpenCV 4 or 5, found ${OpenCV_VERSION}")
elseif(OpenCV_VERSION VERSION_LESS 5)
  set(POLY4_POSE_MODULE calib3d)
else()
  set(POLY4_POSE_MODULE geometry)
endif()
find_package(OpenCV REQUIRED COMPONENTS core ${POLY4_POSE_MODULE} imgproc)  # (imgproc: the tests render tags)
if(TARGET opencv_poly4)
  message(FATAL_ERROR "The OpenCV found (${OpenCV_DIR}) was built with poly4 inside, as an opencv_contrib "
          "module: use that one (find_package(OpenCV COMPONENTS poly4), target opencv_poly4), or point "
          "OpenCV_DIR at an OpenCV built without it.")
endif()
set(POLY4_OPENCV_MODULES opencv_core opencv_${POLY4_POSE_MODULE})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2 REQUIRED)

if(POLY4_BUILD_TESTS)
  enable_testing()  # before every add_subdirectory that adds tests (python/ does)
endif()

add_subdirectory(modules/poly4)

if(POLY4_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()

if(POLY4_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(POLY4_BUILD_PERF)
  add_subdirectory(perf)
endif()

if(POLY4_BUILD_TESTS)
  add_subdirectory(test)
  add_subdirectory(perf/studies)  # they share the tests' scene helpers (test/)
endif()

# find_package(opencv_poly4) for installed trees
include(CMakePackageConfigHelpers)
set(POLY4_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/opencv_poly4)
configure_package_config_file(cmake/opencv_poly4Config.cmake.in
  ${CMAKE_BINARY_DIR}/opencv_poly4Config.cmake INSTALL_DESTINATION ${POLY4_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/opencv_poly4ConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/opencv_poly4Config.cmake ${CMAKE_BINARY_DIR}/opencv_poly4ConfigVersion.cmake
  DESTINATION ${POLY4_CMAKE_DIR})
install(EXPORT opencv_poly4Targets NAMESPACE opencv_poly4:: DESTINATION ${POLY4_CMAKE_DIR})
# pkg-config --cflags --libs opencv_poly4 (relocatable: the prefix is found from the .pc file's place)
file(RELATIVE_PATH POLY4_PC_TO_PREFIX /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
configure_file(cmake/opencv_poly4.pc.in ${CMAKE_BINARY_DIR}/opencv_poly4.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/opencv_poly4.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
