#ifndef OPENCV_POLY4_HPP
#define OPENCV_POLY4_HPP

#include <opencv2/core.hpp>
#include "opencv2/poly4/pose_module.hpp"

#include "opencv2/poly4/lehavi_osserman.hpp"
#include "opencv2/poly4/gao_tang.hpp"
#include "opencv2/poly4/e3q3.hpp"
#include "opencv2/poly4/batch.hpp"

/**
@defgroup poly4 Polynomial pose solvers (SOLVEPNP_POLY4)

The perspective-4-point solver of D. Lehavi and B. Osserman @cite LehaviOsserman2025 behind the
calling conventions of cv::solvePnP and cv::solvePnPGeneric, with a Ceres Levenberg-Marquardt
refinement. Absolute orientation is Horn's @cite Horn1987. The references are in doc/poly4.bib.

How a pose is computed for SOLVEPNP_POLY4:
 1. image points are undistorted to normalized rays (by Newton's method on OpenCV's distortion model;
    a point where that does not converge takes no part in seeding, only in the refinement). A planar
    object whose image needs points behind the camera (the plane-to-image homography gives depths of
    both signs, checked from 6 points on) returns false;
 2. for a 4-tuple, each correspondence plays L_3 in turn: four tuples of the batch core
    (solveP4PBatch). For each, the invariants of §2.4 give the quadrics Q_0..Q_3 (Appendix A), whose
    roots give 16 depth combinations ranked by the residual of equations (4); the best is polished by
    Gauss-Newton on equations (4);
 3. the depths give camera-frame points, Horn's absolute orientation gives R, t;
 4. the candidate poses are ranked by reprojection error and the best is refined by Levenberg-Marquardt
    (ceres::TinySolver, analytic Jacobian) on the pixel reprojection error with the full distortion
    model; for a planar object each refined pose also seeds its mirror image (the two-fold ambiguity);
 5. where the pose is not pinned down (few points and a poor fit, nearly collinear points, distant
    objects), the search retries: the other seeds, more root combinations of every tuple, and for 4
    points the P3P solutions of the subset's triangles. A refinement that its cost-change rule or its
    iteration count stopped where a Gauss-Newton step would still gain goes on (doc/design.md has
    the rules and why).
With more than 4 points (no outliers assumed, as for cv::solvePnP), 8 well-spread 4-subsets seed
step 4, ranked on up to 64 of the points and refined on all of them.

SOLVEPNP_GAO_TANG replaces steps 2 and 3's formula by Gao and Tang's (gao_tang.hpp): for each choice
of the normalizing point C, the rational formula's distances, ranked by the residual of system (1);
the rest is the same (stage 5 has no other root combinations to try: the formula has one solution).

cv::solvePnP cannot be given a new flag from outside (its dispatcher rejects unknown flags), so this
module has its own functions with the same signatures: SOLVEPNP_POLY4 is solved here and every other
flag is passed to OpenCV unchanged (results and errors are then OpenCV's own).
*/

