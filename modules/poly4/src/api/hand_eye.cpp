// calibrateHandEyeKnownTranslation: reading the motions as cv::calibrateHandEye does (3x3 rotations or
// Rodrigues vectors), the checks, and the outputs.
#include "precomp.hpp"
#include "api/output_arrays.hpp"
#include "estimator/hand_eye_motions.hpp"

namespace cv { namespace poly4 {

namespace {

const char* const kFunc = "poly4::calibrateHandEyeKnownTranslation";
const double kRotationTolerance = 1e-6;  // |R^T R - I| and |det R - 1| of an accepted rotation

// the values of element i of an array of arrays, as CV_64F
Mat elementValues(const std::vector<Mat>& all, const char* name, int i)
{
    const Mat& m = all[i];
    if (m.empty() || m.depth() > CV_64F || m.depth() == CV_16F)
        CV_Error_(Error::StsBadArg, ("%s: %s[%d] must be a non-empty array of numbers", kFunc, name, i));
    Mat values;
    m.reshape(1, 1).convertTo(values, CV_64F);
    if (!checkRange(values))
        CV_Error_(Error::StsBadArg, ("%s: %s[%d] contains NaN or Inf", kFunc, name, i));
    return values;
}

std::vector<Mat> readArrays(InputArrayOfArrays arrays)
{
    std::vector<Mat> all;
    if (!arrays.empty())
        arrays.getMatVector(all);
    return all;
}

Matx33d readRotation(const std::vector<Mat>& all, int i)
{
    const Mat v = elementValues(all, "R_A", i);
    Matx33d R;
    if (v.total() == 3)
        Rodrigues(Vec3d(v.at<double>(0), v.at<double>(1), v.at<double>(2)), R);
    else if (v.total() == 9)
        R = Matx33d(v.ptr<double>());
    else
        CV_Error_(Error::StsBadArg, ("%s: R_A[%d] must be a 3x3 rotation or a Rodrigues vector (got %d values)", kFunc, i,
                                     static_cast<int>(v.total())));
    if (norm(R.t() * R - Matx33d::eye(), NORM_INF) > kRotationTolerance ||
        std::abs(determinant(R) - 1) > kRotationTolerance)
        CV_Error_(Error::StsBadArg, ("%s: R_A[%d] is not a rotation (R^T R != I or det R != 1)", kFunc, i));
    return R;
}

Vec3d readTranslation(const std::vector<Mat>& all, const char* name, int i)
{
    const Mat v = elementValues(all, name, i);
    if (v.total() != 3)
        CV_Error_(Error::StsBadArg, ("%s: %s[%d] must hold 3 values (got %d)", kFunc, name, i, static_cast<int>(v.total())));
    return Vec3d(v.at<double>(0), v.at<double>(1), v.at<double>(2));
}

}  // namespace

int calibrateHandEyeKnownTranslation(InputArrayOfArrays R_A, InputArrayOfArrays t_A, InputArrayOfArrays t_B,
                                     OutputArrayOfArrays R_X, OutputArrayOfArrays t_X)
{
    const std::vector<Mat> ra = readArrays(R_A), ta = readArrays(t_A), tb = readArrays(t_B);
    const int n = static_cast<int>(ra.size());
    if (n < 2)
        CV_Error_(Error::StsBadArg, ("%s: at least 2 motions are needed (R_A holds %d)", kFunc, n));
    if (ta.size() != ra.size() || tb.size() != ra.size())
        CV_Error_(Error::StsUnmatchedSizes, ("%s: R_A, t_A and t_B must hold one entry per motion (got %d, %d and %d)",
                                             kFunc, n, static_cast<int>(ta.size()), static_cast<int>(tb.size())));
    std::vector<Matx33d> RA(n);
    std::vector<Vec3d> tA(n), tB(n);
    for (int i = 0; i < n; i++)
    {
        RA[i] = readRotation(ra, i);
        tA[i] = readTranslation(ta, "t_A", i);
        tB[i] = readTranslation(tb, "t_B", i);
    }
    Matx33d RX[e3q3::kMaxSolutions];
    Vec3d tX[e3q3::kMaxSolutions];
    const int k = detail::estimateHandEye(RA.data(), tA.data(), tB.data(), n, RX, tX);
    std::vector<Mat> rs, ts;
    for (int s = 0; s < k; s++)
    {
        rs.push_back(Mat(RX[s], true));
        ts.push_back(Mat(tX[s], true));
    }
    detail::writeMatrices(R_X, rs);
    detail::writeMatrices(t_X, ts);
    return k;
}

}}  // namespace cv::poly4
