// The completeness of E3Q3 case by case: on systems built to land in each case (planted solutions, as
// the tests build them, A = G C_k) and on random systems, how many of the planted solutions and of the
// real solutions multi-start Newton finds each solver returns, and whether every returned solution
// satisfies the system. Beside it, built with -DPOLY4_POSELIB_SOURCE_DIR, PoseLib's re3q3 on the same
// systems.
//
//   poly4_e3q3_study [systems per case=1000]
#include <opencv2/poly4.hpp>

#include "e3q3_systems.hpp"

#ifdef POLY4_HAVE_POSELIB
#include <PoseLib/misc/re3q3.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace e3q3_systems;

typedef std::function<std::vector<Vec3d>(const double c[30])> Solver;

#ifdef POLY4_HAVE_POSELIB
std::vector<Vec3d> re3q3(const double c[30])
{
    Eigen::Matrix<double, 3, 10> coeffs;
    const int order[10] = {0, 3, 4, 1, 5, 2, 6, 7, 8, 9};  // PoseLib's: x^2, xy, xz, y^2, yz, z^2, x, y, z, 1
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 10; j++)
            coeffs(i, j) = c[10 * i + order[j]];
    Eigen::Matrix<double, 3, 8> solutions;
    const int k = poselib::re3q3::re3q3(coeffs, &solutions);
    std::vector<Vec3d> out;
    for (int i = 0; i < k; i++)
        out.push_back(Vec3d(solutions(0, i), solutions(1, i), solutions(2, i)));
    return out;
}
#endif

struct Tally
{
    long planted = 0, plantedFound = 0, newton = 0, newtonFound = 0, returned = 0, wrong = 0;
};

}  // namespace

int main(int argc, char** argv)
{
    const int systems = argc > 1 ? std::atoi(argv[1]) : 1000;
    std::vector<std::pair<std::string, Solver>> solvers = {{"E3Q3", solveAll}};
#ifdef POLY4_HAVE_POSELIB
    solvers.push_back({"PoseLib re3q3", re3q3});
#endif
    const char* names[9] = {"random", "I", "II", "III", "IV", "V", "VI", "VII", "VIII"};
    std::printf("%d systems per row; planted: 1-3 solutions in [-2, 2]^3, found to 1e-8 (or what their condition "
                "allows); Newton: 300 starts in [-4, 4]^3; wrong: a returned point whose relative residual exceeds 1e-8\n\n",
                systems);
    std::printf("| case | solver | planted found | Newton's solutions found | solutions per system | wrong |\n|---|---|---|---|---|---|\n");
    for (int k = 0; k <= 8; k++)
    {
        std::vector<Tally> tally(solvers.size());
        RNG rng(500 + k);
        for (int n = 0; n < systems; n++)
        {
            double c[30];
            std::vector<Vec3d> planted;
            if (k == 0)
                for (double& v : c)
                    v = rng.uniform(-1.0, 1.0);
            else
            {
                planted = randomPoints(rng, 1 + n % 3, 2.0);
                plantedSystem(rng, canonicalForm(k, rng.uniform(0.3, 2.0), -rng.uniform(0.3, 2.0)), planted, c);
            }
            const std::vector<Vec3d> reference = multiStartNewton(c, rng, 300, 4.0);
            for (size_t s = 0; s < solvers.size(); s++)
            {
                const std::vector<Vec3d> found = solvers[s].second(c);
                Tally& t = tally[s];
                for (const Vec3d& p : planted)
                {
                    t.planted++;
                    t.plantedFound += contains(found, p, std::max(1e-8, 1e-15 * conditionNumber(c, p)));
                }
                for (const Vec3d& p : reference)
                {
                    t.newton++;
                    t.newtonFound += contains(found, p, 1e-6);
                }
                t.returned += static_cast<long>(found.size());
                for (const Vec3d& p : found)
                    t.wrong += !(relativeResidual(c, p) <= 1e-8);
            }
        }
        for (size_t s = 0; s < solvers.size(); s++)
        {
            const Tally& t = tally[s];
            char planted[64] = "-";
            if (t.planted > 0)
                std::snprintf(planted, sizeof planted, "%ld / %ld", t.plantedFound, t.planted);
            std::printf("| %s | %s | %s | %ld / %ld | %.2f | %ld |\n", names[k], solvers[s].first.c_str(), planted,
                        t.newtonFound, t.newton, double(t.returned) / systems, t.wrong);
        }
    }
    return 0;
}
