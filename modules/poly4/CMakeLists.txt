# The poly4 module: the library target opencv_poly4 (kept self-contained so that it can later be
# built as an OPENCV_EXTRA_MODULES_PATH module).
set(POLY4_SOURCES
  src/invariants.cpp
  src/quadrics.cpp
  src/depths.cpp
  src/p4p_batch.cpp
  src/horn_batch.cpp
  src/absolute_orientation.cpp
  src/camera_model.cpp
  src/refine_ceres.cpp
  src/refine_tiny.cpp
  src/input_checks.cpp
  src/object_shape.cpp
  src/pnp_poly4.cpp
  src/solvepnp.cpp
)
# The batch kernels once per instruction set (p4p_batch_kernel.simd.hpp, horn_batch_kernel.simd.hpp),
# chosen at run time.
set(POLY4_SIMD_DEFINITIONS)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  list(APPEND POLY4_SOURCES src/p4p_batch_simd128.cpp src/p4p_batch_avx2.cpp src/p4p_batch_avx512.cpp
       src/p4p_batch_avx512_256.cpp src/refine_tiny_avx2.cpp)
  # GCC: scheduling before register allocation, aware of register pressure, and no auto-vectorization of
  # the kernels' scalar loops (tails, output rows). Batch core, ns per tuple: AVX-512 68.2 -> 66.2,
  # AVX2 112.6 -> 109.0, SSE2 208.5 -> 201.8. At -O2 (RelWithDebInfo, distribution flags) the kernels
  # are 1.5x slower than at -O3, so they get -O3 in every configuration but Debug.
  set(POLY4_KERNEL_TUNING ";$<$<NOT:$<CONFIG:Debug>>:-O3>")
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    string(APPEND POLY4_KERNEL_TUNING ";-fschedule-insns;-fsched-pressure;-fno-tree-vectorize")
  endif()
  set_source_files_properties(src/p4p_batch_simd128.cpp PROPERTIES COMPILE_OPTIONS "-msse2${POLY4_KERNEL_TUNING}")
  set_source_files_properties(src/p4p_batch_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-Wno-maybe-uninitialized${POLY4_KERNEL_TUNING}")  # GCC 12 false alarm inside avx2intrin.h (gathers)
  set_source_files_properties(src/refine_tiny_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/p4p_batch_avx512.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512cd;-mavx512bw;-mavx512dq;-mavx512vl;-mfma;-Wno-maybe-uninitialized${POLY4_KERNEL_TUNING}")  # GCC 12 false alarm inside avx512fintrin.h
  set_source_files_properties(src/p4p_batch_avx512_256.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx2;-mavx512f;-mavx512cd;-mavx512bw;-mavx512dq;-mavx512vl;-mfma;-Wno-maybe-uninitialized${POLY4_KERNEL_TUNING}")
  set(POLY4_SIMD_DEFINITIONS POLY4_HAVE_SIMD128 POLY4_HAVE_AVX2 POLY4_HAVE_AVX512)
elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^(aarch64|arm64|ARM64)$")
  list(APPEND POLY4_SOURCES src/p4p_batch_simd128.cpp)
  set(POLY4_SIMD_DEFINITIONS POLY4_HAVE_SIMD128)
endif()
# compiled once, linked into the shared library and (statically) into the Python extension
add_library(opencv_poly4_objects OBJECT ${POLY4_SOURCES})
target_compile_definitions(opencv_poly4_objects PRIVATE ${POLY4_SIMD_DEFINITIONS} CVAPI_EXPORTS)  # CVAPI_EXPORTS: CV_EXPORTS means "visible"
target_include_directories(opencv_poly4_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(opencv_poly4_objects PRIVATE src)
target_link_libraries(opencv_poly4_objects PUBLIC opencv_core opencv_calib3d PRIVATE Ceres::ceres Eigen3::Eigen)
target_compile_options(opencv_poly4_objects PRIVATE -Wall -Wextra)
set_target_properties(opencv_poly4_objects PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

add_library(opencv_poly4 SHARED $<TARGET_OBJECTS:opencv_poly4_objects>)
target_include_directories(opencv_poly4 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(opencv_poly4 PUBLIC opencv_core opencv_calib3d PRIVATE Ceres::ceres)
set_target_properties(opencv_poly4 PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

install(TARGETS opencv_poly4 EXPORT opencv_poly4Targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
