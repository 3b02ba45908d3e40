// The camera of the AprilTag sample, read from a file: OpenCV FileStorage (YAML, XML or JSON, as
// OpenCV's calibration sample writes it) or ROS camera_info YAML (camera_calibration_parsers' format).
#ifndef POLY4_SAMPLES_CAMERA_FILE_HPP
#define POLY4_SAMPLES_CAMERA_FILE_HPP

#include <opencv2/core.hpp>

#include <string>

namespace tag_samples {

struct Camera
{
    cv::Matx33d matrix;
    cv::Mat distortion;  // CV_64F row, possibly empty
};

//! `camera_matrix` (3x3) and `distortion_coefficients` (4, 5, 8, 12 or 14 numbers, or absent), as
//! !!opencv-matrix nodes or as ROS's {rows, cols, data} maps. Throws UsageError (one line saying what
//! is wrong) for a file that is neither, and for ROS's equidistant (fisheye) model, which is not OpenCV's.
Camera readCamera(const std::string& path);

}  // namespace tag_samples

#endif
