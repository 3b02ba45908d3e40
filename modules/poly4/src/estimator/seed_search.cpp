// The staged seed search of SOLVEPNP_POLY4 (no outliers), so that easy cases stop early:
//  - stage 1: the best root combination per 4-tuple and choice of L_3; only the depth solutions of
//    least residual of (4) become poses (one of the four choices of L_3 for 4 points, kFirstPassPoses
//    of the 32 for more, all of them for planar objects of more than 4 points and for
//    solvePnPGeneric), and the best of those by reprojection error is refined;
//  - stage 2, while the pixel noise the best refined pose implies (its RMS error over the 2n - 6
//    degrees of freedom left) is above kRetrySigma: the other seeds of stage 1 are refined;
//  - stage 3, above kDeepRetrySigma and for nearly collinear points: the best eight combinations per
//    tuple (more local minima of the 4-point problem) are polished and their best seeds refined.
//  - stage 4, four points: the P3P solutions of two triangles of the subset (all four for nearly
//    collinear points), every plausible one in solvePnPGeneric (non-planar objects), above
//    kRetrySigma and for nearly collinear points; above kP3PBetterSigma those of the largest
//    triangle that already fit better than the best minimum; every one where the quadrics' seeds
//    found no pose (kFallbackFit). Where P4P has several exact poses the quadrics hold
//    one of them, and every one is a P3P solution of each triangle; under noise the P3P seeds reach
//    minima that the seeds of the solver family miss (doc/benchmarks.md).
// Stages 2 and 3 run for n <= kRetryMaxPoints, and for distant objects (kDistantObject) of any size;
// both also for nearly collinear points, whose formula seeds are far off (10-25% in the depths, noise-free)
// and whose minima crowd along the near-line. Seeds close to a minimum already found are skipped.
// For a planar object each refined minimum also seeds its mirror image (the two-fold ambiguity).
#include "precomp.hpp"

#include <climits>

#include "estimator/p3p_seeds.hpp"
#include "estimator/seed_search.hpp"
#include "estimator/seed_subsets.hpp"
#include "geometry/rotation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kFirstPassSolutions = 1;
// Gauss-Newton steps of the depth polish: 4 in general, 2 for the stage-1 seeds of 4 non-planar
// points, which the refinement moves anyway (doc/benchmarks.md: the same accuracy, a shorter call)
const int kPolish = 4;
const int kFirstPassPolish4NonPlanar = 2;
const int kFirstPassPoses4 = 1;
const int kFirstPassPoses = 8;
const int kSecondPassSolutions = kStackSolutions;
const int kSecondPassPoses = kStackPoses;  // of the 8 x 4 x (subsets) depth solutions of stage 3
const double kRetrySigma = 1.0;
const double kDeepRetrySigma = 2.0;
const int kRetryMaxPoints = 6;   // stages 2 and 3 run for at most this many points
const int kRankingPoints = 64;   // seeds are ranked on at most this many of the points
// A planar image whose homography puts a point behind the camera (by more than kStraddleDepth of the
// deepest point's depth) is refused, from kStraddleMinPoints points on: with 4 or 5 points the
// homography of a nearly collinear set swings with the noise.
const double kStraddleDepth = 1e-2;
const int kStraddleMinPoints = 6;
const int kRefinedCandidates = 4;  // seeds refined by the later stages (solvePnPGeneric: at least its count + 1)
const size_t kArenaBytes = 6144;
// solvePnPGeneric's P3P seeds come from this many triangles of the subset (one holds every exact pose;
// a second covers the poses the first's quartic loses to rounding, as on Table 1 of Gao & Tang)
const int kP3PTriangles = 2;
// the pass for seeds that fit better than the best minimum (solvePnP, fair fits) takes the largest
// triangle only: the second found no better minimum on the accuracy families of test_peer_accuracy.cpp
const int kP3PBetterTriangles = 1;
// Two exact poses can lie closer than kSeedTolerance (near where they coalesce): a P3P seed that fits
// every point to kExactSeedPixels (RMS) is skipped only when it is kP3PSeedTolerance close to a start
// or a minimum
const double kExactSeedPixels = 1e-6;
const double kP3PSeedTolerance = 1e-4;
// P3P seeds are refined when their RMS error is within this factor of solvePnPGeneric's plausibility bound
const double kP3PSeedSlack = 1.5;
// solvePnP on four points also tries the P3P seeds that fit better than its best minimum when the
// noise that minimum implies is above this (pixels); the plausible ones above kRetrySigma
const double kP3PBetterSigma = 0.5;
// beyond this many times its size, an object's view is nearly affine and its flipped (Necker) pose a
// near minimum: stage 2 runs for any number of points
const double kDistantObject = 300;
const double kMinRelativeDepth = 1e-6;
// a depth below this fraction of its terms' size is rounding (double's 2.2e-16 many times over)
const double kRoundingDepth = 1e-12;
// a minimum found only by the P3P seeds (the family's seeds found none) is kept when its RMS error is
// within this fraction of the focal length (8 px at f = 800: several pixels of noise)
const double kFallbackFit = 1e-2;

