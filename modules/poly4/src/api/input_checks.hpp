// Reading and checking the arrays the solvePnP family takes, with errors that name what is wrong.
#ifndef OPENCV_POLY4_INPUT_CHECKS_HPP
#define OPENCV_POLY4_INPUT_CHECKS_HPP

#include <opencv2/core.hpp>

#include <memory_resource>
#include <vector>

namespace cv { namespace poly4 { namespace detail {

struct PnPInput
{
    //! the point arrays draw from `memory` (a caller's stack arena spares a 4-point call two allocations)
    explicit PnPInput(std::pmr::memory_resource* memory = std::pmr::get_default_resource())
        : objectPoints(memory), imagePoints(memory)
    {
    }
    std::pmr::vector<Vec3d> objectPoints;
    std::pmr::vector<Vec2d> imagePoints;  //!< pixels, as given
    Matx33d cameraMatrix;
    Vec<double, 14> distCoeffs;      //!< k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 tau_x tau_y, zeros where not given
};

/** Reads and checks the inputs of solvePnP-like functions; throws cv::Exception (StsBadArg,
StsBadSize, StsUnmatchedSizes, StsOutOfRange) naming `func` and the argument. */
void readPnPInput(const char* func, InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                  InputArray distCoeffs, int minPoints, PnPInput& out);

//! Whether every one of the `count` numbers is finite (their exponent bits at once: cv::checkRange
//! costs more than the batch kernel)
bool allFinite(const double* values, size_t count);

//! Reads a pose (3x1 or 1x3 CV_32F/CV_64F rvec and tvec, finite) into params = (rvec, tvec).
void readPose(const char* func, InputArray rvec, InputArray tvec, double params[6]);

}}}  // namespace cv::poly4::detail

#endif
