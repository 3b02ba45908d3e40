// Hand-eye calibration with known translation as E3Q3 (the appendix's A.3; design.md, "Hand-eye").
//
// With R_X = R'(c) / k in Cayley's form, k = 1 + c.c, and t^ = k t_X, the translation parts (119) of
// two motions are six equations linear in t^ (121): G t^ = R'(c) t_B^i - k t_A^i, G = [R_A^i - I].
// G's left null space (3-dimensional where the rotation axes differ) eliminates t^, and three
// quadrics in c remain: the 3Q3. Then t^ is G's least-squares solution, and t_X = t^ / k.
//
// Cayley's form has no rotation by pi. The unknown is R_X Q^T for a fixed rotation Q (an angle and
// axis no robot mounting has), and where a solution still lies near pi the problem is solved again
// with a second Q, keeping the frame with more solutions, then the better conditioned.
#include "precomp.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "solvers/e3q3/hand_eye.hpp"

namespace cv { namespace poly4 { namespace e3q3 {

namespace {

const double kRankTolerance = 1e-9;  // G's third singular value below this of its first: parallel axes
const double kLargeCayley = 3;       // |c| beyond this (a rotation above 143 degrees): try the other frame

using Coefficients = Matx<double, 6, 10>;  // the six right-hand sides, in Eq. 1's monomials

// R'(c) b, component by component, in [x^2, y^2, z^2, xy, xz, yz, x, y, z, 1]
void addRotated(const Vec3d& b, Coefficients& rhs, int row)
{
    const double r[3][10] = {
        {b[0], -b[0], -b[0], 2 * b[1], 2 * b[2], 0, 0, 2 * b[2], -2 * b[1], b[0]},
        {-b[1], b[1], -b[1], 2 * b[0], 0, 2 * b[2], -2 * b[2], 0, 2 * b[0], b[1]},
        {-b[2], -b[2], b[2], 0, 2 * b[0], 2 * b[1], 2 * b[1], -2 * b[0], 0, b[2]}};
    for (int j = 0; j < 3; j++)
        for (int m = 0; m < 10; m++)
            rhs(row + j, m) += r[j][m];
}

// - k a, k = 1 + x^2 + y^2 + z^2
void addScaled(const Vec3d& a, Coefficients& rhs, int row)
{
    for (int j = 0; j < 3; j++)
        for (int m : {0, 1, 2, 9})
            rhs(row + j, m) -= a[j];
}

Vec<double, 10> monomials(const double c[3])
{
    const double x = c[0], y = c[1], z = c[2];
    return Vec<double, 10>(x * x, y * y, z * z, x * y, x * z, y * z, x, y, z, 1);
}

Matx33d cayley(const double c[3])
{
    const Vec3d v(c[0], c[1], c[2]);
    const double k = 1 + v.dot(v);
    const Matx33d cross(0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0);
    return ((1 - v.dot(v)) * Matx33d::eye() + 2 * v * v.t() + 2 * cross) * (1 / k);
}

// every solution in the frame Q; -1 where the axes are parallel; largestCayley gets max |c|
int solveInFrame(const Matx33d RA[2], const Vec3d tA[2], const Vec3d tB[2], const Matx33d& Q, Matx33d* RX,
                 Vec3d* tX, double& largestCayley)
{
    Matx<double, 6, 3> G;
    Coefficients rhs = Coefficients::zeros();
    for (int i = 0; i < 2; i++)
    {
        const Matx33d d = RA[i] - Matx33d::eye();
        for (int j = 0; j < 3; j++)
            for (int k = 0; k < 3; k++)
                G(3 * i + j, k) = d(j, k);
        addRotated(Q * tB[i], rhs, 3 * i);
        addScaled(tA[i], rhs, 3 * i);
    }
    Matx<double, 3, 1> w;
    Matx<double, 6, 6> U;
    Matx33d Vt;
    SVD::compute(G, w, U, Vt, SVD::FULL_UV);
    if (!(w(2) > kRankTolerance * w(0)))
        return -1;
    double q[30];
    for (int l = 0; l < 3; l++)
        for (int m = 0; m < 10; m++)
        {
            double s = 0;
            for (int r = 0; r < 6; r++)
                s += U(r, 3 + l) * rhs(r, m);
            q[10 * l + m] = s;
        }
    double c[3 * kMaxSolutions];
    const int n = solve(q, c);
    largestCayley = 0;
    for (int s = 0; s < n; s++)
    {
        const Vec<double, 6> b = rhs * monomials(c + 3 * s);
        Vec3d th;  // G^+ b = V diag(1 / w) U_3^T b
        for (int k = 0; k < 3; k++)
        {
            double dot = 0;
            for (int r = 0; r < 6; r++)
                dot += U(r, k) * b[r];
            th += Vec3d(Vt(k, 0), Vt(k, 1), Vt(k, 2)) * (dot / w(k));
        }
        const double k = 1 + c[3 * s] * c[3 * s] + c[3 * s + 1] * c[3 * s + 1] + c[3 * s + 2] * c[3 * s + 2];
        RX[s] = cayley(c + 3 * s) * Q;
        tX[s] = th * (1 / k);
        largestCayley = std::max(largestCayley, std::sqrt(k - 1));
    }
    return n;
}

bool finite(const Matx33d& m)
{
    for (int k = 0; k < 9; k++)
        if (!std::isfinite(m.val[k]))
            return false;
    return true;
}

bool finite(const Vec3d& v)
{
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

namespace detail {

bool independentRotationAxes(const Matx33d* cameraRotations, int motions)
{
    Mat G(3 * motions, 3, CV_64F);
    for (int i = 0; i < motions; i++)
        Mat(cameraRotations[i] - Matx33d::eye()).copyTo(G.rowRange(3 * i, 3 * i + 3));
    Mat w;
    SVD::compute(G, w, SVD::NO_UV);
    return w.at<double>(2) > kRankTolerance * w.at<double>(0);
}

}  // namespace detail

int handEyeKnownTranslation(const Matx33d cameraRotations[2], const Vec3d cameraTranslations[2],
                            const Vec3d gripperTranslations[2], Matx33d rotations[kMaxSolutions],
                            Vec3d translations[kMaxSolutions])
{
    for (int i = 0; i < 2; i++)
        if (!finite(cameraRotations[i]) || !finite(cameraTranslations[i]) || !finite(gripperTranslations[i]))
            return 0;
    Matx33d Q1, Q2;
    Rodrigues(Vec3d(0.36, 0.48, 0.80), Q1);   // 1 rad about (0.36, 0.48, 0.8)
    Rodrigues(Vec3d(-1.02, 0.0, 1.36), Q2);   // 1.7 rad about (-0.6, 0, 0.8)
    double largest = 0;
    const int n = solveInFrame(cameraRotations, cameraTranslations, gripperTranslations, Q1, rotations,
                               translations, largest);
    // real solutions of three quadrics come in an even number when none is at infinity: an odd count
    // means one was lost there, as a large Cayley vector means one nearly was
    if (n < 0 || (largest <= kLargeCayley && n % 2 == 0))
        return std::max(n, 0);
    Matx33d R2[kMaxSolutions];
    Vec3d t2[kMaxSolutions];
    double largest2 = 0;
    const int n2 = solveInFrame(cameraRotations, cameraTranslations, gripperTranslations, Q2, R2, t2, largest2);
    // a solution near pi in one frame may be lost (its Cayley vector near infinity): the frame with
    // more solutions, then the one whose largest Cayley vector is shorter
    if (n2 < n || (n2 == n && largest2 >= largest))
        return n;
    std::copy(R2, R2 + n2, rotations);
    std::copy(t2, t2 + n2, translations);
    return n2;
}

}}}  // namespace cv::poly4::e3q3
