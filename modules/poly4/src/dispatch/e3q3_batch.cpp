#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "dispatch/e3q3_batch.hpp"
#include "dispatch/kernel_table.hpp"
#include "solvers/e3q3/p4pf.hpp"
#include "solvers/e3q3/solve3q3.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

// the reduced rows of a case VIII form in the kernel's layout
void reducedRow(const e3q3::detail::ReducedSystem<double>& form, double* out)
{
    for (const auto& r : form.L)
    {
        const double v[7] = {r.y.c[0], r.y.c[1], r.z.c[0], r.z.c[1], r.one.c[0], r.one.c[1], r.one.c[2]};
        out = std::copy(v, v + 7, out);
    }
}

// M(x) and det M(x) of row r of the kernel's outputs
void hiddenMatrixOf(const double* matrix, const double* det, e3q3::detail::HiddenMatrix<double>& m)
{
    m.size = 3;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            std::copy(matrix + 27 * i + 9 * j, matrix + 27 * i + 9 * j + 9, m.entry[i][j]);
    std::copy(det, det + 9, m.det);
}

int writeRow(const double* s, int k, double* out)
{
    std::fill(out, out + 3 * e3q3::kMaxSolutions, 0.0);
    std::copy(s, s + 3 * k, out);
    return k;
}

}  // namespace

int solve3Q3Rows(const double* coefficients, int n, double* solutions, int* counts)
{
    using namespace e3q3::detail;
    std::vector<PreparedSystem> prepared(n);
    std::vector<int> generic;  // rows in case VIII: their elimination goes to the kernel
    std::vector<double> reduced;
    int total = 0;
    for (int r = 0; r < n; r++)
    {
        if (!prepareSystem(coefficients + 30 * r, prepared[r]))
            total += counts[r] = writeRow(nullptr, 0, solutions + 24 * r);
        else if (prepared[r].form.caseId == 8)
        {
            generic.push_back(r);
            reduced.resize(reduced.size() + kE3Q3ReducedValues);
            reducedRow(prepared[r].form, reduced.data() + reduced.size() - kE3Q3ReducedValues);
        }
        else
        {
            double s[3 * e3q3::kMaxSolutions];
            total += counts[r] = writeRow(s, solveQuadrics(prepared[r].q, s), solutions + 24 * r);
        }
    }
    const int g = static_cast<int>(generic.size());
    std::vector<double> matrix(static_cast<size_t>(g) * kE3Q3MatrixValues), det(static_cast<size_t>(g) * 9);
    E3Q3EliminationArgs args{reduced.data(), g, matrix.data(), det.data()};
    if (g > 0)
        runE3Q3Elimination(args);
    for (int i = 0; i < g; i++)
    {
        const int r = generic[i];
        HiddenMatrix<double> m;
        hiddenMatrixOf(matrix.data() + kE3Q3MatrixValues * i, det.data() + 9 * i, m);
        double s[3 * e3q3::kMaxSolutions];
        total += counts[r] = writeRow(s, finishSystem(prepared[r], m, s), solutions + 24 * r);
    }
    return total;
}

int solveP3PRows(const double* objectTriples, const double* rayTriples, int n, double* poses, int* counts)
{
    P3PBatchKernelArgs args;
    args.objectTriples = objectTriples;
    args.rayTriples = rayTriples;
    args.count = n;
    args.poses = poses;
    args.counts = counts;
    runP3PBatch(args);
    int total = 0;
    for (int r = 0; r < n; r++)
        total += counts[r];
    return total;
}

namespace {

// one row's output: up to 8 x (R row-major, t, f), zeros past k
int writeFocalRow(const Matx33d* R, const Vec3d* t, const double* f, int k, double* out)
{
    std::fill(out, out + 13 * e3q3::kMaxSolutions, 0.0);
    for (int s = 0; s < k; s++)
    {
        std::copy(R[s].val, R[s].val + 9, out + 13 * s);
        std::copy(t[s].val, t[s].val + 3, out + 13 * s + 9);
        out[13 * s + 12] = f[s];
    }
    return k;
}

}  // namespace

int solveP4PfRows(const double* objectQuads, const double* imageQuads, int n, double* poses, int* counts)
{
    using namespace e3q3::detail;
    std::vector<NormalizedP4Pf> problems(n);
    std::vector<P4PfSystem> systems(n);
    std::vector<int> general;  // rows whose orthogonality triple goes to the batch 3Q3 solver
    std::vector<double> coefficients;
    int total = 0;
    for (int r = 0; r < n; r++)
    {
        Vec3d X[4];
        Vec2d u[4];
        for (int i = 0; i < 4; i++)
        {
            X[i] = Vec3d(objectQuads + 12 * r + 3 * i);
            u[i] = Vec2d(imageQuads + 8 * r + 2 * i);
        }
        if (normalizeP4Pf(X, u, problems[r]) && !isCoplanar(problems[r]) && buildP4PfSystem(problems[r], systems[r]))
        {
            general.push_back(r);
            coefficients.resize(coefficients.size() + 30);
            tripleCoefficients(systems[r], 0, coefficients.data() + coefficients.size() - 30);
            continue;
        }
        Matx33d R[e3q3::kMaxSolutions];
        Vec3d t[e3q3::kMaxSolutions];
        double f[e3q3::kMaxSolutions];
        total += counts[r] = writeFocalRow(R, t, f, e3q3::solveP4Pf(X, u, R, t, f), poses + 104 * r);
    }
    const int g = static_cast<int>(general.size());
    std::vector<double> solutions(24 * static_cast<size_t>(g));
    std::vector<int> found(g);
    if (g > 0)
        solve3Q3Rows(coefficients.data(), g, solutions.data(), found.data());
    for (int i = 0; i < g; i++)
    {
        const int r = general[i];
        NormalizedSolution s[e3q3::kMaxSolutions];
        int k = admissibleSolutions(problems[r], systems[r], solutions.data() + 24 * i, found[i], s);
        // the other triples where noise left the first none (e3q3::solveP4Pf's order)
        for (int triple = 1; triple < kTriples && k == 0; triple++)
        {
            double c[30], x[3 * e3q3::kMaxSolutions];
            tripleCoefficients(systems[r], triple, c);
            k = admissibleSolutions(problems[r], systems[r], x, e3q3::solve(c, x), s);
        }
        Matx33d R[e3q3::kMaxSolutions];
        Vec3d t[e3q3::kMaxSolutions];
        double f[e3q3::kMaxSolutions];
        total += counts[r] = writeFocalRow(R, t, f, finishP4Pf(problems[r], s, k, R, t, f), poses + 104 * r);
    }
    return total;
}

}}}  // namespace cv::poly4::detail
