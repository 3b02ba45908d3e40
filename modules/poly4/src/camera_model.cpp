#include "precomp.hpp"
#include "camera_model.hpp"

namespace cv { namespace poly4 { namespace detail {

void CameraModel::set(const Matx33d& K, const std::vector<double>& dist)
{
    // skew and the last row are ignored, as cv::projectPoints and cv::undistortPoints do
    fx = K(0, 0);
    fy = K(1, 1);
    cx = K(0, 2);
    cy = K(1, 2);
    std::fill(k, k + 14, 0.0);
    std::copy(dist.begin(), dist.end(), k);
    distorted = std::any_of(k, k + 14, [](double v) { return v != 0; });
    tilted = k[12] != 0 || k[13] != 0;
    tilt = Matx33d::eye();
    if (tilted)
    {
        // the same matrix as OpenCV's computeTiltProjectionMatrix(tau_x, tau_y)
        const double cX = std::cos(k[12]), sX = std::sin(k[12]), cY = std::cos(k[13]), sY = std::sin(k[13]);
        const Matx33d rotX(1, 0, 0, 0, cX, sX, 0, -sX, cX);
        const Matx33d rotY(cY, 0, -sY, 0, 1, 0, sY, 0, cY);
        const Matx33d rotXY = rotY * rotX;
        const Matx33d projZ(rotXY(2, 2), 0, -rotXY(0, 2), 0, rotXY(2, 2), -rotXY(1, 2), 0, 0, 1);
        tilt = projZ * rotXY;
    }
}

}}}  // namespace cv::poly4::detail
