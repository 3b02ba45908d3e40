#include "precomp.hpp"
#include "input_checks.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

std::string describe(const Mat& m)
{
    return format("%dx%d %s", m.rows, m.cols, typeToString(m.type()).c_str());
}

[[noreturn]] void fail(int code, const char* func, const std::string& what)
{
    error(code, std::string(func) + ": " + what, func, __FILE__, __LINE__);
}

// N points of `dims` coordinates from any layout cv::solvePnP takes, converted to double.
Mat readPoints(const char* func, const char* name, InputArray arr, int dims)
{
    if (arr.empty())
        fail(Error::StsBadArg, func, format("%s is empty", name));
    if (arr.dims() > 2)
        fail(Error::StsBadSize, func, format("%s must be a 2-D array or a vector of points", name));
    Mat m = arr.getMat();
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        fail(Error::StsBadArg, func,
             format("%s must be of type CV_32F or CV_64F (got %s)", name, typeToString(m.type()).c_str()));
    const int n = m.checkVector(dims, -1, false);
    if (n < 0)
        fail(Error::StsBadSize, func,
             format("%s must be an Nx%d 1-channel or a 1xN / Nx1 %d-channel array (got %s)", name, dims, dims,
                    describe(m).c_str()));
    Mat pts;
    (m.isContinuous() ? m : m.clone()).reshape(dims, n).convertTo(pts, CV_MAKETYPE(CV_64F, dims));
    const double* v = pts.ptr<double>();
    for (int i = 0; i < n * dims; i++)
        if (!std::isfinite(v[i]))
            fail(Error::StsBadArg, func, format("%s contains NaN or Inf (point %d)", name, i / dims));
    return pts;
}

}  // namespace

void readPnPInput(const char* func, InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                  InputArray distCoeffs, int minPoints, PnPInput& out)
{
    const Mat obj = readPoints(func, "objectPoints", objectPoints, 3);
    const Mat img = readPoints(func, "imagePoints", imagePoints, 2);
    if (obj.rows != img.rows)
        fail(Error::StsUnmatchedSizes, func,
             format("objectPoints and imagePoints must have the same number of points (got %d and %d)", obj.rows,
                    img.rows));
    if (obj.rows < minPoints)
        fail(Error::StsBadSize, func, format("needs at least %d point correspondences (got %d)", minPoints, obj.rows));
    out.objectPoints.assign(obj.ptr<Vec3d>(), obj.ptr<Vec3d>() + obj.rows);
    out.imagePoints.assign(img.ptr<Vec2d>(), img.ptr<Vec2d>() + img.rows);

    if (cameraMatrix.empty())
        fail(Error::StsBadArg, func, "cameraMatrix is empty");
    const Mat K = cameraMatrix.getMat();
    if (K.rows != 3 || K.cols != 3 || K.channels() != 1 || (K.depth() != CV_32F && K.depth() != CV_64F))
        fail(Error::StsBadArg, func,
             format("cameraMatrix must be a 3x3 CV_32F or CV_64F matrix (got %s)", describe(K).c_str()));
    Mat K64;
    K.convertTo(K64, CV_64F);
    out.cameraMatrix = Matx33d(K64.ptr<double>());
    for (double v : out.cameraMatrix.val)
        if (!std::isfinite(v))
            fail(Error::StsBadArg, func, "cameraMatrix contains NaN or Inf");
    if (!(out.cameraMatrix(0, 0) > 0) || !(out.cameraMatrix(1, 1) > 0))
        fail(Error::StsOutOfRange, func,
             format("cameraMatrix must have fx > 0 and fy > 0 (got fx = %g, fy = %g)", out.cameraMatrix(0, 0),
                    out.cameraMatrix(1, 1)));

    out.distCoeffs.clear();
    if (!distCoeffs.empty())
    {
        const Mat D = distCoeffs.getMat();
        const int count = static_cast<int>(D.total()) * D.channels();
        if ((D.depth() != CV_32F && D.depth() != CV_64F) || (D.rows != 1 && D.cols != 1) ||
            (count != 4 && count != 5 && count != 8 && count != 12 && count != 14))
            fail(Error::StsBadArg, func,
                 format("distCoeffs must be empty or a vector of 4, 5, 8, 12 or 14 CV_32F or CV_64F elements (got %s)",
                        describe(D).c_str()));
        Mat d;
        (D.isContinuous() ? D : D.clone()).reshape(1, count).convertTo(d, CV_64F);
        out.distCoeffs.assign(d.ptr<double>(), d.ptr<double>() + count);
        for (double v : out.distCoeffs)
            if (!std::isfinite(v))
                fail(Error::StsBadArg, func, "distCoeffs contains NaN or Inf");
    }
}

void readPose(const char* func, InputArray rvec, InputArray tvec, double params[6])
{
    const char* names[2] = {"rvec", "tvec"};
    const Mat mats[2] = {rvec.getMat(), tvec.getMat()};
    for (int a = 0; a < 2; a++)
    {
        const Mat& m = mats[a];
        if (m.empty())
            fail(Error::StsBadArg, func, format("%s is empty: an initial pose is needed", names[a]));
        if (m.total() * m.channels() != 3 || (m.rows != 1 && m.cols != 1) ||
            (m.depth() != CV_32F && m.depth() != CV_64F))
            fail(Error::StsBadArg, func,
                 format("%s must be a 3x1 or 1x3 CV_32F or CV_64F vector (got %s)", names[a], describe(m).c_str()));
        Mat v;
        (m.isContinuous() ? m : m.clone()).reshape(1, 3).convertTo(v, CV_64F);
        for (int i = 0; i < 3; i++)
        {
            params[3 * a + i] = v.at<double>(i);
            if (!std::isfinite(params[3 * a + i]))
                fail(Error::StsBadArg, func, format("%s contains NaN or Inf", names[a]));
        }
    }
}

}}}  // namespace cv::poly4::detail
