#include "precomp.hpp"
#include "estimator/minima.hpp"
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

}}}  // namespace cv::poly4::detail
