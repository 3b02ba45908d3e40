# Studies: programs that print accuracy and behaviour tables rather than time anything (perf/ times). poly4_accuracy_table prints POLY4 beside
# OpenCV's solvers on the same noisy cases (method x noise x median / p90 / p99), on the noise study
# that test/test_noise_comparison.cpp asserts on.
add_executable(poly4_accuracy_table accuracy_table.cpp ${PROJECT_SOURCE_DIR}/test/noise_study.cpp)
target_include_directories(poly4_accuracy_table PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(poly4_accuracy_table PRIVATE opencv_poly4)

# what the parts of the POLY4 RANSAC earn (seed rejection, uniting, local optimisation)
add_executable(poly4_ransac_study ransac_study.cpp)
target_include_directories(poly4_ransac_study PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(poly4_ransac_study PRIVATE opencv_poly4)

# the experiments of Gao & Tang (§3.2: experiment 1, Table 2) for both P4P solvers
add_executable(poly4_gao_tang_experiments gao_tang_experiments.cpp)
target_link_libraries(poly4_gao_tang_experiments PRIVATE opencv_poly4)

# the additions and multiplications of each E3Q3 case, beside the appendix's (the case templates on a
# counting scalar)
add_executable(poly4_e3q3_operation_counts e3q3_operation_counts.cpp)
target_include_directories(poly4_e3q3_operation_counts PRIVATE ${PROJECT_SOURCE_DIR}/modules/poly4/src)

# P3P on noise-free scenes: how often each solver finds the true pose, and its error histogram
# (E3Q3, OpenCV's P3P and AP3P; PoseLib's p3p and p3p_lambdatwist where perf/ builds them)
add_executable(poly4_p3p_study p3p_study.cpp)
target_include_directories(poly4_p3p_study PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(poly4_p3p_study PRIVATE opencv_poly4)
if(TARGET poly4_poselib_peer)
  target_link_libraries(poly4_p3p_study PRIVATE poly4_poselib_peer)
  target_compile_definitions(poly4_p3p_study PRIVATE POLY4_HAVE_POSELIB)
endif()

# E3Q3's completeness case by case (planted solutions, multi-start Newton), beside PoseLib's re3q3 where
# perf/ builds it
add_executable(poly4_e3q3_study e3q3_study.cpp)
target_include_directories(poly4_e3q3_study PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(poly4_e3q3_study PRIVATE opencv_poly4)
if(TARGET poly4_poselib_peer)
  target_link_libraries(poly4_e3q3_study PRIVATE poly4_poselib_peer)
  target_compile_definitions(poly4_e3q3_study PRIVATE POLY4_HAVE_POSELIB)
endif()

# P4Pf on random scenes: completeness, error histograms and the focal error under noise (E3Q3's, and
# PoseLib's p4pf where perf/ builds it)
add_executable(poly4_p4pf_study p4pf_study.cpp)
target_include_directories(poly4_p4pf_study PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(poly4_p4pf_study PRIVATE opencv_poly4)
if(TARGET poly4_poselib_peer)
  target_link_libraries(poly4_p4pf_study PRIVATE poly4_poselib_peer)
  target_compile_definitions(poly4_p4pf_study PRIVATE POLY4_HAVE_POSELIB)
endif()

# the E3Q3 appendix's hand-eye experiments (A.3, Figs. 1-2): a simulated arm, a 16 x 16 grid, camera
# poses by solvePnP; E3Q3-HEC beside cv::calibrateHandEye given the gripper rotations
add_executable(poly4_hand_eye_study hand_eye_study.cpp)
target_include_directories(poly4_hand_eye_study PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(poly4_hand_eye_study PRIVATE opencv_poly4)
