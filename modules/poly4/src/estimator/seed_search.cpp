// The staged seed search of SOLVEPNP_POLY4 and SOLVEPNP_GAO_TANG without outliers. What each stage does
// is seed_search.hpp's; its numbers are search_policy.hpp's; why, doc/design.md's.
#include "precomp.hpp"

#include <climits>

#include "estimator/p3p_seeds.hpp"
#include "estimator/search_policy.hpp"
#include "estimator/seed_search.hpp"
#include "estimator/seed_subsets.hpp"
#include "geometry/rotation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

// the policy this search runs with (search_policy.hpp)
const SearchPolicy kPolicy;
const size_t kArenaBytes = 6144;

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
        started_.reserve(2 * kPolicy.refinedCandidates + 1);
    }

    void fromGuess(const double guess[6]);
    //! the four stages on the 4-subsets (seed_search.hpp)
    void staged(const Scratch<Vec4i>& subsets);

private:
    enum class P3PSeeds { None, Plausible, Better };
    //! the stage tests: how many minima the caller wants, stage 1's poses and polish, whether the
    //! retries of stages 2 and 3 run at this implied noise, and which P3P seeds stage 4 refines
    int wantedMinima() const;
    int firstPoses() const;
    int firstPolish() const;
    bool retries(double sigma) const;
    P3PSeeds p3pSeedsWanted() const;
    void p3pPass(const Scratch<Vec4i>& subsets, bool onlyBetter);
    void refineAndKeep(const Matx33d& R, const Vec3d& t, const double* refinedError = nullptr,
                       const RefineSettings* settings = nullptr);
    void refineBest(Scratch<ScoredPose>& candidates, int toRefine, double seedTolerance = kSeedTolerance,
                    const RefineSettings* settings = nullptr);
    //! the search's refinement, stopping as soon as it is within kSeedTolerance of a minimum found, at a
    //! higher cost (LM only descends: from there it cannot reach a new minimum)
    RefineSettings stoppingAtKnownMinima() const;
    bool headsForKnownMinimum(const Matx33d& R, const Vec3d& t, double squaredError) const;
    void refineMirrors(size_t firstNew);
    bool seen(const ScoredPose& c, double seedTolerance) const;
    //! the noise level the best pose implies: its RMS error is sigma sqrt((2n - 6) / 2n) at the minimum
    double bestSigma() const;
    //! a minimum found puts the object further than kPolicy.distantObject times its size
    bool distant() const;

    const PnPEstimator& problem_;
    const int maxSolutions_;
    Poly4Solutions& solutions_;
    std::pmr::memory_resource* arena_;
    Scratch<ScoredPose> started_;  // seeds refined so far
    const RefineSettings refine_;
};


// refine a start on the pixel reprojection error with the full camera model (`settings`, or the
// search's); keep distinct minima (`refinedError`: R, t are refined already, with this final squared
// error); a refinement that its stopAt ended found no new minimum
void SeedSearch::refineAndKeep(const Matx33d& R, const Vec3d& t, const double* refinedError,
                               const RefineSettings* settings)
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
    {
        bool stopped = false;
        problem_.refine(sol.R, sol.t, settings ? *settings : refine_, &err, &stopped);  // (its own final cost)
        if (stopped)
            return;
    }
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
void SeedSearch::refineBest(Scratch<ScoredPose>& candidates, int toRefine, double seedTolerance,
                            const RefineSettings* settings)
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
        refineAndKeep(c.R, c.t, nullptr, settings);
    }
    // many points pin a planar pose down too (the two-fold ambiguity is a few-point, weak-perspective
    // effect): beyond kPolicy.retryMaxPoints only solvePnPGeneric, which reports both minima, tries mirrors
    const bool mirror = problem_.size() <= kPolicy.retryMaxPoints || maxSolutions_ > 1;
    if (problem_.shape().planar && mirror)
        refineMirrors(before);
}

// at (R, t), of this squared error, within kSeedTolerance of a minimum found, at a higher cost
bool SeedSearch::headsForKnownMinimum(const Matx33d& R, const Vec3d& t, double squaredError) const
{
    for (const Poly4Solution& k : solutions_)
        if (squaredError > k.rms * k.rms * (2 * problem_.size()) &&
            samePose(k.R, k.t, R, t, problem_.objectScale(), kSeedTolerance))
            return true;
    return false;
}

