// Reading and checking the arrays the solvePnP family takes, with errors that name what is wrong.
#ifndef OPENCV_POLY4_INPUT_CHECKS_HPP
#define OPENCV_POLY4_INPUT_CHECKS_HPP

#include "core/pnp_input.hpp"

#include <opencv2/core.hpp>
#include "opencv2/poly4.hpp"

namespace cv { namespace poly4 { namespace detail {

/** Reads and checks the inputs of solvePnP-like functions; throws cv::Exception (StsBadArg,
StsBadSize, StsUnmatchedSizes, StsOutOfRange) naming `func` and the argument. */
void readPnPInput(const char* func, InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                  InputArray distCoeffs, int minPoints, PnPInput& out);

//! A square tag's four corners (as image points, named "corners" in errors) and cv::SOLVEPNP_IPPE_SQUARE's
//! object points of side tagSize (checked positive), the camera and the distortion.
void readSquareTagInput(const char* func, InputArray corners, double tagSize, InputArray cameraMatrix,
                        InputArray distCoeffs, PnPInput& out);

//! Whether every one of the `count` numbers is finite (their exponent bits at once: cv::checkRange
//! costs more than the batch kernel)
bool allFinite(const double* values, size_t count);

//! Reads a pose (3x1 or 1x3 CV_32F/CV_64F rvec and tvec, finite) into params = (rvec, tvec).
void readPose(const char* func, InputArray rvec, InputArray tvec, double params[6]);

//! Checks RansacParams' threshold, confidence, maxIterations, seedsPerFamily, seedRejection,
//! unitingTolerance and final loss (not its solver); throws cv::Exception naming `func` and the field.
void checkRansacParams(const char* func, const RansacParams& params);

}}}  // namespace cv::poly4::detail

#endif
