// The batch P4P core: many 4-tuples at once, vectorized with OpenCV's universal intrinsics.
#ifndef OPENCV_POLY4_BATCH_HPP
#define OPENCV_POLY4_BATCH_HPP

#include <opencv2/core.hpp>

namespace cv { namespace poly4 {

//! @addtogroup poly4
//! @{

//! Implementations of the batch core. All compute the same thing; they differ in lanes per instruction.
enum P4PBatchPath
{
    P4P_BATCH_AUTO = 0,     //!< the widest path the CPU supports (the default); up to 4 tuples take a 4-lane path (P4P_BATCH_AVX512_256, else AVX2), whose block costs less than an 8-lane AVX-512 one
    P4P_BATCH_SCALAR = 1,   //!< the scalar reference: lehavi_osserman::computeInvariants + solveDepths per tuple
    P4P_BATCH_SIMD128 = 2,  //!< 2 lanes: SSE2..SSE4.2 (x86-64), NEON (AArch64)
    P4P_BATCH_AVX2 = 3,     //!< 4 lanes: AVX2 + FMA
    P4P_BATCH_AVX512 = 4,   //!< 8 lanes: AVX-512 F/CD/BW/DQ/VL (Skylake-X and later)
    P4P_BATCH_AVX512_256 = 5  //!< 4 lanes on an AVX-512 CPU: 256-bit vectors, 32 registers, the reciprocal estimate (AUTO's choice for up to 4 tuples there)
};

/** @brief Solves N 4-tuples with the formula of Lehavi & Osserman: per tuple the invariants, the
quadrics, the best root combinations by the residual of equations (4), a Gauss-Newton polish of
each, and the camera-frame points. Correspondence 3 of each tuple plays L_3; to try every choice of
L_3, pass the four cyclic rotations of a tuple as four tuples.

@param objectQuads N 4-tuples of object points, 12 numbers per tuple in the order P0 P1 P2 P3
(x, y, z each): N x 12 (1 channel), N x 4 (3 channels) or vector<Point3d> of size 4N. CV_64F or CV_32F.
@param rayQuads the N 4-tuples of viewing rays L0..L3 in the same layout (any non-zero length, e.g.
normalized image points (x, y, 1)). Same N as objectQuads.
@param cameraPoints output N x 12S CV_64F: for solution s of tuple t, the camera-frame points
X_0..X_3 in columns 12s..12s+11 (zero where the solution is invalid). Units of the object points.
@param residuals output N x S CV_64F: the residual of equations (4) (lehavi_osserman::equationResidual, dimensionless) of
each solution, +inf where invalid; the solutions of a tuple are sorted by it, best first.
@param valid optional output N x S CV_8U: 1 where the solution exists with all points in front of
the camera; 0 for degenerate invariants (a ray within acos(minCosine) of orthogonal to L_3, a zero
ray, coincident object points), no finite root combination, or a point behind the camera.
@param solutionsPerTuple S, how many of the 16 root combinations are polished per tuple (1..16).
@param polishIterations Gauss-Newton steps per solution (0: the formula as the paper states it), and
up to two more on a solution that fits (4) to a residual below 1e-6 but whose last step still moved it
(ill-conditioned noise-free tuples; never under noise).
@param minCosine the smallest |cos| allowed between a ray and L_3.
@return the number of valid solutions.

Memory: nothing is allocated per tuple. Besides the outputs (13S doubles and S bytes per tuple) a
float input is converted to one double copy (24 doubles per tuple); the kernels work on up to 32
tuples (8 blocks of 4 with AVX2, 4 of 8 with AVX-512) and 16 solutions at a time, on the stack (about
37 kB with AVX-512, 27 kB with AVX2 and avx512_256). Batches of more than 4096 tuples are split over cv::parallel_for_; the result does not
depend on the number of threads.
*/
CV_EXPORTS int solveP4PBatch(InputArray objectQuads, InputArray rayQuads, OutputArray cameraPoints,
                             OutputArray residuals, OutputArray valid = noArray(), int solutionsPerTuple = 1,
                             int polishIterations = 4, double minCosine = 1e-3);

/** @brief The poses of solveP4PBatch's solutions, by Horn's absolute orientation (unit quaternions),
on the same vectorized paths: for solution s of tuple t, R and t with R P_i + t ~ X_i.

@param objectQuads the N object 4-tuples given to solveP4PBatch (the same layouts and types).
@param cameraPoints its N x 12S output (CV_64F or CV_32F; N x 4S 3-channel also).
@param poses output N x 12S CV_64F: R row-major (9 numbers) then t (3) in columns 12s..12s+11, zeros
where there is no pose.
@param valid optional output N x S CV_8U: 1 where a pose was found, 0 where the camera points are all
zero (solveP4PBatch's mark of an invalid solution), where the four object points or the four camera
points coincide, or where Horn's method fails.
@return the number of poses found. NaN or Inf in a used row raises an error naming the tuple.

Memory: the outputs, and S bytes per tuple; the kernels work on blocks of at most 8 rows on the stack.
*/
CV_EXPORTS int p4pBatchPoses(InputArray objectQuads, InputArray cameraPoints, OutputArray poses,
                             OutputArray valid = noArray());

/** @brief solve3Q3 for N systems at once (E3Q3, e3q3.hpp).
@param coefficients N x 30 (or any N * 30 values, CV_64F or CV_32F): each row solve3Q3's coefficients.
@param solutions output N x 24 CV_64F: row r holds (x, y, z) of its counts[r] solutions, in ascending
x, then zeros.
@param counts output N x 1 CV_32S.
@return the total number of solutions. The rows in case VIII (the general case) are eliminated to det
M(x) together, in universal intrinsics on the current batch path (setP4PBatchPath); everything else,
the roots included, row by row. The results are solve3Q3's, row for row, on every path, to rounding:
on a system that is nearly degenerate in the elimination (the fuzzer's coefficients spread over
hundreds of orders of magnitude) the two roundings can keep a different number of roots. NaN or Inf
raises cv::Exception naming the row. Batches over 4096 rows run in parallel (cv::parallel_for_). */
CV_EXPORTS int solve3Q3Batch(InputArray coefficients, OutputArray solutions, OutputArray counts);

/** @brief P3P on E3Q3 for N triples at once: e3q3::solveP3P's steps in universal intrinsics on the
current batch path (setP4PBatchPath), several triples and candidates at a time.
@param objectTriples N x 9 (X0, X1, X2), CV_64F or CV_32F.
@param rayTriples N x 9 (their rays, any non-zero length).
@param poses output N x 48 CV_64F: up to four poses of 12 numbers (R row-major, then t; X_cam = R X + t),
then zeros.
@param counts output N x 1 CV_32S.
@return the total number of poses. Row for row e3q3::solveP3P's poses, in its order, to rounding (1e-9
on well-conditioned triples); the rows it cannot take in the lanes (zero rays or sides, a quartic that
needs Sturm sequences: about 2% of random triples) go to e3q3::solveP3P itself. NaN or Inf raises
cv::Exception naming the row. Batches over 4096 rows run in parallel (cv::parallel_for_). */
CV_EXPORTS int solveP3PBatch(InputArray objectTriples, InputArray rayTriples, OutputArray poses, OutputArray counts);

/** @brief P4Pf on E3Q3 for N problems at once (e3q3::solveP4Pf row by row): the three-quadric systems
of all rows go to solve3Q3Batch's core together.
@param objectQuads N x 12 (or any N * 12 values, CV_64F or CV_32F): four object points a row.
@param imageQuads N x 8: their image points in pixels, relative to the principal point.
@param poses output N x 104 CV_64F: up to 8 x (R row-major, t, f) a row, best first, then zeros.
@param counts output N x 1 CV_32S.
@return the total number of solutions. NaN or Inf raise cv::Exception naming the row. */
CV_EXPORTS int solveP4PfBatch(InputArray objectQuads, InputArray imageQuads, OutputArray poses, OutputArray counts);

/** @brief Forces a path of the batch core for this process (for tests and benchmarks);
P4P_BATCH_AUTO restores the default. The environment variable POLY4_BATCH_PATH (scalar, simd128,
avx2, avx512, avx512_256 or auto), read once at the first call, sets the initial choice. The choice covers the
whole solver: under P4P_BATCH_SCALAR or P4P_BATCH_SIMD128 the Levenberg-Marquardt refinement also runs
its baseline build instead of its AVX2 + FMA one. Throws
cv::Exception (StsNotImplemented) for a path the CPU or the build does not support. */
CV_EXPORTS void setP4PBatchPath(int path);

/** @brief The path a batch of `batchSize` 4-tuples runs on now (never P4P_BATCH_AUTO); by default a
large batch's. Under AUTO up to 4 tuples take a 4-lane path (see P4P_BATCH_AUTO). */
CV_EXPORTS int getP4PBatchPath(int batchSize = INT_MAX);

/** @brief The path asked for: P4P_BATCH_AUTO, or the one setP4PBatchPath or POLY4_BATCH_PATH forced.
Save and restore this around a forced run. (Restoring getP4PBatchPath() instead would force the path
that AUTO resolves to for large batches, also on the small ones, where AUTO chooses otherwise:
solvePnP's 4 tuples run on a 4-lane path under AUTO and on a half-empty AVX-512 block when that is
forced.) */
CV_EXPORTS int getRequestedP4PBatchPath();

//! Whether this build and this CPU can run `path`.
CV_EXPORTS bool isP4PBatchPathSupported(int path);

//! "auto", "scalar", "simd128", "avx2", "avx512" or "avx512_256".
CV_EXPORTS const char* p4pBatchPathName(int path);

//! @}

}}  // namespace cv::poly4

#endif