RefineSettings SeedSearch::stoppingAtKnownMinima() const
{
    RefineSettings s = refine_;
    const SeedSearch* search = this;  // (one pointer: no heap in std::function)
    s.stopAt = [search](const Matx33d& R, const Vec3d& t, double squaredError) {
        return search->headsForKnownMinimum(R, t, squaredError);
    };
    return s;
}

// Each planar local minimum seeds its mirror image, the other minimum of the two-fold ambiguity.
// Often there is no second minimum and the mirror heads for a minimum already found: its refinement
// stops as soon as it is within kSeedTolerance of one at a higher cost (LM only descends, so from a
// higher cost it cannot reach a new minimum there), and it is dropped.
void SeedSearch::refineMirrors(size_t firstNew)
{
    const RefineSettings mirrorRefine = stoppingAtKnownMinima();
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
        if (std::sqrt(s.t.dot(s.t)) > kPolicy.distantObject * problem_.objectScale())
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

int SeedSearch::wantedMinima() const
{
    // solvePnPGeneric wants several minima: no early stop there
    return maxSolutions_ > 1 ? std::max(kPolicy.refinedCandidates, maxSolutions_ + 1) : 1;
}

int SeedSearch::firstPoses() const
{
    const int n = problem_.size();
    if (maxSolutions_ > 1 || (problem_.shape().planar && n > 4))
        return INT_MAX;
    return n == 4 ? kPolicy.firstPosesFourPoints : kPolicy.firstPoses;
}

int SeedSearch::firstPolish() const
{
    return problem_.size() == 4 && !problem_.shape().planar ? kPolicy.firstPolishFourNonPlanar : kPolicy.polish;
}

// More points pin the pose down: the retries are for the few-point ambiguities where the fit is
// poor; and, whatever the fit, for nearly collinear points (their minima crowd along the near-line)
// and for distant objects of any size (the flipped, Necker, minimum of a nearly affine view).
bool SeedSearch::retries(double sigma) const
{
    const bool fewPoints = problem_.size() <= kPolicy.retryMaxPoints;
    return (fewPoints && (!(bestSigma() <= sigma) || problem_.shape().nearlyCollinear)) || distant();
}

// Four points: every plausible P3P seed in solvePnPGeneric (non-planar: the exact poses of a
// configuration with several), where the fit is poor and for nearly collinear points (minima crowd
// along the near-line); where the fit is fair, the ones that fit better than the best minimum
// already (they can only descend to a lower one).
SeedSearch::P3PSeeds SeedSearch::p3pSeedsWanted() const
{
    if (problem_.size() != 4)
        return P3PSeeds::None;
    if ((maxSolutions_ > 1 && !problem_.shape().planar) || !(bestSigma() <= kPolicy.retrySigma) ||
        problem_.shape().nearlyCollinear)
        return P3PSeeds::Plausible;
    return !(bestSigma() <= kPolicy.p3pBetterSigma) ? P3PSeeds::Better : P3PSeeds::None;
}

void SeedSearch::staged(const Scratch<Vec4i>& subsets)
{
    // stage 1: the best root combination per tuple, its best seeds refined
    const SeedBatch first = problem_.generate(subsets, kPolicy.firstSolutions, firstPolish());
    Scratch<ScoredPose> candidates(arena_);
    candidates.reserve(first.size());
    problem_.scoreSeeds(first, 0, firstPoses(), kPolicy.rankingPoints, candidates);
    refineBest(candidates, wantedMinima());
    // four points fitting poorly in solvePnP: stage 4 first, whose P3P seeds hold every exact pose of
    // the points' triangles, and the retries only while the fit stays poor
    const bool p3pFirst = maxSolutions_ == 1 && p3pSeedsWanted() == P3PSeeds::Plausible;
    if (p3pFirst)
        p3pPass(subsets, false);
    // stage 2: the rest of stage 1's seeds
    if (retries(kPolicy.retrySigma) && wantedMinima() < kPolicy.refinedCandidates)
    {
        problem_.scoreSeeds(first, firstPoses(), INT_MAX, kPolicy.rankingPoints, candidates);
        refineBest(candidates, kPolicy.refinedCandidates - wantedMinima());
    }
    // stage 3: more root combinations per tuple (the Gao-Tang formula has no others)
    if (retries(kPolicy.deepRetrySigma) && maxSolutionsPerTuple(problem_.family()) >= kPolicy.deepSolutions)
    {
        const SeedBatch second = problem_.generate(subsets, kPolicy.deepSolutions, kPolicy.polish);
        candidates.clear();
        problem_.scoreSeeds(second, 0, maxSolutions_ > 1 ? INT_MAX : kPolicy.deepPoses, kPolicy.rankingPoints,
                            candidates);
        refineBest(candidates, std::max(kPolicy.refinedCandidates, wantedMinima()));
    }
    // stage 4: the P3P seeds of four points
    const P3PSeeds p3p = p3pFirst ? P3PSeeds::None : p3pSeedsWanted();
    if (p3p != P3PSeeds::None)
        p3pPass(subsets, p3p == P3PSeeds::Better);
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
    // only seeds that could refine to a plausible minimum (keepPlausible's bound on the RMS error,
    // with room for the refinement's gain) are worth a refinement
    double best = HUGE_VAL;
    for (const Poly4Solution& s : solutions_)
        best = std::min(best, s.rms);
    const CameraModel& cam = problem_.camera();
    const double plausible = kPolicy.p3pSeedSlack * (2 * best + 1e-3 * 0.5 * (cam.fx + cam.fy));
    const double bound = onlyBetter ? best * best * 2 * problem_.size() : plausible * plausible * 2 * problem_.size();
    Scratch<PoseCandidate> poses(arena_);
    const int triangles = problem_.shape().nearlyCollinear ? 4 : (onlyBetter ? kPolicy.p3pBetterTriangles : kPolicy.p3pTriangles);
    for (const Vec4i& s : subsets)
        p3pSeeds(problem_, s, triangles, bound, poses);
    Scratch<ScoredPose> candidates(arena_);
    problem_.scorePoses(poses, kPolicy.rankingPoints, candidates);
    candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                    [bound](const ScoredPose& c) { return !(c.cost <= bound); }),
                     candidates.end());
    // the seeds that fit the image to kPolicy.exactSeedPixels, or better than the best minimum (LM only
    // descends: from there it cannot reach a known minimum), first, each unless within
    // kPolicy.exactSeedTolerance of a start or a minimum; then the others, each unless within kSeedTolerance
    const double exact = std::max(kPolicy.exactSeedPixels * kPolicy.exactSeedPixels, best * best) * 2 * problem_.size();
    Scratch<ScoredPose> exactSeeds(arena_);
    for (const ScoredPose& c : candidates)
        if (c.cost < exact)
            exactSeeds.push_back(c);
    // (the others stop as soon as they head for a known minimum: the exact ones could be a distinct
    // exact pose that close to one)
    refineBest(exactSeeds, static_cast<int>(exactSeeds.size()), kPolicy.exactSeedTolerance);
    const RefineSettings stopping = stoppingAtKnownMinima();
    refineBest(candidates, static_cast<int>(candidates.size()), kSeedTolerance, &stopping);
    // with no minimum of the family's to compare with, a fallback minimum must fit on its own
    if (fallback)
        solutions_.erase(std::remove_if(solutions_.begin(), solutions_.end(),
                                        [&cam](const Poly4Solution& s) { return !(s.rms <= kPolicy.fallbackFit * 0.5 * (cam.fx + cam.fy)); }),
                         solutions_.end());
}

// the seed subsets of the reliable points (indices into all points), without coincident points
// beyond the 4-point case; false when a planar image needs points behind the camera
bool searchSubsets(const PnPEstimator& problem, std::pmr::memory_resource* arena, Scratch<Vec4i>& subsets)
{
    const Vec3d* P = problem.objectPoints();
    const Scratch<int>& reliable = problem.reliable();
    const int nr = static_cast<int>(reliable.size());
    if (problem.shape().planar && nr >= kPolicy.straddleMinPoints &&
        straddlesCameraPlane(P, problem.rays().data(), reliable.data(), nr, problem.shape(), kPolicy.straddleDepth))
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
    solutions.reserve(2 * kPolicy.refinedCandidates + 2);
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
