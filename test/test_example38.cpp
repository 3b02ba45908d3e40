// Example 3.8 of Lehavi & Osserman as an exact test vector.
#include "test_precomp.hpp"

namespace opencv_test { namespace {

struct Example38
{
    Vec3d P[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 3}};
    Vec3d L[4] = {{2, 1, 1}, {17, 9, 13}, {11, 12, 15}, {8, -11, 16}};
};

TEST(Poly4_Example38, invariants)
{
    Example38 ex;
    poly4::lehavi_osserman::Invariants inv;
    ASSERT_TRUE(poly4::lehavi_osserman::computeInvariants(ex.P, ex.L, inv));
    const double s = inv.scale2;  // a, c are divided by the mean squared distance
    EXPECT_NEAR(s, (1 + 2 + 1 + 9 + 10 + 11) / 6.0, 1e-15);
    const double a[3] = {1, 2, 1}, c[3] = {9, 10, 11};
    const double b[3] = {6, 99.0 / 25, 45.0 / 8}, d[3] = {9.0 / 2, 21.0 / 4, 24.0 / 5};
    for (int i = 0; i < 3; i++)
    {
        EXPECT_NEAR(inv.a[i] * s, a[i], 1e-14);
        EXPECT_NEAR(inv.c[i] * s, c[i], 1e-14);
        EXPECT_NEAR(inv.b[i], b[i], 1e-14);
        EXPECT_NEAR(inv.d[i], d[i], 1e-14);
        EXPECT_GT(inv.cosines[i], 0);
    }
}

TEST(Poly4_Example38, quadrics_vanish_at_the_true_depths)
{
    Example38 ex;
    poly4::lehavi_osserman::Invariants inv;
    ASSERT_TRUE(poly4::lehavi_osserman::computeInvariants(ex.P, ex.L, inv));
    double X[4][3];
    poly4::lehavi_osserman::computeQuadrics(inv, X);
    // depths 1, 5/3, 4/3, 3 in the paper's units; ours are in units of sqrt(scale2)
    const double z2[4] = {1, 25.0 / 9, 16.0 / 9, 9};
    for (int i = 0; i < 4; i++)
    {
        const double x = z2[i] / inv.scale2;
        const double q = (X[i][2] * x + X[i][1]) * x + X[i][0];
        const double size = std::abs(X[i][2] * x * x) + std::abs(X[i][1] * x) + std::abs(X[i][0]);
        // the coefficients are sums of up to 88 monomials of degree 7: rounding of order 1e-13 relative
        EXPECT_LT(std::abs(q), 1e-12 * size) << "Q" << i;
        EXPECT_NE(X[i][2], 0) << "Q" << i << " is not quadratic";
    }
}

TEST(Poly4_Example38, depths_are_exact)
{
    Example38 ex;
    poly4::lehavi_osserman::Invariants inv;
    ASSERT_TRUE(poly4::lehavi_osserman::computeInvariants(ex.P, ex.L, inv));
    double z[16][4], res[16];
    for (int polish : {0, 4})
    {
        ASSERT_GE(poly4::lehavi_osserman::solveDepths(inv, z, res, 4, polish), 1);
        const double scale = std::sqrt(inv.scale2);
        const double expected[4] = {1, 5.0 / 3, 4.0 / 3, 3};
        for (int i = 0; i < 4; i++)
            EXPECT_NEAR(z[0][i] * scale, expected[i], 1e-12) << "polish " << polish << ", z" << i;
        EXPECT_LT(res[0], polish ? 1e-14 : 1e-12);
        EXPECT_LT(poly4::lehavi_osserman::equationResidual(inv, z[0]), polish ? 1e-14 : 1e-12);
    }
}

TEST(Poly4_Example38, pose_reproduces_the_canvas_points)
{
    // the canvas points of the example are the images of P under an unknown rigid motion
    Example38 ex;
    vector<Point3d> obj(ex.P, ex.P + 4);
    vector<Point2d> img;
    for (const Vec3d& l : ex.L)
        img.push_back(Point2d(l[0] / l[2], l[1] / l[2]));
    Mat rvec, tvec;
    ASSERT_TRUE(poly4::solvePnP(obj, img, Matx33d::eye(), noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4));
    vector<Point2d> proj;
    projectPoints(obj, rvec, tvec, Matx33d::eye(), noArray(), proj);
    for (int i = 0; i < 4; i++)
        EXPECT_LT(cv::norm(proj[i] - img[i]), 1e-12) << i;
    // the camera-frame points are z_i * p~_i of the example: (2,1,1), (17,9,13)/7, (11,12,15)/7, (8,-11,16)/7
    Matx33d R;
    Rodrigues(rvec, R);
    const Vec3d X0 = R * ex.P[0] + Vec3d(tvec), X3 = R * ex.P[3] + Vec3d(tvec);
    EXPECT_LT(cv::norm(X0 - Vec3d(2, 1, 1)), 1e-12);
    EXPECT_LT(cv::norm(X3 - Vec3d(8, -11, 16) / 7), 1e-12);
}

}}  // namespace opencv_test
