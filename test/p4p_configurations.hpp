// P4P configurations with several exact poses, for the tests of both P4P solvers:
//  - Table 1 of Gao & Tang: ABC equilateral of side 1, D at distance sqrt(13)/6 from each (height
//    1/6 over the centroid); seen from the axis point 1 below the plane, the rays to A, B, C are 30
//    degrees off the ray to D and 120 degrees apart around it. System (1) has five solutions; four
//    are poses (proper rotations) for this image: the true one, |PA| = |PB| = |PC| = 2/sqrt(3) and
//    |PD| = 7/6, and three with one of |PA|, |PB|, |PC| equal to 1/(2 sqrt(3)), the others 2/sqrt(3),
//    and |PD| = 5/6. (The fifth, |PD| = 5/6 with all three 2/sqrt(3), is the mirror image of the true
//    pose: it sees A, B, C in the opposite cyclic order.)
#ifndef OPENCV_POLY4_TEST_P4P_CONFIGURATIONS_HPP
#define OPENCV_POLY4_TEST_P4P_CONFIGURATIONS_HPP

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

}  // namespace p4p_configurations

#endif
