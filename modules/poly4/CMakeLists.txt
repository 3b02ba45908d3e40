# The poly4 module: the library target opencv_poly4 (kept self-contained so that it can later be
# built as an OPENCV_EXTRA_MODULES_PATH module).
set(POLY4_SOURCES
  src/invariants.cpp
  src/quadrics.cpp
  src/depths.cpp
  src/absolute_orientation.cpp
  src/p4p_pose.cpp
  src/camera_model.cpp
  src/refine_ceres.cpp
  src/input_checks.cpp
  src/pnp_poly4.cpp
  src/solvepnp.cpp
)
add_library(opencv_poly4 SHARED ${POLY4_SOURCES})
target_include_directories(opencv_poly4 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(opencv_poly4 PRIVATE src)
target_link_libraries(opencv_poly4 PUBLIC opencv_core opencv_calib3d PRIVATE Ceres::ceres Eigen3::Eigen)
target_compile_definitions(opencv_poly4 PRIVATE CVAPI_EXPORTS)  # makes CV_EXPORTS mean "visible"
target_compile_options(opencv_poly4 PRIVATE -Wall -Wextra)
set_target_properties(opencv_poly4 PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

install(TARGETS opencv_poly4 EXPORT opencv_poly4Targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
