// Input layouts and output conventions of cv::solvePnP / solvePnPGeneric, for SOLVEPNP_POLY4
// (after the input_type and inputShape tests of OpenCV's test_solvepnp_ransac.cpp).
#include "test_precomp.hpp"

namespace opencv_test { namespace {

struct Scene
{
    vector<Point3d> obj;
    vector<Point2d> img;
    Matx33d K = Matx33d(800, 0, 320, 0, 780, 250, 0, 0, 1);
    Vec3d rvec = Vec3d(0.2, -0.3, 0.1), tvec = Vec3d(0.1, -0.2, 6);
    explicit Scene(int n)
    {
        RNG rng(7);
        for (int i = 0; i < n; i++)
            obj.push_back(Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
        projectPoints(obj, rvec, tvec, K, noArray(), img);
    }
};

void expectPose(InputArray rvec, InputArray tvec, const Scene& s, double tol, const std::string& what)
{
    Mat r, t;
    rvec.getMat().convertTo(r, CV_64F);
    tvec.getMat().convertTo(t, CV_64F);
    EXPECT_LT(cv::norm(r.reshape(1, 3), Mat(s.rvec)), tol) << what;
    EXPECT_LT(cv::norm(t.reshape(1, 3), Mat(s.tvec)), tol) << what;
}

TEST(Poly4_SolvePnP, input_type)
{
    for (int n : {4, 10})
    {
        Scene s(n);
        vector<Point3f> obj3f(s.obj.begin(), s.obj.end());
        vector<Point2f> img2f(s.img.begin(), s.img.end());
        Mat obj = Mat(s.obj).clone(), img = Mat(s.img).clone();
        struct Variant { const char* name; Mat o, i; } variants[] = {
            {"Nx1 3-channel double", obj, img},
            {"1xN 3-channel double", obj.reshape(3, 1), img.reshape(2, 1)},
            {"Nx3 1-channel double", obj.reshape(1, n), img.reshape(1, n)},
            {"Nx3 1-channel float", Mat(obj3f).clone().reshape(1, n), Mat(img2f).clone().reshape(1, n)},
            {"mixed float / double", Mat(obj3f).clone(), img},
        };
        for (const Variant& v : variants)
        {
            Mat rvec, tvec;
            ASSERT_TRUE(poly4::solvePnP(v.o, v.i, s.K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4)) << v.name;
            EXPECT_EQ(rvec.type(), CV_64FC1);
            EXPECT_EQ(rvec.size(), Size(1, 3));
            EXPECT_EQ(tvec.size(), Size(1, 3));
            // float inputs carry ~1e-7 relative rounding
            expectPose(rvec, tvec, s, v.o.depth() == CV_32F ? 1e-4 : 1e-6, v.name);
        }
        // vectors of points, float and double
        Mat rvec, tvec;
        ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4));
        expectPose(rvec, tvec, s, 1e-6, "vector<Point3d>");
        ASSERT_TRUE(poly4::solvePnP(obj3f, img2f, Matx33f(s.K), noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4));
        expectPose(rvec, tvec, s, 1e-4, "vector<Point3f>, float camera matrix");
        // a non-contiguous view (every other row of a wider matrix)
        Mat wide(2 * n, 3, CV_64F);
        for (int i = 0; i < n; i++)
        {
            wide.at<double>(2 * i, 0) = s.obj[i].x;
            wide.at<double>(2 * i, 1) = s.obj[i].y;
            wide.at<double>(2 * i, 2) = s.obj[i].z;
        }
        Mat strided(n, 3, CV_64F, wide.data, 2 * wide.step[0]);
        ASSERT_TRUE(poly4::solvePnP(strided, s.img, s.K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4));
        expectPose(rvec, tvec, s, 1e-6, "strided rows");
    }
}

TEST(Poly4_SolvePnP, output_conventions)
{
    Scene s(4);
    // preallocated float outputs keep their depth, as cv::solvePnP does
    Mat rvec(3, 1, CV_32F, Scalar(0)), tvec(3, 1, CV_32F, Scalar(0));
    ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(rvec.type(), CV_32FC1);
    EXPECT_EQ(tvec.type(), CV_32FC1);
    expectPose(rvec, tvec, s, 1e-5, "float outputs");
    Matx31f rf, tf;
    Matx31d rd, td;
    ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rf, tf, false, poly4::SOLVEPNP_POLY4));
    ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rd, td, false, poly4::SOLVEPNP_POLY4));
    expectPose(Mat(rf), Mat(tf), s, 1e-5, "Matx31f");
    expectPose(Mat(rd), Mat(td), s, 1e-9, "Matx31d");
    // the same output kinds as OpenCV's own solver gives for the same call
    Mat rA, tA;
    ASSERT_TRUE(cv::solvePnP(s.obj, s.img, s.K, noArray(), rA, tA, false, SOLVEPNP_AP3P));
    Mat rP, tP;
    ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rP, tP, false, poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(rA.type(), rP.type());
    EXPECT_EQ(rA.size(), rP.size());
    EXPECT_EQ(tA.size(), tP.size());
}

