find_package(GTest REQUIRED)

include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
add_executable(opencv_poly4_test ${POLY4_TEST_SOURCES})
target_link_libraries(opencv_poly4_test PRIVATE opencv_poly4 opencv_imgproc GTest::gtest)  # (imgproc: tags rendered)
include(GoogleTest)
# (the tests are listed when CTest runs, not at build time: a build against an OpenCV outside the
# loader's path then needs LD_LIBRARY_PATH for running the tests only)
gtest_discover_tests(opencv_poly4_test DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)

# the environment variable that forces a path of the batch core, read once per process
foreach(path scalar simd128 avx2 avx512 avx512_256)
  add_test(NAME batch_path_env_${path}
    COMMAND opencv_poly4_test --gtest_filter=Poly4_Batch.environment_variable_chooses_the_path)
  set_tests_properties(batch_path_env_${path} PROPERTIES ENVIRONMENT "POLY4_BATCH_PATH=${path}")
endforeach()

# cmake --install into a temporary prefix, then build and run a find_package(opencv_poly4) app against it
if(TARGET _poly4)
  set(POLY4_PYTHON_PACKAGE ON)
else()
  set(POLY4_PYTHON_PACKAGE OFF)
endif()
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install_consumer
          -DPYTHON_PACKAGE=${POLY4_PYTHON_PACKAGE} -DOpenCV_DIR=${OpenCV_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer_work -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)

# layers look down: every include of modules/poly4/src against the table in doc/design.md
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME include_layers
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}/doc/design.md
          ${PROJECT_SOURCE_DIR}/modules/poly4/src)

# the per-instruction-set units keep their inline code to themselves (see check_isa_objects.cmake)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_NM)
  add_test(NAME ObjectsOfOneIsa
    COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DOBJECTS=$<TARGET_OBJECTS:opencv_poly4_objects>"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_isa_objects.cmake)
endif()

add_subdirectory(fuzz)

# the AprilTag sample's core (samples/cpp/apriltag), where the samples are built
if(TARGET poly4_apriltag_sample)
  add_executable(poly4_apriltag_sample_test test_apriltag_sample.cpp test_main.cpp)
  target_link_libraries(poly4_apriltag_sample_test PRIVATE poly4_apriltag_sample GTest::gtest)
  gtest_discover_tests(poly4_apriltag_sample_test DISCOVERY_TIMEOUT 60)
endif()

# both AprilTag samples on the bundled renders, and their errors (samples/tests)
if(TARGET apriltag_pose)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME apriltag_samples
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/samples/tests)
  set_tests_properties(apriltag_samples PROPERTIES
    ENVIRONMENT "APRILTAG_POSE_BIN=$<TARGET_FILE:apriltag_pose>;PYTHONPATH=${CMAKE_BINARY_DIR}/python")
endif()
