#ifndef OPENCV_POLY4_TEST_PRECOMP_HPP
#define OPENCV_POLY4_TEST_PRECOMP_HPP

#include <gtest/gtest.h>

#include <opencv2/poly4.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

namespace opencv_test {

using namespace cv;
using std::vector;

// Runs `f` and checks that it throws a cv::Exception whose message contains `needle`.
template <typename F>
void expectCvError(F f, const std::string& needle)
{
    try
    {
        f();
        ADD_FAILURE() << "no cv::Exception thrown, expected one mentioning '" << needle << "'";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
            << "message '" << e.what() << "' does not mention '" << needle << "'";
    }
}

// A pose that puts every point in front of the camera, drawn like OpenCV's test_solvepnp_ransac.cpp.
inline void generatePose(const vector<Point3d>& points, Mat& rvec, Mat& tvec, RNG& rng)
{
    rvec.create(3, 1, CV_64F);
    tvec.create(3, 1, CV_64F);
    for (int trial = 0; trial < 10; trial++)
    {
        for (int i = 0; i < 3; i++)
        {
            rvec.at<double>(i) = rng.uniform(1e-3, 1.0);
            tvec.at<double>(i) = (i == 2) ? rng.uniform(1e-2, 1.0) : rng.uniform(-1.0, 1.0);
        }
        Matx33d R;
        Rodrigues(rvec, R);
        bool front = true;
        for (const Point3d& p : points)
            front = front && (R * Vec3d(p) + Vec3d(tvec))[2] > 0;
        if (front)
            return;
    }
}

inline vector<Point3d> toDouble(const vector<Point3f>& v)
{
    return vector<Point3d>(v.begin(), v.end());
}

}  // namespace opencv_test

#endif
