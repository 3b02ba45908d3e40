// Hand-eye calibration with known translation on N motions: minimal solutions on pairs, the best on
// all motions, least squares.
#include "precomp.hpp"
#include "estimator/hand_eye_motions.hpp"
#include "refine/focal_and_hand_eye.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kAllPairsUpTo = 12;  // motions up to which every pair is solved
const int kSpreadPairs = 64;   // pairs solved beyond that

// the pairs of motions to solve: every pair, or pairs (i, j) spread over the sequence
std::vector<std::pair<int, int>> pairsOf(int motions)
{
    std::vector<std::pair<int, int>> pairs;
    if (motions <= kAllPairsUpTo)
    {
        for (int i = 0; i < motions; i++)
            for (int j = i + 1; j < motions; j++)
                pairs.emplace_back(i, j);
        return pairs;
    }
    for (int k = 0; k < kSpreadPairs; k++)
    {
        const int i = static_cast<int>(static_cast<int64>(k) * motions / kSpreadPairs);
        const int j = (i + 1 + (k % 2 ? motions / 2 : 0)) % motions;  // neighbours and far ones, in turn
        pairs.emplace_back(i, j == i ? (i + 1) % motions : j);
    }
    return pairs;
}

}  // namespace

int estimateHandEye(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, Matx33d* RX, Vec3d* tX)
{
    if (motions == 2)
        return e3q3::handEyeKnownTranslation(RA, tA, tB, RX, tX);
    double best = HUGE_VAL;
    for (const auto& pair : pairsOf(motions))
    {
        const Matx33d R2[2] = {RA[pair.first], RA[pair.second]};
        const Vec3d tA2[2] = {tA[pair.first], tA[pair.second]}, tB2[2] = {tB[pair.first], tB[pair.second]};
        Matx33d R[e3q3::kMaxSolutions];
        Vec3d t[e3q3::kMaxSolutions];
        const int n = e3q3::handEyeKnownTranslation(R2, tA2, tB2, R, t);
        for (int s = 0; s < n; s++)
        {
            const double e = handEyeSquaredError(RA, tA, tB, motions, R[s], t[s]);
            if (e < best)
            {
                best = e;
                RX[0] = R[s];
                tX[0] = t[s];
            }
        }
    }
    if (!std::isfinite(best))
        return 0;
    refineHandEye(RA, tA, tB, motions, RX[0], tX[0]);
    return 1;
}

}}}  // namespace cv::poly4::detail
