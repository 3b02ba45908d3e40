// The TinySolver refinement for AVX2 + FMA (CMake gives this file the flags; refinePoseRt calls it
// only on a CPU that has them). Eigen and Ceres are header-only here and renamed, so that none of
// their inline functions compiled for AVX2 can stand in for the baseline unit's copies at link time
// (the one-definition rule would let the linker keep either); the test ObjectsOfOneIsa checks that
// this unit defines no shared weak symbol.
#define Eigen poly4_avx2_Eigen
#define ceres poly4_avx2_ceres
#define POLY4_SIMD_NAMESPACE hal_poly4_refine_avx2
#include "core/simd/intrin_isa.hpp"
#define POLY4_REFINE_TINY_NAME refineTinyAvx2
#include "refine/refine_tiny.impl.hpp"
