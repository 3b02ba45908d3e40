// The batch P4P, Horn and score kernels at 4 lanes on an AVX-512 CPU: universal intrinsics at 256 bits (as the
// AVX2 unit), compiled with AVX-512 F/CD/BW/DQ/VL, so that the compiler has 32 vector registers instead
// of 16 (the AVX2 kernel spills) and the reciprocal takes the 14-bit estimate. AUTO's choice for up to
// 4 tuples, solvePnP's case, on such a CPU (doc/benchmarks_archive.md). CMake gives this file the flags.
#define POLY4_SIMD_NAMESPACE hal_poly4_avx512_256
#define POLY4_SIMD_256  // (intrin_isa.hpp: 256-bit universal intrinsics despite the AVX-512 flags)
#include "core/simd/intrin_isa.hpp"

#if CV_AVX2 && CV_FMA3 && defined(__AVX512VL__) && !CV_AVX_512F
#define POLY4_KERNEL_NAME p4pBatchKernelAvx512x256
#include "batch/p4p_kernel.simd.hpp"
#define POLY4_HORN_KERNEL_NAME hornBatchKernelAvx512x256
#include "batch/horn_kernel.simd.hpp"
#define POLY4_SCORE_KERNEL_NAME msacKernelAvx512x256
#include "batch/score_kernel.simd.hpp"
#define POLY4_E3Q3_KERNEL_NAME e3q3EliminationAvx512x256
#include "batch/e3q3_kernel.simd.hpp"
#define POLY4_P3P_KERNEL_NAME p3pBatchKernelAvx512x256
#include "batch/p3p_kernel.simd.hpp"
#else
#error "kernels_avx512_256.cpp needs its instruction set: check the flags CMake gives it"
#endif
