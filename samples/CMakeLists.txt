add_executable(poly4_demo cpp/poly4_demo.cpp)
target_link_libraries(poly4_demo PRIVATE opencv_poly4)

# The AprilTag sample: detection by libapriltag 3 (Debian's libapriltag-dev), poses by POLY4. Its
# parts (corners to poses, files, the comparison with the other solvers) are a library that the
# tests link too.
find_package(apriltag CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d)
add_library(poly4_apriltag_sample STATIC
  cpp/apriltag/tag_pose.cpp cpp/apriltag/tag_io.cpp cpp/apriltag/tag_detector.cpp cpp/apriltag/tag_compare.cpp
  cpp/apriltag/tag_options.cpp cpp/apriltag/camera_file.cpp
  cpp/apriltag/pose_json.cpp)
target_include_directories(poly4_apriltag_sample PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cpp)
target_link_libraries(poly4_apriltag_sample PUBLIC opencv_poly4 apriltag::apriltag apriltag::apriltag-utils ${OpenCV_LIBS})  # matd_* is in -utils
add_executable(apriltag_pose cpp/apriltag_pose.cpp)
target_link_libraries(apriltag_pose PRIVATE poly4_apriltag_sample)
install(TARGETS apriltag_pose RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
