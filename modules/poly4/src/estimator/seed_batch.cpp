#include "precomp.hpp"
#include "estimator/seed_batch.hpp"
#include "dispatch/kernel_table.hpp"
#include "geometry/absolute_orientation.hpp"

namespace cv { namespace poly4 { namespace detail {

// the most valid rows ranked by counting (more go to std::stable_sort)
const int kCountedRanks = 8;

SeedBatch::SeedBatch(SolverFamily family, const Vec3d* P, const Vec2d* xy, const Scratch<Vec4i>& subsets, int S,
                     int polish, std::pmr::memory_resource* arena)
    : S_(S), tuples_(4 * static_cast<int>(subsets.size())), buffer_((24 + 13 * S) * tuples_), order_(arena)
{
    fillTuples(P, xy, subsets);
    double* objectQuads = buffer_.data();
    double* X = objectQuads + 24 * tuples_;
    AutoBuffer<unsigned char, 4 * kStackSolutions> valid(S * tuples_);
    P4PBatchKernelArgs args;
    args.objectQuads = objectQuads;
    args.rayQuads = objectQuads + 12 * tuples_;
    args.count = tuples_;
    args.solutions = S;
    args.polishIterations = polish;
    args.minCosine = 1e-3;
    args.cameraPoints = X;
    args.residuals = X + 12 * S * tuples_;
    args.valid = valid.data();
    runSeedKernel(family, args);
    rankValid(valid.data());
}

// each subset's points and rays once, then its four cyclic rotations (each correspondence as L_3,
// the other three in cyclic order) as two pieces each
void SeedBatch::fillTuples(const Vec3d* P, const Vec2d* xy, const Scratch<Vec4i>& subsets)
{
    double* objectQuads = buffer_.data();
    double* rayQuads = objectQuads + 12 * tuples_;
    for (size_t q = 0; q < subsets.size(); q++)
    {
        double o[24], l[24];
        for (int i = 0; i < 4; i++)
        {
            const int src = subsets[q][i];
            for (int k = 0; k < 3; k++)
                o[3 * i + k] = o[12 + 3 * i + k] = P[src][k];
            l[3 * i] = l[12 + 3 * i] = xy[src][0];
            l[3 * i + 1] = l[12 + 3 * i + 1] = xy[src][1];
            l[3 * i + 2] = l[12 + 3 * i + 2] = 1.0;
        }
        for (int axis = 0; axis < 4; axis++)
        {
            std::copy(o + 3 * (axis + 1), o + 3 * (axis + 5), &objectQuads[12 * (4 * q + axis)]);
            std::copy(l + 3 * (axis + 1), l + 3 * (axis + 5), &rayQuads[12 * (4 * q + axis)]);
        }
    }
}

void SeedBatch::rankValid(const unsigned char* valid)
{
    const double* residuals = buffer_.data() + (24 + 12 * S_) * tuples_;
    const int rows = tuples_ * S_;
    order_.resize(rows);
    int m = 0;
    for (int row = 0; row < rows; row++)  // (without branches: the flags are random)
    {
        order_[m] = row;
        m += valid[row] != 0;
    }
    order_.resize(m);
    auto byResidual = [&](int a, int b) { return residuals[a] < residuals[b]; };
    if (m > kCountedRanks)
    {
        std::stable_sort(order_.begin(), order_.end(), byResidual);
        return;
    }
    // up to kCountedRanks rows (a 4-point call's 4): each row's rank is the count of rows before it,
    // by residual and then by row, and goes straight to its place; no branch on the random order
    // (and no std::stable_sort, whose temporary buffer would be a heap allocation)
    // (a NaN residual ranks as infinity: the ranks stay a permutation)
    double key[kCountedRanks];
    for (int a = 0; a < m; a++)
    {
        const double r = residuals[order_[a]];
        key[a] = r == r ? r : HUGE_VAL;
    }
    int sorted[kCountedRanks];
    for (int a = 0; a < m; a++)
    {
        int rank = 0;
        for (int b = 0; b < m; b++)
            rank += (key[b] < key[a]) | ((key[b] == key[a]) & (b < a));
        sorted[rank] = order_[a];
    }
    std::copy(sorted, sorted + m, order_.begin());
}

double SeedBatch::residual(int rank) const
{
    return buffer_.data()[(24 + 12 * S_) * tuples_ + order_[rank]];
}

Scratch<PoseCandidate> SeedBatch::poses(int begin, int end) const
{
    end = std::min(end, size());
    const int m = std::max(0, end - begin);
    Scratch<PoseCandidate> out(order_.get_allocator());
    out.reserve(m);
    const double* objectQuads = buffer_.data();
    const double* X = objectQuads + 24 * tuples_;
    if (m == 1)
    {
        const int row = order_[begin];
        PoseCandidate c;
        if (absoluteOrientationHorn(reinterpret_cast<const Vec3d*>(&objectQuads[12 * tupleOf(row)]),
                                    reinterpret_cast<const Vec3d*>(&X[12 * row]), 4, c.R, c.t))
            out.push_back(c);
        return out;
    }
    // the rows' object 4-tuples and camera points side by side, then the poses
    AutoBuffer<double, 36 * kStackPoses> buffer(36 * m);
    AutoBuffer<unsigned char, kStackPoses> solved(m);
    double *Pm = buffer.data(), *Xm = Pm + 12 * m, *poses = Xm + 12 * m;
    for (int r = 0; r < m; r++)
    {
        const int row = order_[begin + r];
        std::copy(objectQuads + 12 * tupleOf(row), objectQuads + 12 * (tupleOf(row) + 1), Pm + 12 * r);
        std::copy(X + 12 * row, X + 12 * (row + 1), Xm + 12 * r);
    }
    HornBatchKernelArgs args;
    args.objectQuads = Pm;
    args.cameraPoints = Xm;
    args.count = m;
    args.solutions = 1;
    args.poses = poses;
    args.solved = solved.data();
    runHornBatch(args);
    for (int r = 0; r < m; r++)
        if (solved[r])
        {
            PoseCandidate c;
            c.R = Matx33d(poses + 12 * r);
            c.t = Vec3d(poses + 12 * r + 9);
            out.push_back(c);
        }
    return out;
}

}}}  // namespace cv::poly4::detail