namespace cv { namespace poly4 {

//! @addtogroup poly4
//! @{

enum
{
    /** The Lehavi-Osserman solver. 100 is used by no cv::SolvePnPMethod or USAC flag of OpenCV 4.x
    (0-8 and 32-38) or 5.x (0-6). */
    SOLVEPNP_POLY4 = 100,
    /** The rational P4P formula of Gao and Tang @cite GaoTang2006 (gao_tang.hpp) in place of the
    Lehavi-Osserman batch core, with the same seed search, ranking and refinement. 101 clashes with
    nothing either. */
    SOLVEPNP_GAO_TANG = 101,
    /** P3P on E3Q3, the three-quadric solver of Kukelova, Heller and Fitzgibbon @cite KukelovaHellerFitzgibbon2016
    (e3q3.hpp), by the law of cosines (A.2.1): solveP3P's method; with solvePnP and solvePnPGeneric,
    3 points give every solution, 4 points the one that fits the fourth best (refined on all four, as
    SOLVEPNP_POLY4 refines), more points the seed search of SOLVEPNP_POLY4 with P3P seeds; with
    solvePnPRansac the seeds of the RANSAC. */
    SOLVEPNP_P3P_E3Q3 = 102
};

//! Loss applied to each point's reprojection error in solvePnPRefineCeres.
enum RefineLoss
{
    REFINE_LOSS_TRIVIAL = 0,  //!< plain least squares (ceres::TinySolver)
    REFINE_LOSS_HUBER = 1,    //!< ceres::HuberLoss(lossScale) (ceres::Solve)
    REFINE_LOSS_CAUCHY = 2    //!< ceres::CauchyLoss(lossScale) (ceres::Solve)
};

/** @brief Finds an object pose from 3D-2D point correspondences; a drop-in for cv::solvePnP.

@param objectPoints Nx3 1-channel or 1xN/Nx1 3-channel array, or vector<Point3f/Point3d>, float or double.
@param imagePoints Nx2 1-channel or 1xN/Nx1 2-channel array, or vector<Point2f/Point2d>, float or double.
@param cameraMatrix 3x3 float or double camera matrix (fx, fy > 0; skew is ignored as OpenCV does).
@param distCoeffs empty, or 4, 5, 8, 12 or 14 distortion coefficients of OpenCV's model.
@param rvec output rotation vector (Rodrigues); 3x1 CV_64F unless a float output was preallocated.
@param tvec output translation vector, the same conventions.
@param useExtrinsicGuess for SOLVEPNP_POLY4: refine from the given rvec, tvec instead of solving.
@param flags SOLVEPNP_POLY4, SOLVEPNP_GAO_TANG, or any cv::SolvePnPMethod (forwarded to cv::solvePnP).

For SOLVEPNP_POLY4 it needs N >= 4 and returns false, leaving rvec and tvec unchanged, for degenerate
data: collinear or (N = 4) coincident object points, rays nearly orthogonal to every choice of L_3, or
no pose found that puts every object point in front of the camera. A returned pose always has every
point in front of the camera; like cv::solvePnP it is the best found, however large its error. Bad input (too few points, counts that
differ, NaN or Inf, wrong types or shapes, an invalid camera matrix or distortion vector) raises
cv::Exception with a message that names the problem.
*/
CV_EXPORTS_W bool solvePnP(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                           InputArray distCoeffs, OutputArray rvec, OutputArray tvec,
                           bool useExtrinsicGuess = false, int flags = cv::SOLVEPNP_ITERATIVE);

/** @brief All plausible poses; a drop-in for cv::solvePnPGeneric.

For SOLVEPNP_POLY4 and SOLVEPNP_GAO_TANG it returns the distinct refined solutions whose RMS
reprojection error is at most twice the best plus 0.1% of the mean focal length (in pixels) - for
instance both poses of a planar square seen nearly head-on - sorted by ascending RMS reprojection
error; 0 for degenerate data (see solvePnP). For four non-planar points, once the seeds found a
minimum, the P3P solutions of two of their triangles that fit within three halves of that bound are
refined too: where P4P has several exact poses (up to four, Gao and Tang's Table 1) the quadrics of
Lehavi-Osserman and the formula of Gao-Tang give one, and every one is a P3P solution of each
triangle, so that all of them are returned. It returns 0 exactly where solvePnP returns false (where one search finds no pose, the
other runs too). Outputs follow cv::solvePnPGeneric: rvecs/tvecs get one 3x1 vector per solution (CV_64F
unless the caller fixed the type), reprojectionError one RMS value per solution.
*/
CV_EXPORTS_W int solvePnPGeneric(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                                 InputArray distCoeffs, OutputArrayOfArrays rvecs, OutputArrayOfArrays tvecs,
                                 bool useExtrinsicGuess = false, int flags = cv::SOLVEPNP_ITERATIVE,
                                 InputArray rvec = noArray(), InputArray tvec = noArray(),
                                 OutputArray reprojectionError = noArray());

/** @brief The parameters of the SOLVEPNP_POLY4 RANSAC (solvePnPRansac with RansacParams). The defaults
work without tuning; threshold, confidence and maxIterations mean what they mean for cv::solvePnPRansac.

The sampling follows §4 of Lehavi-Osserman: random 4-point seeds, 64 at a time through the batch core.
A seed whose residual of equations (4) exceeds seedRejection * (threshold / f) * (depth / size) is
dropped before any pose is computed (f the mean focal length in pixels, depth the seed's RMS camera
distance, size the RMS distance between its object points: the residual is dimensionless and scales
with the angular error times depth over size). With seedsPerFamily > 1 each hypothesis comes from a
*family* of seeds, a random triple of correspondences with that many random fourth ones; surviving
seeds of a family whose depths of the shared triple agree within unitingTolerance * (threshold / f) *
(depth / size) (relative) are united: one pose by Horn from all their points. Within families uniting
saves poses and time (doc/benchmarks_archive.md), but a family needs more seeds than independent seeds for the
same confidence, more than uniting saves: so the default draws independent seeds (seedsPerFamily = 1),
where there is nothing to unite. */
struct CV_EXPORTS_W_SIMPLE RansacParams
{
    // The defaults sit in the constructors: OpenCV 4.6's binding generator reads a default member
    // initializer as part of the field's name.
    CV_WRAP RansacParams()
        : threshold(8.0), confidence(0.99), maxIterations(100), randomSeed(0x506f6c34), seedsPerFamily(1),
          seedRejection(3.0), unitingTolerance(3.0), localOptimization(true), useExtrinsicGuess(false),
          finalLoss(0), finalLossScale(1.0), solver(SOLVEPNP_POLY4) {}
    CV_PROP_RW double threshold;         //!< inlier threshold, pixels (reprojection error) (default 8.0)
    CV_PROP_RW double confidence;        //!< in (0, 1): adaptive termination (default 0.99)
    CV_PROP_RW int maxIterations;        //!< upper bound on the hypotheses (seeds, or seed families); at most 10^6 run (default 100)
    CV_PROP_RW int randomSeed;           //!< the result is a function of the input and this seed (default 0x506f6c34)
    CV_PROP_RW int seedsPerFamily;       //!< fourth correspondences per random triple (1..16; 1: independent seeds) (default 1)
    CV_PROP_RW double seedRejection;     //!< see above; <= 0: no rejection by the residual of (4) (default 3.0)
    CV_PROP_RW double unitingTolerance;  //!< see above; <= 0: no uniting (each seed its own pose) (default 3.0)
    CV_PROP_RW bool localOptimization;   //!< refine each new best hypothesis on its inliers (LO-RANSAC) (default true)
    CV_PROP_RW bool useExtrinsicGuess;   //!< score the pose given in rvec, tvec as the first hypothesis (default false)
    CV_PROP_RW int finalLoss;            //!< a RefineLoss for the final refinement on the inliers (default 0)
    CV_PROP_RW double finalLossScale;    //!< its scale, pixels (Huber, Cauchy) (default 1.0)
    CV_PROP_RW int solver;               //!< the seeds' solver: SOLVEPNP_POLY4, SOLVEPNP_GAO_TANG or SOLVEPNP_P3P_E3Q3 (default SOLVEPNP_POLY4)
};

//! What one SOLVEPNP_POLY4 RANSAC call did (solvePnPRansac with RansacParams).
struct CV_EXPORTS_W_SIMPLE RansacStats
{
    CV_WRAP RansacStats()
        : iterations(0), seedsDrawn(0), seedsRejected(0), seedsUnited(0), poses(0), posesScored(0),
          inliers(0) {}
    CV_PROP_RW int iterations;     //!< seeds (or seed families) counted toward the confidence
    CV_PROP_RW int seedsDrawn;     //!< 4-point seeds solved by the batch core
    CV_PROP_RW int seedsRejected;  //!< dropped by the residual of (4) (or invalid) before any pose
    CV_PROP_RW int seedsUnited;    //!< seeds that joined another seed of their family
    CV_PROP_RW int poses;          //!< poses computed by Horn
    CV_PROP_RW int posesScored;    //!< poses scored over every point (the others stopped early)
    CV_PROP_RW int inliers;        //!< inliers of the returned pose
};

/** @brief Finds an object pose from 3D-2D correspondences with outliers; a drop-in for cv::solvePnPRansac.

The same arguments, defaults and outputs as cv::solvePnPRansac: inliers gets the indices of the points
whose reprojection error at the returned pose is below reprojectionError, as an Nx1 CV_32S array (and
of the points more than 63 degrees off axis whose error is within three standard deviations of their
predicted position: there a tiny change of the pose moves the image by many pixels).
With flags = SOLVEPNP_POLY4 (or SOLVEPNP_GAO_TANG, seeds from its formula; the residual of (1) takes
the place of that of (4), on the same scale) the POLY4 RANSAC runs (RansacParams with the threshold,
confidence and iterationsCount given here, which is an upper bound on the hypotheses: adaptive termination stops
earlier); any other flag calls cv::solvePnPRansac unchanged. With useExtrinsicGuess the given pose is
scored as the first hypothesis. Returns false when no hypothesis has 4 inliers or more; then, as
cv::solvePnPRansac, rvec and tvec are still written (3x1: the guess with useExtrinsicGuess, else zeros)
and inliers is released. Bad input raises cv::Exception: the solvePnP checks, iterationsCount <= 0, reprojectionError
<= 0 or NaN, confidence outside (0, 1), an inliers output that cannot hold CV_32S.
*/
CV_EXPORTS_W bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                                 InputArray distCoeffs, OutputArray rvec, OutputArray tvec,
                                 bool useExtrinsicGuess = false, int iterationsCount = 100,
                                 float reprojectionError = 8.0, double confidence = 0.99,
                                 OutputArray inliers = noArray(), int flags = cv::SOLVEPNP_ITERATIVE);

//! cv::solvePnPRansac's USAC overload, forwarded to OpenCV unchanged (USAC_DEFAULT, USAC_MAGSAC, ...).
CV_EXPORTS_W bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputOutputArray cameraMatrix,
                                 InputArray distCoeffs, OutputArray rvec, OutputArray tvec, OutputArray inliers,
                                 const UsacParams& params = UsacParams());

