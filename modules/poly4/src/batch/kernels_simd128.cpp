// The batch P4P, Horn and score kernels for 128-bit (SSE2..SSE4.2 on x86-64, NEON on AArch64); CMake gives this file the matching compiler flags.
#define POLY4_SIMD_NAMESPACE hal_poly4_simd128
#include "core/simd/intrin_isa.hpp"

#if CV_SIMD128_64F
#define POLY4_KERNEL_NAME p4pBatchKernelSimd128
#include "batch/p4p_kernel.simd.hpp"
#define POLY4_HORN_KERNEL_NAME hornBatchKernelSimd128
#include "batch/horn_kernel.simd.hpp"
#define POLY4_SCORE_KERNEL_NAME msacKernelSimd128
#include "batch/score_kernel.simd.hpp"
#define POLY4_E3Q3_KERNEL_NAME e3q3EliminationSimd128
#include "batch/e3q3_kernel.simd.hpp"
#define POLY4_P3P_KERNEL_NAME p3pBatchKernelSimd128
#include "batch/p3p_kernel.simd.hpp"
#else
#error "kernels_simd128.cpp needs its instruction set: check the flags CMake gives it"
#endif
