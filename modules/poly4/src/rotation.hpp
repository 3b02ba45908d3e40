// Internal: rotation matrix <-> angle-axis (Rodrigues) without cv::Mat, through Ceres' conversions.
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

inline void toParams(const Matx33d& R, const Vec3d& t, double params[6])
{
    ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(R.val), params);
    for (int k = 0; k < 3; k++)
        params[3 + k] = t[k];
}

}}}  // namespace cv::poly4::detail

#endif