RefineSettings searchRefineSettings()
{
    RefineSettings refine;
    refine.maxIterations = 30;
    refine.parameterTolerance = 1e-10;
    // a step that lowers the squared error by less than 1e-6 of its value before the step ends the
    // run: such a step moved the reprojections by about 1e-3 of the RMS error
    refine.relativeCostTolerance = 1e-6;
    refine.continueShortStops = true;
    return refine;
}

class SeedSearch
{
public:
    SeedSearch(const PnPEstimator& problem, int maxSolutions, Poly4Solutions& solutions,
               std::pmr::memory_resource* arena)
        : problem_(problem), maxSolutions_(maxSolutions), solutions_(solutions), arena_(arena), started_(arena),
          refine_(searchRefineSettings())
    {
        started_.reserve(2 * kRefinedCandidates + 1);
    }

    void fromGuess(const double guess[6]);
    //! the three stages on the 4-subsets
    void staged(const Scratch<Vec4i>& subsets);

private:
    void p3pPass(const Scratch<Vec4i>& subsets, bool onlyBetter);
    void refineAndKeep(const Matx33d& R, const Vec3d& t, const double* refinedError = nullptr);
    void refineBest(Scratch<ScoredPose>& candidates, int toRefine, double seedTolerance = kSeedTolerance);
    void refineMirrors(size_t firstNew);
    bool seen(const ScoredPose& c, double seedTolerance) const;
    //! the noise level the best pose implies: its RMS error is sigma sqrt((2n - 6) / 2n) at the minimum
    double bestSigma() const;
    //! a minimum found puts the object further than kDistantObject times its size
    bool distant() const;

    const PnPEstimator& problem_;
    const int maxSolutions_;
    Poly4Solutions& solutions_;
    std::pmr::memory_resource* arena_;
    Scratch<ScoredPose> started_;  // seeds refined so far
    const RefineSettings refine_;
};

// Every point in front of the camera by more than kMinRelativeDepth of the deepest one (a float output
// cannot put it behind), and by more than kRoundingDepth of its depth's own terms (|P| + |t|): the
// returned rvec, R's Rodrigues round trip, cannot put it behind either, and the relative error of
// each depth, and so of each projection, stays near 1e-4 at worst.
bool clearlyInFront(const Matx33d& R, const Vec3d& t, const Vec3d* P, int n)
{
    double deepest = 0;
    bool clear = true;
    const double tNorm = cv::norm(t);
    for (int i = 0; i < n; i++)
    {
        const double z = R(2, 0) * P[i][0] + R(2, 1) * P[i][1] + R(2, 2) * P[i][2] + t[2];
        deepest = std::max(deepest, z);
        clear = clear && z > kRoundingDepth * (cv::norm(P[i]) + tNorm);
    }
    for (int i = 0; i < n && clear; i++)
        clear = R(2, 0) * P[i][0] + R(2, 1) * P[i][1] + R(2, 2) * P[i][2] + t[2] > kMinRelativeDepth * deepest;
    return clear;
}

// refine a start on the pixel reprojection error with the full camera model; keep distinct minima
// (`refinedError`: R, t are refined already, with this final squared error)
void SeedSearch::refineAndKeep(const Matx33d& R, const Vec3d& t, const double* refinedError)
{
    const int n = problem_.size();
    const Vec3d* P = problem_.objectPoints();
    Poly4Solution sol;
    sol.R = R;
    sol.t = t;
    double err = std::numeric_limits<double>::quiet_NaN();
    if (refinedError)
        err = *refinedError;
    else
        problem_.refine(sol.R, sol.t, refine_, &err);  // (its own final cost: one evaluation fewer)
    if (!std::isfinite(err))
        err = problem_.squaredError(sol.R, sol.t);
    sol.rms = std::sqrt(err / (2 * n));
    if (!clearlyInFront(sol.R, sol.t, P, n) || !std::isfinite(sol.rms))
        return;
    for (Poly4Solution& s : solutions_)
        if (samePose(s.R, s.t, sol.R, sol.t, problem_.objectScale()))
        {
            if (sol.rms < s.rms)
                s = sol;
            return;
        }
    solutions_.push_back(sol);
}

