# The fuzz target of every public entry point (fuzz_target.cpp), its random-input driver, and with
# clang and -DPOLY4_LIBFUZZER=ON its libFuzzer build (test/fuzz/run_campaign.sh builds that one).
add_library(poly4_fuzz_target STATIC fuzz_target.cpp fuzz_input.cpp pose_layouts.cpp)
target_link_libraries(poly4_fuzz_target PUBLIC opencv_poly4 ${OpenCV_LIBS})
add_executable(poly4_fuzz_driver random_driver.cpp)
target_link_libraries(poly4_fuzz_driver PRIVATE poly4_fuzz_target)

option(POLY4_LIBFUZZER "build the libFuzzer target (clang)" OFF)
if(POLY4_LIBFUZZER)
  add_executable(poly4_fuzz_libfuzzer libfuzzer_main.cpp)
  target_link_libraries(poly4_fuzz_libfuzzer PRIVATE poly4_fuzz_target)
  target_link_options(poly4_fuzz_libfuzzer PRIVATE -fsanitize=fuzzer)
endif()

# the committed corpus and every defect found so far, then a fixed number of random inputs (about a
# minute in a Release build; deterministic: the seed and the count are fixed)
add_test(NAME fuzz_regressions
  COMMAND poly4_fuzz_driver --quiet ${CMAKE_CURRENT_SOURCE_DIR}/regressions ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
add_test(NAME fuzz_smoke COMMAND poly4_fuzz_driver --quiet --seed 20261218 --runs 120000)
# the library writes nothing to stderr: Ceres' glog messages in the output fail these tests
set_tests_properties(fuzz_regressions fuzz_smoke PROPERTIES
  FAIL_REGULAR_EXPRESSION "Logging before InitGoogleLogging;trust_region_minimizer;residual_block")
