// refineSquareTagPose: its arguments checked, the camera read as solvePnP reads it, the fit
// (refine/square_tag_edges.cpp), and the pose written back in the caller's layout.
#include "precomp.hpp"
#include "api/input_checks.hpp"
#include "api/output_arrays.hpp"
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

}}  // namespace cv::poly4
