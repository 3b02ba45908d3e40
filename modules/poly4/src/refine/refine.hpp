// Levenberg-Marquardt refinement of a pose on the pixel reprojection error, in Ceres: its settings, the
// robust build, the reprojection error. (refinePose, which picks the build: dispatch/refinement.hpp.)
#ifndef OPENCV_POLY4_REFINE_HPP
#define OPENCV_POLY4_REFINE_HPP

#include <functional>

#include "geometry/camera_model.hpp"

namespace cv { namespace poly4 { namespace detail {

struct RefineSettings
{
    int maxIterations = 20;
    double parameterTolerance = 1e-10;  //!< stop when |step| <= tol * (|params| + tol)
    //! also stop when a step changes the squared error by less than this fraction of its value before
    //! the step (ceres::Solver::Options::function_tolerance's meaning; 0: off)
    double relativeCostTolerance = 0;
    //! trivial loss: where relativeCostTolerance or maxIterations ended the run but a Gauss-Newton
    //! step would still lower the squared error by more than 1e-3 of it (a crawl along a narrow
    //! valley, as for nearly collinear points), go on without the cost stop for up to 100 iterations
    bool continueShortStops = false;
    int loss = 0;                       //!< a cv::poly4::RefineLoss
    double lossScale = 1.0;             //!< pixels
    //! if set (trivial loss only): the refinement stops as soon as it is at a pose (R, t), of this sum
    //! of squared pixel errors, for which this returns true; checked at the start and at every trial
    //! point that lowers the error (a start heading for a minimum found before stops on the way there)
    std::function<bool(const Matx33d& R, const Vec3d& t, double squaredError)> stopAt;
};

//! refinePose's robust loss (Huber or Cauchy, settings.loss): ceres::Solve with that LossFunction on
//! each point's 2-vector residual; params = (rvec, tvec) in place. Returns the number of iterations.
int refinePoseRobust(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, const CameraModel& camera,
                     double params[6], const RefineSettings& settings);

//! Sum of squared pixel reprojection errors of R, t; `inFront` tells whether every point has camera depth > 0.
double reprojectionSquaredError(const Vec3d* objectPoints, const Vec2d* imagePoints, int n, const CameraModel& camera,
                                  const Matx33d& R, const Vec3d& t, bool* inFront = nullptr);

}}}  // namespace cv::poly4::detail

#endif