// a seed close to one refined before, or to a minimum found, leads to that minimum again
bool SeedSearch::seen(const ScoredPose& c, double seedTolerance) const
{
    bool close = false;
    for (const ScoredPose& s : started_)
        close = close || samePose(s.R, s.t, c.R, c.t, problem_.objectScale(), seedTolerance);
    for (const Poly4Solution& s : solutions_)
        close = close || samePose(s.R, s.t, c.R, c.t, problem_.objectScale(), seedTolerance);
    return close;
}

// refine the best distinct candidates not refined yet, then (planar) the mirror of every new minimum
void SeedSearch::refineBest(Scratch<ScoredPose>& candidates, int toRefine, double seedTolerance)
{
    std::sort(candidates.begin(), candidates.end(), [](const ScoredPose& a, const ScoredPose& b) { return a.cost < b.cost; });
    int refined = 0;
    const size_t before = solutions_.size();
    for (const ScoredPose& c : candidates)
    {
        if (refined >= toRefine)
            break;
        if (seen(c, seedTolerance))
            continue;
        started_.push_back(c);
        refined++;
        refineAndKeep(c.R, c.t);
    }
    // many points pin a planar pose down too (the two-fold ambiguity is a few-point, weak-perspective
    // effect): beyond kRetryMaxPoints only solvePnPGeneric, which reports both minima, tries mirrors
    const bool mirror = problem_.size() <= kRetryMaxPoints || maxSolutions_ > 1;
    if (problem_.shape().planar && mirror)
        refineMirrors(before);
}

// Each planar local minimum seeds its mirror image, the other minimum of the two-fold ambiguity.
// Often there is no second minimum and the mirror heads for a minimum already found: its refinement
// stops as soon as it is within kSeedTolerance of one at a higher cost (LM only descends, so from a
// higher cost it cannot reach a new minimum there), and it is dropped.
void SeedSearch::refineMirrors(size_t firstNew)
{
    const struct
    {
        const Poly4Solutions& minima;
        double scale;
        int points;
    } known{solutions_, problem_.objectScale(), problem_.size()};  // (one reference: no heap in std::function)
    RefineSettings mirrorRefine = refine_;
    mirrorRefine.stopAt = [&known](const Matx33d& R, const Vec3d& t, double squaredError) {
        for (const Poly4Solution& k : known.minima)
            if (squaredError > k.rms * k.rms * (2 * known.points) && samePose(k.R, k.t, R, t, known.scale, kSeedTolerance))
                return true;
        return false;
    };
    const ObjectShape& shape = problem_.shape();
    const Scratch<Poly4Solution> found(solutions_.begin() + firstNew, solutions_.end(), arena_);
    for (const Poly4Solution& s : found)
    {
        Matx33d R2;
        Vec3d t2;
        flippedPlanarPose(s.R, s.t, shape.centre, shape.normal, R2, t2);
        double err;
        bool reachedKnown = false;
        problem_.refine(R2, t2, mirrorRefine, &err, &reachedKnown);
        if (!reachedKnown && std::isfinite(err))  // (a failed refinement found no minimum)
            refineAndKeep(R2, t2, &err);
    }
}

bool SeedSearch::distant() const
{
    for (const Poly4Solution& s : solutions_)
        if (std::sqrt(s.t.dot(s.t)) > kDistantObject * problem_.objectScale())
            return true;
    return false;
}

double SeedSearch::bestSigma() const
{
    double best = HUGE_VAL;
    for (const Poly4Solution& s : solutions_)
        best = std::min(best, s.rms);
    const int n = problem_.size();
    return best * std::sqrt(2.0 * n / (2.0 * n - 6));
}

void SeedSearch::fromGuess(const double guess[6])
{
    Scratch<ScoredPose> candidates(1, arena_);
    candidates[0].R = rotationOf(guess);
    candidates[0].t = Vec3d(guess[3], guess[4], guess[5]);
    candidates[0].cost = 0;
    refineBest(candidates, 1);
}

