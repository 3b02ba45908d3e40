// P4Pf's last step: Gauss-Newton on the four reprojection errors in the rotation, the translation
// and the focal length (7 unknowns, 8 residuals), from the algebraic solution. The algebraic R is
// the nearest rotation to the projection's rows and f the mean of their norms; under noise these do
// not reproject the points as well as the pose and focal length that minimise the error.
#include "precomp.hpp"
#include "solvers/e3q3/p4pf.hpp"

namespace cv { namespace poly4 { namespace e3q3 { namespace detail {

namespace {

const int kSteps = 6;
const double kTinyStep = 1e-14;  // a step this small (relative) ends the iteration

// the squared reprojection error; +inf where a point is not in front
double cost(const NormalizedP4Pf& p, const Matx33d& R, const Vec3d& t, double f)
{
    double c = 0;
    for (int i = 0; i < 4; i++)
    {
        const Vec3d x = R * p.X[i] + t;
        if (!(x[2] > 0))
            return HUGE_VAL;
        const double ex = f * x[0] / x[2] - p.u[i][0], ey = f * x[1] / x[2] - p.u[i][1];
        c += ex * ex + ey * ey;
    }
    return c;
}

// the normal equations J^T J and J^T r in (omega, t, f), omega the rotation's left increment
void normalEquations(const NormalizedP4Pf& p, const NormalizedSolution& s, Matx<double, 7, 7>& jtj,
                     Vec<double, 7>& jtr)
{
    jtj = Matx<double, 7, 7>::zeros();
    jtr = Vec<double, 7>::all(0);
    for (int i = 0; i < 4; i++)
    {
        const Vec3d y = s.R * p.X[i], x = y + s.t;
        const double iz = 1 / x[2];
        const double px = x[0] * iz, py = x[1] * iz;
        // d(f x / z) / dx = f (1 / z, 0, -x / z^2); dx / domega = -[y]x; dx / dt = I
        const Vec3d gx(s.f * iz, 0, -s.f * px * iz), gy(0, s.f * iz, -s.f * py * iz);
        const Vec3d wx = y.cross(gx), wy = y.cross(gy);  // g^T (-[y]x) = (y x g)^T
        const Vec<double, 7> jx(wx[0], wx[1], wx[2], gx[0], gx[1], gx[2], px);
        const Vec<double, 7> jy(wy[0], wy[1], wy[2], gy[0], gy[1], gy[2], py);
        const double rx = s.f * px - p.u[i][0], ry = s.f * py - p.u[i][1];
        jtj += jx * jx.t() + jy * jy.t();
        jtr += rx * jx + ry * jy;
    }
}

}  // namespace

void polishP4Pf(const NormalizedP4Pf& p, NormalizedSolution& s)
{
    double c = cost(p, s.R, s.t, s.f);
    for (int step = 0; step < kSteps && c > 0 && std::isfinite(c); step++)
    {
        Matx<double, 7, 7> jtj;
        Vec<double, 7> jtr;
        normalEquations(p, s, jtj, jtr);
        Vec<double, 7> d;
        if (!solve(jtj, -jtr, d, DECOMP_CHOLESKY))
            break;
        Matx33d dR;
        Rodrigues(Vec3d(d[0], d[1], d[2]), dR);
        const Matx33d R = dR * s.R;
        const Vec3d t = s.t + Vec3d(d[3], d[4], d[5]);
        const double f = s.f + d[6];
        const double next = cost(p, R, t, f);
        if (!(next < c) || !(f > 0))
            break;
        s.R = R;
        s.t = t;
        s.f = f;
        c = next;
        if (norm(d) < kTinyStep * (1 + norm(s.t) + s.f))
            break;
    }
    s.residual = c;
}

}}}}  // namespace cv::poly4::e3q3::detail
