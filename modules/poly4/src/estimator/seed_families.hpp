// Internal: "generate" of the RANSAC (§4 of Lehavi-Osserman): families of 4-point seeds that share a
// random triple of correspondences, solved by the batch core in one call; seeds rejected by the
// residual of equations (4) before any pose; surviving seeds whose depths of the shared triple agree
// united into one pose by Horn from all of their points.
#ifndef OPENCV_POLY4_ESTIMATOR_SEED_FAMILIES_HPP
#define OPENCV_POLY4_ESTIMATOR_SEED_FAMILIES_HPP

#include <vector>

#include "estimator/pnp_estimator.hpp"

namespace cv { namespace poly4 { namespace detail {

struct FamilySettings
{
    int seedsPerFamily = 1;
    double angularTolerance = 0;   //!< threshold / f: the angular size of an inlier's error
    double rejection = 3.0;        //!< residual of (4) allowed, in angularTolerance * depth / size (<= 0: off)
    double uniting = 3.0;          //!< relative depth agreement, in the same unit (<= 0: no uniting)
};

//! A pose hypothesis, how many seeds of its family agreed on it (1 when not united), and its family's
//! place in the order of drawing within its generate() call.
struct Hypothesis
{
    Matx33d R;
    Vec3d t;
    int support;
    int family;
};

struct FamilyCounters
{
    int seeds = 0, rejected = 0, united = 0, poses = 0;
};

class SeedFamilies
{
public:
    //! draws from the indices `pool` (at least 4) of the estimator's points
    SeedFamilies(const PnPEstimator& problem, const std::vector<int>& pool, const FamilySettings& settings);

    /** Draws `families` families with `rng`, and appends the hypotheses of those that survive,
    most supported first within this call. */
    void generate(RNG& rng, int families, std::vector<Hypothesis>& out, FamilyCounters& counters);

    //! the seeds of a family (settings.seedsPerFamily, at most the pool's size less the triple)
    int seedsPerFamily() const { return K_; }

private:
    void drawFamily(RNG& rng, int family);
    //! draws the families and runs the batch core on their seeds
    void solveSeeds(RNG& rng, int families);
    //! marks invalid the seeds whose residual of (4) is too high; returns the invalid ones
    int rejectSeeds();
    void largestAgreement(int family, std::vector<int>& members) const;
    //! whether seed a and seed b of one family agree on the depths of their triple
    bool agree(int a, int b) const;
    //! Horn's pose from the union of the seeds `members` of one family
    bool unitedPose(const std::vector<int>& members, Hypothesis& h) const;

    const PnPEstimator& problem_;
    const std::vector<int>& pool_;
    FamilySettings settings_;
    int K_;                          // seeds per family
    std::vector<int> indices_;       // 4 per seed: the triple, then the fourth
    std::vector<double> objectQuads_, rayQuads_, cameraPoints_, residuals_, tolerance_;
    std::vector<unsigned char> valid_;
};

}}}  // namespace cv::poly4::detail

#endif
