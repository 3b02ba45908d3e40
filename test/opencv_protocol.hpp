// The case generator of OpenCV's accuracy protocol for solvePnP and solvePnPRansac
// (modules/calib3d/test/test_solvepnp_ransac.cpp, 4.x): fixed object points per kind (non-planar:
// 500 points in [-1, 1]^2 x [5, 10]; planar: 30 points of the z = 0 square moved by a random pose;
// planar tag: the 4 corners of a square of side 0.01..1), then per case a camera with fx, fy, cx, cy
// in [1e-3, 100], distortion k1, k2, p1 in [0, 1e-6] or none, and a random pose (OpenCV's generator,
// which gives up after 10 draws and may leave points behind the camera).
#ifndef OPENCV_POLY4_TEST_OPENCV_PROTOCOL_HPP
#define OPENCV_POLY4_TEST_OPENCV_PROTOCOL_HPP

#include "test_precomp.hpp"

namespace opencv_test {

enum { NONPLANAR = 0, PLANAR = 1, PLANAR_TAG = 2 };

inline vector<Point3f> protocolPoints(int kind, RNG& rng)
{
    vector<Point3f> points;
    if (kind == PLANAR_TAG)
    {
        const float h = rng.uniform(0.01f, 1.0f) / 2;
        points = {Point3f(-h, h, 0), Point3f(h, h, 0), Point3f(h, -h, 0), Point3f(-h, -h, 0)};
    }
    else if (kind == PLANAR)
    {
        // 30 points of the z = 0 square moved by a random pose: a plane in general position
        points.resize(30);
        Mat rvec, tvec;
        generatePose(vector<Point3d>(30), rvec, tvec, rng);
        Matx33d R;
        Rodrigues(rvec, R);
        for (Point3f& p : points)
        {
            const Vec3d q = R * Vec3d(rng.uniform(-1.f, 1.f), rng.uniform(-1.f, 1.f), 0) + Vec3d(tvec);
            p = Point3f(Vec3f(q));
        }
    }
    else
    {
        points.resize(500);
        for (Point3f& p : points)
            p = Point3f(rng.uniform(-1.f, 1.f), rng.uniform(-1.f, 1.f), rng.uniform(5.f, 10.f));
    }
    return points;
}

struct ProtocolCase
{
    Mat K, dist, rvecTrue, tvecTrue;
    vector<Point2d> projected;  //!< the true projections (double)
    bool inFront = true;        //!< every object point in front of the camera at the true pose
};

inline ProtocolCase protocolCase(const vector<Point3f>& points, bool distortion, RNG& rng)
{
    ProtocolCase c;
    c.K = Mat::zeros(3, 3, CV_64F);
    c.K.at<double>(0, 0) = rng.uniform(1e-3, 100.0);
    c.K.at<double>(1, 1) = rng.uniform(1e-3, 100.0);
    c.K.at<double>(0, 2) = rng.uniform(1e-3, 100.0);
    c.K.at<double>(1, 2) = rng.uniform(1e-3, 100.0);
    c.K.at<double>(2, 2) = 1;
    c.dist = Mat::zeros(4, 1, CV_64F);
    if (distortion)
        for (int i = 0; i < 3; i++)
            c.dist.at<double>(i) = rng.uniform(0.0, 1e-6);
    generatePose(toDouble(points), c.rvecTrue, c.tvecTrue, rng);
    projectPoints(toDouble(points), c.rvecTrue, c.tvecTrue, c.K, c.dist, c.projected);
    Matx33d R;
    Rodrigues(c.rvecTrue, R);
    for (const Point3f& p : points)
        c.inFront = c.inFront && (R * Vec3d(p.x, p.y, p.z) + Vec3d(c.tvecTrue))[2] > 0;
    return c;
}

}  // namespace opencv_test

#endif
