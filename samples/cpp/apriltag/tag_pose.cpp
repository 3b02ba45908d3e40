#include "tag_pose.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/poly4.hpp>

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

std::vector<TagSolution> solveTagPoses(const TagCorners& corners, double tagSize, const cv::Matx33d& cameraMatrix,
                                       const cv::Mat& distCoeffs)
{
    const std::vector<cv::Point3d> object = tagObjectPoints(tagSize);
    const std::vector<cv::Point2d> image(corners.begin(), corners.end());
    std::vector<cv::Mat> rvecs, tvecs;
    std::vector<double> errors;
    const int found = cv::poly4::solvePnPGeneric(object, image, cameraMatrix, distCoeffs, rvecs, tvecs, false,
                                                 cv::poly4::SOLVEPNP_POLY4, cv::noArray(), cv::noArray(), errors);
    std::vector<TagSolution> solutions(found);
    for (int i = 0; i < found; i++)
    {
        solutions[i].rvec = cv::Vec3d(rvecs[i].ptr<double>());
        solutions[i].tvec = cv::Vec3d(tvecs[i].ptr<double>());
        solutions[i].rms = errors[i];
    }
    return solutions;
}

bool refineOnBorder(const cv::Mat& gray, const TagCorners& corners, double tagSize, int borderCells,
                    const cv::Matx33d& cameraMatrix, const cv::Mat& distCoeffs, TagSolution& solution)
{
    if (!cv::poly4::refineSquareTagPose(gray, tagSize, borderCells, cameraMatrix, distCoeffs, solution.rvec, solution.tvec))
        return false;
    std::vector<cv::Point2d> projected;
    cv::projectPoints(tagObjectPoints(tagSize), solution.rvec, solution.tvec, cameraMatrix, distCoeffs, projected);
    double sum = 0;
    for (int i = 0; i < 4; i++)
    {
        const cv::Point2d d = projected[i] - corners[i];
        sum += d.dot(d);
    }
    solution.rms = std::sqrt(sum / 4);
    return true;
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

int pickSolution(const std::vector<TagSolution>& solutions, const TagSolution* previous, double ambiguityFactor)
{
    if (solutions.empty())
        return -1;
    int best = 0;
    for (int i = 1; i < (int)solutions.size(); i++)
        if (solutions[i].rms < solutions[best].rms)
            best = i;
    if (!previous)
        return best;
    int closest = best;
    double closestAngle = rotationAngleDeg(solutions[best].rvec, previous->rvec);
    for (int i = 0; i < (int)solutions.size(); i++)
    {
        const double angle = rotationAngleDeg(solutions[i].rvec, previous->rvec);
        if (solutions[i].rms <= ambiguityFactor * solutions[best].rms && angle < closestAngle)
        {
            closest = i;
            closestAngle = angle;
        }
    }
    return closest;
}

double tagWidthPx(const TagCorners& corners)
{
    double sum = 0;
    for (int i = 0; i < 4; i++)
        sum += cv::norm(corners[(i + 1) % 4] - corners[i]);
    return sum / 4;
}

}  // namespace tag_samples
