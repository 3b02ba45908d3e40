#include "precomp.hpp"
#include "estimator/solver_family.hpp"
#include "dispatch/kernel_table.hpp"
#include "solvers/e3q3/tuples.hpp"
#include "solvers/gao_tang/tuples.hpp"

namespace cv { namespace poly4 { namespace detail {

void runSeedKernel(SolverFamily family, const P4PBatchKernelArgs& args)
{
    if (family == SolverFamily::GaoTang)
        solveGaoTangTuples(args);
    else if (family == SolverFamily::E3Q3)
        solveE3Q3Tuples(args);
    else
        runP4PBatch(args);
}

}}}  // namespace cv::poly4::detail
