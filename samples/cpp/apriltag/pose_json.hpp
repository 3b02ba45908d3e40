// The AprilTag sample's --json file, which samples/python/apriltag_pose.py writes identically.
#ifndef POLY4_SAMPLES_POSE_JSON_HPP
#define POLY4_SAMPLES_POSE_JSON_HPP

#include "camera_file.hpp"
#include "tag_io.hpp"

#include <string>
#include <vector>

namespace tag_samples {

/** @brief Writes {"camera", "units", "images": [{"file", "detections": [...]}]}.

"camera" holds camera_matrix (3x3, row by row) and distortion_coefficients; each detection holds id,
family, hamming, decision_margin, tag_size (metres), corners (AprilTag's order, OpenCV's pixel
convention), refined_on_border, solutions (both planar poses: rvec, tvec, rms) and, when a pose was
found, the reported one: rvec, tvec, R (3x3, row by row), quaternion (w, x, y, z) and rms (pixels, on
the corners). Numbers have 17 significant digits; a number that is not finite is written null.
Throws UsageError when the file cannot be written. */
void writePoseJson(const std::string& path, const Camera& camera, const std::string& family,
                   const std::vector<ImageResult>& images);

}  // namespace tag_samples

#endif
