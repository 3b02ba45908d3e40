// Internal: every tuned number of the staged seed search (seed_search.cpp) in one place. What the
// stages do is seed_search.hpp's; why each number is what it is, doc/design.md's ("The seed search's
// policy"), with the measurements in doc/benchmarks_archive.md.
#ifndef OPENCV_POLY4_ESTIMATOR_SEARCH_POLICY_HPP
#define OPENCV_POLY4_ESTIMATOR_SEARCH_POLICY_HPP

#include "estimator/seed_batch.hpp"

namespace cv { namespace poly4 { namespace detail {

struct SearchPolicy
{
    // stage 1: one root combination per tuple and choice of L_3
    int firstSolutions = 1;                //!< root combinations polished per tuple
    int polish = 4;                        //!< Gauss-Newton steps of the depth polish
    int firstPolishFourNonPlanar = 2;      //!< ... in stage 1 on 4 non-planar points
    int firstPosesFourPoints = 1;          //!< depth solutions of least residual made poses, 4 points
    int firstPoses = 8;                    //!< ... more points (planar ones and solvePnPGeneric: all)
    int rankingPoints = 64;                //!< seeds are ranked on at most this many of the points
    int refinedCandidates = 4;             //!< seeds refined by the later stages (Generic: its count + 1)

    // stages 2 and 3: the retries of few-point problems
    double retrySigma = 1.0;               //!< implied noise (px) above which stage 2 runs
    double deepRetrySigma = 2.0;           //!< implied noise (px) above which stage 3 runs
    int retryMaxPoints = 6;                //!< the retries run for at most this many points ...
    double distantObject = 300;            //!< ... and for objects further than this many sizes away
    int deepSolutions = kStackSolutions;   //!< stage 3's root combinations per tuple
    int deepPoses = kStackPoses;           //!< stage 3's depth solutions made poses

    // stage 4: four points, the P3P solutions of the subset's triangles
    int p3pTriangles = 2;                  //!< triangles whose P3P solutions seed (nearly collinear: 4)
    int p3pBetterTriangles = 1;            //!< ... when only seeds that fit better than the best are wanted
    double p3pBetterSigma = 0.5;           //!< implied noise (px) above which the better-fitting ones run
    double p3pSeedSlack = 1.5;             //!< a seed is refined within this factor of the plausibility bound
    double exactSeedPixels = 1e-6;         //!< a seed fitting every point to this RMS (px) is exact ...
    double exactSeedTolerance = 1e-4;      //!< ... and is skipped only this close to a start or a minimum
    double fallbackFit = 1e-2;             //!< P3P-only minima kept within this fraction of the focal length

    // which poses and subsets are valid
    double minRelativeDepth = 1e-6;        //!< every depth above this fraction of the deepest point's
    double roundingDepth = 1e-12;          //!< every depth above this fraction of its terms' size
    double straddleDepth = 1e-2;           //!< a planar image needing depths below -this x the deepest fails ...
    int straddleMinPoints = 6;             //!< ... from this many points on
};

}}}  // namespace cv::poly4::detail

#endif
