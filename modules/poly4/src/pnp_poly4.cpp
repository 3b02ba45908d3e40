// SOLVEPNP_POLY4 for n >= 4 points: every seed 4-tuple with each correspondence as L_3 goes through
// the batch core in one call, Horn turns the depths into poses, the poses are ranked by their
// reprojection error over all points, and the best few are refined with Ceres.
#include "precomp.hpp"

#include <climits>
#include <memory_resource>

#include "pnp_poly4.hpp"
#include "absolute_orientation.hpp"
#include "object_shape.hpp"
#include "p4p_batch.hpp"
#include "refine.hpp"
#include "rotation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kSeedSubsets = 8;           // 4-subsets tried when n > 4
// The search is staged so that easy cases stop early.
// Stage 1: the best root combination per 4-tuple and choice of L_3; only the depth solutions of
// least residual of (4) become poses (one of the four choices of L_3 for 4 points, kFirstPassPoses
// of the 32 for more, all of them for planar objects of more than 4 points and for solvePnPGeneric),
// and the best of those by reprojection error is refined. Stages 2 and 3 run for n <= kRetryMaxPoints.
// Stage 2, while the pixel noise the best refined pose implies (its RMS error over the 2n - 6
// degrees of freedom left) is above kRetrySigma: the other seeds of stage 1 are refined.
// Stage 3, above kDeepRetrySigma: the best eight combinations per tuple (more local minima of the
// 4-point problem) are polished and their best seeds refined.
// Seeds close to a minimum already found are skipped. Measured in the closing notes of issue 3.
const int kFirstPassSolutions = 1;
// Gauss-Newton steps of the depth polish: the batch core's default, and two for the stage-1 seeds of
// 4 non-planar points, which the refinement then moves anyway. Against 4 steps, every non-planar row
// of poly4_accuracy_table keeps its accuracy figures but the 2 px tail, which improves (rms p90
// 1.57 -> 1.56, p99 3.50 -> 3.46 px; 3 steps give the same table), and the call is 60 ns shorter.
// Planar objects keep 4 (with 3, the far tag's rows moved by up to 0.9%: 0.5 px rotation median
// 0.947 -> 0.955 deg), and so do more points (their 32 seed tuples are not in that table).
const int kPolish = 4;
const int kFirstPassPolish4NonPlanar = 2;
const int kFirstPassPoses4 = 1;
const int kFirstPassPoses = 8;
const int kSecondPassSolutions = 8;
const int kSecondPassPoses = 32;     // of the 8 x 4 x (subsets) depth solutions of stage 3
const double kRetrySigma = 1.0;
const double kDeepRetrySigma = 2.0;
const int kRetryMaxPoints = 6;        // stages 2 and 3 run for at most this many points
const int kRankingPoints = 64;        // seeds are ranked on at most this many of the points
// A planar image whose homography puts a point behind the camera (by more than kStraddleDepth of the
// deepest point's depth) is refused, from kStraddleMinPoints points on: with 4 or 5 points the
// homography of a nearly collinear set swings with the noise (7.5% false refusals at 1 px, 4 points).
const double kStraddleDepth = 1e-2;
const int kStraddleMinPoints = 6;
const double kSeedTolerance = 3e-2;   // seeds closer than this (rotation, translation / size) are one seed
const int kRefinedCandidates = 4;     // seeds refined by the later stages (solvePnPGeneric: at least its count + 1)
const double kKeepRatio = 2.0;        // solvePnPGeneric keeps rms <= kKeepRatio * best + kKeepFocal * f
const double kKeepFocal = 1e-3;
const double kValleyRise = 1.01;      // refined poses with at most this rise of the squared error halfway are one minimum

// The working vectors of one call draw from one stack arena (the heap only once it is used up): a
// 4-point call made ten small allocations
template <typename T>
using Scratch = std::pmr::vector<T>;
const size_t kArenaBytes = 6144;

template <typename V>
double sqNorm(const V& v)
{
    return v.dot(v);
}

