#include "precomp.hpp"
#include "estimator/seed_subsets.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

double sqNorm(const Vec3d& v)
{
    return v.dot(v);
}

// the index of the largest score(i) over [0, n)
template <typename Score>
int argmax(int n, Score score)
{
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
}

Vec4i farthestPointSubset(const Vec3d* P, int n)
{
    Vec3d c;
    for (int i = 0; i < n; i++)
        c += P[i];
    c *= 1.0 / n;
    const int i0 = argmax(n, [&](int i) { return sqNorm(P[i] - c); });
    const int i1 = argmax(n, [&](int i) { return sqNorm(P[i] - P[i0]); });
    const int i2 = argmax(n, [&](int i) { return sqNorm((P[i] - P[i0]).cross(P[i1] - P[i0])); });
    const Vec3d normal = (P[i1] - P[i0]).cross(P[i2] - P[i0]);
    const int i3 = argmax(n, [&](int i) {
        if (i == i0 || i == i1 || i == i2)
            return -1.0;
        // out of the plane first; for planar objects, far from the three chosen points
        const double h = std::abs(normal.dot(P[i] - P[i0]));
        const double m = std::min(sqNorm(P[i] - P[i0]), std::min(sqNorm(P[i] - P[i1]), sqNorm(P[i] - P[i2])));
        return h * 1e6 + m;
    });
    return Vec4i(i0, i1, i2, i3);
}

// four distinct indices of [0, n)
Vec4i randomSubset(RNG& rng, int n)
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
    return s;
}

}  // namespace

void seedSubsets(const Vec3d* P, int n, Scratch<Vec4i>& subsets)
{
    subsets.reserve(kSeedSubsets);
    if (n == 4)
    {
        subsets.push_back(Vec4i(0, 1, 2, 3));
        return;
    }
    subsets.push_back(farthestPointSubset(P, n));
    RNG rng(0x506f6c34);
    for (int attempt = 0; attempt < 10 * kSeedSubsets && static_cast<int>(subsets.size()) < kSeedSubsets; attempt++)
        subsets.push_back(randomSubset(rng, n));
}

}}}  // namespace cv::poly4::detail
