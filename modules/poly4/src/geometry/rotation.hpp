// Internal: rotation matrix <-> angle-axis (Rodrigues) without cv::Mat: Ceres' conversions, and a
// shorter one from the matrix for angles below 148 degrees.
#ifndef OPENCV_POLY4_ROTATION_HPP
#define OPENCV_POLY4_ROTATION_HPP

#include <opencv2/core.hpp>
#include <ceres/rotation.h>

namespace cv { namespace poly4 { namespace detail {

inline Matx33d rotationOf(const double rvec[3])
{
    Matx33d R;
    ceres::AngleAxisToRotationMatrix(rvec, ceres::RowMajorAdapter3x3(R.val));
    return R;
}

//! the rotation vector of R: from its skew part v = 2 sin(theta) axis and its trace 1 + 2 cos(theta)
//! while theta is below 148 degrees (cos theta > -0.85; no quaternion on the way), through Ceres'
//! quaternion route beyond, where the skew part vanishes and loses precision; the two agree to
//! rounding (a test covers every angle, both sides of the switch)
inline void rotationVectorOf(const Matx33d& R, double rvec[3])
{
    const double v[3] = {R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)};
    const double c2 = R(0, 0) + R(1, 1) + R(2, 2) - 1;  // 2 cos(theta)
    if (c2 > -1.7)                                     // cos(theta) > -0.85
    {
        const double s2 = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);  // 2 sin(theta)
        // theta / (2 sin theta), 1/2 in the limit
        const double k = s2 > 0 ? std::atan2(s2, c2) / s2 : 0.5;
        for (int i = 0; i < 3; i++)
            rvec[i] = k * v[i];
        return;
    }
    ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(R.val), rvec);
}

inline void toParams(const Matx33d& R, const Vec3d& t, double params[6])
{
    rotationVectorOf(R, params);
    for (int k = 0; k < 3; k++)
        params[3 + k] = t[k];
}

}}}  // namespace cv::poly4::detail

#endif
