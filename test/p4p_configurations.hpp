// P4P configurations with several exact poses, for the tests of both P4P solvers:
//  - Table 1 of Gao & Tang: ABC equilateral of side 1, D at distance sqrt(13)/6 from each (height
//    1/6 over the centroid); seen from the axis point 1 below the plane, the rays to A, B, C are 30
//    degrees off the ray to D and 120 degrees apart around it. System (1) has five solutions; four
//    are poses (proper rotations) for this image: the true one, |PA| = |PB| = |PC| = 2/sqrt(3) and
//    |PD| = 7/6, and three with one of |PA|, |PB|, |PC| equal to 1/(2 sqrt(3)), the others 2/sqrt(3),
//    and |PD| = 5/6. (The fifth, |PD| = 5/6 with all three 2/sqrt(3), is the mirror image of the true
//    pose: it sees A, B, C in the opposite cyclic order.)
//  - two-pose configurations: a triangle ABC seen from a random pose, a second P3P solution of ABC
//    for the same image, and D where the two cameras' rays of one image direction meet (a direction
//    on the conic d^T E d = 0 of their essential matrix), off the plane ABC and in front of both.
#ifndef OPENCV_POLY4_TEST_P4P_CONFIGURATIONS_HPP
#define OPENCV_POLY4_TEST_P4P_CONFIGURATIONS_HPP

#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/core.hpp>

#include <cmath>
#include <vector>

namespace p4p_configurations {

struct Table1
{
    cv::Vec3d objectPoints[4];           //!< A, B, C, D
    cv::Vec3d rays[4];                   //!< normalized image points (x, y, 1), K = I, seen from below
    std::vector<cv::Vec4d> poseDistances;  //!< the four poses' |PA|, |PB|, |PC|, |PD|, the true one first

