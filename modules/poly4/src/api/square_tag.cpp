// refineSquareTagPose and estimateSquareTagPose: their arguments checked, the camera read as solvePnP
// reads it, a detector's corner convention, the work (refine/square_tag_edges.cpp,
// estimator/square_tag_pose.cpp), and the outputs.
#include "precomp.hpp"
#include "api/input_checks.hpp"
#include "api/output_arrays.hpp"
#include "api/square_tag_families.hpp"
#include "estimator/square_tag_pose.hpp"
#include "refine/square_tag_edges.hpp"

namespace cv { namespace poly4 {

bool refineSquareTagPose(InputArray image, double tagSize, int borderCells, InputArray cameraMatrix,
                         InputArray distCoeffs, InputOutputArray rvec, InputOutputArray tvec)
{
    const char* func = "poly4::refineSquareTagPose";
    if (image.empty() || image.type() != CV_8UC1 || image.dims() != 2)
        CV_Error(Error::StsBadArg, std::string(func) + ": image must be a non-empty 8-bit grayscale (CV_8UC1) image");
    if (!(tagSize > 0) || !std::isfinite(tagSize))
        CV_Error(Error::StsBadArg, std::string(func) + ": tagSize must be positive and finite");
    if (borderCells < 3)
        CV_Error(Error::StsOutOfRange, std::string(func) + ": borderCells must be at least 3 (8 for tag36h11)");
    // the camera and distortion as solvePnP reads them (four dummy correspondences carry the check)
    const Matx<double, 4, 3> square(-1, 1, 0, 1, 1, 0, 1, -1, 0, -1, -1, 0);
    const Matx<double, 4, 2> pixels = Matx<double, 4, 2>::zeros();
    detail::PnPInput input;
    detail::readPnPInput(func, Mat(square), Mat(pixels), cameraMatrix, distCoeffs, 4, input);
    double pose[6];
    detail::readPose(func, rvec, tvec, pose);
    detail::CameraModel model;
    model.set(input.cameraMatrix, input.distCoeffs);
    Vec3d r(pose[0], pose[1], pose[2]), t(pose[3], pose[4], pose[5]);
    if (!detail::refineSquareTagEdges(image.getMat(), tagSize, borderCells, model, r, t))
        return false;
    Mat rm = rvec.getMat(), tm = tvec.getMat();
    if (rm.depth() == CV_32F)
        detail::checkFitsFloat(r.val, 3);
    if (tm.depth() == CV_32F)
        detail::checkFitsFloat(t.val, 3);
    detail::store3(rm, r.val);
    detail::store3(tm, t.val);
    return true;
}

namespace {

// AprilTag 3 puts the pixel (0, 0) at the first pixel's corner, OpenCV at its centre
const double kAprilTagPixelShift = -0.5;

void readPreviousRvec(const char* func, InputArray previousRvec, double previous[3])
{
    Mat p = previousRvec.getMat();
    if (p.total() * p.channels() != 3 || (p.depth() != CV_32F && p.depth() != CV_64F))
        CV_Error(Error::StsBadArg, std::string(func) + ": previousRvec must be empty or 3 CV_32F or CV_64F numbers");
    Mat d;
    p.reshape(1, 3).convertTo(d, CV_64F);
    for (int i = 0; i < 3; i++)
        previous[i] = d.at<double>(i);
    if (!detail::allFinite(previous, 3))
        CV_Error(Error::StsBadArg, std::string(func) + ": previousRvec contains NaN or Inf");
}

}  // namespace

bool estimateSquareTagPose(InputArray corners, double tagSize, InputArray cameraMatrix, InputArray distCoeffs,
                           SquareTagPose& pose, InputArray image, int detector, const String& family,
                           InputArray previousRvec)
{
    const char* func = "poly4::estimateSquareTagPose";
    if (detector != TAG_DETECTOR_APRILTAG && detector != TAG_DETECTOR_ARUCO)
        CV_Error_(Error::StsBadArg, ("%s: detector must be TAG_DETECTOR_APRILTAG or TAG_DETECTOR_ARUCO (got %d)", func, detector));
    const int borderCells = detail::squareTagBorderCells(detector, family);
    if (borderCells < 0)
        CV_Error_(Error::StsBadArg, ("%s: unknown %s family '%s' (known: %s)", func,
                                     detector == TAG_DETECTOR_ARUCO ? "ArUco" : "AprilTag", family.c_str(),
                                     detail::squareTagFamilyNames(detector).c_str()));
    if (!image.empty() && (image.type() != CV_8UC1 || image.dims() != 2))
        CV_Error(Error::StsBadArg, std::string(func) + ": image must be empty or an 8-bit grayscale (CV_8UC1) image");
    detail::PnPInput input;
    detail::readSquareTagInput(func, corners, tagSize, cameraMatrix, distCoeffs, input);
    if (detector == TAG_DETECTOR_APRILTAG)
        for (Vec2d& p : input.imagePoints)
            p += Vec2d(kAprilTagPixelShift, kAprilTagPixelShift);
    double previous[3];
    if (!previousRvec.empty())
        readPreviousRvec(func, previousRvec, previous);
    detail::SquareTagEstimate e;
    const bool found = detail::estimateSquareTag(input, image.empty() ? Mat() : image.getMat(), tagSize, borderCells,
                                                 previousRvec.empty() ? nullptr : previous, e);
    pose = SquareTagPose();
    pose.solutionRvecs = e.rvecs;
    pose.solutionTvecs = e.tvecs;
    pose.solutionErrors = e.errors;
    pose.picked = e.picked;
    if (!found)
        return false;
    pose.rvec = e.rvec;
    pose.tvec = e.tvec;
    pose.rms = e.rms;
    pose.refinedOnBorder = e.refinedOnBorder;
    return true;
}

}}  // namespace cv::poly4
