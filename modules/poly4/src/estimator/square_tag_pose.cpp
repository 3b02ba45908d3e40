#include "precomp.hpp"
#include "estimator/square_tag_pose.hpp"
#include "estimator/seed_search.hpp"
#include "geometry/camera_model.hpp"
#include "geometry/rotation.hpp"
#include "refine/square_tag_edges.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

double rotationAngle(const Vec3d& a, const double b[3])
{
    const Matx33d D = rotationOf(a.val).t() * rotationOf(b);
    const double c = std::max(-1.0, std::min(1.0, (trace(D) - 1) / 2));
    // acos loses digits near 0: the angle from the skew part there
    const double s = 0.5 * std::sqrt((D(2, 1) - D(1, 2)) * (D(2, 1) - D(1, 2)) + (D(0, 2) - D(2, 0)) * (D(0, 2) - D(2, 0)) +
                                     (D(1, 0) - D(0, 1)) * (D(1, 0) - D(0, 1)));
    return std::atan2(s, c);
}

// the lowest error, or the closest rotation to `previous` among the solutions within
// kTagAmbiguityFactor of it (errors sorted: index 0 is the lowest)
int pickSolution(const SquareTagEstimate& e, const double* previous)
{
    if (e.rvecs.empty())
        return -1;
    int closest = 0;
    if (!previous)
        return closest;
    double closestAngle = rotationAngle(e.rvecs[0], previous);
    for (int i = 1; i < (int)e.rvecs.size(); i++)
    {
        const double angle = rotationAngle(e.rvecs[i], previous);
        if (e.errors[i] <= kTagAmbiguityFactor * e.errors[0] && angle < closestAngle)
        {
            closest = i;
            closestAngle = angle;
        }
    }
    return closest;
}

// the RMS corner error of a pose, per coordinate (solvePnPGeneric's measure)
double cornerError(const PnPInput& corners, const CameraModel& model, const Vec3d& r, const Vec3d& t)
{
    const Matx33d R = rotationOf(r.val);
    double sum = 0;
    for (size_t i = 0; i < corners.objectPoints.size(); i++)
    {
        const Vec3d X = R * corners.objectPoints[i] + t;
        double uv[2];
        projectCameraPoint(model, X.val, uv);
        const double dx = uv[0] - corners.imagePoints[i][0], dy = uv[1] - corners.imagePoints[i][1];
        sum += dx * dx + dy * dy;
    }
    return std::sqrt(sum / (2 * corners.objectPoints.size()));
}

}  // namespace

bool estimateSquareTag(const PnPInput& corners, const Mat& gray, double tagSize, int borderCells,
                       const double* previousRvec, SquareTagEstimate& out)
{
    out = SquareTagEstimate();
    const Poly4Solutions solutions = solveSeedSearch(corners, SolverFamily::LehaviOsserman, kMaxGenericSolutions,
                                                     nullptr, std::pmr::get_default_resource());
    for (const Poly4Solution& s : solutions)
    {
        out.rvecs.push_back(Vec3d(s.params[0], s.params[1], s.params[2]));
        out.tvecs.push_back(Vec3d(s.params[3], s.params[4], s.params[5]));
        out.errors.push_back(s.rms);
    }
    out.picked = pickSolution(out, previousRvec);
    if (out.picked < 0)
        return false;
    out.rvec = out.rvecs[out.picked];
    out.tvec = out.tvecs[out.picked];
    out.rms = out.errors[out.picked];
    if (gray.empty() || borderCells <= 0)
        return true;
    CameraModel model;
    model.set(corners.cameraMatrix, corners.distCoeffs);
    Vec3d r = out.rvec, t = out.tvec;
    if (refineSquareTagEdges(gray, tagSize, borderCells, model, r, t))
    {
        out.rvec = r;
        out.tvec = t;
        out.rms = cornerError(corners, model, r, t);
        out.refinedOnBorder = true;
    }
    return true;
}

}}}  // namespace cv::poly4::detail
