// Degenerate but finite data returns false (and leaves the outputs alone), never a NaN pose.
#include "test_precomp.hpp"

namespace opencv_test { namespace {

const Matx33d kCamera(500, 0, 320, 0, 500, 240, 0, 0, 1);

bool solveKeeps(const vector<Point3d>& obj, const vector<Point2d>& img)
{
    Mat r = Mat::ones(3, 1, CV_64F), t = Mat::ones(3, 1, CV_64F);
    const bool ok = poly4::solvePnP(obj, img, kCamera, noArray(), r, t, false, poly4::SOLVEPNP_POLY4);
    if (!ok)
    {
        EXPECT_EQ(cv::norm(r, Mat::ones(3, 1, CV_64F), NORM_INF), 0) << "rvec changed on failure";
        EXPECT_EQ(cv::norm(t, Mat::ones(3, 1, CV_64F), NORM_INF), 0) << "tvec changed on failure";
    }
    else
    {
        EXPECT_TRUE(cv::checkRange(r) && cv::checkRange(t)) << "NaN pose reported as success";
    }
    vector<Mat> rs, ts;
    EXPECT_EQ(poly4::solvePnPGeneric(obj, img, kCamera, noArray(), rs, ts, false, poly4::SOLVEPNP_POLY4) > 0, ok);
    return ok;
}

vector<Point2d> project(const vector<Point3d>& obj, const Vec3d& r = Vec3d(0.1, 0.2, 0.1),
                        const Vec3d& t = Vec3d(0, 0, 5))
{
    vector<Point2d> img;
    projectPoints(obj, r, t, kCamera, noArray(), img);
    return img;
}

TEST(Poly4_Degenerate, coincident_object_points)
{
    const vector<Point3d> obj = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 1}};
    EXPECT_FALSE(solveKeeps(obj, project(obj)));
}

TEST(Poly4_Degenerate, collinear_object_points)
{
    for (int n : {4, 7})
    {
        vector<Point3d> obj;
        for (int i = 0; i < n; i++)
            obj.push_back(Point3d(i, 2 * i, -i));
        EXPECT_FALSE(solveKeeps(obj, project(obj))) << n;
    }
    const vector<Point3d> same(5, Point3d(1, 2, 3));
    EXPECT_FALSE(solveKeeps(same, project(same)));
}

TEST(Poly4_Degenerate, points_behind_the_camera)
{
    // Points behind the camera project like points in front mirrored through the centre; POLY4 only
    // returns poses with every point in front: false, or an in-front pose (never one behind).
    const vector<Point3d> obj = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0.5}};
    RNG rng(9);
    int returnedFalse = 0;
    for (int c = 0; c < 100; c++)
    {
        const Vec3d r(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        const Vec3d t(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-3.0, -1.5));
        const vector<Point3d> sub(obj.begin(), obj.begin() + 4 + c % 2);
        const vector<Point2d> img = project(sub, r, t);
        Mat rvec, tvec;
        if (!poly4::solvePnP(sub, img, kCamera, noArray(), rvec, tvec, false, poly4::SOLVEPNP_POLY4))
        {
            returnedFalse++;
            continue;
        }
        Matx33d R;
        Rodrigues(rvec, R);
        for (const Point3d& p : sub)
            EXPECT_GT((R * Vec3d(p) + Vec3d(tvec))[2], 0) << "case " << c;
    }
    std::cout << returnedFalse << " of 100 returned false" << std::endl;
}

TEST(Poly4_Degenerate, planar_object_across_the_camera_plane)
{
    // Some points in front, some behind: cv::projectPoints mirrors the ones behind, and no pose with
    // every point in front explains the image (the plane-to-image homography gives depths of both signs).
    RNG rng(11);
    vector<Point3d> obj;
    for (int i = 0; i < 12; i++)
        obj.push_back(Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0));
    int refused = 0, cases = 0;
    for (int c = 0; c < 50; c++)
    {
        // tilt the plane steeply and put its centre at a small depth: some points end up behind
        const Vec3d r(rng.uniform(1.2, 1.5), rng.uniform(-0.2, 0.2), 0);
        const Vec3d t(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.05, 0.3));
        Matx33d R;
        Rodrigues(r, R);
        int behind = 0;
        for (const Point3d& p : obj)
            behind += (R * Vec3d(p) + t)[2] < -0.05 ? 1 : 0;
        if (behind == 0 || behind == static_cast<int>(obj.size()))
            continue;
        cases++;
        refused += solveKeeps(obj, project(obj, r, t)) ? 0 : 1;
    }
    ASSERT_GE(cases, 20);
    EXPECT_EQ(refused, cases);
}

TEST(Poly4_Degenerate, rays_orthogonal_to_every_axis)
{
    // four rays at 90 degrees from each neighbour (image points far out along +-x, +-y): every choice
    // of L_3 has a ray orthogonal to it
    const vector<Point3d> obj = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0.5}};
    const double far = 1e7;
    const vector<Point2d> img = {{320 + far, 240}, {320, 240 + far}, {320 - far, 240}, {320, 240 - far}};
    EXPECT_FALSE(solveKeeps(obj, img));
}

