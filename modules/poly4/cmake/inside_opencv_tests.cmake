# opencv_test_poly4 and opencv_perf_poly4 inside OpenCV's CMake, from the sources where the project
# keeps them (ocv_add_accuracy_tests and ocv_add_perf_tests would look in modules/poly4/test and perf):
# - opencv_test_poly4: the repository's GoogleTest suite (test/, its list in test/sources.cmake) on
#   OpenCV's ts, which bundles GoogleTest, with CV_TEST_MAIN; and OpenCV's own solvePnP tests on poly4.
#   Built where OpenCV builds its test targets: BUILD_TESTS, and poly4 in OPENCV_BUILD_TEST_MODULES_LIST
#   when that is set.
# - opencv_perf_poly4: the benchmarks (perf/, perf/sources.cmake). They are written for Google
#   Benchmark, not ts's perf framework, in both builds (one set of rows, one table tool); built with
#   BUILD_PERF_TESTS (and OPENCV_BUILD_PERF_TEST_MODULES_LIST) where Google Benchmark is installed.
get_filename_component(POLY4_TEST_DIR "${CMAKE_CURRENT_LIST_DIR}/../../../test" ABSOLUTE)

# OUT: ON where poly4 is in OpenCV's list LIST_VAR (OPENCV_BUILD_TEST_MODULES_LIST or its perf twin), or
# that list is unset or "all": the rule ocv_add_accuracy_tests and ocv_add_perf_tests apply
function(poly4_in_opencv_list LIST_VAR OUT)
  set(in OFF)
  if(NOT DEFINED ${LIST_VAR} OR ${LIST_VAR} STREQUAL "all" OR ";${${LIST_VAR}};" MATCHES ";poly4;")
    set(in ON)
  endif()
  set(${OUT} ${in} PARENT_SCOPE)
endfunction()

set(POLY4_TEST_WANTED OFF)
if(BUILD_TESTS AND EXISTS "${POLY4_TEST_DIR}/sources.cmake")
  poly4_in_opencv_list(OPENCV_BUILD_TEST_MODULES_LIST POLY4_TEST_WANTED)
endif()

if(POLY4_TEST_WANTED)
  set(POLY4_TEST_DEPS opencv_ts opencv_poly4 opencv_imgcodecs opencv_videoio ${OPENCV_MODULE_opencv_ts_DEPS})
  ocv_check_dependencies(${POLY4_TEST_DEPS})
  if(OCV_DEPENDENCIES_FOUND)
    include(${POLY4_TEST_DIR}/sources.cmake)
    list(TRANSFORM POLY4_TEST_SOURCES PREPEND "${POLY4_TEST_DIR}/")
    # OpenCV's own solvePnP tests (calib3d's in 4.x, geometry's in 5.x) on poly4, adapted at build time
    # by tools/adapt_opencv_pnp_tests.py: their test names start with OpenCV_
    get_filename_component(POLY4_ADAPTER "${POLY4_TEST_DIR}/../tools/adapt_opencv_pnp_tests.py" ABSOLUTE)
    set(POLY4_OPENCV_PNP_TEST "${OPENCV_MODULE_${POLY4_POSE_MODULE}_LOCATION}/test/test_solvepnp_ransac.cpp")
    if(EXISTS "${POLY4_OPENCV_PNP_TEST}" AND PYTHON_DEFAULT_EXECUTABLE)
      set(POLY4_ADAPTED_TEST "${CMAKE_CURRENT_BINARY_DIR}/opencv_tests/test_solvepnp_ransac_poly4.cpp")
      add_custom_command(OUTPUT "${POLY4_ADAPTED_TEST}"
        COMMAND ${CMAKE_COMMAND} -E make_directory "${CMAKE_CURRENT_BINARY_DIR}/opencv_tests"
        COMMAND ${PYTHON_DEFAULT_EXECUTABLE} "${POLY4_ADAPTER}" "${POLY4_OPENCV_PNP_TEST}" "${POLY4_ADAPTED_TEST}"
        DEPENDS "${POLY4_OPENCV_PNP_TEST}" "${POLY4_ADAPTER}"
        COMMENT "Adapting OpenCV's test_solvepnp_ransac.cpp to poly4")
      list(APPEND POLY4_TEST_SOURCES "${POLY4_ADAPTED_TEST}")
    else()
      message(STATUS "poly4: OpenCV's test_solvepnp_ransac.cpp not found (or no Python): opencv_test_poly4 runs without it")
    endif()
    ocv_add_executable(opencv_test_poly4 ${POLY4_TEST_SOURCES})
    ocv_target_include_modules(opencv_test_poly4 ${POLY4_TEST_DEPS} ${OPENCV_MODULE_opencv_poly4_DEPS})
    ocv_target_link_libraries(opencv_test_poly4 LINK_PRIVATE ${POLY4_TEST_DEPS} ${OPENCV_MODULE_opencv_poly4_DEPS}
                              ${OPENCV_LINKER_LIBS})
    target_include_directories(opencv_test_poly4 PRIVATE "${POLY4_TEST_DIR}")
    target_compile_definitions(opencv_test_poly4 PRIVATE POLY4_OPENCV_TS)
    set_target_properties(opencv_test_poly4 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
      FOLDER "tests accuracy" RUNTIME_OUTPUT_DIRECTORY "${EXECUTABLE_OUTPUT_PATH}")
    ocv_add_test_from_target(opencv_test_poly4 "Accuracy" opencv_test_poly4)
  endif()
endif()

set(POLY4_PERF_WANTED OFF)
get_filename_component(POLY4_PERF_DIR "${POLY4_TEST_DIR}/../perf" ABSOLUTE)
if(BUILD_PERF_TESTS AND EXISTS "${POLY4_PERF_DIR}/sources.cmake")
  poly4_in_opencv_list(OPENCV_BUILD_PERF_TEST_MODULES_LIST POLY4_PERF_WANTED)
  if(POLY4_PERF_WANTED)
    find_package(benchmark QUIET)
    if(NOT benchmark_FOUND)
      set(POLY4_PERF_WANTED OFF)
      message(STATUS "poly4: Google Benchmark not found: no opencv_perf_poly4")
    endif()
  endif()
endif()

if(POLY4_PERF_WANTED)
  include(${POLY4_PERF_DIR}/sources.cmake)
  list(TRANSFORM POLY4_PERF_SOURCES PREPEND "${POLY4_PERF_DIR}/")
  ocv_add_executable(opencv_perf_poly4 ${POLY4_PERF_SOURCES})
  ocv_target_include_modules(opencv_perf_poly4 opencv_poly4 ${OPENCV_MODULE_opencv_poly4_DEPS})
  ocv_target_link_libraries(opencv_perf_poly4 LINK_PRIVATE opencv_poly4 ${OPENCV_MODULE_opencv_poly4_DEPS}
                            benchmark::benchmark ${OPENCV_LINKER_LIBS})
  target_include_directories(opencv_perf_poly4 PRIVATE "${POLY4_TEST_DIR}")  # the scene helpers
  set_target_properties(opencv_perf_poly4 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
    FOLDER "tests performance" RUNTIME_OUTPUT_DIRECTORY "${EXECUTABLE_OUTPUT_PATH}")
endif()
