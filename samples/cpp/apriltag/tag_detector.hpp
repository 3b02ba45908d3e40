// The AprilTag 3 detector for one family, owned (created and destroyed with the object), with the
// settings of Debian's python3-apriltag binding, so that the C++ and Python samples see the same corners.
#ifndef POLY4_SAMPLES_TAG_DETECTOR_HPP
#define POLY4_SAMPLES_TAG_DETECTOR_HPP

#include <opencv2/core.hpp>

#include <string>
#include <vector>

struct apriltag_detector;
struct apriltag_family;
struct apriltag_detection;
struct zarray;

namespace tag_samples {

//! The family names libapriltag 3.3 knows.
std::vector<std::string> tagFamilyNames();

class TagDetector
{
public:
    //! Throws UsageError for an unknown family (the message lists the known ones).
    explicit TagDetector(const std::string& family);
    ~TagDetector();
    TagDetector(const TagDetector&) = delete;
    TagDetector& operator=(const TagDetector&) = delete;

    //! Detections in an 8-bit grayscale image; valid until the next call.
    const std::vector<apriltag_detection*>& detect(const cv::Mat& gray);

private:
    void clear();
    std::string family_;
    apriltag_detector* detector_ = nullptr;
    apriltag_family* tagFamily_ = nullptr;
    zarray* raw_ = nullptr;
    std::vector<apriltag_detection*> detections_;
};

}  // namespace tag_samples

#endif