// rvec is the rotation vector of cv::Rodrigues at every angle: small ones, both sides of 148 degrees
// (where the conversion switches from the skew part to the quaternion route), and near 180 degrees
TEST(Poly4_SolvePnP, rotation_vector_at_every_angle)
{
    const std::vector<Point3d> obj = {{-0.5, -0.4, 0.1}, {0.6, -0.3, -0.2}, {0.1, 0.7, 0.3}, {-0.2, 0.1, -0.6}};
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    const Vec3d axis = Vec3d(0.3, -0.8, 0.5) * (1 / cv::norm(Vec3d(0.3, -0.8, 0.5)));
    for (double angle : {0.0, 1e-9, 1e-4, 0.5, 2.0, 2.58, 2.5867, 2.5869, 2.6, 3.0, CV_PI - 1e-4})
    {
        const Vec3d rTrue = axis * angle, tTrue(0.1, -0.2, 6);
        std::vector<Point2d> img;
        projectPoints(obj, rTrue, tTrue, K, noArray(), img);
        Vec3d r, t;
        ASSERT_TRUE(poly4::solvePnP(obj, img, K, noArray(), r, t, false, poly4::SOLVEPNP_POLY4)) << angle;
        EXPECT_LT(cv::norm(r - rTrue), 1e-9) << "angle " << angle << ": " << r;
        EXPECT_LT(cv::norm(t - tTrue), 1e-9) << "angle " << angle;
    }
}

// The outputs are written directly (not through Mat::convertTo): every preallocated kind ends up
// with the shape and depth cv::solvePnP gives it, and with the pose
TEST(Poly4_SolvePnP, preallocated_outputs_as_cv_solvePnP)
{
    Scene s(4);
    auto check = [&](const char* what, auto makeR, auto makeT) {
        auto rA = makeR(), tA = makeT(), rP = makeR(), tP = makeT();
        ASSERT_TRUE(cv::solvePnP(s.obj, s.img, s.K, noArray(), rA, tA, false, SOLVEPNP_AP3P)) << what;
        ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rP, tP, false, poly4::SOLVEPNP_POLY4)) << what;
        const Mat a = _InputArray(rA).getMat(), p = _InputArray(rP).getMat();
        EXPECT_EQ(a.type(), p.type()) << what;
        EXPECT_EQ(a.size(), p.size()) << what;
        EXPECT_EQ(_InputArray(tA).getMat().size(), _InputArray(tP).getMat().size()) << what;
        if (a.depth() == CV_32S)  // rounded: the same integers as OpenCV's
        {
            EXPECT_EQ(cv::norm(a, p, NORM_INF), 0) << what;
            EXPECT_EQ(cv::norm(_InputArray(tA).getMat(), _InputArray(tP).getMat(), NORM_INF), 0) << what;
            return;
        }
        Mat r, t;
        p.reshape(1, 3).convertTo(r, CV_64F);
        _InputArray(tP).getMat().reshape(1, 3).convertTo(t, CV_64F);
        expectPose(r, t, s, a.depth() == CV_32F ? 1e-5 : 1e-6, what);
    };
    check("1x3 CV_64F Mat", [] { return Mat(1, 3, CV_64F, Scalar(0)); }, [] { return Mat(1, 3, CV_64F, Scalar(0)); });
    check("3x1 CV_32F Mat", [] { return Mat(3, 1, CV_32F, Scalar(0)); }, [] { return Mat(3, 1, CV_32F, Scalar(0)); });
    check("3x1 CV_32S Mat", [] { return Mat(3, 1, CV_32S, Scalar(0)); }, [] { return Mat(3, 1, CV_32S, Scalar(0)); });
    check("std::vector<double>", [] { return std::vector<double>(3); }, [] { return std::vector<double>(3); });
    check("std::vector<float>", [] { return std::vector<float>(3); }, [] { return std::vector<float>(3); });
    check("empty std::vector<double>", [] { return std::vector<double>(); }, [] { return std::vector<double>(); });
    // a column of a wider matrix: a non-continuous 3x1 view that keeps its place
    Mat wide(3, 4, CV_64F, Scalar(-7));
    Mat rCol = wide.col(1), tCol = wide.col(2);
    ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rCol, tCol, false, poly4::SOLVEPNP_POLY4));
    EXPECT_EQ(rCol.data, wide.ptr(0) + sizeof(double));
    expectPose(wide.col(1), wide.col(2), s, 1e-6, "columns of a wider matrix");
    EXPECT_EQ(wide.at<double>(1, 0), -7);
    EXPECT_EQ(wide.at<double>(1, 3), -7);
}

