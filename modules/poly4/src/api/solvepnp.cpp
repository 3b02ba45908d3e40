// The public solvePnP family: flag dispatch to the module's solvers (SOLVEPNP_POLY4, SOLVEPNP_GAO_TANG) or
// to OpenCV, input reading, outputs.
#include "precomp.hpp"
#include "api/input_checks.hpp"
#include "api/module_flags.hpp"
#include "api/output_arrays.hpp"
#include "estimator/p3p_minimal.hpp"
#include "estimator/seed_search.hpp"
#include "dispatch/refinement.hpp"

namespace cv { namespace poly4 {

namespace {

// (the points of a small problem and the solutions on a stack arena of the caller's, past it on the heap)
const size_t kCallArenaBytes = 4096;

detail::Poly4Solutions runSeedSearch(const char* func, int flags, InputArray objectPoints, InputArray imagePoints,
                                InputArray cameraMatrix, InputArray distCoeffs, bool useExtrinsicGuess,
                                InputArray rvec, InputArray tvec, int maxSolutions, std::pmr::memory_resource* arena,
                                detail::PnPInput& input)
{
    // (P3P on E3Q3 takes 3 points, as the minimal problem it is)
    detail::readPnPInput(func, objectPoints, imagePoints, cameraMatrix, distCoeffs, flags == SOLVEPNP_P3P_E3Q3 ? 3 : 4,
                         input);
    double guess[6];
    if (useExtrinsicGuess)
        detail::readPose(func, rvec, tvec, guess);
    if (flags == SOLVEPNP_P3P_E3Q3 && input.objectPoints.size() <= 4 && !useExtrinsicGuess)
        return detail::solveMinimalP3P(input, true, arena);
    return detail::solveSeedSearch(input, detail::solverFamilyOf(flags), maxSolutions,
                                   useExtrinsicGuess ? guess : nullptr, arena);
}

// solvePnPGeneric's outputs (and solveP3P's): the poses in the caller's layout and depth, and the RMS
// errors of errorDepth
void writeGenericOutputs(const detail::PnPInput& input, const detail::Poly4Solutions& solutions, OutputArrayOfArrays rvecs,
                         OutputArrayOfArrays tvecs, OutputArray reprojectionError, int errorDepth)
{
    std::vector<Vec3d> r, t;
    std::vector<double> rms;
    r.reserve(solutions.size());
    t.reserve(solutions.size());
    rms.reserve(solutions.size());
    for (const detail::Poly4Solution& s : solutions)
    {
        r.push_back(Vec3d(s.params[0], s.params[1], s.params[2]));
        t.push_back(Vec3d(s.params[3], s.params[4], s.params[5]));
        rms.push_back(s.rms);
    }
    // float poses: each reported error is the rounded pose's own, as the caller will recompute it
    const bool floatR = detail::vectorsDepth(rvecs) == CV_32F, floatT = detail::vectorsDepth(tvecs) == CV_32F;
    if (floatR || floatT)
        detail::roundPosesToFloat(input, floatR, floatT, r, t, rms);
    detail::writeVectors(rvecs, r);
    detail::writeVectors(tvecs, t);
    if (reprojectionError.needed())
        detail::writeErrors(reprojectionError, rms, errorDepth);
}

}  // namespace

bool solvePnP(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
              OutputArray rvec, OutputArray tvec, bool useExtrinsicGuess, int flags)
{
    if (!detail::isModuleFlag(flags))
        return cv::solvePnP(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, useExtrinsicGuess, flags);
    alignas(64) unsigned char arenaBytes[kCallArenaBytes];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    detail::PnPInput input(&arena);
    const detail::Poly4Solutions solutions = runSeedSearch("poly4::solvePnP", flags, objectPoints, imagePoints, cameraMatrix,
                                                           distCoeffs, useExtrinsicGuess, rvec, tvec, 1, &arena, input);
    if (solutions.empty())
        return false;
    detail::writeVector3(rvec, solutions[0].params);
    detail::writeVector3(tvec, solutions[0].params + 3);
    return true;
}

int solvePnPGeneric(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                    OutputArrayOfArrays rvecs, OutputArrayOfArrays tvecs, bool useExtrinsicGuess, int flags,
                    InputArray rvec, InputArray tvec, OutputArray reprojectionError)
{
    if (!detail::isModuleFlag(flags))
        return cv::solvePnPGeneric(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvecs, tvecs, useExtrinsicGuess,
                                   static_cast<SolvePnPMethod>(flags), rvec, tvec, reprojectionError);
    alignas(64) unsigned char arenaBytes[kCallArenaBytes];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    detail::PnPInput input(&arena);
    const detail::Poly4Solutions solutions =
        runSeedSearch("poly4::solvePnPGeneric", flags, objectPoints, imagePoints, cameraMatrix, distCoeffs, useExtrinsicGuess, rvec,
                 tvec, detail::kMaxGenericSolutions, &arena, input);
    writeGenericOutputs(input, solutions, rvecs, tvecs, reprojectionError,
                        std::max(imagePoints.depth(), objectPoints.depth()) == CV_64F ? CV_64F : CV_32F);
    return static_cast<int>(solutions.size());
}

int solveP3P(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
             OutputArrayOfArrays rvecs, OutputArrayOfArrays tvecs, int flags)
{
    if (flags != SOLVEPNP_P3P_E3Q3)
        return cv::solveP3P(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvecs, tvecs, flags);
    const char* func = "poly4::solveP3P";
    alignas(64) unsigned char arenaBytes[kCallArenaBytes];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    detail::PnPInput input(&arena);
    detail::readPnPInput(func, objectPoints, imagePoints, cameraMatrix, distCoeffs, 3, input);
    const int n = static_cast<int>(input.objectPoints.size());
    if (n != 3 && n != 4)
        CV_Error_(Error::StsBadArg, ("%s: objectPoints and imagePoints must hold 3 or 4 points, as for cv::solveP3P (got %d)",
                                     func, n));
    const detail::Poly4Solutions solutions = detail::solveMinimalP3P(input, false, &arena);
    writeGenericOutputs(input, solutions, rvecs, tvecs, noArray(), CV_64F);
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
    if ((criteria.type & TermCriteria::COUNT) && criteria.maxCount <= 0)
        CV_Error_(Error::StsBadArg, ("%s: criteria.maxCount must be positive with COUNT (got %d)", func, criteria.maxCount));
    if ((criteria.type & TermCriteria::EPS) && !(criteria.epsilon >= 0 && std::isfinite(criteria.epsilon)))
        CV_Error_(Error::StsBadArg, ("%s: criteria.epsilon must be a non-negative number with EPS (got %g)", func,
                                     criteria.epsilon));
    detail::RefineSettings settings;
    // at most kMaxRefineIterations: a pose converges in tens of iterations, and a count of 10^9 with
    // no tolerance (allowed by TermCriteria) would otherwise run for minutes on a drifting pose
    const int kMaxRefineIterations = 10000;
    settings.maxIterations =
        (criteria.type & TermCriteria::COUNT) ? std::min(criteria.maxCount, kMaxRefineIterations) : 100;
    settings.parameterTolerance = (criteria.type & TermCriteria::EPS) ? criteria.epsilon : 0.0;
    settings.loss = loss;
    settings.lossScale = lossScale;
    detail::CameraModel cam;
    cam.set(input.cameraMatrix, input.distCoeffs);
    const int n = static_cast<int>(input.objectPoints.size());
    detail::refinePose(input.objectPoints.data(), input.imagePoints.data(), n, cam, params, settings);
    // A refinement that overflowed (an rvec of 1e154 and more) leaves the pose as it was: never NaN.
    if (!detail::allFinite(params, 6))
        return;
    // in place, in the caller's layout and depth (as cv::solvePnPRefineLM), every layout readPose
    // accepts (3x1, 1x3, 1x1 3-channel, a vector of one Point3d)
    Mat r = rvec.getMat(), t = tvec.getMat();
    detail::store3(r, params);
    detail::store3(t, params + 3);
}

}}  // namespace cv::poly4
