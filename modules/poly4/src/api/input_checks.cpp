#include "precomp.hpp"
#include "api/input_checks.hpp"

#include <cstring>

namespace cv { namespace poly4 { namespace detail {

namespace {

std::string describe(const Mat& m)
{
    return format("%dx%d %s", m.rows, m.cols, typeToString(m.type()).c_str());
}

[[noreturn]] void fail(Error::Code code, const char* func, const std::string& what)
{
    error(code, std::string(func) + ": " + what, func, __FILE__, __LINE__);
}


// The numbers of the commonest layouts, read through the InputArray's object itself: a vector of
// points (vector<Point3d>, vector<Point2f> ...) or a continuous 2-D Mat of N x D (1 channel) or 1 x N /
// N x 1 (D channels), of CV_32F or CV_64F, without getMat, checkVector or a Mat header (whose
// reference count is a cost a small call notices). False for anything else, empty arrays included: the general path
// reads those, or names what is wrong with them.
template <int D>
bool viewNumbers(InputArray arr, const void*& data, int& n, int& depth)
{
    const int flags = arr.getFlags();
    const int kind = flags & _InputArray::KIND_MASK;
    if (kind == _InputArray::STD_VECTOR)
    {
        const int type = CV_MAT_TYPE(flags);
        if (type != CV_MAKETYPE(CV_64F, D) && type != CV_MAKETYPE(CV_32F, D))
            return false;
        // (how OpenCV itself reads a vector of any element type: as bytes)
        const std::vector<uchar>& v = *static_cast<const std::vector<uchar>*>(arr.getObj());
        depth = CV_MAT_DEPTH(type);
        // (divisions by constants, not by the run-time element size: an integer division is slow)
        n = static_cast<int>(depth == CV_64F ? v.size() / (8 * D) : v.size() / (4 * D));
        data = v.data();
        return n > 0;
    }
    if (kind == _InputArray::MAT)
    {
        const Mat& m = *static_cast<const Mat*>(arr.getObj());
        if (m.dims != 2 || !m.isContinuous() || (m.depth() != CV_64F && m.depth() != CV_32F))
            return false;
        if (m.channels() == D && (m.rows == 1 || m.cols == 1))
            n = m.rows * m.cols;
        else if (m.channels() == 1 && m.cols == D)
            n = m.rows;
        else
            return false;
        data = m.data;
        depth = m.depth();
        return n > 0;
    }
    return false;
}

// A continuous single-channel 2-D array of CV_32F or CV_64F numbers (a Mat, a Matx, a vector of
// numbers as a column), read in place as viewNumbers does; false for anything else
bool viewMatrix(InputArray arr, const void*& data, int& rows, int& cols, int& depth)
{
    const int flags = arr.getFlags();
    const int kind = flags & _InputArray::KIND_MASK;
    const int type = CV_MAT_TYPE(flags);
    if (kind == _InputArray::MATX && (type == CV_64FC1 || type == CV_32FC1))
    {
        rows = arr.getSz().height;
        cols = arr.getSz().width;
        data = arr.getObj();
        depth = CV_MAT_DEPTH(type);
        return true;
    }
    if (kind == _InputArray::STD_VECTOR && (type == CV_64FC1 || type == CV_32FC1))
    {
        const std::vector<uchar>& v = *static_cast<const std::vector<uchar>*>(arr.getObj());
        rows = static_cast<int>(v.size() / CV_ELEM_SIZE(type));
        cols = 1;
        data = v.data();
        depth = CV_MAT_DEPTH(type);
        return rows > 0;
    }
    if (kind == _InputArray::MAT)
    {
        const Mat& m = *static_cast<const Mat*>(arr.getObj());
        if (m.dims != 2 || !m.isContinuous() || m.channels() != 1 || (m.depth() != CV_64F && m.depth() != CV_32F) ||
            m.empty())
            return false;
        rows = m.rows;
        cols = m.cols;
        data = m.data;
        depth = m.depth();
        return true;
    }
    return false;
}

bool allowedDistortionCount(int count)
{
    return count == 4 || count == 5 || count == 8 || count == 12 || count == 14;
}

void copyNumbers(const void* src, int depth, int count, double* dst)
{
    if (depth == CV_64F)
        std::copy(static_cast<const double*>(src), static_cast<const double*>(src) + count, dst);
    else
        std::copy(static_cast<const float*>(src), static_cast<const float*>(src) + count, dst);
}

// The first `count` numbers of a CV_32F or CV_64F array in memory order (a non-continuous one, a
// ROI or a strided view, is cloned first), as doubles.
void copyToDouble(const Mat& m, int count, double* dst)
{
    const Mat src = m.isContinuous() ? m : m.clone();
    copyNumbers(src.data, src.depth(), count, dst);
}

template <int D>
void checkFinite(const char* func, const char* name, const double* values, int n)
{
    // (all at once, then the search for the first bad one)
    if (allFinite(values, static_cast<size_t>(n) * D))
        return;
    for (int i = 0; i < n * D; i++)
        if (!std::isfinite(values[i]))
            fail(Error::StsBadArg, func, format("%s contains NaN or Inf (point %d)", name, i / D));
}

// N points of D coordinates from any layout cv::solvePnP takes, converted to double. Every accepted
// layout of continuous data is the same run of N * D numbers, so it is read in place.
template <int D>
void readPoints(const char* func, const char* name, InputArray arr, std::pmr::vector<Vec<double, D>>& out)
{
    {
        const void* data;
        int count, depth;
        if (viewNumbers<D>(arr, data, count, depth))
        {
            out.resize(count);
            copyNumbers(data, depth, count * D, out[0].val);
            checkFinite<D>(func, name, out[0].val, count);
            return;
        }
    }
    if (arr.empty())
        fail(Error::StsBadArg, func, format("%s is empty", name));
    if (arr.dims() > 2)
        fail(Error::StsBadSize, func, format("%s must be a 2-D array or a vector of points", name));
    const Mat m = arr.getMat();
    if (m.depth() != CV_32F && m.depth() != CV_64F)
        fail(Error::StsBadArg, func,
             format("%s must be of type CV_32F or CV_64F (got %s)", name, typeToString(m.type()).c_str()));
    const int n = m.checkVector(D, -1, false);
    if (n < 0)
        fail(Error::StsBadSize, func,
             format("%s must be an Nx%d 1-channel or a 1xN / Nx1 %d-channel array (got %s)", name, D, D,
                    describe(m).c_str()));
    out.resize(n);
    double* dst = out.empty() ? nullptr : out[0].val;
    copyToDouble(m, n * D, dst);
    checkFinite<D>(func, name, dst, n);
}

// the depths cv::solvePnP reads a camera matrix and distortion of (through Mat_<double>): the integers,
// CV_32F, CV_64F and CV_16F
bool isNumberDepth(int depth)
{
    return depth <= CV_64F || depth == CV_16F;
}

// a 3x3 one-channel camera matrix of any number depth (integers too, as cv::solvePnP takes it), finite,
// fx > 0 and fy > 0
void readCameraMatrix(const char* func, InputArray cameraMatrix, Matx33d& K)
{
    const void* data;
    int rows, cols, depth;
    if (viewMatrix(cameraMatrix, data, rows, cols, depth) && rows == 3 && cols == 3)
        copyNumbers(data, depth, 9, K.val);
    else
    {
        if (cameraMatrix.empty())
            fail(Error::StsBadArg, func, "cameraMatrix is empty");
        const Mat m = cameraMatrix.getMat();
        if (m.rows != 3 || m.cols != 3 || m.channels() != 1 || !isNumberDepth(m.depth()))
            fail(Error::StsBadArg, func,
                 format("cameraMatrix must be a 3x3 one-channel matrix (got %s)", describe(m).c_str()));
        Mat k;
        m.convertTo(k, CV_64F);
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                K(r, c) = k.at<double>(r, c);
    }
    if (!allFinite(K.val, 9))
        fail(Error::StsBadArg, func, "cameraMatrix contains NaN or Inf");
    if (!(K(0, 0) > 0) || !(K(1, 1) > 0))
        fail(Error::StsOutOfRange, func,
             format("cameraMatrix must have fx > 0 and fy > 0 (got fx = %g, fy = %g)", K(0, 0), K(1, 1)));
}

// none, or a vector of 4, 5, 8, 12 or 14 finite numbers of any number depth (isNumberDepth); zeros where
// not given
void readDistortion(const char* func, InputArray distCoeffs, Vec<double, 14>& dist)
{
    // (the coefficients given, then zeros: a cleared Vec first would be a block store, seen in a 4-point
    // call's profile)
    int given = 0;
    const void* data;
    int rows, cols, depth;
    const bool none = (distCoeffs.getFlags() & _InputArray::KIND_MASK) == _InputArray::NONE;
    if (!none && viewMatrix(distCoeffs, data, rows, cols, depth) && (rows == 1 || cols == 1) &&
        allowedDistortionCount(rows * cols))
    {
        given = rows * cols;
        copyNumbers(data, depth, given, dist.val);
    }
    else if (!none && !distCoeffs.empty())
    {
        const Mat D = distCoeffs.getMat();
        const int count = static_cast<int>(D.total()) * D.channels();
        if (!isNumberDepth(D.depth()) || (D.rows != 1 && D.cols != 1) || !allowedDistortionCount(count))
            fail(Error::StsBadArg, func,
                 format("distCoeffs must be empty or a vector of 4, 5, 8, 12 or 14 numbers (got %s)",
                        describe(D).c_str()));
        Mat asDouble;
        D.convertTo(asDouble, CV_64F);
        given = count;
        copyToDouble(asDouble, count, dist.val);
    }
    for (int i = given; i < 14; i++)
        dist.val[i] = 0;
    if (!allFinite(dist.val, 14))
        fail(Error::StsBadArg, func, "distCoeffs contains NaN or Inf");
}

}  // namespace

void readPnPInput(const char* func, InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                  InputArray distCoeffs, int minPoints, PnPInput& out)
{
    readPoints<3>(func, "objectPoints", objectPoints, out.objectPoints);
    readPoints<2>(func, "imagePoints", imagePoints, out.imagePoints);
    const int nObj = static_cast<int>(out.objectPoints.size()), nImg = static_cast<int>(out.imagePoints.size());
    if (nObj != nImg)
        fail(Error::StsUnmatchedSizes, func,
             format("objectPoints and imagePoints must have the same number of points (got %d and %d)", nObj, nImg));
    if (nObj < minPoints)
        fail(Error::StsBadSize, func, format("needs at least %d point correspondences (got %d)", minPoints, nObj));
    readCameraMatrix(func, cameraMatrix, out.cameraMatrix);
    readDistortion(func, distCoeffs, out.distCoeffs);
}

void readSquareTagInput(const char* func, InputArray corners, double tagSize, InputArray cameraMatrix,
                        InputArray distCoeffs, PnPInput& out)
{
    if (!(tagSize > 0) || !std::isfinite(tagSize))
        fail(Error::StsBadArg, func, format("tagSize must be positive and finite (got %g)", tagSize));
    readPoints<2>(func, "corners", corners, out.imagePoints);
    if (out.imagePoints.size() != 4)
        fail(Error::StsBadSize, func,
             format("corners must hold the tag's 4 corners (got %d points)", static_cast<int>(out.imagePoints.size())));
    const double h = tagSize / 2;
    out.objectPoints.assign({Vec3d(-h, h, 0), Vec3d(h, h, 0), Vec3d(h, -h, 0), Vec3d(-h, -h, 0)});
    readCameraMatrix(func, cameraMatrix, out.cameraMatrix);
    readDistortion(func, distCoeffs, out.distCoeffs);
}

bool allFinite(const double* values, size_t count)
{
    // NaN and Inf have every exponent bit set: adding the exponent's lowest bit to the exponent field
    // carries into bit 63 only for them. An OR of sums, which the compiler vectorizes (a compare per
    // value did not).
    const uint64 exponent = 0x7ff0000000000000ULL, carry = 0x0010000000000000ULL;
    uint64 bad = 0;
    for (size_t i = 0; i < count; i++)
    {
        uint64 bits;
        std::memcpy(&bits, values + i, sizeof(bits));
        bad |= (bits & exponent) + carry;
    }
    return (bad >> 63) == 0;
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

void checkRansacParams(const char* func, const RansacParams& p)
{
    if (!(p.threshold > 0) || !std::isfinite(p.threshold))
        CV_Error_(Error::StsOutOfRange, ("%s: reprojectionError (threshold) must be a positive number of pixels (got %g)",
                                         func, p.threshold));
    if (!(p.confidence > 0 && p.confidence < 1))
        CV_Error_(Error::StsOutOfRange, ("%s: confidence must be in (0, 1) (got %g)", func, p.confidence));
    if (p.maxIterations <= 0)
        CV_Error_(Error::StsOutOfRange, ("%s: iterationsCount (maxIterations) must be positive (got %d)", func,
                                         p.maxIterations));
    if (p.seedsPerFamily < 1 || p.seedsPerFamily > 16)
        CV_Error_(Error::StsOutOfRange, ("%s: seedsPerFamily must be in 1..16 (got %d)", func, p.seedsPerFamily));
    if (std::isnan(p.seedRejection) || std::isnan(p.unitingTolerance))
        CV_Error_(Error::StsOutOfRange, ("%s: seedRejection and unitingTolerance must be numbers (<= 0: off)", func));
    if (p.finalLoss != REFINE_LOSS_TRIVIAL && p.finalLoss != REFINE_LOSS_HUBER && p.finalLoss != REFINE_LOSS_CAUCHY)
        CV_Error_(Error::StsBadArg, ("%s: finalLoss must be a RefineLoss (got %d)", func, p.finalLoss));
    if (p.finalLoss != REFINE_LOSS_TRIVIAL && !(p.finalLossScale > 0 && std::isfinite(p.finalLossScale)))
        CV_Error_(Error::StsOutOfRange, ("%s: finalLossScale must be a positive number of pixels (got %g)", func,
                                         p.finalLossScale));
}

}}}  // namespace cv::poly4::detail