/** @brief The SOLVEPNP_POLY4 RANSAC with all of its parameters, and (optionally) what it did.
Deterministic for a given params.randomSeed; safe to call from several threads at once. */
#ifndef OPENCV_BINDINGS_PARSER
CV_EXPORTS bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                               InputArray distCoeffs, InputOutputArray rvec, InputOutputArray tvec,
                               OutputArray inliers, const RansacParams& params, RansacStats* stats = nullptr);
#else
// (what OpenCV's binding generator sees of the same call: it wraps no pointer argument)
CV_EXPORTS_W bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                                 InputArray distCoeffs, InputOutputArray rvec, InputOutputArray tvec,
                                 OutputArray inliers, const RansacParams& params);
#endif

//! The same, with what it did in stats (cv2.poly4.solvePnPRansacStats in OpenCV's Python bindings).
CV_EXPORTS_AS(solvePnPRansacStats) bool solvePnPRansac(InputArray objectPoints, InputArray imagePoints,
                                                       InputArray cameraMatrix, InputArray distCoeffs,
                                                       InputOutputArray rvec, InputOutputArray tvec,
                                                       OutputArray inliers, const RansacParams& params,
                                                       CV_OUT RansacStats& stats);

/** @brief Levenberg-Marquardt refinement of a pose in Ceres, on the pixel reprojection error with
OpenCV's distortion model; the counterpart of cv::solvePnPRefineLM.

@param objectPoints, imagePoints, cameraMatrix, distCoeffs as for solvePnP (N >= 3).
@param rvec, tvec the initial pose, refined in place: 3x1 or 1x3, CV_32F or CV_64F (kept).
@param criteria maxCount iterations (COUNT; at most 10000 are run) and epsilon, the relative step size
that ends the run (EPS).
@param loss a RefineLoss. REFINE_LOSS_TRIVIAL runs ceres::TinySolver (about 3 us for 4 points);
Huber and Cauchy run ceres::Solve with that loss on each point (about 20 us and more).
@param lossScale the scale of the robust loss, in pixels.
*/
CV_EXPORTS_W void solvePnPRefineCeres(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                                      InputArray distCoeffs, InputOutputArray rvec, InputOutputArray tvec,
                                      TermCriteria criteria = TermCriteria(TermCriteria::EPS + TermCriteria::COUNT,
                                                                           20, FLT_EPSILON),
                                      int loss = REFINE_LOSS_TRIVIAL, double lossScale = 1.0);