void SeedSearch::staged(const Scratch<Vec4i>& subsets)
{
    const int n = problem_.size();
    const bool planar = problem_.shape().planar;
    // solvePnPGeneric wants several minima: no early stop there
    const int wanted = maxSolutions_ > 1 ? std::max(kRefinedCandidates, maxSolutions_ + 1) : 1;
    const int all = INT_MAX;
    const int firstPoses = maxSolutions_ > 1 || (planar && n > 4) ? all : (n == 4 ? kFirstPassPoses4 : kFirstPassPoses);
    const int firstPolish = n == 4 && !planar ? kFirstPassPolish4NonPlanar : kPolish;
    const SeedBatch first = problem_.generate(subsets, kFirstPassSolutions, firstPolish);
    Scratch<ScoredPose> candidates(arena_);
    candidates.reserve(first.size());
    problem_.scoreSeeds(first, 0, firstPoses, kRankingPoints, candidates);
    refineBest(candidates, wanted);
    // more points pin the pose down: the retries are for the few-point ambiguities; and, whatever the
    // fit, for nearly collinear points (their minima crowd along the near-line) and for distant
    // objects of any size (the flipped, Necker, minimum of a nearly affine view)
    const bool retry = n <= kRetryMaxPoints;
    const bool crowded = problem_.shape().nearlyCollinear;
    if (((retry && (!(bestSigma() <= kRetrySigma) || crowded)) || distant()) && wanted < kRefinedCandidates)
    {
        problem_.scoreSeeds(first, firstPoses, all, kRankingPoints, candidates);  // the rest of stage 1's
        refineBest(candidates, kRefinedCandidates - wanted);
    }
    // (the Gao-Tang formula has no other root combinations to try); nearly collinear points: whatever
    // the fit, as stage 2
    if (((retry && (!(bestSigma() <= kDeepRetrySigma) || crowded)) || distant()) &&
        maxSolutionsPerTuple(problem_.family()) >= kSecondPassSolutions)
    {
        const SeedBatch second = problem_.generate(subsets, kSecondPassSolutions, kPolish);
        candidates.clear();
        problem_.scoreSeeds(second, 0, maxSolutions_ > 1 ? all : kSecondPassPoses, kRankingPoints, candidates);
        refineBest(candidates, std::max(kRefinedCandidates, wanted));
    }
    // four points: the P3P seeds of p3pPass, every plausible one in solvePnPGeneric (non-planar: the
    // exact poses of a configuration with several), where the fit is poor and for nearly collinear
    // points (minima crowd along the near-line); where the fit is fair, the ones that fit better than
    // the best minimum already (they can only descend to a lower one)
    if (n != 4)
        return;
    if ((maxSolutions_ > 1 && !planar) || !(bestSigma() <= kRetrySigma) || crowded)
        p3pPass(subsets, false);
    else if (!(bestSigma() <= kP3PBetterSigma))
        p3pPass(subsets, true);
}

// Stage 4: the P3P solutions of the subsets' triangles, which hold every exact pose of a configuration
// with several (the quadrics hold one), refined when plausible or (onlyBetter) when they fit better
// than the best minimum found. They complete the minima the solver family's seeds found. Where those
// found none, the quadrics' seeds failed on data that is not degenerate for P4P (a planar object seen
// nearly edge-on, whose image is nearly collinear): SOLVEPNP_POLY4 then refines every P3P seed, and
// SOLVEPNP_GAO_TANG stays the formula (false where it fails for every subset).
void SeedSearch::p3pPass(const Scratch<Vec4i>& subsets, bool onlyBetter)
{
    const bool fallback = solutions_.empty();
    if (fallback && problem_.family() != SolverFamily::LehaviOsserman)
        return;
    Scratch<PoseCandidate> poses(arena_);
    for (const Vec4i& s : subsets)
        p3pSeeds(problem_, s, problem_.shape().nearlyCollinear ? 4 : (onlyBetter ? kP3PBetterTriangles : kP3PTriangles), poses);
    Scratch<ScoredPose> candidates(arena_);
    problem_.scorePoses(poses, kRankingPoints, candidates);
    // only seeds that could refine to a plausible minimum (keepPlausible's bound on the RMS error,
    // with room for the refinement's gain) are worth a refinement
    double best = HUGE_VAL;
    for (const Poly4Solution& s : solutions_)
        best = std::min(best, s.rms);
    const CameraModel& cam = problem_.camera();
    const double plausible = kP3PSeedSlack * (2 * best + 1e-3 * 0.5 * (cam.fx + cam.fy));
    const double bound = onlyBetter ? best * best * 2 * problem_.size() : plausible * plausible * 2 * problem_.size();
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [bound](const ScoredPose& c) { return !(c.cost <= bound); }),
                     candidates.end());
    // the seeds that fit the image to kExactSeedPixels, or better than the best minimum (LM only
    // descends: from there it cannot reach a known minimum), first, each unless within
    // kP3PSeedTolerance of a start or a minimum; then the others, each unless within kSeedTolerance
    const double exact = std::max(kExactSeedPixels * kExactSeedPixels, best * best) * 2 * problem_.size();
    Scratch<ScoredPose> exactSeeds(arena_);
    for (const ScoredPose& c : candidates)
        if (c.cost < exact)
            exactSeeds.push_back(c);
    refineBest(exactSeeds, static_cast<int>(exactSeeds.size()), kP3PSeedTolerance);
    refineBest(candidates, static_cast<int>(candidates.size()));
    // with no minimum of the family's to compare with, a fallback minimum must fit on its own
    if (fallback)
        solutions_.erase(std::remove_if(solutions_.begin(), solutions_.end(),
                                        [&cam](const Poly4Solution& s) { return !(s.rms <= kFallbackFit * 0.5 * (cam.fx + cam.fy)); }),
                         solutions_.end());
}

