// A simulated arm with a camera looking at a planar calibration grid, as in the E3Q3 appendix's hand-eye
// experiments (A.3): stations whose camera looks at the grid from 0.6-1.0 m within 30 degrees of its
// normal, the gripper's poses that mount that camera through X, and the motions between stations,
// from the true poses or from the grid's image through solvePnP. Shared by the tests, perf/ and the study.
#ifndef OPENCV_POLY4_TEST_HAND_EYE_STATIONS_HPP
#define OPENCV_POLY4_TEST_HAND_EYE_STATIONS_HPP

#include "p4pf_scenes.hpp"

#include <opencv2/poly4/pose_module.hpp>

namespace poly4_data {

//! a rigid transformation x' = R x + t
struct Rigid
{
    cv::Matx33d R = cv::Matx33d::eye();
    cv::Vec3d t;
    Rigid inv() const { return {R.t(), -(R.t() * t)}; }
    Rigid operator*(const Rigid& o) const { return {R * o.R, R * o.t + t}; }
};

struct Stations
{
    Rigid X;                                 //!< gripper to camera, x_cam = X x_grip
    std::vector<Rigid> gripperToBase;        //!< the arm's poses
    std::vector<Rigid> targetToCamera;       //!< the grid in each camera (true)
    std::vector<cv::Point3d> grid;           //!< the grid's points in its own frame (z = 0)
};

//! the 16 x 16 grid, 2 cm apart, centred on its origin
inline std::vector<cv::Point3d> calibrationGrid()
{
    std::vector<cv::Point3d> g;
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 16; j++)
            g.push_back(cv::Point3d(0.02 * (i - 7.5), 0.02 * (j - 7.5), 0));
    return g;
}

//! a camera at 0.6-1.0 m from the grid's centre, within 30 degrees of its normal, looking at it, rolled at random
inline Rigid cameraLookingAtGrid(cv::RNG& rng)
{
    const double tilt = rng.uniform(0.0, 30.0) * CV_PI / 180, azimuth = rng.uniform(0.0, 2 * CV_PI);
    const double d = rng.uniform(0.6, 1.0);
    const cv::Vec3d centre(d * std::sin(tilt) * std::cos(azimuth), d * std::sin(tilt) * std::sin(azimuth), -d * std::cos(tilt));
    const cv::Vec3d z = -centre / cv::norm(centre);  // the optical axis, toward the grid's centre
    cv::Vec3d up(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
    const cv::Vec3d x = cv::normalize(up.cross(z)), y = z.cross(x);
    // camera to target: columns x, y, z; target to camera is its inverse
    const cv::Matx33d camToTarget(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);
    return Rigid{camToTarget, centre}.inv();
}

//! `count` stations; the grid sits at a random pose in the base frame, X is random (10 cm, any rotation)
inline Stations randomStations(cv::RNG& rng, int count)
{
    Stations s;
    s.grid = calibrationGrid();
    s.X = Rigid{randomRotation(rng, 0, CV_PI),
                cv::Vec3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(0.0, 0.15))};
    const Rigid targetToBase{randomRotation(rng, 0, CV_PI), cv::Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 0)};
    for (int k = 0; k < count; k++)
    {
        const Rigid targetToCamera = cameraLookingAtGrid(rng);
        // x_base = targetToBase x_target = G X^-1 x_cam, so G = targetToBase targetToCamera^-1 X
        s.targetToCamera.push_back(targetToCamera);
        s.gripperToBase.push_back(targetToBase * targetToCamera.inv() * s.X);
    }
    return s;
}

//! the grid's pose in each camera recovered by solvePnP from its image (f = 800, 640 x 480) with `noise` px
inline std::vector<Rigid> observedTargets(cv::RNG& rng, const Stations& s, double noise)
{
    const cv::Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    std::vector<Rigid> out;
    for (const Rigid& T : s.targetToCamera)
    {
        cv::Vec3d r;
        cv::Rodrigues(T.R, r);
        std::vector<cv::Point2d> image;
        cv::projectPoints(s.grid, r, T.t, K, cv::noArray(), image);
        for (auto& p : image)
            p += cv::Point2d(rng.gaussian(noise), rng.gaussian(noise));
        cv::Vec3d rv = r, tv = T.t;  // solvePnP from the true pose: the least-squares pose near it
        cv::solvePnP(s.grid, image, K, cv::noArray(), rv, tv, true, cv::SOLVEPNP_ITERATIVE);
        Rigid e;
        cv::Rodrigues(rv, e.R);
        e.t = tv;
        out.push_back(e);
    }
    return out;
}

//! motion i (station i + 1 against station 0): the camera's A = T_0 T_i^-1, the gripper's t_B = R_0^T (p_i - p_0)
inline void motionsFrom(const Stations& s, const std::vector<Rigid>& targets, std::vector<cv::Matx33d>& RA,
                        std::vector<cv::Vec3d>& tA, std::vector<cv::Vec3d>& tB)
{
    RA.clear();
    tA.clear();
    tB.clear();
    for (size_t i = 1; i < targets.size(); i++)
    {
        const Rigid A = targets[0] * targets[i].inv();
        RA.push_back(A.R);
        tA.push_back(A.t);
        const Rigid B = s.gripperToBase[0].inv() * s.gripperToBase[i];
        tB.push_back(B.t);
    }
}

}  // namespace poly4_data

#endif
