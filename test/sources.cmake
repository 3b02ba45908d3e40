# The GoogleTest suite's sources, relative to test/: one list for both builds (this directory's
# CMakeLists.txt, and modules/poly4/cmake/inside_opencv_tests.cmake inside OpenCV's CMake)
set(POLY4_TEST_SOURCES
  test_main.cpp
  test_example38.cpp
  test_p4p_core.cpp
  test_p4p_batch.cpp
  test_horn_batch.cpp
  test_solvepnp_accuracy.cpp
  test_solvepnp_inputs.cpp
  test_bad_input.cpp
  test_degenerate.cpp
  test_refine_ceres.cpp
  test_solvepnp_ransac.cpp
  test_noise_comparison.cpp
  test_square_tag.cpp
  test_gao_tang.cpp
  test_e3q3.cpp
  test_e3q3_p3p.cpp
  test_p4pf.cpp
  test_hand_eye.cpp
  test_e3q3_batch.cpp
  test_multiple_poses.cpp
  test_peer_accuracy.cpp
  noise_study.cpp
  fuzz/pose_layouts.cpp
)
