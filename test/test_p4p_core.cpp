// The formula itself on random 4-tuples: exact on perfect data, polish behaviour, residual as a seed filter.
#include "test_precomp.hpp"

namespace opencv_test { namespace {

struct Tuple
{
    Vec3d P[4], L[4];
};

// 4 points in [-1,1]^3 (or the plane z = 0), a random rotation, depth 4-8: rays L = R P + t.
Tuple randomTuple(RNG& rng, bool planar)
{
    Tuple t;
    Vec3d r(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
    Matx33d R;
    Rodrigues(r, R);
    const Vec3d tr(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(4.0, 8.0));
    for (int i = 0; i < 4; i++)
    {
        t.P[i] = Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), planar ? 0.0 : rng.uniform(-1.0, 1.0));
        t.L[i] = R * t.P[i] + tr;
    }
    return t;
}

// the true z_i: camera-frame point . unit L_3, in units of sqrt(scale2)
void trueDepths(const Tuple& t, const poly4::lehavi_osserman::Invariants& inv, double z[4])
{
    const Vec3d u3 = t.L[3] * (1.0 / cv::norm(t.L[3]));
    for (int i = 0; i < 4; i++)
        z[i] = t.L[i].dot(u3) / std::sqrt(inv.scale2);
}

class Poly4_P4PCore : public testing::TestWithParam<bool> {};

TEST_P(Poly4_P4PCore, perfect_data_gives_the_true_depths)
{
    const bool planar = GetParam();
    RNG rng(planar ? 11 : 12);
    vector<double> errUnpolished, errPolished;
    for (int c = 0; c < 1000; c++)
    {
        const Tuple t = randomTuple(rng, planar);
        poly4::lehavi_osserman::Invariants inv;
        ASSERT_TRUE(poly4::lehavi_osserman::computeInvariants(t.P, t.L, inv));
        double zTrue[4];
        trueDepths(t, inv, zTrue);
        EXPECT_LT(poly4::lehavi_osserman::equationResidual(inv, zTrue), 1e-12);
        for (int polish : {0, 4})
        {
            double z[16][4], res[16];
            const int count = poly4::lehavi_osserman::solveDepths(inv, z, res, 16, polish);
            ASSERT_GE(count, 1);
            double best = DBL_MAX;  // the true depths are among the combinations
            for (int s = 0; s < count; s++)
            {
                double e = 0;
                for (int i = 0; i < 4; i++)
                    e = std::max(e, std::abs(z[s][i] - zTrue[i]) / std::abs(zTrue[i]));
                best = std::min(best, e);
            }
            (polish ? errPolished : errUnpolished).push_back(best);
        }
    }
    std::sort(errUnpolished.begin(), errUnpolished.end());
    std::sort(errPolished.begin(), errPolished.end());
    std::cout << "relative depth error median/p99: unpolished " << errUnpolished[500] << " / " << errUnpolished[990]
              << ", polished " << errPolished[500] << " / " << errPolished[990] << std::endl;
    EXPECT_LT(errUnpolished[500], 1e-7);
    EXPECT_LT(errPolished[500], 1e-12);
    EXPECT_LT(errPolished[990], 1e-9);
}

INSTANTIATE_TEST_CASE_P(Poly4, Poly4_P4PCore, testing::Values(false, true));

TEST(Poly4_P4PCore, residual_separates_a_wrong_match)
{
    // §4.2: the residual of equations (4) ranks all-inlier 4-tuples below 4-tuples with one wrong match
    RNG rng(13);
    const double f = 800, noisePx = 1.0;
    vector<double> good, bad;
    for (int c = 0; c < 500; c++)
    {
        for (int wrong = 0; wrong < 2; wrong++)
        {
            Tuple t = randomTuple(rng, false);
            if (wrong)  // the ray of correspondence 0 replaced by the ray of an unrelated point
                t.L[0] = t.L[0] + Vec3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
            for (Vec3d& l : t.L)
                l = Vec3d(l[0] / l[2] + rng.gaussian(noisePx / f), l[1] / l[2] + rng.gaussian(noisePx / f), 1);
            poly4::lehavi_osserman::Invariants inv;
            if (!poly4::lehavi_osserman::computeInvariants(t.P, t.L, inv))
                continue;
            double z[16][4], res[16];
            if (poly4::lehavi_osserman::solveDepths(inv, z, res, 4, 4) < 1)
                continue;
            (wrong ? bad : good).push_back(res[0]);
        }
    }
    // area under the ROC curve: the probability that a wrong tuple scores above a right one
    double above = 0;
    for (double b : bad)
        for (double g : good)
            above += b > g ? 1 : (b == g ? 0.5 : 0);
    const double auc = above / (double(bad.size()) * good.size());
    std::cout << "AUC at 1 px: " << auc << std::endl;
    EXPECT_GT(auc, 0.9);
}

TEST(Poly4_P4PCore, ray_orthogonal_to_the_axis_is_refused)
{
    Vec3d P[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3d L[4] = {{1, 0, 0}, {0, 1, 1}, {0, 0, 1}, {0, 0, 1}};  // L_0 . L_3 = 0
    poly4::lehavi_osserman::Invariants inv;
    EXPECT_FALSE(poly4::lehavi_osserman::computeInvariants(P, L, inv));
    L[0] = Vec3d(0, 0, 0);
    EXPECT_FALSE(poly4::lehavi_osserman::computeInvariants(P, L, inv));
}

}}  // namespace opencv_test