TEST(Poly4_Degenerate, random_garbage_never_gives_a_nan_pose)
{
    RNG rng(5);
    for (int c = 0; c < 300; c++)
    {
        vector<Point3d> obj(4 + c % 3);
        vector<Point2d> img(obj.size());
        for (size_t i = 0; i < obj.size(); i++)
        {
            obj[i] = Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
            img[i] = Point2d(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));
        }
        solveKeeps(obj, img);
    }
}

}}  // namespace opencv_test

namespace opencv_test { namespace {

// Regression of the hardening issue's defect 3: the mirror seed of a planar target lost its
// orthonormality where its turn came near 180 degrees, the refinement kept the non-rigid matrix, and
// the reported error and the in-front check were those of another pose than the returned rvec. On
// random planar 4-6 point problems (focal lengths 0.03 to 1000 px) every returned solution must have
// the reported RMS error and every point in front. (Before the fix: 1.5% of the calls failed.)
TEST(Poly4_Degenerate, reported_error_is_the_returned_poses)
{
    RNG rng(77);
    int bad = 0, calls = 0;
    for (int c = 0; c < 5000; c++)
    {
        const int n = 4 + c % 3;
        const double f = std::pow(10.0, rng.uniform(-1.5, 3.0));
        const Matx33d K(f, 0, rng.uniform(0., 100.), 0, f * rng.uniform(0.5, 2.0), rng.uniform(0., 100.), 0, 0, 1);
        vector<Point3d> obj;
        for (int i = 0; i < n; i++)
            obj.push_back(Point3d(rng.uniform(-1., 1.), rng.uniform(-1., 1.), 0));
        const Vec3d r(rng.uniform(-2., 2.), rng.uniform(-2., 2.), rng.uniform(-2., 2.));
        const Vec3d t(rng.uniform(-1., 1.), rng.uniform(-1., 1.), rng.uniform(0.5, 10.));
        vector<Point2d> img;
        projectPoints(obj, r, t, K, noArray(), img);
        for (Point2d& p : img)
            p += Point2d(rng.gaussian(0.3), rng.gaussian(0.3));
        vector<Mat> rs, ts;
        vector<double> err;
        const int m = poly4::solvePnPGeneric(obj, img, K, noArray(), rs, ts, false, poly4::SOLVEPNP_POLY4, noArray(),
                                             noArray(), err);
        calls++;
        for (int k = 0; k < m; k++)
        {
            vector<Point2d> proj;
            projectPoints(obj, rs[k], ts[k], K, noArray(), proj);
            double sum = 0;
            for (int i = 0; i < n; i++)
                sum += (proj[i] - img[i]).dot(proj[i] - img[i]);
            Matx33d R;
            Rodrigues(rs[k], R);
            bool front = true;
            for (const Point3d& P : obj)
                front = front && (R * Vec3d(P) + Vec3d(ts[k]))[2] > 0;
            const double rms = std::sqrt(sum / (2 * n));
            bad += (std::abs(rms - err[k]) > 1e-6 * err[k] + 1e-9 || !front) ? 1 : 0;
        }
    }
    EXPECT_EQ(bad, 0) << "of " << calls << " calls";
}

}}  // namespace opencv_test

namespace opencv_test { namespace {

// Regression of the hardening issue's defect 6: solvePnP and solvePnPGeneric disagreed on whether a
// pose exists (their searches stop differently). On arbitrary image points (most have no exact pose,
// many none in front of the camera) either both return a pose or neither does. (Before the fix: about
// 5% of these calls disagreed.)
TEST(Poly4_Degenerate, solvePnP_and_generic_agree_on_existence)
{
    RNG rng(99);
    int disagree = 0;
    for (int c = 0; c < 2000; c++)
    {
        const int n = 4 + c % 4;
        const bool planar = c % 2;
        const double f = std::pow(10.0, rng.uniform(-1.0, 3.0));
        const Matx33d K(f, 0, rng.uniform(0., 100.), 0, f, rng.uniform(0., 100.), 0, 0, 1);
        vector<Point3d> obj;
        vector<Point2d> img;
        for (int i = 0; i < n; i++)
        {
            obj.push_back(Point3d(rng.uniform(-1., 1.), rng.uniform(-1., 1.), planar ? 0 : rng.uniform(-1., 1.)));
            img.push_back(Point2d(rng.uniform(0., 200.), rng.uniform(0., 200.)));
        }
        Mat r, t;
        vector<Mat> rs, ts;
        const bool one = poly4::solvePnP(obj, img, K, noArray(), r, t, false, poly4::SOLVEPNP_POLY4);
        const int all = poly4::solvePnPGeneric(obj, img, K, noArray(), rs, ts, false, poly4::SOLVEPNP_POLY4);
        disagree += one != (all > 0) ? 1 : 0;
    }
    EXPECT_EQ(disagree, 0);
}

}}  // namespace opencv_test
