// Files of the AprilTag sample: the camera (OpenCV FileStorage, as OpenCV's calibration sample
// writes it), the renders' ground truth, and the JSON of the poses found.
#ifndef POLY4_SAMPLES_TAG_IO_HPP
#define POLY4_SAMPLES_TAG_IO_HPP

#include "tag_pose.hpp"

#include <map>
#include <stdexcept>
#include <string>

namespace tag_samples {

//! An expected failure (bad file, bad option): main prints the message and exits with status 2.
struct UsageError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

struct Camera
{
    cv::Matx33d matrix;
    cv::Mat distortion;  // CV_64F row, possibly empty
};

//! `camera_matrix` (3x3) and `distortion_coefficients` (4, 5, 8, 12 or 14 numbers, or absent).
Camera readCamera(const std::string& path);

//! The tag's pose as one detection of one image reports it.
struct TagDetection
{
    int id = -1;
    TagCorners corners;                   // OpenCV's pixel convention
    std::vector<TagSolution> solutions;   // both planar poses, lowest error first
    int picked = -1;                      // index into solutions, -1 when none was found
    TagSolution pose;                     // the reported pose: solutions[picked], refined on the border
    bool onBorder = false;                // whether the border refinement took
};

struct ImageResult
{
    std::string file;
    std::vector<TagDetection> detections;
};

//! {"images": [{"file", "detections": [{"id", "corners", "rvec", "tvec", "rms", "refined_on_border",
//! "solutions": [...]}]}]}: rvec / tvec / rms the reported pose, solutions solvePnPGeneric's; corners
//! in AprilTag's order and OpenCV's pixel convention; numbers with 17 significant digits.
void writeJson(const std::string& path, const std::vector<ImageResult>& images);

struct TruthTag
{
    int id;
    cv::Vec3d rvec, tvec;
};

//! The renders' ground_truth.json (samples/data/render_apriltags.py): image file name -> its tags.
struct GroundTruth
{
    double tagSize = 0;
    std::map<std::string, std::vector<TruthTag>> images;
    const TruthTag* find(const std::string& file, int id) const;
};
GroundTruth readGroundTruth(const std::string& path);

}  // namespace tag_samples

#endif