TEST(Poly4_SolvePnPGeneric, outputs_and_errors)
{
    Scene s(4);
    vector<Mat> rvecs, tvecs;
    Mat err;
    const int n = poly4::solvePnPGeneric(s.obj, s.img, s.K, noArray(), rvecs, tvecs, false, poly4::SOLVEPNP_POLY4,
                                         noArray(), noArray(), err);
    ASSERT_GE(n, 1);
    ASSERT_EQ(rvecs.size(), size_t(n));
    ASSERT_EQ(tvecs.size(), size_t(n));
    EXPECT_EQ(err.rows, n);
    EXPECT_EQ(err.type(), CV_64FC1);  // double inputs
    expectPose(rvecs[0], tvecs[0], s, 1e-6, "best solution");
    for (int i = 1; i < n; i++)
        EXPECT_LE(err.at<double>(i - 1), err.at<double>(i));
    // the RMS is the one cv::solvePnPGeneric reports
    vector<Point2d> proj;
    projectPoints(s.obj, rvecs[0], tvecs[0], s.K, noArray(), proj);
    EXPECT_NEAR(err.at<double>(0), cv::norm(proj, s.img, NORM_L2) / std::sqrt(8.0), 1e-9);
    // fixed-type vector<Vec3f> outputs and float errors
    vector<Vec3f> rv3, tv3;
    vector<float> errf;
    const int m = poly4::solvePnPGeneric(s.obj, s.img, s.K, noArray(), rv3, tv3, false, poly4::SOLVEPNP_POLY4,
                                         noArray(), noArray(), errf);
    ASSERT_EQ(m, n);
    ASSERT_EQ(rv3.size(), size_t(n));
    EXPECT_LT(cv::norm(Vec3d(rv3[0]) - s.rvec), 1e-5);
    EXPECT_EQ(errf.size(), size_t(n));
}

// The vectors' matrices are written as cv::solvePnPGeneric writes them, new ones: a matrix the caller
// still holds from an earlier call keeps its values, and one on the caller's own buffer is not written.
// (A matrix nobody else holds is reused, which no caller can tell apart.)
TEST(Poly4_SolvePnPGeneric, earlier_outputs_the_caller_holds_are_not_overwritten)
{
    Scene a(4), b(4);
    b.tvec = Vec3d(0.3, 0.1, 9);
    projectPoints(b.obj, b.rvec, b.tvec, b.K, noArray(), b.img);
    vector<Mat> rvecs, tvecs;
    ASSERT_GE(poly4::solvePnPGeneric(a.obj, a.img, a.K, noArray(), rvecs, tvecs, false, poly4::SOLVEPNP_POLY4), 1);
    const Mat heldT = tvecs[0];  // a second reference, as `t = tvecs[0]` in user code
    const Vec3d firstT(heldT.ptr<double>());
    double buffer[3] = {-1, -1, -1};
    rvecs[0] = Mat(3, 1, CV_64F, buffer);  // a matrix on the caller's own memory
    ASSERT_GE(poly4::solvePnPGeneric(b.obj, b.img, b.K, noArray(), rvecs, tvecs, false, poly4::SOLVEPNP_POLY4), 1);
    expectPose(rvecs[0], tvecs[0], b, 1e-6, "second call");
    EXPECT_EQ(Vec3d(heldT.ptr<double>()), firstT);
    EXPECT_NE(tvecs[0].data, heldT.data);
    EXPECT_EQ(buffer[0], -1);
    EXPECT_NE(rvecs[0].data, reinterpret_cast<uchar*>(buffer));
    // cv::solvePnPGeneric behaves the same on both counts
    vector<Mat> cvR, cvT;
    ASSERT_EQ(cv::solvePnPGeneric(a.obj, a.img, a.K, noArray(), cvR, cvT, false, SOLVEPNP_SQPNP), 1);
    const Mat cvHeld = cvT[0];
    ASSERT_EQ(cv::solvePnPGeneric(b.obj, b.img, b.K, noArray(), cvR, cvT, false, SOLVEPNP_SQPNP), 1);
    EXPECT_NE(cvT[0].data, cvHeld.data);
}

