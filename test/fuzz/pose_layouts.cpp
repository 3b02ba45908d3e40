#include "pose_layouts.hpp"

namespace poly4_fuzz {

namespace {
// layouts 0-5: cv::Mat (3x1, 1x3, 1x1 three-channel) x (CV_64F, CV_32F); 6: a column of a 3x3 CV_64F
enum { kMatLayouts = 6, kColumn = 6, kVectorD, kVectorF, kVec3d, kVec3f, kPoint3d, kPoint3f, kMatx31d };
}

cv::Vec3d roundedToFloat(const cv::Vec3d& v)
{
    // through volatile floats: GCC 12.2's SLP vectorizer (-O2 and up) drops the double -> float -> double
    // round trip of two neighbouring elements written as Vec3d(float(a), float(b), float(c))
    volatile float f[3];
    for (int i = 0; i < 3; i++)
        f[i] = static_cast<float>(v[i]);
    return cv::Vec3d(f[0], f[1], f[2]);
}

PoseVector::PoseVector(int layout, const cv::Vec3d& v) : layout_(layout)
{
    isFloat_ = (layout < kMatLayouts && layout >= 3) || layout == kVectorF || layout == kVec3f || layout == kPoint3f;
    const cv::Vec3d f = roundedToFloat(v);
    if (layout < kMatLayouts)
    {
        cv::Mat m(v);
        if (layout % 3 == 1)
            m = m.t();
        else if (layout % 3 == 2)
            m = m.reshape(3, 1);
        m.convertTo(mat_, isFloat_ ? CV_32F : CV_64F);
        return;
    }
    switch (layout)
    {
    case kColumn:
        parent_ = cv::Mat(3, 3, CV_64F, cv::Scalar(-7));
        cv::Mat(v).copyTo(parent_.col(1));
        mat_ = parent_.col(1);
        break;
    case kVectorD: vd_.assign(v.val, v.val + 3); break;
    case kVectorF: vf_ = {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])}; break;
    case kVec3d: v3d_ = v; break;
    case kVec3f: v3f_ = cv::Vec3f(f); break;
    case kPoint3d: pd_ = {cv::Point3d(v)}; break;
    case kPoint3f: pf_ = {cv::Point3f(cv::Vec3f(f))}; break;
    default: m31_ = cv::Matx31d(v[0], v[1], v[2]); break;
    }
}

cv::_InputOutputArray PoseVector::arg()
{
    switch (layout_)
    {
    case kVectorD: return cv::_InputOutputArray(vd_);
    case kVectorF: return cv::_InputOutputArray(vf_);
    case kVec3d: return cv::_InputOutputArray(v3d_);
    case kVec3f: return cv::_InputOutputArray(v3f_);
    case kPoint3d: return cv::_InputOutputArray(pd_);
    case kPoint3f: return cv::_InputOutputArray(pf_);
    case kMatx31d: return cv::_InputOutputArray(m31_);
    default: return cv::_InputOutputArray(mat_);
    }
}

cv::Vec3d PoseVector::values() const
{
    switch (layout_)
    {
    case kVectorD: return cv::Vec3d(vd_[0], vd_[1], vd_[2]);
    case kVectorF: return cv::Vec3d(vf_[0], vf_[1], vf_[2]);
    case kVec3d: return v3d_;
    case kVec3f: return cv::Vec3d(v3f_);
    case kPoint3d: return cv::Vec3d(pd_[0]);
    case kPoint3f: return cv::Vec3d(pf_[0].x, pf_[0].y, pf_[0].z);
    case kMatx31d: return cv::Vec3d(m31_(0), m31_(1), m31_(2));
    default:
    {
        cv::Mat d;
        (mat_.isContinuous() ? mat_ : mat_.clone()).reshape(1, 3).convertTo(d, CV_64F);
        return cv::Vec3d(d.ptr<double>());
    }
    }
}

}  // namespace poly4_fuzz
