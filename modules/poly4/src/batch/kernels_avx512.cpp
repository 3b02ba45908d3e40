// The batch P4P, Horn and score kernels for AVX-512 F/CD/BW/DQ/VL; CMake gives this file the matching compiler flags.
#define POLY4_SIMD_NAMESPACE hal_poly4_avx512
#include "core/simd/intrin_isa.hpp"

#if CV_AVX512_SKX
#define POLY4_KERNEL_NAME p4pBatchKernelAvx512
#include "batch/p4p_kernel.simd.hpp"
#define POLY4_HORN_KERNEL_NAME hornBatchKernelAvx512
#include "batch/horn_kernel.simd.hpp"
#define POLY4_SCORE_KERNEL_NAME msacKernelAvx512
#include "batch/score_kernel.simd.hpp"
#define POLY4_E3Q3_KERNEL_NAME e3q3EliminationAvx512
#include "batch/e3q3_kernel.simd.hpp"
#define POLY4_P3P_KERNEL_NAME p3pBatchKernelAvx512
#include "batch/p3p_kernel.simd.hpp"
#else
#error "kernels_avx512.cpp needs its instruction set: check the flags CMake gives it"
#endif