    std::vector<cv::Point3d> object() const
    {
        return std::vector<cv::Point3d>(objectPoints, objectPoints + 4);
    }
    std::vector<cv::Point2d> image() const
    {
        std::vector<cv::Point2d> out;
        for (const cv::Vec3d& r : rays)
            out.push_back(cv::Point2d(r[0], r[1]));
        return out;
    }
};

inline Table1 table1()
{
    Table1 t;
    const double R = 1 / std::sqrt(3.0);  // circumradius of the unit equilateral triangle
    for (int i = 0; i < 3; i++)
    {
        const double a = 2 * CV_PI * i / 3;
        t.objectPoints[i] = cv::Vec3d(R * std::cos(a), R * std::sin(a), 0);
    }
    t.objectPoints[3] = cv::Vec3d(0, 0, 1.0 / 6);
    // the camera at (0, 0, -1) looking along +z: R = I, t = (0, 0, 1)
    for (int i = 0; i < 4; i++)
    {
        const cv::Vec3d X = t.objectPoints[i] + cv::Vec3d(0, 0, 1);
        t.rays[i] = X / X[2];
    }
    const double onAxis = 2 / std::sqrt(3.0), near = 1 / (2 * std::sqrt(3.0));
    t.poseDistances = {cv::Vec4d(onAxis, onAxis, onAxis, 7.0 / 6), cv::Vec4d(near, onAxis, onAxis, 5.0 / 6),
                       cv::Vec4d(onAxis, near, onAxis, 5.0 / 6), cv::Vec4d(onAxis, onAxis, near, 5.0 / 6)};
    return t;
}

struct TwoPoses
{
    std::vector<cv::Point3d> object;  //!< A, B, C, D
    std::vector<cv::Point2d> image;   //!< pixels, camera matrix K
    cv::Matx33d R[2];
    cv::Vec3d t[2];
};

// cv::solveP3P's solution made exact by Levenberg-Marquardt on the three points (six equations in six
// unknowns; its solutions are good to about 1e-6); false where it does not reproject to 1e-10
inline bool exactP3PPose(const std::vector<cv::Point3d>& tri, const std::vector<cv::Point2d>& triImage,
                         const cv::Matx33d& K, const cv::Mat& rvec, const cv::Mat& tvec, cv::Matx33d& R, cv::Vec3d& t)
{
    using namespace cv;
    Mat r2 = rvec.clone(), t2m = tvec.clone();
    solvePnPRefineLM(tri, triImage, K, noArray(), r2, t2m, TermCriteria(TermCriteria::COUNT, 50, 0));
    std::vector<Point2d> reprojected;
    projectPoints(tri, r2, t2m, K, noArray(), reprojected);
    if (!(cv::norm(reprojected, triImage, NORM_INF) < 1e-10))
        return false;
    Rodrigues(r2, R);
    t = Vec3d(t2m);
    return true;
}

// whether every object point is in front of both cameras and inside the 640 x 480 image
inline bool visibleFromBoth(const TwoPoses& c, const cv::Matx33d& R1, const cv::Vec3d& t1, const cv::Matx33d& R2,
                            const cv::Vec3d& t2)
{
    bool ok = true;
    for (const cv::Point2d& p : c.image)
        ok = ok && p.x > 0 && p.x < 640 && p.y > 0 && p.y < 480;
    for (const cv::Point3d& p : c.object)
        ok = ok && (R1 * cv::Vec3d(p) + t1)[2] > 0 && (R2 * cv::Vec3d(p) + t2)[2] > 0;
    return ok;
}

// a fourth point D whose image is the same from both poses of the triangle (on both cameras' ray of one
// image direction d: d^T [t]x R d = 0), far enough off the triangle's plane; up to 20 random attempts
inline bool fourthPoint(cv::RNG& rng, const cv::Matx33d& K, const std::vector<cv::Point3d>& tri, const cv::Matx33d& R1,
                        const cv::Vec3d& t1, const cv::Matx33d& R2, const cv::Vec3d& t2, double minHeight, TwoPoses& out)
{
    using namespace cv;
    const double size = cv::norm(tri[1] - tri[0]) + cv::norm(tri[2] - tri[1]) + cv::norm(tri[0] - tri[2]);
    const Vec3d normal = normalize(Vec3d(tri[1] - tri[0]).cross(Vec3d(tri[2] - tri[0])));
    // camera 2 from camera 1: X2 = R X1 + t
    const Matx33d R = R2 * R1.t();
    const Vec3d t = t2 - R * t1;
    const Matx33d tx(0, -t[2], t[1], t[2], 0, -t[0], -t[1], t[0], 0);
    const Matx33d E = tx * R, S = 0.5 * (E + E.t());
    for (int attempt = 0; attempt < 20; attempt++)
    {
        const double x = (rng.uniform(40.0, 600.0) - K(0, 2)) / K(0, 0);
        const double qa = S(1, 1), qb = 2 * (S(0, 1) * x + S(1, 2)), qc = S(0, 0) * x * x + 2 * S(0, 2) * x + S(2, 2);
        const double disc = qb * qb - 4 * qa * qc;
        if (!(disc >= 0) || std::abs(qa) < 1e-12)
            continue;
        const double y = (-qb + (rng.uniform(0, 2) ? 1 : -1) * std::sqrt(disc)) / (2 * qa);
        const Vec3d d(x, y, 1);
        // lambda d and mu d are the same point: mu d - lambda R d = t (least squares on 3 equations)
        const Matx32d A(d[0], -(R * d)[0], d[1], -(R * d)[1], d[2], -(R * d)[2]);
        Vec2d mu_lambda;
        solve(Mat(A), Mat(t), mu_lambda, DECOMP_SVD);
        const double mu = mu_lambda[0], lambda = mu_lambda[1];
        if (!(lambda > 0.5 && mu > 0.5))
            continue;
        const Vec3d D = R1.t() * (lambda * d - t1);
        if (std::abs((D - Vec3d(tri[0])).dot(normal)) < minHeight * size || cv::norm(D - Vec3d(tri[0])) > 3 * size)
            continue;
        out.object = tri;
        out.object.push_back(Point3d(D));
        projectPoints(out.object, Mat(R1), Mat(t1), K, noArray(), out.image);
        if (visibleFromBoth(out, R1, t1, R2, t2))
            return true;
    }
    return false;
}

/** Draws a configuration with two exact poses (the image of A, B, C, D is the same from both), with
every point in front of both cameras, D at least `minHeight` (relative to the triangle's size) off the
plane ABC and every image point within the image of K (640 x 480). False when this draw has none
(no second P3P solution far enough from the first, or no usable direction on the conic). */
inline bool twoPoseConfiguration(cv::RNG& rng, const cv::Matx33d& K, TwoPoses& out, double minHeight = 0.05)
{
    using namespace cv;
    std::vector<Point3d> tri(3);
    for (Point3d& p : tri)
        p = Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    Matx33d R1;
    Rodrigues(Vec3d(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)), R1);
    const Vec3d t1(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(3.0, 6.0));
    std::vector<Point2d> triImage;
    projectPoints(tri, Mat(R1), Mat(t1), K, noArray(), triImage);
    std::vector<Mat> rvecs, tvecs;
    const int n = solveP3P(tri, triImage, K, noArray(), rvecs, tvecs, SOLVEPNP_P3P);
    for (int s = 0; s < n; s++)
    {
        Matx33d R2;
        Vec3d t2;
        if (!exactP3PPose(tri, triImage, K, rvecs[s], tvecs[s], R2, t2) || cv::norm(R2 - R1) < 1e-3)
            continue;  // not exact, or the first pose itself
        if (fourthPoint(rng, K, tri, R1, t1, R2, t2, minHeight, out))
        {
            out.R[0] = R1;
            out.t[0] = t1;
            out.R[1] = R2;
            out.t[1] = t2;
            return true;
        }
    }
    return false;
}

}  // namespace p4p_configurations

#endif
