// Synthetic RANSAC scenes shared by the tests and the study program: an object of size 2 seen by an
// 800 px camera, tilted up to 60 degrees, with Gaussian pixel noise on the inliers and outliers drawn
// uniformly over the 640 x 480 image. Non-planar objects fill [-1, 1]^3 at depth 3-5, planar ones
// [-1, 1]^2 at depth 2-3: close enough that the pose of the ~15 inliers of 50 points at 70% outliers
// is determined to 1 degree at 1 px when the inliers are known (at depth 4-8 the true inliers alone
// miss that in 2% of the non-planar scenes and a fifth of the planar ones, a limit of the data that no
// RANSAC can pass).
#ifndef OPENCV_POLY4_TEST_RANSAC_SCENES_HPP
#define OPENCV_POLY4_TEST_RANSAC_SCENES_HPP

#include <opencv2/poly4/pose_module.hpp>

#include <vector>

namespace opencv_test {

struct RansacScene
{
    std::vector<cv::Point3d> objectPoints;
    std::vector<cv::Point2d> imagePoints;
    std::vector<int> inliers;  // the indices that are not outliers
    cv::Matx33d K = cv::Matx33d(800, 0, 320, 0, 800, 240, 0, 0, 1);
    cv::Vec3d rvec, tvec;
};

inline RansacScene makeRansacScene(cv::RNG& rng, int n, double outlierRate, double noise, bool planar)
{
    RansacScene s;
    cv::Vec3d axis(rng.gaussian(1.0), rng.gaussian(1.0), rng.gaussian(1.0));
    s.rvec = axis * (rng.uniform(0.0, 60.0) * CV_PI / 180 / cv::norm(axis));
    s.tvec = cv::Vec3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), planar ? rng.uniform(2.0, 3.0) : rng.uniform(3.0, 5.0));
    for (int i = 0; i < n; i++)
        s.objectPoints.push_back(cv::Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), planar ? 0.0 : rng.uniform(-1.0, 1.0)));
    cv::projectPoints(s.objectPoints, s.rvec, s.tvec, s.K, cv::noArray(), s.imagePoints);
    for (int i = 0; i < n; i++)
    {
        if (rng.uniform(0.0, 1.0) < outlierRate)
            s.imagePoints[i] = cv::Point2d(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));
        else
        {
            s.imagePoints[i] += cv::Point2d(rng.gaussian(noise), rng.gaussian(noise));
            s.inliers.push_back(i);
        }
    }
    return s;
}

//! rotation error (degrees) and translation error relative to the true translation's length
inline void ransacPoseErrors(const RansacScene& s, const cv::Vec3d& rvec, const cv::Vec3d& tvec, double& rotDeg,
                             double& transRel)
{
    cv::Matx33d R, Rt;
    cv::Rodrigues(rvec, R);
    cv::Rodrigues(s.rvec, Rt);
    cv::Vec3d d;
    cv::Rodrigues(R.t() * Rt, d);
    rotDeg = cv::norm(d) * 180 / CV_PI;
    transRel = cv::norm(tvec - s.tvec) / cv::norm(s.tvec);
}

}  // namespace opencv_test

#endif