/** @brief Refines the pose of a square fiducial (AprilTag, ArUco) on the image of its border's outer edge.

The corners a tag detector reports are the intersections of straight lines fitted to the border,
which lens distortion bends, blur shifts and four numbers summarize poorly. This refinement goes
back to the image: points along the four sides of the border's outer edge (the square of side
tagSize) are projected with the camera's distortion, the light-to-dark step is located along each
one's edge normal (the crossing of the mid level between the light margin and the dark border),
and the pose minimizes the normal distances (Gauss-Newton with Huber weights, up to three rounds of
measure-and-fit, fewer once a round moves no corner by 0.01 px). The search stays within 0.35 of a
cell of the border, so that neither the margin's far side nor the data bits inside reach it.

@param image 8-bit grayscale (CV_8UC1) image the tag was detected in.
@param tagSize side of the border's outer edge, in the units of tvec.
@param borderCells cells across that edge (AprilTag's width_at_border: 8 for tag36h11, 7 for
tag25h9, 6 for tag16h5; 6 for a 4x4 ArUco marker): the border is one cell wide.
@param cameraMatrix, distCoeffs as for solvePnP.
@param rvec, tvec the initial pose (for example solvePnP(SOLVEPNP_POLY4) on the four corners), in
cv::SOLVEPNP_IPPE_SQUARE's tag frame: corners (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0),
(-s/2, -s/2, 0), z into the tag; refined in place (3x1 or 1x3, CV_32F or CV_64F, kept).
@return true when the pose was refined; false, leaving it unchanged, where too few edge points
are found (the tag is too small or too blurred for a border step, or leaves the image) or the fit
does not give a finite pose in front of the camera.

A dark border on a light margin is assumed (AprilTag's classic families, ArUco); AprilTag's
reversed-border families (tagStandard41h12, tagCircle21h7, ...) are not refined by this.
*/
CV_EXPORTS_W bool refineSquareTagPose(InputArray image, double tagSize, int borderCells, InputArray cameraMatrix,
                                      InputArray distCoeffs, InputOutputArray rvec, InputOutputArray tvec);

