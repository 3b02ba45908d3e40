// N random non-planar 4-tuples for the batch core, shared by the tests and the benchmarks: points in
// [-1,1]^3 under a random rotation at depth 4-8, rays (x, y, 1) with `noise` px of noise at f = 800.
#ifndef OPENCV_POLY4_TEST_RANDOM_QUADS_HPP
#define OPENCV_POLY4_TEST_RANDOM_QUADS_HPP

#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/core.hpp>

namespace poly4_data {

//! a random rotation (its rvec in [-3, 3]^3) and a translation in [-1, 1]^2 x [4, 8]: every random
//! 4-tuple of the tests and benchmarks is drawn at such a pose
inline void randomPose(cv::RNG& rng, cv::Matx33d& R, cv::Vec3d& T)
{
    cv::Rodrigues(cv::Vec3d(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)), R);
    T = cv::Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(4.0, 8.0));
}

//! a random object point in [-1, 1]^3
inline cv::Vec3d randomPoint(cv::RNG& rng)
{
    return cv::Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
}

inline void randomQuads(int n, double noise, uint64 seed, cv::Mat& P, cv::Mat& L)
{
    using namespace cv;
    RNG rng(seed);
    P.create(n, 12, CV_64F);
    L.create(n, 12, CV_64F);
    for (int t = 0; t < n; t++)
    {
        Matx33d R;
        Vec3d T;
        randomPose(rng, R, T);
        for (int i = 0; i < 4; i++)
        {
            const Vec3d p = randomPoint(rng);
            const Vec3d X = R * p + T;
            const double x = X[0] / X[2] + rng.gaussian(noise) / 800, y = X[1] / X[2] + rng.gaussian(noise) / 800;
            for (int k = 0; k < 3; k++)
                P.at<double>(t, 3 * i + k) = p[k];
            L.at<double>(t, 3 * i) = x;
            L.at<double>(t, 3 * i + 1) = y;
            L.at<double>(t, 3 * i + 2) = 1;
        }
    }
}

}  // namespace poly4_data

#endif