TEST(Poly4_SolvePnPGeneric, planar_square_head_on_gives_both_poses)
{
    // a square nearly facing the camera: where both poses of the flip ambiguity explain the noisy
    // corners (IPPE's two poses, refined, stay apart and within the keep rule), POLY4 returns both
    const vector<Point3d> obj = {{-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    RNG rng(3);
    int twoMinima = 0, missed = 0;
    for (int c = 0; c < 40; c++)
    {
        vector<Point2d> img;
        projectPoints(obj, Vec3d(0.02, -0.01, 0), Vec3d(0, 0, 20), K, noArray(), img);
        for (Point2d& p : img)
            p += Point2d(rng.gaussian(0.5), rng.gaussian(0.5));
        vector<Mat> rvecs, tvecs;
        vector<double> err;
        const int n = poly4::solvePnPGeneric(obj, img, K, noArray(), rvecs, tvecs, false, poly4::SOLVEPNP_POLY4,
                                             noArray(), noArray(), err);
        ASSERT_GE(n, 1);
        vector<Mat> rI, tI;
        ASSERT_EQ(cv::solvePnPGeneric(obj, img, K, noArray(), rI, tI, false, SOLVEPNP_IPPE_SQUARE), 2);
        vector<Mat> minima;
        for (int i = 0; i < 2; i++)
        {
            poly4::solvePnPRefineCeres(obj, img, K, noArray(), rI[i], tI[i],
                                       TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 50, 1e-12));
            vector<Point2d> proj;
            projectPoints(obj, rI[i], tI[i], K, noArray(), proj);
            const double rms = cv::norm(proj, img, NORM_L2) / std::sqrt(8.0);
            // (the refinement stops once a step lowers the squared error by less than 1e-6 of it: the
            // best RMS may sit up to about that fraction above its minimum's)
            EXPECT_LE(err[0], rms * (1 + 1e-6)) << "POLY4's best is the best minimum";
            const bool distinct = minima.empty() || cv::norm(rI[i], minima[0]) > 1e-4;
            if (distinct && rms <= 2 * err[0] + 0.8)  // the keep rule: 2 x best + 0.1% of f
                minima.push_back(rI[i]);
        }
        twoMinima += minima.size() == 2 ? 1 : 0;
        bool all = true;
        for (const Mat& m : minima)
        {
            double closest = DBL_MAX;
            for (const Mat& r : rvecs)
                closest = std::min(closest, cv::norm(r, m));
            // head-on the cost is flat along the tilt: minima agree to ~1e-4 rad, not to 1e-9
            all = all && closest < 1e-3;
        }
        missed += all ? 0 : 1;
    }
    std::cout << twoMinima << " of 40 cases with two minima, " << missed << " with a minimum missed" << std::endl;
    EXPECT_GE(twoMinima, 5) << "the ambiguity was not exercised";
    EXPECT_LE(missed, 2);
}

// a planar target is one whatever plane it lies in: the square and 8 random points moved off z = 0 by
// a rigid motion M give the poses of z = 0 composed with M^-1 and the same errors (the plane's normal
// drives the mirror start, its basis the camera-plane test of >= 6 points): the square's two minima,
// the best of the 8 points' (their other local minima near the keep rule's bound come and go with
// the rounding of the start)
TEST(Poly4_SolvePnPGeneric, planar_targets_in_any_plane)
{
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    Matx33d Q;
    Rodrigues(Vec3d(0.7, -1.1, 0.4), Q);
    const Vec3d m(0.3, -0.2, 0.5);
    RNG rng(11);
    double worstRotation = 0, worstError = 0;
    int squareMinima = 0;
    for (int n : {4, 8})
        for (int c = 0; c < 10; c++)
        {
            vector<Point3d> flat, moved;
            for (int i = 0; i < n; i++)
            {
                const Vec3d p = n == 4 ? Vec3d(i == 1 || i == 2 ? 1 : -1, i < 2 ? 1 : -1, 0)
                                       : Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0);
                flat.push_back(Point3d(p));
                moved.push_back(Point3d(Q * p + m));
            }
            vector<Point2d> img;
            projectPoints(flat, Vec3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), 0.1), Vec3d(0.1, -0.1, 30), K,
                          noArray(), img);
            for (Point2d& p : img)
                p += Point2d(rng.gaussian(0.5), rng.gaussian(0.5));
            vector<Mat> rf, tf, rm, tm;
            vector<double> ef, em;
            const int nf = poly4::solvePnPGeneric(flat, img, K, noArray(), rf, tf, false, poly4::SOLVEPNP_POLY4,
                                                  noArray(), noArray(), ef);
            const int nm = poly4::solvePnPGeneric(moved, img, K, noArray(), rm, tm, false, poly4::SOLVEPNP_POLY4,
                                                  noArray(), noArray(), em);
            ASSERT_GE(nf, 1);
            ASSERT_GE(nm, 1);
            if (n == 4)
            {
                ASSERT_EQ(nm, nf) << "case " << c;
                squareMinima += nf;
            }
            for (int k = 0; k < (n == 4 ? nf : 1); k++)
            {
                // R_m = R_f Q^T, t_m = t_f - R_m m
                Matx33d Rf, Rm;
                Rodrigues(rf[k], Rf);
                Rodrigues(rm[k], Rm);
                const Vec3d tExpected = Vec3d(tf[k]) - Rf * Q.t() * m;
                // (each refinement stops once a step lowers the squared error by less than 1e-6 of it:
                // the two runs, from starts apart by rounding, stop up to ~1e-4 apart along a flat
                // direction, at errors equal to ~1e-7)
                EXPECT_LT(cv::norm(Rm - Rf * Q.t(), NORM_INF), 1e-3) << n << " points, case " << c << ", solution " << k;
                EXPECT_LT(cv::norm(Vec3d(tm[k]) - tExpected), 1e-3 * cv::norm(tExpected)) << n << " points, case " << c;
                EXPECT_NEAR(em[k], ef[k], 1e-6 * ef[k]) << n << " points, case " << c << ", solution " << k;
                worstRotation = std::max(worstRotation, cv::norm(Rm - Rf * Q.t(), NORM_INF));
                worstError = std::max(worstError, std::abs(em[k] - ef[k]) / ef[k]);
            }
        }
    std::cout << "largest differences: rotation " << worstRotation << ", relative RMS " << worstError << "; "
              << squareMinima << " minima in 10 square cases" << std::endl;
    EXPECT_GE(squareMinima, 13) << "the mirror was not exercised (measured: 5 of the 10 squares have two minima)";
}