//! The tag detectors whose corner conventions estimateSquareTagPose knows.
enum SquareTagDetector
{
    //! AprilTag 3 (libapriltag, pupil-apriltags, dt-apriltags): its corners p[0..3] as it reports them
    //! (the pose is then in AprilTag's tag frame: x right, y down, z into the tag), with the pixel (0, 0)
    //! at the first pixel's corner, half a pixel off OpenCV's convention (shifted here)
    TAG_DETECTOR_APRILTAG = 0,
    //! cv::aruco (cv2.aruco): its corners top-left, top-right, bottom-right, bottom-left, in OpenCV's
    //! pixel convention (the pose in ArUco's marker frame: x right, y up, z out of the marker)
    TAG_DETECTOR_ARUCO = 1
};

//! What estimateSquareTagPose found for one tag.
struct CV_EXPORTS_W_SIMPLE SquareTagPose
{
    CV_WRAP SquareTagPose() : rms(0), refinedOnBorder(false), picked(-1) {}
    CV_PROP_RW Vec3d rvec;               //!< the reported pose (tag frame to camera), the pick, refined when refinedOnBorder
    CV_PROP_RW Vec3d tvec;               //!< in the units of tagSize
    CV_PROP_RW double rms;               //!< its RMS reprojection error on the four corners, pixels (per coordinate, as solvePnPGeneric's)
    CV_PROP_RW bool refinedOnBorder;     //!< whether the border refinement moved the pick
    CV_PROP_RW int picked;               //!< the index of the pick in the solutions, -1 when there is none
    CV_PROP_RW std::vector<Vec3d> solutionRvecs;   //!< both planar poses from the corners, the lower error first
    CV_PROP_RW std::vector<Vec3d> solutionTvecs;
    CV_PROP_RW std::vector<double> solutionErrors; //!< their reprojection errors on the corners, pixels
};

