// The refinement on the current instruction set: the trivial loss through the dispatch table's
// TinySolver build, a robust loss through ceres::Solve (refine/refine_ceres.cpp).
#include "precomp.hpp"
#include "dispatch/refinement.hpp"
#include "dispatch/kernel_table.hpp"

#include <ceres/rotation.h>

namespace cv { namespace poly4 { namespace detail {

int refinePoseRt(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, Matx33d& R, Vec3d& t,
                 const RefineSettings& s, double* squaredError, bool* stopped)
{
    // the build of the current instruction-set row (the refinement's count does not change the row)
    return kernelsFor(1).refine(P, p, n, cam, R, t, s, squaredError, stopped);
}

int refinePose(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, double params[6],
               const RefineSettings& s)
{
    if (s.loss != REFINE_LOSS_TRIVIAL)
        return refinePoseRobust(P, p, n, cam, params, s);
    Matx33d R;
    ceres::AngleAxisToRotationMatrix(params, ceres::RowMajorAdapter3x3(R.val));
    Vec3d t(params[3], params[4], params[5]);
    const int iterations = refinePoseRt(P, p, n, cam, R, t, s);
    ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(static_cast<const double*>(R.val)), params);
    for (int k = 0; k < 3; k++)
        params[3 + k] = t[k];
    return iterations;
}

}}}  // namespace cv::poly4::detail