TEST(Poly4_SolvePnP, use_extrinsic_guess_refines_from_the_guess)
{
    Scene s(6);
    Mat rvec = Mat(Vec3d(0.25, -0.25, 0.12)), tvec = Mat(Vec3d(0.12, -0.18, 5.9));
    ASSERT_TRUE(poly4::solvePnP(s.obj, s.img, s.K, noArray(), rvec, tvec, true, poly4::SOLVEPNP_POLY4));
    expectPose(rvec, tvec, s, 1e-8, "from a guess");
}

TEST(Poly4_SolvePnP, other_flags_are_opencvs)
{
    Scene s(8);
    for (int flag : {SOLVEPNP_ITERATIVE, SOLVEPNP_EPNP, SOLVEPNP_SQPNP, SOLVEPNP_AP3P})
    {
        if (flag == SOLVEPNP_AP3P)
            s = Scene(4);
        Mat r1, t1, r2, t2;
        const bool a = cv::solvePnP(s.obj, s.img, s.K, noArray(), r1, t1, false, flag);
        const bool b = poly4::solvePnP(s.obj, s.img, s.K, noArray(), r2, t2, false, flag);
        EXPECT_EQ(a, b);
        EXPECT_EQ(cv::norm(r1, r2, NORM_INF), 0) << flag;
        EXPECT_EQ(cv::norm(t1, t2, NORM_INF), 0) << flag;
    }
    // and so are their errors
    expectCvError([&] { Mat r, t; poly4::solvePnP(s.obj, s.img, s.K, noArray(), r, t, false, 999); }, "flags");
}

