// The layouts a pose vector (rvec, tvec) may have in a call, each holding its own storage: cv::Mat
// 3x1 / 1x3 / 1x1 three-channel in CV_64F or CV_32F, a non-continuous 3x1 column of a larger matrix,
// std::vector<double> / <float>, cv::Vec3d / Vec3f, a std::vector of one Point3d / Point3f, a Matx31d.
// The fuzz target passes rvec and tvec in any pair of these and compares with 3x1 CV_64F.
#ifndef POLY4_FUZZ_POSE_LAYOUTS_HPP
#define POLY4_FUZZ_POSE_LAYOUTS_HPP

#include <opencv2/core.hpp>

#include <vector>

namespace poly4_fuzz {

class PoseVector
{
public:
    static const int kLayouts = 13;
    //! layout 0 .. kLayouts-1 holding v (rounded to float in the float layouts)
    PoseVector(int layout, const cv::Vec3d& v);
    PoseVector(const PoseVector&) = delete;
    PoseVector& operator=(const PoseVector&) = delete;
    //! the argument to pass for an InputOutputArray
    cv::_InputOutputArray arg();
    //! the three values held, as doubles
    cv::Vec3d values() const;
    //! whether the layout stores floats (its values are the float rounding of a double result)
    bool isFloat() const { return isFloat_; }

private:
    int layout_;
    bool isFloat_;
    cv::Mat mat_, parent_;
    std::vector<double> vd_;
    std::vector<float> vf_;
    cv::Vec3d v3d_;
    cv::Vec3f v3f_;
    std::vector<cv::Point3d> pd_;
    std::vector<cv::Point3f> pf_;
    cv::Matx31d m31_;
};

//! v as the float layouts store it
cv::Vec3d roundedToFloat(const cv::Vec3d& v);

}  // namespace poly4_fuzz

#endif