// Well-spread 4-subsets: a greedy farthest-point one, then pseudo-random ones (fixed seed: the
// result does not depend on cv::theRNG()).
void seedSubsets(const Vec3d* P, int n, Scratch<Vec4i>& subsets)
{
    subsets.reserve(kSeedSubsets);
    if (n == 4)
    {
        subsets.push_back(Vec4i(0, 1, 2, 3));
        return;
    }
    Vec3d c;
    for (int i = 0; i < n; i++)
        c += P[i];
    c *= 1.0 / n;
    auto argmax = [&](auto score) {
        int best = 0;
        double bestScore = -1;
        for (int i = 0; i < n; i++)
        {
            const double s = score(i);
            if (s > bestScore)
            {
                bestScore = s;
                best = i;
            }
        }
        return best;
    };
    const int i0 = argmax([&](int i) { return sqNorm(P[i] - c); });
    const int i1 = argmax([&](int i) { return sqNorm(P[i] - P[i0]); });
    const int i2 = argmax([&](int i) { return sqNorm((P[i] - P[i0]).cross(P[i1] - P[i0])); });
    const Vec3d normal = (P[i1] - P[i0]).cross(P[i2] - P[i0]);
    const int i3 = argmax([&](int i) {
        if (i == i0 || i == i1 || i == i2)
            return -1.0;
        // out of the plane first; for planar objects, far from the three chosen points
        const double h = std::abs(normal.dot(P[i] - P[i0]));
        const double m = std::min(sqNorm(P[i] - P[i0]),
                                  std::min(sqNorm(P[i] - P[i1]), sqNorm(P[i] - P[i2])));
        return h * 1e6 + m;
    });
    subsets.push_back(Vec4i(i0, i1, i2, i3));
    RNG rng(0x506f6c34);
    for (int attempt = 0; attempt < 10 * kSeedSubsets && static_cast<int>(subsets.size()) < kSeedSubsets; attempt++)
    {
        Vec4i s;
        for (int k = 0; k < 4; k++)
        {
            bool fresh;
            do
            {
                s[k] = rng.uniform(0, n);
                fresh = true;
                for (int q = 0; q < k; q++)
                    fresh = fresh && s[q] != s[k];
            } while (!fresh);
        }
        subsets.push_back(s);
    }
}

bool samePose(const Matx33d& Ra, const Vec3d& ta, const Matx33d& Rb, const Vec3d& tb, double scale,
              double tolerance = 1e-6)
{
    return norm(ta - tb) < tolerance * scale && norm(Ra - Rb, NORM_INF) < tolerance;
}

struct PoseCandidate
{
    Matx33d R;
    Vec3d t;
};

// The seed depths: each 4-subset with each correspondence as L_3 (keeping the cyclic order of the
// other three) is one tuple of the batch core, run once; the valid depth solutions are kept in order
// of their residual of (4), which ranks them before any pose is computed (§4: a configuration with a
// large error is dropped without solving the absolute orientation). poses() turns a range of that
// order into poses with Horn, so a later stage takes more of the same batch without running it again.
class SeedBatch
{
public:
    SeedBatch(const Vec3d* P, const Scratch<Vec2d>& xy, const Scratch<Vec4i>& subsets, int S, int polish,
              std::pmr::memory_resource* arena)
        : S_(S), tuples_(4 * static_cast<int>(subsets.size())), buffer_((24 + 13 * S) * tuples_), order_(arena)
    {
        double* objectQuads = buffer_.data();
        double* rayQuads = objectQuads + 12 * tuples_;
        double* X = rayQuads + 12 * tuples_;
        double* residuals = X + 12 * S * tuples_;
        AutoBuffer<unsigned char, 4 * kSecondPassSolutions> valid(S * tuples_);
        for (size_t q = 0; q < subsets.size(); q++)
        {
            // the subset's points and rays once, then its four cyclic rotations as two pieces each
            double o[24], l[24];
            for (int i = 0; i < 4; i++)
            {
                const int src = subsets[q][i];
                for (int k = 0; k < 3; k++)
                    o[3 * i + k] = o[12 + 3 * i + k] = P[src][k];
                l[3 * i] = l[12 + 3 * i] = xy[src][0];
                l[3 * i + 1] = l[12 + 3 * i + 1] = xy[src][1];
                l[3 * i + 2] = l[12 + 3 * i + 2] = 1.0;
            }
            for (int axis = 0; axis < 4; axis++)
            {
                std::copy(o + 3 * (axis + 1), o + 3 * (axis + 5), &objectQuads[12 * (4 * q + axis)]);
                std::copy(l + 3 * (axis + 1), l + 3 * (axis + 5), &rayQuads[12 * (4 * q + axis)]);
            }
        }
        P4PBatchKernelArgs args;
        args.objectQuads = objectQuads;
        args.rayQuads = rayQuads;
        args.count = tuples_;
        args.solutions = S;
        args.polishIterations = polish;
        args.minCosine = 1e-3;
        args.cameraPoints = X;
        args.residuals = residuals;
        args.valid = valid.data();
        runP4PBatch(args);
        order_.reserve(tuples_ * S);
        for (int row = 0; row < tuples_ * S; row++)
            if (valid[row])
                order_.push_back(row);
        // (stable: equal residuals keep the batch's order; insertion sort for the 4 rows of a 4-point
        // call, where std::stable_sort's temporary buffer was a heap allocation; its quadratic cost
        // and mispredicted exits made the 32 rows of a 10-point call 3 us slower, so no further)
        auto byResidual = [&](int a, int b) { return residuals[a] < residuals[b]; };
        if (order_.size() <= 8)
            for (size_t q = 1; q < order_.size(); q++)
                for (size_t k = q; k > 0 && byResidual(order_[k], order_[k - 1]); k--)
                    std::swap(order_[k], order_[k - 1]);
        else
            std::stable_sort(order_.begin(), order_.end(), byResidual);
    }

