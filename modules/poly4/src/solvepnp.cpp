// The public solvePnP family: flag dispatch, input checks, and OpenCV's output conventions.
#include "precomp.hpp"
#include "input_checks.hpp"
#include "pnp_poly4.hpp"
#include "refine.hpp"

namespace cv { namespace poly4 {

namespace {

const int kMaxGenericSolutions = 4;

// cv::solvePnPGeneric's convention for one output vector: CV_64F unless the caller fixed the type;
// a fixed-type vector<Vec3f/Vec3d> gets elements written in place.
void writeVectors(OutputArrayOfArrays out, const std::vector<Vec3d>& values)
{
    const int n = static_cast<int>(values.size());
    const int depth = out.fixedType() ? out.depth() : CV_64F;
    const bool vectorOfVec = out.fixedType() && out.kind() == _InputArray::STD_VECTOR;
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
void store3(Mat& m, int depth, const double v[3])
{
    for (int i = 0; i < 3; i++)
    {
        uchar* e = m.isContinuous() ? m.data + i * m.elemSize() : m.ptr(i);
        if (depth == CV_64F)
            *reinterpret_cast<double*>(e) = v[i];
        else
            *reinterpret_cast<float*>(e) = static_cast<float>(v[i]);
    }
}

// cv::solvePnP's output convention: the depth of a preallocated output kept, CV_64F otherwise, a 3x1
// vector (Mat::convertTo's semantics, written directly for the two floating-point depths: the
// convertTo pair cost a tenth of a 4-point call)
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
            store3(m, depth, v);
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
    store3(m, depth, v);
}

// (the points of a small problem and the solutions on a stack arena of the caller's, past it on the heap)
const size_t kCallArenaBytes = 4096;

detail::Poly4Solutions runPoly4(const char* func, InputArray objectPoints, InputArray imagePoints,
                                InputArray cameraMatrix, InputArray distCoeffs, bool useExtrinsicGuess,
                                InputArray rvec, InputArray tvec, int maxSolutions, std::pmr::memory_resource* arena)
{
    detail::PnPInput input(arena);
    detail::readPnPInput(func, objectPoints, imagePoints, cameraMatrix, distCoeffs, 4, input);
    double guess[6];
    if (useExtrinsicGuess)
        detail::readPose(func, rvec, tvec, guess);
    return detail::solvePoly4(input, maxSolutions, useExtrinsicGuess ? guess : nullptr, arena);
}

}  // namespace

bool solvePnP(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
              OutputArray rvec, OutputArray tvec, bool useExtrinsicGuess, int flags)
{
    if (flags != SOLVEPNP_POLY4)
        return cv::solvePnP(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, useExtrinsicGuess, flags);
    alignas(64) unsigned char arenaBytes[kCallArenaBytes];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    const detail::Poly4Solutions solutions = runPoly4(
        "poly4::solvePnP", objectPoints, imagePoints, cameraMatrix, distCoeffs, useExtrinsicGuess, rvec, tvec, 1, &arena);
    if (solutions.empty())
        return false;
    writeVector3(rvec, solutions[0].params);
    writeVector3(tvec, solutions[0].params + 3);
    return true;
}

int solvePnPGeneric(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                    OutputArrayOfArrays rvecs, OutputArrayOfArrays tvecs, bool useExtrinsicGuess, int flags,
                    InputArray rvec, InputArray tvec, OutputArray reprojectionError)
{
    if (flags != SOLVEPNP_POLY4)
        return cv::solvePnPGeneric(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvecs, tvecs, useExtrinsicGuess,
                                   static_cast<SolvePnPMethod>(flags), rvec, tvec, reprojectionError);
    alignas(64) unsigned char arenaBytes[kCallArenaBytes];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    const detail::Poly4Solutions solutions =
        runPoly4("poly4::solvePnPGeneric", objectPoints, imagePoints, cameraMatrix, distCoeffs, useExtrinsicGuess, rvec,
                 tvec, kMaxGenericSolutions, &arena);
    std::vector<Vec3d> r, t;
    std::vector<double> rms;
    for (const detail::Poly4Solution& s : solutions)
    {
        r.push_back(Vec3d(s.params[0], s.params[1], s.params[2]));
        t.push_back(Vec3d(s.params[3], s.params[4], s.params[5]));
        rms.push_back(s.rms);
    }
    writeVectors(rvecs, r);
    writeVectors(tvecs, t);
    if (reprojectionError.needed())
        writeErrors(reprojectionError, rms,
                    std::max(imagePoints.depth(), objectPoints.depth()) == CV_64F ? CV_64F : CV_32F);
    return static_cast<int>(solutions.size());
}

void solvePnPRefineCeres(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                         InputOutputArray rvec, InputOutputArray tvec, TermCriteria criteria, int loss, double lossScale)
{
    const char* func = "poly4::solvePnPRefineCeres";
    detail::PnPInput input;
    detail::readPnPInput(func, objectPoints, imagePoints, cameraMatrix, distCoeffs, 3, input);
    double params[6];
    detail::readPose(func, rvec, tvec, params);
    if (loss != REFINE_LOSS_TRIVIAL && loss != REFINE_LOSS_HUBER && loss != REFINE_LOSS_CAUCHY)
        CV_Error_(Error::StsBadArg, ("%s: loss must be REFINE_LOSS_TRIVIAL, REFINE_LOSS_HUBER or REFINE_LOSS_CAUCHY (got %d)",
                                     func, loss));
    if (loss != REFINE_LOSS_TRIVIAL && !(lossScale > 0 && std::isfinite(lossScale)))
        CV_Error_(Error::StsOutOfRange, ("%s: lossScale must be a positive number of pixels (got %g)", func, lossScale));
    if (!criteria.isValid())
        CV_Error(Error::StsBadArg, std::string(func) + ": criteria needs COUNT with maxCount > 0 or EPS with epsilon > 0");
    detail::RefineSettings settings;
    settings.maxIterations = (criteria.type & TermCriteria::COUNT) ? criteria.maxCount : 100;
    settings.parameterTolerance = (criteria.type & TermCriteria::EPS) ? criteria.epsilon : 0.0;
    settings.loss = loss;
    settings.lossScale = lossScale;
    detail::CameraModel cam;
    cam.set(input.cameraMatrix, input.distCoeffs);
    const int n = static_cast<int>(input.objectPoints.size());
    detail::refinePose(input.objectPoints.data(), input.imagePoints.data(), n, cam, params, settings);
    // in place, in the caller's layout and depth (as cv::solvePnPRefineLM)
    Mat r = rvec.getMat(), t = tvec.getMat();
    Mat(3, 1, CV_64F, params).reshape(1, r.rows).convertTo(r, r.depth());
    Mat(3, 1, CV_64F, params + 3).reshape(1, t.rows).convertTo(t, t.depth());
}

}}  // namespace cv::poly4
