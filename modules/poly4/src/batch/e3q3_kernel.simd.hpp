// E3Q3's case VIII elimination, lane-wise: caseVIII (solvers/e3q3/particular_solvers.impl.hpp) on a
// scalar type whose arithmetic is this instruction set's v_float64, so that the kernel is the scalar
// formula itself, term for term. Included by batch/kernels_<isa>.cpp after batch/p4p_kernel.simd.hpp
// (V, vset, kLanes); that file defines POLY4_E3Q3_KERNEL_NAME. See batch/e3q3_kernel.hpp.
#include "batch/e3q3_kernel.hpp"
#include "batch/lanes.simd.hpp"
#include "solvers/e3q3/particular_solvers.impl.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

// value k of every lane's system (rows l at src + stride l)
Lanes gather(const double* src, int stride, int k, int lanes)
{
    alignas(64) double buffer[kLanes];
    for (int l = 0; l < kLanes; l++)
        buffer[l] = src[stride * (l < lanes ? l : lanes - 1) + k];
    return Lanes(vx_load_aligned(buffer));
}

void scatter(const Lanes& value, double* dst, int stride, int k, int lanes)
{
    alignas(64) double buffer[kLanes];
    v_store_aligned(buffer, value.v);
    for (int l = 0; l < lanes; l++)
        dst[stride * l + k] = buffer[l];
}

template <int D>
void gatherPoly(const double* src, int lanes, int& k, e3q3::detail::XPoly<Lanes, D>& p)
{
    for (int j = 0; j <= D; j++)
        p.c[j] = gather(src, kE3Q3ReducedValues, k++, lanes);
}

}  // namespace

void POLY4_E3Q3_KERNEL_NAME(const E3Q3EliminationArgs& args)
{
    using namespace e3q3::detail;
    for (int start = 0; start < args.count; start += kLanes)
    {
        const int lanes = std::min(args.count - start, kLanes);
        const double* src = args.reduced + kE3Q3ReducedValues * start;
        ReducedSystem<Lanes> s;
        s.caseId = 8;
        int k = 0;
        for (LinRow<Lanes, 1>& r : s.L)
        {
            gatherPoly(src, lanes, k, r.y);
            gatherPoly(src, lanes, k, r.z);
            gatherPoly(src, lanes, k, r.one);
        }
        HiddenMatrix<Lanes> m;
        caseVIII(s, m);
        double* matrix = args.matrix + kE3Q3MatrixValues * start;
        double* det = args.det + 9 * start;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                for (int c = 0; c < 9; c++)
                    scatter(m.entry[i][j][c], matrix, kE3Q3MatrixValues, 27 * i + 9 * j + c, lanes);
        for (int c = 0; c < 9; c++)
            scatter(m.det[c], det, 9, c, lanes);
    }
}

}}}  // namespace cv::poly4::detail

#undef POLY4_E3Q3_KERNEL_NAME
