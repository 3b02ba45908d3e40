#include "tag_pose.hpp"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>

namespace tag_samples {

std::vector<cv::Point3d> tagObjectPoints(double tagSize)
{
    const double h = tagSize / 2;
    return {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
}

cv::Point2d aprilTagToOpenCVPixel(const double p[2])
{
    return cv::Point2d(p[0] - 0.5, p[1] - 0.5);
}

double rotationAngleDeg(const cv::Vec3d& rvecA, const cv::Vec3d& rvecB)
{
    cv::Matx33d Ra, Rb;
    cv::Rodrigues(rvecA, Ra);
    cv::Rodrigues(rvecB, Rb);
    const cv::Matx33d D = Ra.t() * Rb;
    const double c = std::max(-1.0, std::min(1.0, (cv::trace(D) - 1) / 2));
    // acos loses digits near 0: the angle from the skew part there
    const double s = 0.5 * std::sqrt((D(2, 1) - D(1, 2)) * (D(2, 1) - D(1, 2)) + (D(0, 2) - D(2, 0)) * (D(0, 2) - D(2, 0)) +
                                     (D(1, 0) - D(0, 1)) * (D(1, 0) - D(0, 1)));
    return std::atan2(s, c) * 180 / CV_PI;
}

double tagWidthPx(const TagCorners& corners)
{
    double sum = 0;
    for (int i = 0; i < 4; i++)
        sum += cv::norm(corners[(i + 1) % 4] - corners[i]);
    return sum / 4;
}

}  // namespace tag_samples
