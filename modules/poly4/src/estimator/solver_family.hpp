// Internal: the P4P solvers that seed the estimator. Each turns 4-tuples laid out as for the batch
// core (batch/p4p_kernel.hpp: points P0..P3, rays L0..L3, correspondence 3 distinguished) into
// camera-frame points, a residual that ranks them before any pose is computed, and validity.
#ifndef OPENCV_POLY4_ESTIMATOR_SOLVER_FAMILY_HPP
#define OPENCV_POLY4_ESTIMATOR_SOLVER_FAMILY_HPP

#include "batch/p4p_kernel.hpp"

namespace cv { namespace poly4 { namespace detail {

enum class SolverFamily
{
    LehaviOsserman,  //!< SOLVEPNP_POLY4: the batch core (runP4PBatch), up to 16 solutions per tuple
    GaoTang,         //!< SOLVEPNP_GAO_TANG: the rational formula (solveGaoTangTuples), one per tuple
    E3Q3             //!< SOLVEPNP_P3P_E3Q3: P3P on E3Q3 of three points, the fourth on its ray (solveE3Q3Tuples)
};

//! the most solutions per tuple the family's kernel gives
inline int maxSolutionsPerTuple(SolverFamily family)
{
    return family == SolverFamily::GaoTang ? 1 : (family == SolverFamily::E3Q3 ? 4 : 16);
}

//! runs the family's kernel; for GaoTang args.solutions must be 1
void runSeedKernel(SolverFamily family, const P4PBatchKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
