#include "precomp.hpp"
#include "estimator/solver_family.hpp"
#include "dispatch/kernel_table.hpp"
#include "solvers/gao_tang/tuples.hpp"

namespace cv { namespace poly4 { namespace detail {

void runSeedKernel(SolverFamily family, const P4PBatchKernelArgs& args)
{
    if (family == SolverFamily::GaoTang)
        solveGaoTangTuples(args);
    else
        runP4PBatch(args);
}

}}}  // namespace cv::poly4::detail
