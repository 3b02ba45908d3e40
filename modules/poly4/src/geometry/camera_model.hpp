// OpenCV's pinhole camera with its distortion model (k1..k6, p1, p2, s1..s4, tau_x, tau_y), written
// once as a template so that the Ceres cost functor (Jets) and the plain evaluation share it.
#ifndef OPENCV_POLY4_CAMERA_MODEL_HPP
#define OPENCV_POLY4_CAMERA_MODEL_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace detail {

struct CameraModel
{
    double fx = 1, fy = 1, cx = 0, cy = 0;
    double k[14] = {};       //!< k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 tau_x tau_y (zeros where not given)
    bool distorted = false;  //!< any of k is non-zero
    bool rational = false;   //!< k4, k5 or k6 is non-zero (the radial factor has a denominator)
    bool thinPrism = false;  //!< s1..s4 is non-zero
    bool tilted = false;     //!< tau_x or tau_y is non-zero
    Matx33d tilt = Matx33d::eye();  //!< OpenCV's tilt projection matrix (computeTiltProjectionMatrix)

    //! Fills the model from a 3x3 double camera matrix and the 14 distortion coefficients (zeros where not given).
    void set(const Matx33d& K, const Vec<double, 14>& dist);
};

//! OpenCV's distortion of the normalized point (x, y) (a no-op for an undistorted model); T may be a Jet.
template <typename T>
inline void distortNormalized(const CameraModel& m, const T& x, const T& y, T& xd, T& yd)
{
    // (the terms of zero coefficients are left out: they add exact zeros, and a Jet division by 1 is
    // the costliest part of the common five-coefficient model)
    const double* k = m.k;
    const T r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
    T radial = T(1.0) + k[0] * r2 + k[1] * r4 + k[4] * r6;
    if (m.rational)
        radial = radial / (T(1.0) + k[5] * r2 + k[6] * r4 + k[7] * r6);
    const T a1 = T(2.0) * x * y, a2 = r2 + T(2.0) * x * x, a3 = r2 + T(2.0) * y * y;
    xd = x * radial + k[2] * a1 + k[3] * a2;
    yd = y * radial + k[2] * a3 + k[3] * a1;
    if (m.thinPrism)
    {
        xd = xd + k[8] * r2 + k[9] * r4;
        yd = yd + k[10] * r2 + k[11] * r4;
    }
    if (m.tilted)
    {
        const Matx33d& t = m.tilt;
        const T w = T(1.0) / (t(2, 0) * xd + t(2, 1) * yd + T(t(2, 2)));
        const T xt = (t(0, 0) * xd + t(0, 1) * yd + T(t(0, 2))) * w;
        const T yt = (t(1, 0) * xd + t(1, 1) * yd + T(t(1, 2))) * w;
        xd = xt;
        yd = yt;
    }
}

/** The normalized point (x, y) that distortNormalized maps to (xd, yd), by Newton's method. Returns
false where it does not converge (the model folds there, or the point is beyond its range). */
bool undistortNormalized(const CameraModel& m, double xd, double yd, double& x, double& y);

//! Pixel coordinates of the camera-frame point X (X[2] != 0), as cv::projectPoints computes them.
template <typename T>
inline void projectCameraPoint(const CameraModel& m, const T X[3], T uv[2])
{
    const T iz = T(1.0) / X[2];
    T x = X[0] * iz, y = X[1] * iz;
    if (m.distorted)
    {
        T xd, yd;
        distortNormalized(m, x, y, xd, yd);
        x = xd;
        y = yd;
    }
    uv[0] = m.fx * x + T(m.cx);
    uv[1] = m.fy * y + T(m.cy);
}

}}}  // namespace cv::poly4::detail

#endif
