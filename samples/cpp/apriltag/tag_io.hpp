// What the AprilTag sample finds in an image (TagDetection, ImageResult), and the renders' ground
// truth it is compared with (the camera file: camera_file.hpp; the --json output: pose_json.hpp).
#ifndef POLY4_SAMPLES_TAG_IO_HPP
#define POLY4_SAMPLES_TAG_IO_HPP

#include "camera_file.hpp"
#include "tag_pose.hpp"
#include "usage_error.hpp"

#include <map>
#include <string>

namespace tag_samples {

//! The tag's pose as one detection of one image reports it.
struct TagDetection
{
    int id = -1;
    int hamming = 0;                      // bits the detector corrected
    float decisionMargin = 0;             // the detector's confidence (AprilTag's decision_margin)
    double tagSize = 0;                   // metres; 0: none given for this id (no pose)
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
