#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "estimator/p3p_minimal.hpp"
#include "estimator/pnp_estimator.hpp"
#include "geometry/rotation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

RefineSettings minimalRefineSettings()
{
    RefineSettings refine;
    refine.maxIterations = 30;
    refine.parameterTolerance = 1e-10;
    return refine;
}

}  // namespace

Poly4Solutions solveMinimalP3P(const PnPInput& input, bool refine, std::pmr::memory_resource* memory)
{
    alignas(64) unsigned char arenaBytes[2048];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    Poly4Solutions solutions(memory);
    solutions.reserve(4);
    PnPEstimator problem(input, SolverFamily::E3Q3, &arena);
    const int n = problem.size();
    if (problem.shape().collinear || n < 3 || n > 4)
        return solutions;
    problem.computeRays();
    Vec3d rays[3];
    for (int i = 0; i < 3; i++)
        rays[i] = Vec3d(problem.rays()[i][0], problem.rays()[i][1], 1.0);
    Matx33d R[4];
    Vec3d t[4];
    const int k = e3q3::solveP3P(problem.objectPoints(), rays, R, t);
    int best = -1;
    double bestError = HUGE_VAL;
    for (int s = 0; s < k; s++)
    {
        bool inFront = false;
        Poly4Solution sol;
        sol.R = R[s];
        sol.t = t[s];
        const double err = problem.squaredError(sol.R, sol.t, &inFront);
        if (!inFront || !std::isfinite(err) || !clearlyInFront(sol.R, sol.t, problem.objectPoints(), n))
            continue;
        sol.rms = std::sqrt(err / (2 * n));
        if (n == 3)
            solutions.push_back(sol);
        else if (err < bestError)
        {
            bestError = err;
            best = s;
        }
    }
    if (n == 4 && best >= 0)
    {
        Poly4Solution sol;
        sol.R = R[best];
        sol.t = t[best];
        double err = bestError;
        if (refine)
        {
            problem.refine(sol.R, sol.t, minimalRefineSettings(), &err);
            bool inFront = false;
            err = problem.squaredError(sol.R, sol.t, &inFront);
            if (!inFront || !(err <= bestError) || !clearlyInFront(sol.R, sol.t, problem.objectPoints(), n))
            {
                sol.R = R[best];  // (a refinement that does not help is not kept)
                sol.t = t[best];
                err = bestError;
            }
        }
        sol.rms = std::sqrt(err / (2 * n));
        solutions.push_back(sol);
    }
    std::sort(solutions.begin(), solutions.end(), [](const Poly4Solution& a, const Poly4Solution& b) { return a.rms < b.rms; });
    for (Poly4Solution& s : solutions)
        toParams(s.R, s.t, s.params);
    return solutions;
}

}}}  // namespace cv::poly4::detail
