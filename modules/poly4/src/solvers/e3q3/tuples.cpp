#include "precomp.hpp"
#include "geometry/absolute_orientation.hpp"
#include "solvers/e3q3/p3p.hpp"
#include "solvers/e3q3/tuples.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

struct TupleSolution
{
    Vec3d X[4];
    double residual;
};

// the camera-frame points of the P3P solution `depths` with the fourth on its ray, and the residual
bool tupleSolution(const Vec3d P[4], const Vec3d L[4], const double depths[3], TupleSolution& out)
{
    Vec3d unit[4], X[3];
    for (int i = 0; i < 4; i++)
        unit[i] = L[i] / norm(L[i]);
    for (int i = 0; i < 3; i++)
        X[i] = unit[i] * depths[i];
    Matx33d R;
    Vec3d t;
    if (!absoluteOrientationTriad(P, X, R, t))
        return false;
    const double l3 = unit[3].dot(R * P[3] + t);
    if (!(l3 > 0))
        return false;  // the fourth point behind the camera: no pose of the tuple
    for (int i = 0; i < 3; i++)
        out.X[i] = X[i];
    out.X[3] = unit[3] * l3;
    double sum = 0, mean = 0;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
        {
            const double d2 = (P[i] - P[j]).dot(P[i] - P[j]);
            const double e = (out.X[i] - out.X[j]).dot(out.X[i] - out.X[j]) - d2;
            sum += e * e;
            mean += d2 / 6;
        }
    out.residual = std::sqrt(sum / 6) / mean;
    return std::isfinite(out.residual);
}

int solveTuple(const double* object, const double* rays, TupleSolution out[4])
{
    Vec3d P[4], L[4];
    for (int i = 0; i < 4; i++)
    {
        P[i] = Vec3d(object + 3 * i);
        L[i] = Vec3d(rays + 3 * i);
        if (!(norm(L[i]) > 0))
            return 0;
    }
    double depths[4][3];
    const int n = e3q3::detail::p3pDepths(P, L, depths);
    int count = 0;
    for (int s = 0; s < n; s++)
        count += tupleSolution(P, L, depths[s], out[count]) ? 1 : 0;
    std::sort(out, out + count, [](const TupleSolution& a, const TupleSolution& b) { return a.residual < b.residual; });
    return count;
}

}  // namespace

void solveE3Q3Tuples(const P4PBatchKernelArgs& args)
{
    const int S = args.solutions;
    for (int t = 0; t < args.count; t++)
    {
        TupleSolution solutions[4];
        const int n = solveTuple(args.objectQuads + 12 * t, args.rayQuads + 12 * t, solutions);
        for (int s = 0; s < S; s++)
        {
            double* X = args.cameraPoints + (t * S + s) * 12;
            const bool ok = s < n;
            args.valid[t * S + s] = ok ? 1 : 0;
            args.residuals[t * S + s] = ok ? solutions[s].residual : HUGE_VAL;
            for (int i = 0; i < 4; i++)
                for (int c = 0; c < 3; c++)
                    X[3 * i + c] = ok ? solutions[s].X[i][c] : 0.0;
        }
    }
}

}}}  // namespace cv::poly4::detail
