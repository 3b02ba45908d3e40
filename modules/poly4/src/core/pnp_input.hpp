// Internal: one pose problem as the solvers read it, shared by every layer from the estimator down
// (api/input_checks.hpp fills it from the caller's arrays).
#ifndef OPENCV_POLY4_CORE_PNP_INPUT_HPP
#define OPENCV_POLY4_CORE_PNP_INPUT_HPP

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

}}}  // namespace cv::poly4::detail

#endif
