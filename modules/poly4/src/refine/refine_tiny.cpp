// The TinySolver refinement for the baseline instruction set.
#define POLY4_SIMD_NAMESPACE hal_poly4_refine_baseline
#include "core/simd/intrin_isa.hpp"
#include "refine/refine_tiny.hpp"
#define POLY4_REFINE_TINY_NAME refineTinyBaseline
#include "refine/refine_tiny.impl.hpp"
