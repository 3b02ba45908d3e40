// Internal: "generate" of the estimator. Minimal samples (4-subsets of the correspondences) go
// through the solver family's kernel (the Lehavi-Osserman batch core, or the Gao-Tang formula) in one call, each subset with each of its correspondences
// as L_3; the depth solutions are ranked by their residual of equations (4) before any pose is
// computed (§4), and Horn's absolute orientation turns a range of that ranking into poses.
#ifndef OPENCV_POLY4_ESTIMATOR_SEED_BATCH_HPP
#define OPENCV_POLY4_ESTIMATOR_SEED_BATCH_HPP

#include <opencv2/core.hpp>

#include "estimator/scratch.hpp"
#include "estimator/solver_family.hpp"

namespace cv { namespace poly4 { namespace detail {

struct PoseCandidate
{
    Matx33d R;
    Vec3d t;
};

//! The sizes a batch keeps on the stack: 4 tuples of kStackSolutions solutions, kStackPoses poses at once.
const int kStackSolutions = 8;
const int kStackPoses = 32;

class SeedBatch
{
public:
    /** Runs the family's kernel (the batch core for Lehavi-Osserman) on the 4 x subsets.size() tuples
    of object points P and normalized rays xy (x, y, 1), with S solutions per tuple and `polish`
    Gauss-Newton steps each, and ranks the valid depth solutions by their residual (of (4), or of
    (1) for Gao-Tang; stable: equal residuals keep the batch's order). */
    SeedBatch(SolverFamily family, const Vec3d* P, const Vec2d* xy, const Scratch<Vec4i>& subsets, int S, int polish,
              std::pmr::memory_resource* arena);

    //! the number of valid depth solutions
    int size() const { return static_cast<int>(order_.size()); }

    //! the residual of (4) of the depth solution ranked `rank` (0 = best)
    double residual(int rank) const;

    //! Horn's poses of the depth solutions ranked [begin, end) (clamped to the valid ones); more than
    //! one at a time go through the vectorized Horn of the batch core.
    Scratch<PoseCandidate> poses(int begin, int end) const;

private:
    //! the tuple of a depth solution's row (no division in stage 1, one solution a tuple)
    int tupleOf(int row) const { return S_ == 1 ? row : row / S_; }
    void fillTuples(const Vec3d* P, const Vec2d* xy, const Scratch<Vec4i>& subsets);
    void rankValid(const unsigned char* valid);

    int S_, tuples_;
    // object quads, rays, camera points and residuals in one buffer, on the stack up to the 4-point
    // case with kStackSolutions solutions per tuple
    AutoBuffer<double, 4 * (24 + 13 * kStackSolutions)> buffer_;
    Scratch<int> order_;
};

}}}  // namespace cv::poly4::detail

#endif
