#include "precomp.hpp"
#include "estimator/seed_families.hpp"
#include "dispatch/kernel_table.hpp"
#include "geometry/absolute_orientation.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kPolish = 2;  // Gauss-Newton steps of a seed's depths: the pose is refined later anyway

// the mean squared distance between four object points (the square of the unit the residual of (4)
// is relative to)
double meanSquaredSpread(const double* q)
{
    double sum = 0;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
        {
            const double dx = q[3 * i] - q[3 * j], dy = q[3 * i + 1] - q[3 * j + 1], dz = q[3 * i + 2] - q[3 * j + 2];
            sum += dx * dx + dy * dy + dz * dz;
        }
    return sum / 6;
}

// the mean squared distance of four camera points from the camera centre
double meanSquaredDepth(const double* X)
{
    double sum = 0;
    for (int i = 0; i < 12; i++)
        sum += X[i] * X[i];
    return sum / 4;
}

double length3(const double* x)
{
    return std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
}

// a uniform index in [0, m) from the generator's next 32 bits, by a multiply and a shift (Lemire
// 2019) instead of RNG::uniform's integer division: the sampling is a tenth of a RANSAC's time at
// high outlier rates
inline int uniformIndex(RNG& rng, int m)
{
    return static_cast<int>((static_cast<uint64>(static_cast<unsigned>(rng)) * static_cast<uint64>(m)) >> 32);
}

}  // namespace

SeedFamilies::SeedFamilies(const PnPEstimator& problem, const std::vector<int>& pool, const FamilySettings& settings)
    : problem_(problem), pool_(pool), settings_(settings),
      K_(std::max(1, std::min(settings.seedsPerFamily, static_cast<int>(pool.size()) - 3)))
{
}

// a random triple and K_ distinct fourth correspondences, from the pool
void SeedFamilies::drawFamily(RNG& rng, int family)
{
    const int m = static_cast<int>(pool_.size());
    int* idx = &indices_[4 * K_ * family];
    int chosen[3 + 16];
    int count = 0;
    while (count < 3 + K_)
    {
        const int c = uniformIndex(rng, m);
        bool fresh = true;
        for (int k = 0; k < count; k++)
            fresh = fresh && chosen[k] != c;
        if (fresh)
            chosen[count++] = c;
    }
    for (int s = 0; s < K_; s++)
    {
        for (int k = 0; k < 3; k++)
            idx[4 * s + k] = pool_[chosen[k]];
        idx[4 * s + 3] = pool_[chosen[3 + s]];
    }
}

void SeedFamilies::solveSeeds(RNG& rng, int families)
{
    const int seeds = families * K_;
    indices_.resize(4 * seeds);
    objectQuads_.resize(12 * seeds);
    rayQuads_.resize(12 * seeds);
    cameraPoints_.resize(12 * seeds);
    residuals_.resize(seeds);
    tolerance_.resize(seeds);
    valid_.resize(seeds);
    const Vec3d* P = problem_.objectPoints();
    const Vec2d* xy = problem_.rays().data();
    for (int f = 0; f < families; f++)
        drawFamily(rng, f);
    for (int s = 0; s < seeds; s++)
        for (int i = 0; i < 4; i++)
        {
            const int j = indices_[4 * s + i];
            for (int k = 0; k < 3; k++)
                objectQuads_[12 * s + 3 * i + k] = P[j][k];
            rayQuads_[12 * s + 3 * i] = xy[j][0];
            rayQuads_[12 * s + 3 * i + 1] = xy[j][1];
            rayQuads_[12 * s + 3 * i + 2] = 1.0;
        }
    P4PBatchKernelArgs args;
    args.objectQuads = objectQuads_.data();
    args.rayQuads = rayQuads_.data();
    args.count = seeds;
    args.solutions = 1;
    args.polishIterations = kPolish;
    args.minCosine = 1e-3;
    args.cameraPoints = cameraPoints_.data();
    args.residuals = residuals_.data();
    args.valid = valid_.data();
    runSeedKernel(problem_.family(), args);
}