/** @brief A square tag's pose from a detector's four corners: both planar solutions, the pick, and the
refinement on the tag's border when the image is given.

1. The corners are read in the detector's convention (SquareTagDetector): AprilTag 3's are shifted by
   -0.5 px to OpenCV's pixel convention, ArUco's are taken as they are. They pair with
   cv::SOLVEPNP_IPPE_SQUARE's object points (-s/2, s/2, 0), (s/2, s/2, 0), (s/2, -s/2, 0),
   (-s/2, -s/2, 0), as each detector's own pose code pairs them.
2. Both planar poses come from solvePnPGeneric(SOLVEPNP_POLY4) on the four corners.
3. The pick is the solution of the lower error, or, given previousRvec (the same tag's rotation in
   the previous frame), the one closest to it among those within twice the lower error.
4. With the image, the pick is refined on the image of the border's outer edge
   (refineSquareTagPose), with the border of the family; its rms is then recomputed on the corners.
   AprilTag's reversed-border families (tagStandard41h12, tagStandard52h13, tagCircle21h7,
   tagCircle49h12, tagCustom48h12) are not refined.

@param corners the four corners as the detector reports them (4x2, 1x4 or 4x1 2-channel, a vector
of Point2f or Point2d; CV_32F or CV_64F).
@param tagSize the side of the square through the corners, in the units the pose is wanted in: for
AprilTag's tag36h11, tag25h9, tag16h5 and for ArUco markers the black border's outer edge; for
AprilTag's other families a square inside the printed tag (5 of tagStandard41h12's 9 cells, 6 of
tagStandard52h13's and tagCustom48h12's 10, 5 of tagCircle21h7's 9 and of tagCircle49h12's 11).
@param cameraMatrix, distCoeffs as for solvePnP.
@param pose the result (SquareTagPose).
@param image the 8-bit grayscale (CV_8UC1) image, for the border refinement; empty: the corners alone.
@param detector a SquareTagDetector.
@param family the tag family: AprilTag's (tag36h11, tag25h9, tag16h5, tagStandard41h12, ...) or
ArUco's dictionary name (DICT_4X4_50, ..., DICT_ARUCO_ORIGINAL, DICT_APRILTAG_36h11, ...); it sets
the border's cells (AprilTag's width_at_border; a marker's bits plus two for ArUco).
@param previousRvec the same tag's rotation in the previous frame (3 numbers), or empty.
@return whether a pose was found (false for corners of no square in front of the camera). Bad input
(a wrong number of corners, NaN, a non-positive size, an unknown detector or family, an image that is
not CV_8UC1) raises cv::Exception.
*/
CV_EXPORTS_W bool estimateSquareTagPose(InputArray corners, double tagSize, InputArray cameraMatrix,
                                        InputArray distCoeffs, CV_OUT SquareTagPose& pose,
                                        InputArray image = noArray(), int detector = TAG_DETECTOR_APRILTAG,
                                        const String& family = "tag36h11", InputArray previousRvec = noArray());

/** @brief Finds every pose of three points; a drop-in for cv::solveP3P.
@param objectPoints, imagePoints, cameraMatrix, distCoeffs as for cv::solveP3P: 3 points (every
solution), or 4 (the one of the first three's solutions whose fourth point reprojects best).
@param rvecs, tvecs the poses, as cv::solveP3P and cv::solvePnPGeneric write them.
@param flags SOLVEPNP_P3P_E3Q3 (E3Q3's P3P, e3q3.hpp), or SOLVEPNP_P3P / SOLVEPNP_AP3P (forwarded to
cv::solveP3P).
@return the number of poses, 0..4 (0 for collinear points); the poses in front of the camera, by
ascending reprojection error. Bad input raises cv::Exception as cv::solveP3P does, naming the argument. */
CV_EXPORTS_W int solveP3P(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                          OutputArrayOfArrays rvecs, OutputArrayOfArrays tvecs, int flags);

/** @brief Every real solution of three quadrics in x, y, z: E3Q3, the complete solver of Kukelova,
Heller and Fitzgibbon @cite KukelovaHellerFitzgibbon2016 (e3q3.hpp).
@param coefficients 3 x 10 (or any 30 values, of any depth up to CV_64F): row i is c_i of
q_i = c_i . [x^2, y^2, z^2, xy, xz, yz, x, y, z, 1]. The scale of each row is free.
@param solutions output K x 3 CV_64F, one solution (x, y, z) per row, in ascending x (or K Vec3d, for
an output that holds points such as std::vector<Vec3d>).
@return K, 0..8: 0 also for a quadric that is all zero, and for a system with a curve of solutions.
NaN or infinite coefficients, or a count other than 30, raise cv::Exception naming coefficients. */
CV_EXPORTS_W int solve3Q3(InputArray coefficients, OutputArray solutions);

/** @brief The case of E3Q3, 1..8 for I..VIII, that solve3Q3 solves these quadrics by: the form (5) of
the appendix that Gauss-Jordan elimination leaves A in (0 for a quadric that is all zero). */
CV_EXPORTS_W int e3q3Case(InputArray coefficients);

