// Internal: the three parts every search drives, for one PnP problem (the contract of PoseLib's
// robust estimators: generate_models, score_model, refine_model; and of OpenCV's PnPRansacCallback):
//  - generate: minimal samples -> candidate poses, through the batch core (SeedBatch);
//  - score: a pose over the points, as a sum of squared reprojection errors (here) or a truncated
//    (MSAC) sum (msac_score.hpp, on the vectorized score kernel);
//  - refine: Levenberg-Marquardt on the pixel reprojection error with the full camera model.
// The seed search of solvePnP / solvePnPGeneric (seed_search.cpp) and the RANSAC driver both use it.
#ifndef OPENCV_POLY4_ESTIMATOR_PNP_ESTIMATOR_HPP
#define OPENCV_POLY4_ESTIMATOR_PNP_ESTIMATOR_HPP

#include <climits>

#include "core/pnp_input.hpp"
#include "estimator/scratch.hpp"
#include "estimator/seed_batch.hpp"
#include "geometry/camera_model.hpp"
#include "geometry/object_shape.hpp"
#include "dispatch/refinement.hpp"

namespace cv { namespace poly4 { namespace detail {

struct ScoredPose
{
    Matx33d R;
    Vec3d t;
    double cost;
};

class PnPEstimator
{
public:
    //! The problem of the checked input, seeded by `family`; the working vectors draw from `arena`.
    PnPEstimator(const PnPInput& input, SolverFamily family, std::pmr::memory_resource* arena);

    SolverFamily family() const { return family_; }

    int size() const { return n_; }
    const Vec3d* objectPoints() const { return P_; }
    const Vec2d* imagePoints() const { return p_; }
    const CameraModel& camera() const { return cam_; }
    const ObjectShape& shape() const { return shape_; }
    //! the largest distance from the first object point: the unit of translation tolerances
    double objectScale() const { return scale_; }
    //! collinear points, or (4 points) two that coincide: no unique pose
    bool degenerate() const;

    /** Undistorts the image points to normalized rays (x, y, 1). A point whose undistortion does not
    converge (far off axis the model can fold) is not "reliable": it seeds nothing and ranks nothing,
    but the refinement, in distorted pixels, still uses it (all points are reliable if fewer than 4
    would be). */
    void computeRays();
    const Scratch<Vec2d>& rays() const { return xy_; }
    const Scratch<int>& reliable() const { return reliable_; }

    //! generate: the family's kernel on these 4-subsets (indices of the points), S solutions per tuple
    SeedBatch generate(const Scratch<Vec4i>& subsets, int S, int polish) const;

    /** score, for ranking seeds: appends the poses of the depth solutions ranked [begin, end) with
    their squared reprojection error in undistorted pixels over at most `rankingPoints` evenly spaced
    reliable points; a pose that puts a point behind the camera ranks after every pose that does not. */
    void scoreSeeds(const SeedBatch& batch, int begin, int end, int rankingPoints, Scratch<ScoredPose>& out) const;
    //! the same score for poses from elsewhere
    void scorePoses(const Scratch<PoseCandidate>& poses, int rankingPoints, Scratch<ScoredPose>& out) const;

    /** The indices of the points in front of the camera whose squared reprojection error (pixels, the
    full camera model, as cv::solvePnPRansac measures it) is below threshold2, and those errors; with
    `order`, the first `maxCount` such points in that order of all the points. `farOffAxis` (if given)
    gets the other points in front that are more than 63 degrees off axis (normalized radius > 2). */
    void inliers(const Matx33d& R, const Vec3d& t, double threshold2, std::vector<int>& out,
                 std::vector<double>* errors = nullptr, const int* order = nullptr, int maxCount = INT_MAX,
                 std::vector<int>* farOffAxis = nullptr) const;

    //! score over every point with the full camera model (distorted pixels); see reprojectionSquaredError
    double squaredError(const Matx33d& R, const Vec3d& t, bool* inFront = nullptr) const;
    //! the squared error of point i alone (the full camera model; +inf behind the camera)
    double pointSquaredError(const Matx33d& R, const Vec3d& t, int i) const;

    //! refine: refinePoseRt on every point (see refine.hpp)
    int refine(Matx33d& R, Vec3d& t, const RefineSettings& settings, double* squaredError = nullptr,
               bool* stopped = nullptr) const;

private:
    SolverFamily family_;
    const Vec3d* P_;
    const Vec2d* p_;
    int n_;
    CameraModel cam_;
    ObjectShape shape_;
    double scale_;
    Scratch<Vec2d> xy_;
    Scratch<int> reliable_;
};

}}}  // namespace cv::poly4::detail

#endif
