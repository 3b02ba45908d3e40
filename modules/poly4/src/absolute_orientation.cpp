// Horn (1987): the rotation is the unit quaternion of the largest eigenvalue of a symmetric 4x4
// matrix built from the cross-covariance of the centred point sets.
#include "precomp.hpp"
#include "absolute_orientation.hpp"

#include <Eigen/Eigenvalues>

namespace cv { namespace poly4 { namespace detail {

bool absoluteOrientationHorn(const Vec3d* P, const Vec3d* X, int n, Matx33d& R, Vec3d& t)
{
    if (n < 3)
        return false;
    Vec3d pc, xc;
    for (int i = 0; i < n; i++)
    {
        pc += P[i];
        xc += X[i];
    }
    pc *= 1.0 / n;
    xc *= 1.0 / n;
    Matx33d S;  // S(a, b) = sum (P - pc)_a (X - xc)_b
    for (int i = 0; i < n; i++)
    {
        const Vec3d p = P[i] - pc, x = X[i] - xc;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                S(a, b) += p[a] * x[b];
    }
    Eigen::Matrix4d N;
    const double Sxx = S(0, 0), Sxy = S(0, 1), Sxz = S(0, 2), Syx = S(1, 0), Syy = S(1, 1), Syz = S(1, 2),
                 Szx = S(2, 0), Szy = S(2, 1), Szz = S(2, 2);
    N << Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx,
         Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz,
         Szx - Sxz, Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy,
         Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz;
    if (!N.allFinite())
        return false;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(N);
    if (eig.info() != Eigen::Success)
        return false;
    const Eigen::Vector4d q = eig.eigenvectors().col(3);  // eigenvalues ascending: the largest is last
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    R = Matx33d(w * w + x * x - y * y - z * z, 2 * (x * y - w * z), 2 * (x * z + w * y),
                2 * (x * y + w * z), w * w - x * x + y * y - z * z, 2 * (y * z - w * x),
                2 * (x * z - w * y), 2 * (y * z + w * x), w * w - x * x - y * y + z * z);
    t = xc - R * pc;
    return true;
}

}}}  // namespace cv::poly4::detail
