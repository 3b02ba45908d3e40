// solvePnPRansac: the flag dispatch (SOLVEPNP_POLY4 and SOLVEPNP_GAO_TANG here, every other flag and
// the USAC overload to OpenCV), the checks of the RANSAC parameters, and cv::solvePnPRansac's output conventions.
#include "precomp.hpp"
#include "api/input_checks.hpp"
#include "api/module_flags.hpp"
#include "api/output_arrays.hpp"
#include "estimator/ransac.hpp"
#include "geometry/rotation.hpp"

namespace cv { namespace poly4 {

namespace {

const char* const kFunc = "poly4::solvePnPRansac";

void checkParams(const RansacParams& p)
{
    if (!detail::isModuleFlag(p.solver))
        CV_Error_(Error::StsBadArg, ("%s: solver must be SOLVEPNP_POLY4, SOLVEPNP_GAO_TANG or SOLVEPNP_P3P_E3Q3 (got %d)", kFunc, p.solver));
    detail::checkRansacParams(kFunc, p);
}

void checkInliersOutput(OutputArray inliers)
{
    if (inliers.needed() && inliers.fixedType() && inliers.type() != CV_32SC1)
        CV_Error_(Error::StsUnsupportedFormat, ("%s: inliers must be able to hold CV_32SC1 indices (its fixed type is %s)",
                                                kFunc, typeToString(inliers.type()).c_str()));
}

bool runRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
               OutputArray rvec, OutputArray tvec, bool useExtrinsicGuess, OutputArray inliers,
               const RansacParams& params, RansacStats* stats)
{
    checkParams(params);
    checkInliersOutput(inliers);
    detail::PnPInput input;
    detail::readPnPInput(kFunc, objectPoints, imagePoints, cameraMatrix, distCoeffs, 4, input);
    double guess[6] = {0, 0, 0, 0, 0, 0};
    if (useExtrinsicGuess)
        detail::readPose(kFunc, rvec, tvec, guess);
    // at most 10^6 hypotheses: enough for 0.999 confidence at 95% outliers (1.1 10^6 for 4-point
    // samples), and a bound on the time of a call that finds no consensus (a count of 10^9 would run
    // for minutes; the count, not a clock, keeps the result a function of the input and the seed)
    RansacParams bounded = params;
    bounded.maxIterations = std::min(params.maxIterations, 1000000);
    detail::RansacOutcome outcome;
    detail::runRansac(input, detail::solverFamilyOf(params.solver), bounded, useExtrinsicGuess ? guess : nullptr,
                      outcome);
    if (stats)
        *stats = outcome.stats;
    if (!outcome.found)
    {
        // as cv::solvePnPRansac: rvec and tvec are still written (3x1), here with the guess or zeros
        detail::writeVector3(rvec, guess);
        detail::writeVector3(tvec, guess + 3);
        if (inliers.needed())
            inliers.release();
        return false;
    }
    double pose[6];
    detail::toParams(outcome.R, outcome.t, pose);
    detail::writeVector3(rvec, pose);
    detail::writeVector3(tvec, pose + 3);
    if (inliers.needed())
        // N x 1, as cv::solvePnPRansac writes it (OpenCV 5 makes a Mat of a std::vector a row: not that)
        Mat(static_cast<int>(outcome.inliers.size()), 1, CV_32S, outcome.inliers.data()).copyTo(inliers);
    return true;
}

}  // namespace

bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                    OutputArray rvec, OutputArray tvec, bool useExtrinsicGuess, int iterationsCount,
                    float reprojectionError, double confidence, OutputArray inliers, int flags)
{
    if (!detail::isModuleFlag(flags))
        return cv::solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, useExtrinsicGuess,
                                  iterationsCount, reprojectionError, confidence, inliers, flags);
    RansacParams params;
    params.threshold = reprojectionError;
    params.confidence = confidence;
    params.maxIterations = iterationsCount;
    params.solver = flags;
    return runRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, useExtrinsicGuess, inliers,
                     params, nullptr);
}

bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputOutputArray cameraMatrix,
                    InputArray distCoeffs, OutputArray rvec, OutputArray tvec, OutputArray inliers,
                    const UsacParams& params)
{
    return cv::solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, inliers, params);
}

bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                    InputOutputArray rvec, InputOutputArray tvec, OutputArray inliers, const RansacParams& params,
                    RansacStats* stats)
{
    return runRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, params.useExtrinsicGuess,
                     inliers, params, stats);
}

bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                    InputOutputArray rvec, InputOutputArray tvec, OutputArray inliers, const RansacParams& params,
                    RansacStats& stats)
{
    return solvePnPRansac(objectPoints, imagePoints, cameraMatrix, distCoeffs, rvec, tvec, inliers, params, &stats);
}

}}  // namespace cv::poly4
