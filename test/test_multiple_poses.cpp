// solvePnPGeneric on P4P configurations with several exact poses (Gao & Tang, Table 1 and Theorem
// 2.3): every exact pose is returned, and where the Gao-Tang formula cannot tell them apart it fails
// cleanly.
#include "test_precomp.hpp"
#include "p4p_configurations.hpp"

namespace opencv_test { namespace {

namespace cfg = p4p_configurations;

// the distances from the camera centre to the object points at pose (rvec, tvec)
Vec4d cameraDistances(const vector<Point3d>& object, const Mat& rvec, const Mat& tvec)
{
    Matx33d R;
    Rodrigues(rvec, R);
    Vec4d d;
    for (int i = 0; i < 4; i++)
        d[i] = cv::norm(R * Vec3d(object[i]) + Vec3d(tvec));
    return d;
}

bool samePose(const Mat& rvec, const Mat& tvec, const Matx33d& R, const Vec3d& t, double tol)
{
    Matx33d Rs;
    Rodrigues(rvec, Rs);
    return cv::norm(Rs - R) < tol && cv::norm(Vec3d(tvec) - t) < tol * cv::norm(t);
}

TEST(Poly4_MultiplePoses, generic_returns_the_four_poses_of_table_1)
{
    const cfg::Table1 t1 = cfg::table1();
    vector<Mat> rvecs, tvecs;
    Mat errors;
    const int n = poly4::solvePnPGeneric(t1.object(), t1.image(), Matx33d::eye(), noArray(), rvecs, tvecs, false,
                                         poly4::SOLVEPNP_POLY4, noArray(), noArray(), errors);
    vector<bool> found(t1.poseDistances.size(), false);
    for (int s = 0; s < n; s++)
    {
        const Vec4d d = cameraDistances(t1.object(), rvecs[s], tvecs[s]);
        std::cout << "solution " << s << ": distances " << d << ", RMS " << errors.at<double>(s) << std::endl;
        for (size_t k = 0; k < found.size(); k++)
            if (cv::norm(d - t1.poseDistances[k]) < 1e-6)
            {
                found[k] = true;
                EXPECT_LT(errors.at<double>(s), 1e-9) << "pose " << k;
            }
    }
    for (size_t k = 0; k < found.size(); k++)
        EXPECT_TRUE(found[k]) << "pose " << k << " with distances " << t1.poseDistances[k] << " not returned";
}

TEST(Poly4_MultiplePoses, generic_returns_both_poses_of_two_pose_configurations)
{
    RNG rng(2024);
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    int configurations = 0, both = 0, gaoTangWrong = 0, gaoTangFalse = 0, peers[2] = {0, 0};
    while (configurations < 200)
    {
        cfg::TwoPoses c;
        if (!cfg::twoPoseConfiguration(rng, K, c))
            continue;
        configurations++;
        vector<Mat> rvecs, tvecs;
        const int n = poly4::solvePnPGeneric(c.object, c.image, K, noArray(), rvecs, tvecs, false, poly4::SOLVEPNP_POLY4);
        bool found[2] = {false, false};
        for (int s = 0; s < n; s++)
            for (int k = 0; k < 2; k++)
                found[k] = found[k] || samePose(rvecs[s], tvecs[s], c.R[k], c.t[k], 1e-6);
        both += found[0] && found[1] ? 1 : 0;
        for (int m = 0; m < 2; m++)
        {
            const int n2 = solvePnPGeneric(c.object, c.image, K, noArray(), rvecs, tvecs, false,
                                           m == 0 ? SOLVEPNP_SQPNP : SOLVEPNP_AP3P);
            bool peerFound[2] = {false, false};
            for (int s = 0; s < n2; s++)
                for (int k = 0; k < 2; k++)
                    peerFound[k] = peerFound[k] || samePose(rvecs[s], tvecs[s], c.R[k], c.t[k], 1e-6);
            peers[m] += peerFound[0] && peerFound[1] ? 1 : 0;
        }
        // the formula: false, or one of the two (never another pose reported as exact)
        Mat rvec, tvec;
        if (poly4::solvePnP(c.object, c.image, K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_GAO_TANG))
        {
            vector<Point2d> projected;
            projectPoints(c.object, rvec, tvec, K, noArray(), projected);
            const double rms = cv::norm(projected, c.image, NORM_L2) / std::sqrt(8.0);
            const bool exact = samePose(rvec, tvec, c.R[0], c.t[0], 1e-6) || samePose(rvec, tvec, c.R[1], c.t[1], 1e-6);
            gaoTangWrong += (!exact && rms < 1e-6) ? 1 : 0;
        }
        else
            gaoTangFalse++;
    }
    std::cout << "both poses returned by solvePnPGeneric(POLY4) in " << both << " of " << configurations
              << " (cv::solvePnPGeneric SQPNP " << peers[0] << ", AP3P " << peers[1] << "); solvePnP(GAO_TANG) false in "
              << gaoTangFalse << std::endl;
    EXPECT_GE(both, 0.99 * configurations);
    EXPECT_EQ(gaoTangWrong, 0);
}

// Near such configurations, under noise, the two minima are what makes poses flip: solvePnPGeneric
// keeps both: a returned pose within 0.1 of each exact pose (rotation entries, relative translation:
// 0.5 px moves a 4-point pose by up to a few 1e-2; the two exact poses of these draws are further apart)
TEST(Poly4_MultiplePoses, generic_keeps_both_minima_under_noise)
{
    RNG rng(77);
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    int configurations = 0, both = 0;
    while (configurations < 200)
    {
        cfg::TwoPoses c;
        if (!cfg::twoPoseConfiguration(rng, K, c))
            continue;
        configurations++;
        for (Point2d& p : c.image)
            p += Point2d(rng.gaussian(0.5), rng.gaussian(0.5));
        vector<Mat> rvecs, tvecs;
        const int n = poly4::solvePnPGeneric(c.object, c.image, K, noArray(), rvecs, tvecs, false, poly4::SOLVEPNP_POLY4);
        bool found[2] = {false, false};
        for (int s = 0; s < n; s++)
            for (int k = 0; k < 2; k++)
                found[k] = found[k] || samePose(rvecs[s], tvecs[s], c.R[k], c.t[k], 0.1);
        both += found[0] && found[1] ? 1 : 0;
    }
    std::cout << "both minima kept under 0.5 px of noise in " << both << " of " << configurations << std::endl;
    EXPECT_GE(both, 0.95 * configurations);
}

// The batch core's 16 root combinations on Table 1's tuple, for each choice of L_3, against the five
// solutions of (1) (the four poses and the mirror image of the true one). Table 1 is the symmetric
// case where every quadric Q_0..Q_3 of Lemma 3.3 vanishes identically (its coefficients are rounding
// errors, for every choice of L_3): the roots carry no information, and whatever the batch core
// reports as exact must still be one of the five solutions.
TEST(Poly4_MultiplePoses, batch_core_on_table_1)
{
    const cfg::Table1 t1 = cfg::table1();
    vector<Vec4d> solutions = t1.poseDistances;
    solutions.push_back(Vec4d(t1.poseDistances[0][0], t1.poseDistances[0][1], t1.poseDistances[0][2], 5.0 / 6));
    Mat P(4, 12, CV_64F), L(4, 12, CV_64F);
    for (int axis = 0; axis < 4; axis++)
    {
        Vec3d Pq[4], Lq[4];
        for (int i = 0; i < 4; i++)
        {
            const int src = (axis + 1 + i) % 4;
            Pq[i] = t1.objectPoints[src];
            Lq[i] = t1.rays[src];
            for (int k = 0; k < 3; k++)
            {
                P.at<double>(axis, 3 * i + k) = Pq[i][k];
                L.at<double>(axis, 3 * i + k) = Lq[i][k];
            }
        }
        poly4::lehavi_osserman::Invariants inv;
        ASSERT_TRUE(poly4::lehavi_osserman::computeInvariants(Pq, Lq, inv));
        double X[4][3];
        poly4::lehavi_osserman::computeQuadrics(inv, X);
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 3; j++)
                EXPECT_LT(std::abs(X[i][j]), 1e-12) << "L_3 = point " << axis << ", Q_" << i << " coefficient " << j;
    }
    Mat X, residuals, valid;
    poly4::solveP4PBatch(P, L, X, residuals, valid, 16, 4);
    int exactRows = 0;
    for (int axis = 0; axis < 4; axis++)
    {
        std::cout << "L_3 = point " << axis << ":";
        for (int s = 0; s < 16; s++)
        {
            if (!valid.at<uchar>(axis, s))
                continue;
            Vec4d d;
            for (int i = 0; i < 4; i++)
                d[(axis + 1 + i) % 4] = cv::norm(Vec3d(X.ptr<double>(axis) + 12 * s + 3 * i));
            int match = -1;
            for (size_t k = 0; k < solutions.size(); k++)
                match = cv::norm(d - solutions[k]) < 1e-6 ? static_cast<int>(k) : match;
            if (match >= 0)
                std::cout << " solution " << match << " (residual " << residuals.at<double>(axis, s) << ")";
            if (residuals.at<double>(axis, s) < 1e-9)
            {
                exactRows++;
                EXPECT_GE(match, 0) << "a row reported exact is none of the five solutions";
            }
        }
        std::cout << std::endl;
    }
    std::cout << exactRows << " rows with a residual below 1e-9" << std::endl;
}

// Table 1 perturbed: D moved along its ray of the true pose by eps (the image is unchanged, the true
// pose stays exact); the other poses stop being exact. POLY4 keeps the true pose, and the others as
// nearby minima while they stay plausible.
TEST(Poly4_MultiplePoses, generic_on_perturbed_table_1)
{
    const cfg::Table1 base = cfg::table1();
    for (double eps : {1e-8, 1e-6, 1e-4, 1e-2, 1e-1})
    {
        cfg::Table1 t1 = base;
        const Vec3d X = t1.objectPoints[3] + Vec3d(0, 0, 1);  // camera frame: the true pose is R = I, t = (0, 0, 1)
        t1.objectPoints[3] = X * (1 + eps) - Vec3d(0, 0, 1);
        vector<Mat> rvecs, tvecs;
        Mat errors;
        const int n = poly4::solvePnPGeneric(t1.object(), t1.image(), Matx33d::eye(), noArray(), rvecs, tvecs, false,
                                             poly4::SOLVEPNP_POLY4, noArray(), noArray(), errors);
        int exact = 0;
        bool truth = false;
        for (int s = 0; s < n; s++)
        {
            exact += errors.at<double>(s) < 1e-9 ? 1 : 0;
            truth = truth || samePose(rvecs[s], tvecs[s], Matx33d::eye(), Vec3d(0, 0, 1), 1e-8);
        }
        std::cout << "eps " << eps << ": " << n << " solutions, " << exact << " exact; RMS " << errors.t() << std::endl;
        EXPECT_TRUE(truth) << eps;
        EXPECT_EQ(exact, 1) << eps;
        EXPECT_LT(errors.at<double>(0), 1e-9) << eps;
    }
}

}}  // namespace opencv_test
