# The poly4 module, built two ways from this one file: standalone (the library target opencv_poly4,
# against an installed OpenCV 4 or 5), or inside OpenCV's own CMake as an opencv_contrib module
# (-DOPENCV_EXTRA_MODULES_PATH=<this repository>/modules, cmake/inside_opencv.cmake). src/ is laid out
# in the order the data flows: api -> estimator -> dispatch -> batch -> solvers -> refine -> geometry
# -> core (doc/design.md).
set(POLY4_SOURCES
  src/api/solvepnp.cpp
  src/api/output_arrays.cpp
  src/api/input_checks.cpp
  src/api/solvepnp_ransac.cpp
  src/api/batch_api.cpp
  src/api/square_tag.cpp
  src/api/square_tag_families.cpp
  src/api/e3q3_api.cpp
  src/api/e3q3_batch_api.cpp
  src/api/focal_pose.cpp
  src/api/hand_eye.cpp
  src/estimator/seed_subsets.cpp
  src/estimator/seed_batch.cpp
  src/estimator/pnp_estimator.cpp
  src/estimator/minima.cpp
  src/estimator/seed_search.cpp
  src/estimator/seed_families.cpp
  src/estimator/msac_score.cpp
  src/estimator/ransac.cpp
  src/estimator/ransac/context.cpp
  src/estimator/ransac/termination.cpp
  src/estimator/ransac/local_optimization.cpp
  src/estimator/ransac/final_refinement.cpp
  src/estimator/solver_family.cpp
  src/estimator/p3p_seeds.cpp
  src/estimator/p3p_minimal.cpp
  src/estimator/square_tag_pose.cpp
  src/estimator/focal_pose.cpp
  src/estimator/hand_eye_motions.cpp
  src/solvers/lehavi_osserman/invariants.cpp
  src/solvers/lehavi_osserman/quadrics.cpp
  src/solvers/lehavi_osserman/depths.cpp
  src/solvers/gao_tang/parameters.cpp
  src/solvers/gao_tang/subresultant.cpp
  src/solvers/gao_tang/tuples.cpp
  src/solvers/gao_tang/p3p.cpp
  src/solvers/e3q3/canonical_form.cpp
  src/solvers/e3q3/hand_eye.cpp
  src/solvers/e3q3/newton_polish.cpp
  src/solvers/e3q3/p3p.cpp
  src/solvers/e3q3/p4pf.cpp
  src/solvers/e3q3/p4pf_planar.cpp
  src/solvers/e3q3/p4pf_polish.cpp
  src/solvers/e3q3/solve3q3.cpp
  src/solvers/e3q3/tuples.cpp
  src/solvers/e3q3/variable_change.cpp
  src/solvers/polynomial_roots.cpp
  src/solvers/sturm_roots.cpp
  src/dispatch/kernel_table.cpp
  src/dispatch/e3q3_batch.cpp
  src/dispatch/refinement.cpp
  src/batch/kernels_scalar.cpp
  src/geometry/camera_model.cpp
  src/geometry/object_shape.cpp
  src/geometry/absolute_orientation.cpp
  src/refine/refine_ceres.cpp
  src/refine/refine_tiny.cpp
  src/refine/square_tag_edges.cpp
  src/refine/focal_and_hand_eye.cpp
)
# The kernels once per instruction set (batch/kernels_<isa>.cpp include batch/*.simd.hpp;
# refine/refine_tiny_avx2.cpp the TinySolver refinement), registered in dispatch/kernel_table.cpp's table.
set(POLY4_SIMD_DEFINITIONS)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  list(APPEND POLY4_SOURCES src/batch/kernels_simd128.cpp src/batch/kernels_avx2.cpp src/batch/kernels_avx512.cpp
       src/batch/kernels_avx512_256.cpp src/refine/refine_tiny_avx2.cpp)
  # The kernels get -O3 in every configuration but Debug (distribution flags are often -O2), and with
  # GCC register-pressure-aware scheduling and no auto-vectorization of their scalar tail loops
  # (doc/benchmarks_archive.md has what each of these is worth).
  set(POLY4_KERNEL_TUNING ";$<$<NOT:$<CONFIG:Debug>>:-O3>")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    string(APPEND POLY4_KERNEL_TUNING ";-fschedule-insns;-fsched-pressure;-fno-tree-vectorize")
  endif()
  set(POLY4_AVX512_FLAGS "-mavx512f;-mavx512cd;-mavx512bw;-mavx512dq;-mavx512vl;-mfma")
  # GCC 12 warns inside its own emmintrin.h / avx2intrin.h / avx512fintrin.h (their _mm*_undefined_pd)
  set(POLY4_NO_FALSE_ALARM "-Wno-maybe-uninitialized;-Wno-uninitialized")
  set_source_files_properties(src/batch/kernels_simd128.cpp PROPERTIES COMPILE_OPTIONS "-msse2;${POLY4_NO_FALSE_ALARM}${POLY4_KERNEL_TUNING}")
  set_source_files_properties(src/batch/kernels_avx2.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mfma;${POLY4_NO_FALSE_ALARM}${POLY4_KERNEL_TUNING}")
  set_source_files_properties(src/batch/kernels_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "${POLY4_AVX512_FLAGS};${POLY4_NO_FALSE_ALARM}${POLY4_KERNEL_TUNING}")
  set_source_files_properties(src/batch/kernels_avx512_256.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;${POLY4_AVX512_FLAGS};${POLY4_NO_FALSE_ALARM}${POLY4_KERNEL_TUNING}")
  set_source_files_properties(src/refine/refine_tiny_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set(POLY4_SIMD_DEFINITIONS POLY4_HAVE_SIMD128 POLY4_HAVE_AVX2 POLY4_HAVE_AVX512)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  list(APPEND POLY4_SOURCES src/batch/kernels_simd128.cpp)
  set(POLY4_SIMD_DEFINITIONS POLY4_HAVE_SIMD128)
endif()

if(COMMAND ocv_add_module)
  include(${CMAKE_CURRENT_LIST_DIR}/cmake/inside_opencv.cmake)
  return()
endif()

# compiled once, linked into the shared library and (statically) into the Python extension
add_library(opencv_poly4_objects OBJECT ${POLY4_SOURCES})
target_compile_definitions(opencv_poly4_objects PRIVATE ${POLY4_SIMD_DEFINITIONS} CVAPI_EXPORTS)  # CVAPI_EXPORTS: CV_EXPORTS means "visible"
target_include_directories(opencv_poly4_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(opencv_poly4_objects PRIVATE src)
target_link_libraries(opencv_poly4_objects PUBLIC ${POLY4_OPENCV_MODULES} PRIVATE Ceres::ceres Eigen3::Eigen)
target_compile_options(opencv_poly4_objects PRIVATE -Wall -Wextra)
set_target_properties(opencv_poly4_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(opencv_poly4 SHARED $<TARGET_OBJECTS:opencv_poly4_objects>)
target_include_directories(opencv_poly4 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(opencv_poly4 PUBLIC ${POLY4_OPENCV_MODULES} PRIVATE Ceres::ceres)
set_target_properties(opencv_poly4 PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME opencv_poly4)
# the name find_package(opencv_poly4) gives, for projects that add this tree with add_subdirectory too
add_library(opencv_poly4::opencv_poly4 ALIAS opencv_poly4)

install(TARGETS opencv_poly4 EXPORT opencv_poly4Targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
