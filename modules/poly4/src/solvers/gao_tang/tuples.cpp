#include "precomp.hpp"
#include "opencv2/poly4/gao_tang.hpp"
#include "solvers/gao_tang/tuples.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

// tuple point i -> the paper's A, B, C, D index, and back: P3 is C
const int kPaperIndexOf[4] = {0, 1, 3, 2};

bool solveTuple(const double* object, const double* rays, double* cameraPoints, double& residual)
{
    Vec3d P[4], L[4];
    for (int i = 0; i < 4; i++)
    {
        const int k = kPaperIndexOf[i];
        P[k] = Vec3d(object + 3 * i);
        L[k] = Vec3d(rays + 3 * i);
    }
    gao_tang::Parameters g;
    double v[4];
    if (!gao_tang::computeParameters(P, L, g) || !gao_tang::solveRatios(g, v))
        return false;
    const double dist[4] = {v[0], v[1], 1.0, v[2]};  // in units of L = |PC|
    const double L3 = std::sqrt(g.AC2 / v[3]);
    for (int i = 0; i < 4; i++)
    {
        const int k = kPaperIndexOf[i];
        const Vec3d X = L[k] * (dist[k] * L3 / std::sqrt(L[k].dot(L[k])));
        if (!(X[2] > 0))
            return false;  // rays of any direction come in: a point behind the camera is no pose
        for (int c = 0; c < 3; c++)
            cameraPoints[3 * i + c] = X[c];
    }
    residual = gao_tang::systemResidual(g, v);
    return std::isfinite(residual) && std::isfinite(L3);
}

}  // namespace

void solveGaoTangTuples(const P4PBatchKernelArgs& args)
{
    CV_Assert(args.solutions == 1);
    for (int t = 0; t < args.count; t++)
    {
        double* X = args.cameraPoints + 12 * t;
        const bool ok = solveTuple(args.objectQuads + 12 * t, args.rayQuads + 12 * t, X, args.residuals[t]);
        args.valid[t] = ok ? 1 : 0;
        if (!ok)
        {
            std::fill(X, X + 12, 0.0);
            args.residuals[t] = HUGE_VAL;
        }
    }
}

}}}  // namespace cv::poly4::detail
