#include "precomp.hpp"
#include "api/output_arrays.hpp"

namespace cv { namespace poly4 { namespace detail {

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
        {
            Mat v;
            Mat(values[i]).convertTo(v, depth);
            out.getMatRef(i) = v;
        }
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
