// Random P4Pf and hand-eye problems, shared by the tests and the studies: four object points in
// [-1, 1]^3 (or on a plane) at a random pose, a focal length in [200, 3000] px, image points relative
// to the principal point; and two or more robot motions with their camera motions.
#ifndef OPENCV_POLY4_TEST_P4PF_SCENES_HPP
#define OPENCV_POLY4_TEST_P4PF_SCENES_HPP

#include "random_quads.hpp"
#include <vector>

namespace poly4_data {

struct FocalScene
{
    cv::Matx33d R;
    cv::Vec3d t;
    double f = 0;
    std::vector<cv::Vec3d> X;
    std::vector<cv::Vec2d> u;  //!< pixels, relative to the principal point
};

//! n points (4 for P4Pf), `noise` px of Gaussian noise; planar puts them on z = 0 in the object frame
inline FocalScene randomFocalScene(cv::RNG& rng, int n = 4, double noise = 0, bool planar = false)
{
    FocalScene s;
    randomPose(rng, s.R, s.t);
    s.f = rng.uniform(200.0, 3000.0);
    for (int i = 0; i < n; i++)
    {
        cv::Vec3d X = randomPoint(rng);
        if (planar)
            X[2] = 0;
        const cv::Vec3d c = s.R * X + s.t;
        s.X.push_back(X);
        s.u.push_back(cv::Vec2d(s.f * c[0] / c[2] + rng.gaussian(noise), s.f * c[1] / c[2] + rng.gaussian(noise)));
    }
    return s;
}

//! the largest of the rotation's entry error, the relative translation error and the relative focal error
inline double focalPoseError(const cv::Matx33d& R, const cv::Vec3d& t, double f, const FocalScene& s)
{
    return std::max(std::max(cv::norm(R - s.R, cv::NORM_INF), cv::norm(t - s.t) / cv::norm(s.t)),
                    std::abs(f - s.f) / s.f);
}

//! a hand-eye problem: X (gripper to camera), and motions i: the camera's (R_A, t_A) and the gripper's (R_B, t_B)
struct HandEyeScene
{
    cv::Matx33d RX;
    cv::Vec3d tX;
    std::vector<cv::Matx33d> RA, RB;
    std::vector<cv::Vec3d> tA, tB;
};

//! a random rotation by an angle in [minAngle, maxAngle] radians
inline cv::Matx33d randomRotation(cv::RNG& rng, double minAngle, double maxAngle)
{
    cv::Vec3d axis(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
    axis *= rng.uniform(minAngle, maxAngle) / cv::norm(axis);
    cv::Matx33d R;
    cv::Rodrigues(axis, R);
    return R;
}

//! motions B of the gripper (rotations of 10-90 degrees, translations in [-0.5, 0.5]^3 m), A = X B X^-1
inline HandEyeScene randomHandEyeScene(cv::RNG& rng, int motions = 2, const cv::Matx33d* RX = nullptr)
{
    HandEyeScene s;
    s.RX = RX ? *RX : randomRotation(rng, 0, CV_PI);
    s.tX = cv::Vec3d(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
    for (int i = 0; i < motions; i++)
    {
        const cv::Matx33d RB = randomRotation(rng, 10 * CV_PI / 180, 90 * CV_PI / 180);
        const cv::Vec3d tB(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
        // A X = X B: R_A = R_X R_B R_X^T, t_A = R_X t_B + t_X - R_A t_X
        const cv::Matx33d RA = s.RX * RB * s.RX.t();
        s.RA.push_back(RA);
        s.RB.push_back(RB);
        s.tA.push_back(s.RX * tB + s.tX - RA * s.tX);
        s.tB.push_back(tB);
    }
    return s;
}

}  // namespace poly4_data

#endif
