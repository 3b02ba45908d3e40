// Internal: OpenCV's output conventions of the solvePnP family (CV_64F unless the caller fixed the
// type or preallocated a float output; 3x1 vectors; one vector per solution for solvePnPGeneric).
#ifndef OPENCV_POLY4_API_OUTPUT_ARRAYS_HPP
#define OPENCV_POLY4_API_OUTPUT_ARRAYS_HPP

#include "api/input_checks.hpp"

#include <opencv2/core.hpp>

#include <vector>

namespace cv { namespace poly4 { namespace detail {

//! cv::solvePnPGeneric's convention for rvecs / tvecs: CV_64F unless the caller fixed the type; a
//! fixed-type vector<Vec3f/Vec3d> gets elements written in place. (Float outputs: see checkFitsFloat.)
void writeVectors(OutputArrayOfArrays out, const std::vector<Vec3d>& values);

//! cv::calibrateHandEye's convention for R / t outputs, for arrays of arrays: one CV_64F matrix per
//! value (vector<Mat>), or the values in place where the output is a vector of fixed-size elements
//! (vector<Matx33d>, vector<Vec3d>) whose element holds as many numbers.
void writeMatrices(OutputArrayOfArrays out, const std::vector<Mat>& values);

//! The depth writeVectors gives `out`: CV_64F unless the caller fixed the type.
int vectorsDepth(OutputArrayOfArrays out);

//! Generic's poses as float outputs will hold them: r (where floatR) and t (where floatT) rounded to
//! float, rms recomputed from the rounded poses, the three re-sorted by rms; a pose the rounding put
//! a point behind the camera in is dropped.
void roundPosesToFloat(const PnPInput& input, bool floatR, bool floatT, std::vector<Vec3d>& r, std::vector<Vec3d>& t,
                       std::vector<double>& rms);

//! cv::solvePnPGeneric's reprojectionError: one RMS value per solution, CV_32FC1 or CV_64FC1.
void writeErrors(OutputArray out, const std::vector<double>& rms, int defaultDepth);

//! Raises cv::Exception (StsOutOfRange) when a value does not fit a float: a result is never inf.
void checkFitsFloat(const double* v, int n);

//! The 3 values into the 3-element floating-point Mat m in place: element i in memory order when m is
//! continuous (3x1, 1x3, 1x1 3-channel), row i otherwise.
void store3(Mat& m, const double v[3]);

//! cv::solvePnP's convention for rvec / tvec: the depth of a preallocated output kept, CV_64F
//! otherwise, a 3x1 vector.
void writeVector3(OutputArray dst, const double v[3]);

}}}  // namespace cv::poly4::detail

#endif
