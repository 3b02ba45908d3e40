// Internal: a square tag's pose fitted to the image of its border's outer edge (the work of
// refineSquareTagPose, whose checks and outputs are api/square_tag.cpp's).
#ifndef OPENCV_POLY4_REFINE_SQUARE_TAG_EDGES_HPP
#define OPENCV_POLY4_REFINE_SQUARE_TAG_EDGES_HPP

#include "geometry/camera_model.hpp"

#include <opencv2/core.hpp>

namespace cv { namespace poly4 { namespace detail {

//! Refines r, t (the tag frame's pose: x right, y down, corners at +-tagSize/2) on the edge points of
//! the border (borderCells cells across) in the CV_8UC1 image `gray`. False where a round finds too
//! few edge points or the pose is not finite with the tag in front; r, t are then undefined.
bool refineSquareTagEdges(const Mat& gray, double tagSize, int borderCells, const CameraModel& model, Vec3d& r,
                          Vec3d& t);

}}}  // namespace cv::poly4::detail

#endif