// the seed subsets of the reliable points (indices into all points), without coincident points
// beyond the 4-point case; false when a planar image needs points behind the camera
bool searchSubsets(const PnPEstimator& problem, std::pmr::memory_resource* arena, Scratch<Vec4i>& subsets)
{
    const Vec3d* P = problem.objectPoints();
    const Scratch<int>& reliable = problem.reliable();
    const int nr = static_cast<int>(reliable.size());
    if (problem.shape().planar && nr >= kStraddleMinPoints &&
        straddlesCameraPlane(P, problem.rays().data(), reliable.data(), nr, problem.shape(), kStraddleDepth))
        return false;
    Scratch<Vec3d> Pr(nr, arena);
    for (int k = 0; k < nr; k++)
        Pr[k] = P[reliable[k]];
    Scratch<Vec4i> seeds(arena);
    seedSubsets(Pr.data(), nr, seeds);
    subsets.reserve(seeds.size());
    for (Vec4i s : seeds)
    {
        for (int k = 0; k < 4; k++)
            s[k] = reliable[s[k]];
        const Vec3d Ps[4] = {P[s[0]], P[s[1]], P[s[2]], P[s[3]]};
        if (problem.size() == 4 || !hasCoincidentPoints(Ps))
            subsets.push_back(s);
    }
    return true;
}

}  // namespace

Poly4Solutions solveSeedSearch(const PnPInput& in, SolverFamily family, int maxSolutions, const double* guess,
                               std::pmr::memory_resource* memory)
{
    alignas(64) unsigned char arenaBytes[kArenaBytes];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    Poly4Solutions solutions(memory);
    solutions.reserve(2 * kRefinedCandidates + 2);
    PnPEstimator problem(in, family, &arena);
    if (problem.degenerate())
        return solutions;
    // four nearly collinear points: the search of solvePnPGeneric (every seed of stage 1) for solvePnP
    // too, whose minima crowd along the near-line; the best is returned
    const bool crowded = problem.size() == 4 && problem.shape().nearlyCollinear;
    SeedSearch search(problem, crowded ? std::max(maxSolutions, kMaxGenericSolutions) : maxSolutions, solutions, &arena);
    if (guess)
        search.fromGuess(guess);
    else
    {
        problem.computeRays();
        Scratch<Vec4i> subsets(&arena);
        if (!searchSubsets(problem, &arena, subsets))
            return solutions;  // some points are behind the camera: no valid pose
        search.staged(subsets);
        // One rule for solvePnP and solvePnPGeneric on whether a pose exists: where one search (one
        // pose, early stops; or every minimum) finds none, the other runs too, so that either both
        // return a pose or neither does. (Only data where a search fails pays for it.)
        if (solutions.empty())
            SeedSearch(problem, maxSolutions > 1 ? 1 : kMaxGenericSolutions, solutions, &arena).staged(subsets);
    }
    std::sort(solutions.begin(), solutions.end(),
              [](const Poly4Solution& a, const Poly4Solution& b) { return a.rms < b.rms; });
    if (maxSolutions > 1)
        mergeFlatValleys(problem, solutions, &arena);
    keepPlausible(solutions, maxSolutions, problem.camera());
    for (Poly4Solution& s : solutions)
        toParams(s.R, s.t, s.params);
    return solutions;
}

}}}  // namespace cv::poly4::detail