    int size() const { return static_cast<int>(order_.size()); }

    //! Horn's poses of the depth solutions ranked [begin, end) by residual (clamped to the valid ones);
    //! more than one at a time go through the vectorized Horn of the batch core.
    Scratch<PoseCandidate> poses(int begin, int end) const
    {
        end = std::min(end, size());
        const int m = std::max(0, end - begin);
        Scratch<PoseCandidate> out(order_.get_allocator());
        out.reserve(m);
        const double* objectQuads = buffer_.data();
        const double* X = objectQuads + 24 * tuples_;
        if (m == 1)
        {
            const int row = order_[begin];
            PoseCandidate c;
            if (absoluteOrientationHorn(reinterpret_cast<const Vec3d*>(&objectQuads[12 * tupleOf(row)]),
                                        reinterpret_cast<const Vec3d*>(&X[12 * row]), 4, c.R, c.t))
                out.push_back(c);
            return out;
        }
        // the rows' object 4-tuples and camera points side by side, then the poses
        AutoBuffer<double, 36 * kSecondPassPoses> buffer(36 * m);
        AutoBuffer<unsigned char, kSecondPassPoses> solved(m);
        double *Pm = buffer.data(), *Xm = Pm + 12 * m, *poses = Xm + 12 * m;
        for (int r = 0; r < m; r++)
        {
            const int row = order_[begin + r];
            std::copy(objectQuads + 12 * tupleOf(row), objectQuads + 12 * (tupleOf(row) + 1), Pm + 12 * r);
            std::copy(X + 12 * row, X + 12 * (row + 1), Xm + 12 * r);
        }
        HornBatchKernelArgs args;
        args.objectQuads = Pm;
        args.cameraPoints = Xm;
        args.count = m;
        args.solutions = 1;
        args.poses = poses;
        args.solved = solved.data();
        runHornBatch(args);
        for (int r = 0; r < m; r++)
            if (solved[r])
            {
                PoseCandidate c;
                c.R = Matx33d(poses + 12 * r);
                c.t = Vec3d(poses + 12 * r + 9);
                out.push_back(c);
            }
        return out;
    }

private:
    //! the tuple of a depth solution's row (no division in stage 1, one solution a tuple)
    int tupleOf(int row) const { return S_ == 1 ? row : row / S_; }

    int S_, tuples_;
    // object quads, rays, camera points, residuals in one buffer, on the stack up to the 4-point case
    // with 8 solutions per tuple: a 4-point call allocates almost nothing (allocations were a tenth
    // of its time)
    AutoBuffer<double, 4 * (24 + 13 * kSecondPassSolutions)> buffer_;
    Scratch<int> order_;
};

struct Scored
{
    Matx33d R;
    Vec3d t;
    double cost;
};

}  // namespace

