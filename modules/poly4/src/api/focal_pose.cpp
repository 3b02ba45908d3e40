// solveP4Pf, solvePnPf and solvePnPfRansac: a pose with an unknown focal length (E3Q3's P4Pf).
#include "precomp.hpp"
#include "api/input_checks.hpp"
#include "api/output_arrays.hpp"
#include "estimator/focal_pose.hpp"

namespace cv { namespace poly4 {

namespace {

// the points, with the image points made relative to the principal point
struct FocalInput
{
    std::vector<Vec3d> X;
    std::vector<Vec2d> u;
};

FocalInput readFocalInput(const char* func, InputArray objectPoints, InputArray imagePoints, Point2d principalPoint,
                          int minPoints)
{
    if (!std::isfinite(principalPoint.x) || !std::isfinite(principalPoint.y))
        CV_Error_(Error::StsBadArg, ("%s: principalPoint must be finite (got (%g, %g))", func, principalPoint.x,
                                     principalPoint.y));
    detail::PnPInput in;
    const Matx33d K(1, 0, principalPoint.x, 0, 1, principalPoint.y, 0, 0, 1);
    detail::readPnPInput(func, objectPoints, imagePoints, K, noArray(), minPoints, in);
    FocalInput out;
    out.X.assign(in.objectPoints.begin(), in.objectPoints.end());
    for (const Vec2d& p : in.imagePoints)
        out.u.push_back(p - Vec2d(principalPoint.x, principalPoint.y));
    return out;
}

void writePose(const Matx33d& R, const Vec3d& t, OutputArray rvec, OutputArray tvec)
{
    Vec3d r;
    Rodrigues(R, r);
    detail::writeVector3(rvec, r.val);
    detail::writeVector3(tvec, t.val);
}

void writeFailure(OutputArray rvec, OutputArray tvec, double& focalLength)
{
    const double zeros[3] = {0, 0, 0};
    detail::writeVector3(rvec, zeros);
    detail::writeVector3(tvec, zeros);
    focalLength = 0;
}

}  // namespace

int solveP4Pf(InputArray objectPoints, InputArray imagePoints, OutputArrayOfArrays rvecs, OutputArrayOfArrays tvecs,
              OutputArray focalLengths, Point2d principalPoint)
{
    const char* func = "poly4::solveP4Pf";
    const FocalInput in = readFocalInput(func, objectPoints, imagePoints, principalPoint, 4);
    if (in.X.size() != 4)
        CV_Error_(Error::StsBadArg, ("%s: objectPoints and imagePoints must hold 4 points (got %d); solvePnPf takes more",
                                     func, static_cast<int>(in.X.size())));
    Matx33d R[e3q3::kMaxSolutions];
    Vec3d t[e3q3::kMaxSolutions];
    double f[e3q3::kMaxSolutions];
    const int n = e3q3::solveP4Pf(in.X.data(), in.u.data(), R, t, f);
    std::vector<Vec3d> r(n), tv(t, t + n);
    for (int i = 0; i < n; i++)
        Rodrigues(R[i], r[i]);
    detail::writeVectors(rvecs, r);
    detail::writeVectors(tvecs, tv);
    if (focalLengths.needed())
        Mat(n, 1, CV_64F, f).copyTo(focalLengths);
    return n;
}

bool solvePnPf(InputArray objectPoints, InputArray imagePoints, Point2d principalPoint, OutputArray rvec,
               OutputArray tvec, double& focalLength)
{
    const FocalInput in = readFocalInput("poly4::solvePnPf", objectPoints, imagePoints, principalPoint, 4);
    detail::FocalPose pose;
    if (!detail::estimateFocalPose(in.X.data(), in.u.data(), static_cast<int>(in.X.size()), pose))
    {
        writeFailure(rvec, tvec, focalLength);
        return false;
    }
    writePose(pose.R, pose.t, rvec, tvec);
    focalLength = pose.f;
    return true;
}

bool solvePnPfRansac(InputArray objectPoints, InputArray imagePoints, Point2d principalPoint, OutputArray rvec,
                     OutputArray tvec, double& focalLength, OutputArray inliers, const RansacParams& params)
{
    const char* func = "poly4::solvePnPfRansac";
    detail::checkRansacParams(func, params);
    if (inliers.needed() && inliers.fixedType() && inliers.type() != CV_32SC1)
        CV_Error_(Error::StsUnsupportedFormat, ("%s: inliers must be able to hold CV_32SC1 indices (its fixed type is %s)",
                                                func, typeToString(inliers.type()).c_str()));
    const FocalInput in = readFocalInput(func, objectPoints, imagePoints, principalPoint, 4);
    detail::FocalPose pose;
    std::vector<int> indices;
    RansacStats stats;
    if (!detail::ransacFocalPose(in.X.data(), in.u.data(), static_cast<int>(in.X.size()), params, pose, indices, stats))
    {
        writeFailure(rvec, tvec, focalLength);
        if (inliers.needed())
            inliers.release();
        return false;
    }
    writePose(pose.R, pose.t, rvec, tvec);
    focalLength = pose.f;
    if (inliers.needed())
        Mat(static_cast<int>(indices.size()), 1, CV_32S, indices.data()).copyTo(inliers);
    return true;
}

}}  // namespace cv::poly4