/** @brief Every pose and focal length of a camera with square pixels and no skew that sees four points
where they are: P4Pf on E3Q3 (e3q3::solveP4Pf), for a photo whose focal length is not known.
@param objectPoints 4 points, any layout cv::solvePnP takes.
@param imagePoints their 4 image points in pixels, any layout cv::solvePnP takes.
@param rvecs, tvecs the poses, one 3x1 CV_64F vector each (X_cam = R X + t), best first.
@param focalLengths the focal length of each, pixels, n x 1 CV_64F.
@param principalPoint in pixels (the image centre for most cameras).
@return n, 0..8: the solutions with f > 0, the points in front and the two rows' focal lengths within
2x of each other, best first (the least reprojection error after a Gauss-Newton polish). 0 for
degenerate geometry (coincident or collinear points, a plane seen head-on). Coplanar points give at
most one solution, through their homography. A count other than 4, NaN or Inf raise cv::Exception. */
CV_EXPORTS_W int solveP4Pf(InputArray objectPoints, InputArray imagePoints, OutputArrayOfArrays rvecs,
                           OutputArrayOfArrays tvecs, OutputArray focalLengths,
                           Point2d principalPoint = Point2d(0, 0));

/** @brief The pose and focal length that best reproject N >= 4 points: P4Pf's minimal solutions on up
to 16 four-point subsets, the best on all points, refined (pose and focal length) by Levenberg-Marquardt
in Ceres. No outliers (see solvePnPfRansac).
@param rvec, tvec, focalLength outputs (3x1 CV_64F vectors, pixels). Returns false where no subset
has a solution (rvec, tvec then zeros and focalLength 0). */
CV_EXPORTS_W bool solvePnPf(InputArray objectPoints, InputArray imagePoints, Point2d principalPoint,
                            OutputArray rvec, OutputArray tvec, CV_OUT double& focalLength);

/** @brief solvePnPf with outliers: LO-MSAC on P4Pf's four-point samples. Of params, threshold,
confidence, maxIterations, randomSeed, localOptimization and finalLoss / finalLossScale apply; each
sample is solved by P4Pf, so log(1 - confidence) / log(1 - w^4) samples are needed at an inlier ratio
w (71 at 50% outliers for 0.99: raise maxIterations, 100 by default, for more outliers; at most 20000
run). inliers gets the indices (N x 1 CV_32S) whose reprojection error is below the threshold.
Returns false where no sample gives 4 inliers. */
CV_EXPORTS_W bool solvePnPfRansac(InputArray objectPoints, InputArray imagePoints, Point2d principalPoint,
                                  OutputArray rvec, OutputArray tvec, CV_OUT double& focalLength,
                                  OutputArray inliers, const RansacParams& params = RansacParams());

/** @brief Hand-eye calibration when the gripper's rotations are not known, only its translations
(the appendix's A.3, on E3Q3). Finds X, x_cam = R_X x_grip + t_X, from AX = XB for motions i whose
gripper rotation R_B^i is unknown.
@param R_A camera rotations of each motion (a vector of 3x3 Mats, or of Rodrigues vectors, as
cv::calibrateHandEye takes them), x_cam1 = R_A x_cam2 + t_A:
from the camera's poses T_1, T_2 of a fixed target (x_cam = T x_target), A = T_1 T_2^-1.
@param t_A camera translations of each motion.
@param t_B the gripper's translation in each motion, in the gripper frame of the motion's first
station: with the gripper's positions p_1, p_2 in the robot base and its rotation R_1 at the first,
t_B = R_1^T (p_2 - p_1). The rotation at the second station is not needed (cv::calibrateHandEye needs
every station's).
@param R_X, t_X outputs: 3x3 and 3x1 CV_64F each. Two motions with different rotation axes give every
solution (up to 8); more give one, the best pair's minimal solution refined on all motions in Ceres.
@return their number; 0 where the rotation axes are parallel or a rotation is the identity. Fewer
than 2 motions, counts that differ, NaN, Inf or an R_A that is not a rotation raise cv::Exception. */
CV_EXPORTS_W int calibrateHandEyeKnownTranslation(InputArrayOfArrays R_A, InputArrayOfArrays t_A,
                                                  InputArrayOfArrays t_B, OutputArrayOfArrays R_X,
                                                  OutputArrayOfArrays t_X);

//! @}

}}  // namespace cv::poly4

#endif
