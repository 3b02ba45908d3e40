// The tag families estimateSquareTagPose knows: the cells across the square through a detector's
// corners, which the border refinement needs.
#ifndef OPENCV_POLY4_API_SQUARE_TAG_FAMILIES_HPP
#define OPENCV_POLY4_API_SQUARE_TAG_FAMILIES_HPP

#include <string>

namespace cv { namespace poly4 { namespace detail {

//! The border's cells for `family` under `detector` (a SquareTagDetector): AprilTag's width_at_border
//! (0 for the reversed-border families, which are not refined), an ArUco dictionary's marker bits
//! plus two; -1 for a family the detector does not have.
int squareTagBorderCells(int detector, const std::string& family);

//! The family names of `detector`, comma-separated (for error messages).
std::string squareTagFamilyNames(int detector);

}}}  // namespace cv::poly4::detail

#endif