TEST(Poly4_SolvePnP, distortion_models)
{
    Scene s(8);
    const vector<vector<double>> models = {
        {-0.2, 0.05, 0.001, -0.002},
        {-0.2, 0.05, 0.001, -0.002, 0.01},
        {-0.2, 0.05, 0.001, -0.002, 0.01, 0.02, 0.001, 0.001},
        {-0.2, 0.05, 0.001, -0.002, 0.01, 0.02, 0.001, 0.001, 0.001, -0.001, 0.002, 0.0005},
        {-0.2, 0.05, 0.001, -0.002, 0.01, 0.02, 0.001, 0.001, 0.001, -0.001, 0.002, 0.0005, 0.01, -0.02},
    };
    for (const vector<double>& d : models)
    {
        vector<Point2d> img;
        projectPoints(s.obj, s.rvec, s.tvec, s.K, d, img);
        Mat rvec, tvec;
        ASSERT_TRUE(poly4::solvePnP(s.obj, img, s.K, d, rvec, tvec, false, poly4::SOLVEPNP_POLY4)) << d.size();
        expectPose(rvec, tvec, s, 1e-8, format("%d coefficients", int(d.size())));
    }
}

// every layout of the camera matrix and of the distortion coefficients cv::solvePnP takes gives the
// same pose (the common ones are read in place, the others through a Mat)
TEST(Poly4_SolvePnP, camera_matrix_and_distortion_layouts)
{
    Scene s(6);
    const vector<double> d = {-0.2, 0.05, 0.001, -0.002, 0.01};
    vector<Point2d> img;
    projectPoints(s.obj, s.rvec, s.tvec, s.K, d, img);
    Mat big(5, 6, CV_64F, Scalar(0));
    Mat(s.K).copyTo(big(Rect(2, 1, 3, 3)));
    Mat dWide(2, 10, CV_64F, Scalar(0));
    Mat(d).reshape(1, 1).copyTo(dWide(Rect(3, 1, 5, 1)));
    Mat Kf, df;
    Mat(s.K).convertTo(Kf, CV_32F);
    Mat(d).convertTo(df, CV_32F);
    const vector<float> dvf(d.begin(), d.end());
    const Matx<double, 1, 5> dx(d.data());
    const Mat K64 = Mat(s.K), d64 = Mat(d), dRow = Mat(d).reshape(1, 1), Kroi = big(Rect(2, 1, 3, 3)),
              droi = dWide(Rect(3, 1, 5, 1));
    // (an _InputArray refers to its array: the arrays outlive the table)
    struct Layout { const char* name; _InputArray K, dist; double tol; } layouts[] = {
        {"Matx33d, vector<double>", s.K, d, 1e-8},
        {"Mat 3x3 CV_64F, Mat 5x1", K64, d64, 1e-8},
        {"Mat 3x3 CV_32F, Mat 5x1 CV_32F", Kf, df, 1e-5},
        {"3x3 ROI of a wider Mat, 1x5 ROI", Kroi, droi, 1e-8},
        {"Matx33d, Matx<double, 1, 5>", s.K, dx, 1e-8},
        {"Matx33d, vector<float>", s.K, dvf, 1e-5},
        {"Matx33d, 1x5 Mat", s.K, dRow, 1e-8},
    };
    for (const Layout& l : layouts)
    {
        Mat rvec, tvec;
        ASSERT_TRUE(poly4::solvePnP(s.obj, img, l.K, l.dist, rvec, tvec, false, poly4::SOLVEPNP_POLY4)) << l.name;
        expectPose(rvec, tvec, s, l.tol, l.name);
    }
    // and the wrong ones still name what is wrong
    expectCvError([&] { Mat r, t; poly4::solvePnP(s.obj, img, Mat(s.K).rowRange(0, 2), d, r, t, false, poly4::SOLVEPNP_POLY4); },
                  "cameraMatrix");
    expectCvError([&] { Mat r, t; poly4::solvePnP(s.obj, img, s.K, vector<double>(6, 0.0), r, t, false, poly4::SOLVEPNP_POLY4); },
                  "distCoeffs");
}

}}  // namespace opencv_test
