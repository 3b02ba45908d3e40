// The TinySolver refinement for the baseline instruction set.
#define POLY4_REFINE_TINY_NAME refineTinyBaseline
#include "refine_tiny.impl.hpp"