// the residual of (4) against what the threshold allows at this seed's depth over size, compared in
// squares (no root, no division per seed); the tolerance itself (for uniting) from the same squares
int SeedFamilies::rejectSeeds()
{
    int rejected = 0;
    const double limit = settings_.rejection * settings_.angularTolerance, limit2 = limit * limit;
    const bool uniting = settings_.uniting > 0 && K_ > 1;
    for (size_t s = 0; s < residuals_.size(); s++)
    {
        const double depth2 = meanSquaredDepth(&cameraPoints_[12 * s]), size2 = meanSquaredSpread(&objectQuads_[12 * s]);
        if (valid_[s] && settings_.rejection > 0 && !(residuals_[s] * residuals_[s] * size2 <= limit2 * depth2))
            valid_[s] = 0;
        if (valid_[s] && uniting)
            tolerance_[s] = settings_.angularTolerance * std::sqrt(depth2 / size2);
        rejected += valid_[s] ? 0 : 1;
    }
    return rejected;
}

// the surviving seed of family f that agrees with the most others (the lower residual on a tie), and
// those others
void SeedFamilies::largestAgreement(int f, std::vector<int>& members) const
{
    members.clear();
    int best = -1, bestCount = 0;
    for (int a = f * K_; a < (f + 1) * K_; a++)
    {
        if (!valid_[a])
            continue;
        int count = 1;
        for (int b = f * K_; b < (f + 1) * K_ && settings_.uniting > 0; b++)
            count += b != a && valid_[b] && agree(a, b) ? 1 : 0;
        if (count > bestCount || (count == bestCount && residuals_[a] < residuals_[best]))
        {
            best = a;
            bestCount = count;
        }
    }
    if (best < 0)
        return;
    members.push_back(best);
    for (int b = f * K_; b < (f + 1) * K_ && settings_.uniting > 0; b++)
        if (b != best && valid_[b] && agree(best, b))
            members.push_back(b);
}

void SeedFamilies::generate(RNG& rng, int families, std::vector<Hypothesis>& out, FamilyCounters& counters)
{
    solveSeeds(rng, families);
    counters.seeds += families * K_;
    counters.rejected += rejectSeeds();
    const size_t first = out.size();
    std::vector<int> members;
    for (int f = 0; f < families; f++)
    {
        if (!(settings_.uniting > 0))
        {
            // no uniting: every surviving seed is its own hypothesis
            for (int s = f * K_; s < (f + 1) * K_; s++)
            {
                members.assign(1, s);
                Hypothesis h;
                if (valid_[s] && unitedPose(members, h))
                {
                    h.family = f;
                    out.push_back(h);
                    counters.poses++;
                }
            }
            continue;
        }
        largestAgreement(f, members);
        Hypothesis h;
        if (!members.empty() && unitedPose(members, h))
        {
            h.family = f;
            out.push_back(h);
            counters.poses++;
            counters.united += static_cast<int>(members.size()) - 1;
        }
    }
    std::stable_sort(out.begin() + first, out.end(),
                     [](const Hypothesis& a, const Hypothesis& b) { return a.support > b.support; });
}

bool SeedFamilies::agree(int a, int b) const
{
    const double tol = settings_.uniting * std::max(tolerance_[a], tolerance_[b]);
    for (int i = 0; i < 3; i++)
    {
        const double da = length3(&cameraPoints_[12 * a + 3 * i]), db = length3(&cameraPoints_[12 * b + 3 * i]);
        if (!(std::abs(da - db) <= tol * 0.5 * (da + db)))
            return false;
    }
    return true;
}

// Horn from the union: the triple's camera points averaged over the members, each member's fourth
bool SeedFamilies::unitedPose(const std::vector<int>& members, Hypothesis& h) const
{
    const int m = static_cast<int>(members.size());
    Vec3d Pu[3 + 16], Xu[3 + 16];
    for (int i = 0; i < 3; i++)
    {
        Pu[i] = Vec3d(&objectQuads_[12 * members[0] + 3 * i]);
        Xu[i] = Vec3d(0, 0, 0);
        for (int s : members)
            Xu[i] += Vec3d(&cameraPoints_[12 * s + 3 * i]);
        Xu[i] *= 1.0 / m;
    }
    for (int k = 0; k < m; k++)
    {
        Pu[3 + k] = Vec3d(&objectQuads_[12 * members[k] + 9]);
        Xu[3 + k] = Vec3d(&cameraPoints_[12 * members[k] + 9]);
    }
    h.support = m;
    return absoluteOrientationHorn(Pu, Xu, 3 + m, h.R, h.t);
}

}}}  // namespace cv::poly4::detail
