#include "precomp.hpp"
#include "api/output_arrays.hpp"
#include "geometry/camera_model.hpp"
#include "geometry/rotation.hpp"
#include "refine/refine.hpp"

namespace cv { namespace poly4 { namespace detail {

int vectorsDepth(OutputArrayOfArrays out)
{
    return out.fixedType() ? out.depth() : CV_64F;
}

namespace {
// v as a float output holds it. Through volatile floats: GCC 12.2's SLP vectorizer (-O2 and up) drops
// the double -> float -> double round trip of neighbouring elements (test/fuzz/pose_layouts.cpp has
// the same helper; checked with objdump).
Vec3d roundedToFloat(const Vec3d& v)
{
    volatile float f[3];
    for (int i = 0; i < 3; i++)
        f[i] = static_cast<float>(v[i]);
    return Vec3d(f[0], f[1], f[2]);
}
}  // namespace

void roundPosesToFloat(const PnPInput& input, bool floatR, bool floatT, std::vector<Vec3d>& r, std::vector<Vec3d>& t,
                       std::vector<double>& rms)
{
    CameraModel camera;
    camera.set(input.cameraMatrix, input.distCoeffs);
    const int n = static_cast<int>(input.objectPoints.size());
    std::vector<int> order(r.size());
    std::vector<bool> inFront(r.size());
    for (size_t i = 0; i < r.size(); i++)
    {
        if (floatR)
        {
            checkFitsFloat(r[i].val, 3);
            r[i] = roundedToFloat(r[i]);
        }
        if (floatT)
        {
            checkFitsFloat(t[i].val, 3);
            t[i] = roundedToFloat(t[i]);
        }
        bool front = false;
        const double squared = reprojectionSquaredError(input.objectPoints.data(), input.imagePoints.data(), n, camera,
                                                        rotationOf(r[i].val), t[i], &front);
        rms[i] = std::sqrt(squared / (2 * n));
        inFront[i] = front;
        order[i] = static_cast<int>(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return rms[a] < rms[b]; });
    std::vector<Vec3d> r2, t2;
    std::vector<double> rms2;
    for (int i : order)
    {
        if (!inFront[i])
            continue;  // the rounding put a point on or behind the camera plane: no pose any more
        r2.push_back(r[i]);
        t2.push_back(t[i]);
        rms2.push_back(rms[i]);
    }
    r.swap(r2);
    t.swap(t2);
    rms.swap(rms2);
}

namespace {

/** v into the 3 x 1 matrix of the given depth in `slot`. As cv::solvePnPGeneric, which assigns a new
matrix: the slot's own buffer is reused only where nothing else can see it (allocated by OpenCV, the
only reference, the right shape), which no caller can tell from a new matrix. */
void writeColumn(Mat& slot, const Vec3d& v, int depth)
{
    if (depth != CV_32F && depth != CV_64F)
    {
        Mat converted;
        Mat(v).convertTo(converted, depth);
        slot = converted;
        return;
    }
    const int type = CV_MAKETYPE(depth, 1);
    const bool owned = slot.u && slot.u->refcount == 1 && slot.u->origdata && slot.rows == 3 && slot.cols == 1 &&
                       slot.type() == type && slot.isContinuous() && slot.data == slot.u->data;
    if (!owned)
        slot = Mat(3, 1, type);
    for (int k = 0; k < 3; k++)
        if (depth == CV_32F)
            slot.at<float>(k) = static_cast<float>(v[k]);
        else
            slot.at<double>(k) = v[k];
}

}  // namespace

// cv::solvePnPGeneric's convention for one output vector: CV_64F unless the caller fixed the type;
// a fixed-type vector<Vec3f/Vec3d> gets elements written in place.
void writeVectors(OutputArrayOfArrays out, const std::vector<Vec3d>& values)
{
    const int n = static_cast<int>(values.size());
    const int depth = out.fixedType() ? out.depth() : CV_64F;
    const bool vectorOfVec = out.fixedType() && out.kind() == _InputArray::STD_VECTOR;
    if (depth == CV_32F)
        for (const Vec3d& v : values)
            checkFitsFloat(v.val, 3);
    out.create(n, 1, CV_MAKETYPE(depth, vectorOfVec ? 3 : 1));
    for (int i = 0; i < n; i++)
    {
        if (vectorOfVec)
        {
            Mat ref = out.getMat_();
            if (depth == CV_32F)
                ref.at<Vec3f>(0, i) = Vec3f(values[i]);
            else
                ref.at<Vec3d>(0, i) = values[i];
        }
        else
            writeColumn(out.getMatRef(i), values[i], depth);
    }
}

void writeMatrices(OutputArrayOfArrays out, const std::vector<Mat>& values)
{
    const int n = static_cast<int>(values.size());
    if (out.kind() == _InputArray::STD_VECTOR)
    {
        const int type = out.fixedType() ? out.type() : CV_64FC1;
        out.create(n, 1, type);
        if (n == 0)
            return;
        Mat all = out.getMat_().reshape(1, n);
        for (int i = 0; i < n; i++)
        {
            if (static_cast<int>(values[i].total()) != all.cols)
                CV_Error_(Error::StsBadArg, ("an output element holds %d numbers; this output needs %d", all.cols,
                                             static_cast<int>(values[i].total())));
            Mat row = all.row(i);
            values[i].reshape(1, 1).convertTo(row, all.depth());
        }
        return;
    }
    out.create(n, 1, CV_64F);
    for (int i = 0; i < n; i++)
    {
        out.create(values[i].rows, values[i].cols, CV_64F, i);
        Mat m = out.getMat(i);
        values[i].copyTo(m);
    }
}

void writeErrors(OutputArray out, const std::vector<double>& rms, int defaultDepth)
{
    const int type = (out.fixedType() || !out.empty()) ? out.type() : CV_MAKETYPE(defaultDepth, 1);
    if (type != CV_32FC1 && type != CV_64FC1)
        CV_Error(Error::StsBadArg, "poly4::solvePnPGeneric: reprojectionError must be CV_32FC1 or CV_64FC1");
    if (type == CV_32FC1)
        checkFitsFloat(rms.data(), static_cast<int>(rms.size()));
    out.create(static_cast<int>(rms.size()), 1, type);
    Mat m = out.getMat();
    for (size_t i = 0; i < rms.size(); i++)
    {
        if (type == CV_32FC1)
            m.at<float>(static_cast<int>(i)) = static_cast<float>(rms[i]);
        else
            m.at<double>(static_cast<int>(i)) = rms[i];
    }
}

// the 3 values into the 3-vector m of the floating-point `depth` (element i in memory order when m is
// continuous, also a 1x3 one; row i otherwise)
void checkFitsFloat(const double* v, int n)
{
    for (int i = 0; i < n; i++)
        if (std::abs(v[i]) > FLT_MAX)
            CV_Error_(Error::StsOutOfRange, ("poly4: a result (%g) does not fit the caller's CV_32F output", v[i]));
}

void store3(Mat& m, const double v[3])
{
    const int depth = m.depth();
    if (depth == CV_32F)
        checkFitsFloat(v, 3);
    for (int i = 0; i < 3; i++)
    {
        uchar* e = m.isContinuous() ? m.data + i * m.elemSize1() : m.ptr(i);
        if (depth == CV_64F)
            *reinterpret_cast<double*>(e) = v[i];
        else
            *reinterpret_cast<float*>(e) = static_cast<float>(v[i]);
    }
}

// cv::solvePnP's output convention: the depth of a preallocated output kept, CV_64F otherwise, a 3x1
// vector (Mat::convertTo's semantics, written directly for the two floating-point depths, which
// spares a small call two conversions)
void writeVector3(OutputArray dst, const double v[3])
{
    // a plain Mat (the usual output), written through its own header: no Mat made and released
    const int flags = dst.getFlags();
    if ((flags & _InputArray::KIND_MASK) == _InputArray::MAT &&
        !(flags & (_InputArray::FIXED_TYPE | _InputArray::FIXED_SIZE)))
    {
        Mat& m = *static_cast<Mat*>(dst.getObj());
        const int depth = m.empty() ? CV_64F : m.depth();
        if (depth == CV_64F || depth == CV_32F)
        {
            m.create(3, 1, depth);
            store3(m, v);
            return;
        }
    }
    const int depth = dst.empty() ? CV_64F : dst.depth();
    if (depth != CV_64F && depth != CV_32F)
    {
        Mat(3, 1, CV_64F, const_cast<double*>(v)).convertTo(dst, depth);
        return;
    }
    dst.create(3, 1, depth);
    Mat m = dst.getMat();
    store3(m, v);
}

}}}  // namespace cv::poly4::detail
