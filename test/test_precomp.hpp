#ifndef OPENCV_POLY4_TEST_PRECOMP_HPP
#define OPENCV_POLY4_TEST_PRECOMP_HPP

// GoogleTest: the system's in the standalone build, OpenCV's ts (which bundles its own) inside
// OpenCV's build (modules/poly4/cmake/inside_opencv_tests.cmake defines POLY4_OPENCV_TS)
#ifdef POLY4_OPENCV_TS
#include <opencv2/ts.hpp>
#include <sstream>
#ifndef GTEST_SKIP
// ts's GoogleTest has no GTEST_SKIP; its test bodies report a cvtest::SkipTestException as skipped.
// `GTEST_SKIP() << why;` throws one, with the message, at the end of the statement.
namespace opencv_test {
struct SkipWithMessage
{
    std::ostringstream why;
    template <typename T>
    SkipWithMessage& operator<<(const T& v)
    {
        why << v;
        return *this;
    }
    ~SkipWithMessage() noexcept(false) { throw cvtest::SkipTestException(why.str()); }
};
}  // namespace opencv_test
#define GTEST_SKIP() ::opencv_test::SkipWithMessage()
#endif
#else
#include <gtest/gtest.h>
#endif

#include <opencv2/poly4.hpp>
#include <opencv2/poly4/pose_module.hpp>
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