Poly4Solutions solvePoly4(const PnPInput& in, int maxSolutions, const double* guess, std::pmr::memory_resource* memory)
{
    const int n = static_cast<int>(in.objectPoints.size());
    const Scratch<Vec3d>& P = in.objectPoints;
    const Scratch<Vec2d>& p = in.imagePoints;
    alignas(64) unsigned char arenaBytes[kArenaBytes];
    std::pmr::monotonic_buffer_resource arena(arenaBytes, sizeof(arenaBytes));
    CameraModel cam;
    cam.set(in.cameraMatrix, in.distCoeffs);
    Poly4Solutions solutions(memory);
    solutions.reserve(2 * kRefinedCandidates + 2);
    const ObjectShape shape = objectShape(P.data(), n);
    if (shape.collinear || (n == 4 && hasCoincidentPoints(P.data())))
        return solutions;

    double objectScale2 = 0;
    for (const Vec3d& q : P)
        objectScale2 = std::max(objectScale2, sqNorm(q - P[0]));
    const double objectScale = std::sqrt(objectScale2);
    RefineSettings refine;
    refine.maxIterations = 30;
    refine.parameterTolerance = 1e-10;
    // a step that lowers the squared error by less than 1e-6 of its value before the step ends the run:
    // such a step moved the reprojections by about 1e-3 of the RMS error (the square root), and a
    // converging run's later steps move them less. Against the earlier rule (1e-8 of the starting
    // error) every row of the accuracy table is unchanged to 3 digits, and a converged 4-point
    // refinement ends one step earlier (a Jacobian, a solve and a residual evaluation fewer).
    refine.relativeCostTolerance = 1e-6;
    // a mirror start (below) stops where it comes within kSeedTolerance of a minimum found before, at
    // a higher cost than that minimum's: LM only descends, so from a lower cost it is headed elsewhere
    // (one captured reference: std::function keeps that without a heap allocation)
    const struct
    {
        const Poly4Solutions& minima;
        double scale;
        int points;
    } known{solutions, objectScale, n};

    // refine a start on the pixel reprojection error with the full camera model; keep distinct minima
    // (`refinedError`: R, t are refined already, with this final squared error)
    auto refineAndKeep = [&](const Matx33d& R, const Vec3d& t, const double* refinedError = nullptr) {
        Poly4Solution sol;
        sol.R = R;
        sol.t = t;
        // the refinement reports its final squared error (one evaluation of all points fewer)
        double err = std::numeric_limits<double>::quiet_NaN();
        if (refinedError)
            err = *refinedError;
        else
            refinePoseRt(P.data(), p.data(), n, cam, sol.R, sol.t, refine, &err);
        bool inFront = true;
        if (std::isfinite(err))
            for (int i = 0; i < n && inFront; i++)
                inFront = sol.R(2, 0) * P[i][0] + sol.R(2, 1) * P[i][1] + sol.R(2, 2) * P[i][2] + sol.t[2] > 0;
        else
            err = reprojectionSquaredError(P.data(), p.data(), n, cam, sol.R, sol.t, &inFront);
        sol.rms = std::sqrt(err / (2 * n));
        if (!inFront || !std::isfinite(sol.rms))
            return;
        for (Poly4Solution& s : solutions)
            if (samePose(s.R, s.t, sol.R, sol.t, objectScale))
            {
                if (sol.rms < s.rms)
                    s = sol;
                return;
            }
        solutions.push_back(sol);
    };
    auto bestRms = [&] {
        double best = HUGE_VAL;
        for (const Poly4Solution& s : solutions)
            best = std::min(best, s.rms);
        return best;
    };
    Scratch<Scored> started(&arena);
    started.reserve(2 * kRefinedCandidates + 1);
    // refine the best distinct candidates not refined yet, then (planar) the mirror of every minimum
    auto refineBest = [&](Scratch<Scored>& candidates, int toRefine) {
        std::sort(candidates.begin(), candidates.end(), [](const Scored& a, const Scored& b) { return a.cost < b.cost; });
        int refined = 0;
        const size_t before = solutions.size();
        for (const Scored& c : candidates)
        {
            if (refined >= toRefine)
                break;
            // a seed close to one refined before, or to a minimum found, leads to that minimum again
            bool seen = false;
            for (const Scored& s : started)
                seen = seen || samePose(s.R, s.t, c.R, c.t, objectScale, kSeedTolerance);
            for (const Poly4Solution& s : solutions)
                seen = seen || samePose(s.R, s.t, c.R, c.t, objectScale, kSeedTolerance);
            if (seen)
                continue;
            started.push_back(c);
            refined++;
            refineAndKeep(c.R, c.t);
        }
        // many points pin a planar pose down too (the two-fold ambiguity is a few-point, weak-perspective
        // effect): beyond kRetryMaxPoints only solvePnPGeneric, which reports both minima, tries mirrors
        const bool mirror = n <= kRetryMaxPoints || maxSolutions > 1;
        if (shape.planar && mirror)
        {
            // (made here: a std::function copied and assigned on every call was 2% of a non-planar one)
            RefineSettings mirrorRefine = refine;
            mirrorRefine.stopAt = [&known](const Matx33d& R, const Vec3d& t, double squaredError) {
                for (const Poly4Solution& k : known.minima)
                    if (squaredError > k.rms * k.rms * (2 * known.points) &&
                        samePose(k.R, k.t, R, t, known.scale, kSeedTolerance))
                        return true;
                return false;
            };
            // each planar local minimum seeds its mirror image, the other minimum of the two-fold ambiguity.
            // Often there is no second minimum and the mirror heads for a minimum already found: its
            // refinement stops as soon as it is within kSeedTolerance of one, and it is dropped there.
            const Scratch<Poly4Solution> found(solutions.begin() + before, solutions.end(), &arena);
            for (const Poly4Solution& s : found)
            {
                Matx33d R2;
                Vec3d t2;
                flippedPlanarPose(s.R, s.t, shape.centre, shape.normal, R2, t2);
                double err;
                bool reachedKnown = false;
                refinePoseRt(P.data(), p.data(), n, cam, R2, t2, mirrorRefine, &err, &reachedKnown);
                if (!reachedKnown && std::isfinite(err))  // (a failed refinement found no minimum)
                    refineAndKeep(R2, t2, &err);
            }
        }
    };

    if (guess)
    {
        Scratch<Scored> candidates(1, &arena);
        candidates[0].R = rotationOf(guess);
        candidates[0].t = Vec3d(guess[3], guess[4], guess[5]);
        candidates[0].cost = 0;
        refineBest(candidates, 1);
    }
    else
    {
        // normalized rays (x, y, 1) of the undistorted image points; a point whose undistortion
        // does not converge (far off axis the model can fold) seeds nothing and ranks nothing, but
        // the refinement, in distorted pixels, still uses it
        Scratch<Vec2d> xy(n, &arena);
        Scratch<int> reliable(&arena);
        reliable.reserve(n);
        for (int i = 0; i < n; i++)
        {
            const double xd = (p[i][0] - cam.cx) / cam.fx, yd = (p[i][1] - cam.cy) / cam.fy;
            bool ok = true;
            if (cam.distorted)
                ok = undistortNormalized(cam, xd, yd, xy[i][0], xy[i][1]);
            else
                xy[i] = Vec2d(xd, yd);
            if (ok)
                reliable.push_back(i);
        }
        if (reliable.size() < 4)
        {
            reliable.resize(n);
            for (int i = 0; i < n; i++)
                reliable[i] = i;
        }
        if (shape.planar && static_cast<int>(reliable.size()) >= kStraddleMinPoints &&
            straddlesCameraPlane(P.data(), xy.data(), reliable.data(), static_cast<int>(reliable.size()), shape, kStraddleDepth))
            return solutions;  // some points are behind the camera: no valid pose
        const int nr = static_cast<int>(reliable.size());
        Scratch<Vec3d> Pr(nr, &arena);
        for (int k = 0; k < nr; k++)
            Pr[k] = P[reliable[k]];
        Scratch<Vec4i> seeds(&arena), subsets(&arena);
        seedSubsets(Pr.data(), nr, seeds);
        subsets.reserve(seeds.size());
        for (Vec4i s : seeds)
        {
            for (int k = 0; k < 4; k++)
                s[k] = reliable[s[k]];
            const Vec3d Ps[4] = {P[s[0]], P[s[1]], P[s[2]], P[s[3]]};
            if (n == 4 || !hasCoincidentPoints(Ps))
                subsets.push_back(s);
        }
        // rank by the reprojection error over all points in undistorted pixels; a pose that puts a
        // point behind the camera ranks after every pose that does not (the refinement may still
        // bring it in front: points near the camera plane are at the mercy of small errors)
        // (on at most kRankingPoints evenly spaced points: the ranking only has to find the basin)
        const int rankStep = (nr + kRankingPoints - 1) / kRankingPoints;
        // appends the poses of the batch's depth solutions ranked [begin, end), scored
        auto scoreSeeds = [&](const SeedBatch& batch, int begin, int end, Scratch<Scored>& candidates) {
            for (const PoseCandidate& c : batch.poses(begin, end))
            {
                double cost = 0;
                int behind = 0;
                for (int k = 0; k < nr; k += rankStep)
                {
                    const int i = reliable[k];
                    const Vec3d X = c.R * P[i] + c.t;
                    behind += X[2] > 0 ? 0 : 1;
                    const double dx = cam.fx * (X[0] / X[2] - xy[i][0]), dy = cam.fy * (X[1] / X[2] - xy[i][1]);
                    cost += dx * dx + dy * dy;
                }
                if (!std::isfinite(cost))
                    continue;
                Scored s;
                s.R = c.R;
                s.t = c.t;
                s.cost = cost + behind * 1e300;  // lexicographic: fewer points behind first
                candidates.push_back(s);
            }
        };
        // solvePnPGeneric wants several minima: no early stop there
        const int wanted = maxSolutions > 1 ? std::max(kRefinedCandidates, maxSolutions + 1) : 1;
        const int all = INT_MAX;
        const int firstPoses = maxSolutions > 1 || (shape.planar && n > 4) ? all : (n == 4 ? kFirstPassPoses4 : kFirstPassPoses);
        const int firstPolish = n == 4 && !shape.planar ? kFirstPassPolish4NonPlanar : kPolish;
        const SeedBatch first(P.data(), xy, subsets, kFirstPassSolutions, firstPolish, &arena);
        Scratch<Scored> candidates(&arena);
        candidates.reserve(first.size());
        scoreSeeds(first, 0, firstPoses, candidates);
        refineBest(candidates, wanted);
        // more points pin the pose down: the retries are for the few-point ambiguities
        const bool retry = n <= kRetryMaxPoints;
        // the noise level the best pose implies: its RMS error is sigma sqrt((2n - 6) / 2n) at the minimum
        auto bestSigma = [&] { return bestRms() * std::sqrt(2.0 * n / (2.0 * n - 6)); };
        if (retry && !(bestSigma() <= kRetrySigma) && wanted < kRefinedCandidates)
        {
            scoreSeeds(first, firstPoses, all, candidates);  // the rest of stage 1's depth solutions
            refineBest(candidates, kRefinedCandidates - wanted);
        }
        if (retry && !(bestSigma() <= kDeepRetrySigma))
        {
            const SeedBatch second(P.data(), xy, subsets, kSecondPassSolutions, kPolish, &arena);
            candidates.clear();
            scoreSeeds(second, 0, maxSolutions > 1 ? all : kSecondPassPoses, candidates);
            refineBest(candidates, std::max(kRefinedCandidates, wanted));
        }
    }

    std::sort(solutions.begin(), solutions.end(),
              [](const Poly4Solution& a, const Poly4Solution& b) { return a.rms < b.rms; });
    if (solutions.empty())
        return solutions;
    // Where the cost is flat (a planar target seen head-on, along its tilt), refinements from
    // different starts stop apart, each where a step gained less than the stop rule: ~1e-4 apart,
    // at errors equal to 1e-7, which samePose's 1e-6 keeps as distinct minima. Two of them are one
    // minimum when they are within kSeedTolerance and the pose halfway between them costs no more than
    // the higher of the two (by kValleyRise): distinct minima have a ridge between them. The lower is kept.
    if (maxSolutions > 1)
    {
        Scratch<Poly4Solution> distinct(&arena);
        for (const Poly4Solution& s : solutions)
        {
            bool same = false;
            for (const Poly4Solution& k : distinct)
                if (!same && samePose(k.R, k.t, s.R, s.t, objectScale, kSeedTolerance))
                {
                    Vec3d half;
                    Rodrigues(k.R.t() * s.R, half);
                    const Matx33d R = k.R * rotationOf((0.5 * half).val);
                    const double halfway = reprojectionSquaredError(P.data(), p.data(), n, cam, R, 0.5 * (k.t + s.t));
                    same = halfway <= kValleyRise * s.rms * s.rms * (2 * n);  // (s is the higher: sorted)
                }
            if (!same)
                distinct.push_back(s);
        }
        solutions.assign(distinct.begin(), distinct.end());
    }
    const double keep = kKeepRatio * solutions[0].rms + kKeepFocal * 0.5 * (cam.fx + cam.fy);
    size_t kept = 1;
    while (kept < solutions.size() && static_cast<int>(kept) < maxSolutions && solutions[kept].rms <= keep)
        kept++;
    solutions.resize(kept);
    for (Poly4Solution& s : solutions)
        toParams(s.R, s.t, s.params);
    return solutions;
}

}}}  // namespace cv::poly4::detail
