// Internal: the solution of small normal equations J^T J d = -J^T r by Cholesky, for the Gauss-Newton
// fits that build their own (the P4Pf polish, the tag's edge fit).
#ifndef OPENCV_POLY4_GEOMETRY_NORMAL_EQUATIONS_HPP
#define OPENCV_POLY4_GEOMETRY_NORMAL_EQUATIONS_HPP

#include <cmath>

namespace cv { namespace poly4 { namespace detail {

//! Solves A d = -b for the symmetric N x N matrix A, of which only the upper triangle is read; A's
//! upper triangle is overwritten by U, A = U^T U. False where A is not positive definite (a pivot at
//! or below 1e-300).
template <int N>
bool solveNormalEquations(double a[N][N], const double b[N], double d[N])
{
    for (int j = 0; j < N; j++)
    {
        for (int k = 0; k < j; k++)
            for (int i = j; i < N; i++)
                a[j][i] -= a[k][j] * a[k][i];
        if (!(a[j][j] > 1e-300))
            return false;
        const double r = 1 / std::sqrt(a[j][j]);
        for (int i = j; i < N; i++)
            a[j][i] *= r;  // row j of U
    }
    double y[N];
    for (int i = 0; i < N; i++)
    {
        double v = -b[i];
        for (int k = 0; k < i; k++)
            v -= a[k][i] * y[k];
        y[i] = v / a[i][i];
    }
    for (int i = N - 1; i >= 0; i--)
    {
        double v = y[i];
        for (int k = i + 1; k < N; k++)
            v -= a[i][k] * d[k];
        d[i] = v / a[i][i];
    }
    return true;
}

}}}  // namespace cv::poly4::detail

#endif
