// Internal: the layout of a batch of 4-tuples, shared by the batch kernels (batch/) and the solvers that
// work on tuples the same way (solvers/gao_tang/tuples.hpp). Free of OpenCV headers, like the kernels'
// own headers: the per-instruction-set units include it.
#ifndef OPENCV_POLY4_CORE_P4P_TUPLES_HPP
#define OPENCV_POLY4_CORE_P4P_TUPLES_HPP

namespace cv { namespace poly4 { namespace detail {

/** What every kernel does to each 4-tuple t (rows of 12 doubles, point 3 plays L_3):
 - invariants of §2.4 (computeInvariants), quadrics Q0..Q3, both roots of each;
 - the 16 root combinations with the signs of §4, ranked by the sum of squares of equations (4);
 - for each of the best `solutions` combinations: `polishIterations` Gauss-Newton steps on (4), each
   kept only if it lowers the cost (solveDepths with maxSolutions = 1 is the scalar reference for
   solutions = 1), then the camera-frame points.
 Outputs for solution s of tuple t: cameraPoints[(t * solutions + s) * 12 + 3 * i + c],
 residuals[t * solutions + s] (equationResidual; +inf when invalid), valid[t * solutions + s] (1 or 0:
 degenerate invariants, no finite combination, or a point behind the camera). */
struct P4PBatchKernelArgs
{
    const double* objectQuads;  //!< count x 12: P0 P1 P2 P3
    const double* rayQuads;     //!< count x 12: L0 L1 L2 L3, any non-zero length
    int count;
    int solutions;              //!< 1..16 combinations polished per tuple
    int polishIterations;
    double minCosine;
    double* cameraPoints;       //!< count x solutions x 12
    double* residuals;          //!< count x solutions
    unsigned char* valid;       //!< count x solutions
};

}}}  // namespace cv::poly4::detail

#endif
