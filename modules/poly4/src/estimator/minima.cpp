#include "precomp.hpp"
#include "estimator/minima.hpp"
#include "estimator/search_policy.hpp"
#include "geometry/rotation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const double kValleyRise = 1.01;  // at most this rise of the squared error halfway: one minimum
const double kKeepRatio = 2.0;    // solvePnPGeneric keeps rms <= kKeepRatio * best + kKeepFocal * f
const double kKeepFocal = 1e-3;

// whether s (the higher) and k lie in one valley: close, with no ridge between them
bool oneValley(const PnPEstimator& problem, const Poly4Solution& k, const Poly4Solution& s)
{
    if (!samePose(k.R, k.t, s.R, s.t, problem.objectScale(), kSeedTolerance))
        return false;
    Vec3d half;
    Rodrigues(k.R.t() * s.R, half);
    const Matx33d R = k.R * rotationOf((0.5 * half).val);
    const double halfway = problem.squaredError(R, 0.5 * (k.t + s.t));
    return halfway <= kValleyRise * s.rms * s.rms * (2 * problem.size());
}

}  // namespace

bool samePose(const Matx33d& Ra, const Vec3d& ta, const Matx33d& Rb, const Vec3d& tb, double scale, double tolerance)
{
    return norm(ta - tb) < tolerance * scale && norm(Ra - Rb, NORM_INF) < tolerance;
}

void mergeFlatValleys(const PnPEstimator& problem, Poly4Solutions& solutions, std::pmr::memory_resource* arena)
{
    Scratch<Poly4Solution> distinct(arena);
    for (const Poly4Solution& s : solutions)
    {
        bool same = false;
        for (const Poly4Solution& k : distinct)
            same = same || oneValley(problem, k, s);
        if (!same)
            distinct.push_back(s);
    }
    solutions.assign(distinct.begin(), distinct.end());
}

void keepPlausible(Poly4Solutions& solutions, int maxSolutions, const CameraModel& camera)
{
    if (solutions.empty())
        return;
    const double keep = kKeepRatio * solutions[0].rms + kKeepFocal * 0.5 * (camera.fx + camera.fy);
    size_t kept = 1;
    while (kept < solutions.size() && static_cast<int>(kept) < maxSolutions && solutions[kept].rms <= keep)
        kept++;
    solutions.resize(kept);
}

// Every point in front of the camera by more than kPolicy.minRelativeDepth of the deepest one (a float output
// cannot put it behind), and by more than kPolicy.roundingDepth of its depth's own terms (|P| + |t|): the
// returned rvec, R's Rodrigues round trip, cannot put it behind either, and the relative error of
// each depth, and so of each projection, stays near 1e-4 at worst.
bool clearlyInFront(const Matx33d& R, const Vec3d& t, const Vec3d* P, int n)
{
    const SearchPolicy kPolicy;  // (the search's own policy, its defaults)
    double nearest = HUGE_VAL, deepest = 0;
    bool clear = true;  // (false for a NaN depth too)
    const double tNorm = cv::norm(t);
    for (int i = 0; i < n; i++)
    {
        const double z = R(2, 0) * P[i][0] + R(2, 1) * P[i][1] + R(2, 2) * P[i][2] + t[2];
        nearest = std::min(nearest, z);
        deepest = std::max(deepest, z);
        clear = clear && z > kPolicy.roundingDepth * (cv::norm(P[i]) + tNorm);
    }
    return clear && nearest > kPolicy.minRelativeDepth * deepest;
}

}}}  // namespace cv::poly4::detail
