// Hand-eye calibration with known translation on N motions: minimal solutions on pairs, the best on
// all motions, least squares.
#include "precomp.hpp"
#include "estimator/hand_eye_motions.hpp"
#include "refine/focal_and_hand_eye.hpp"
#include "solvers/e3q3/hand_eye.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kAllPairsUpTo = 12;  // motions up to which every pair is solved
const int kSpreadPairs = 64;   // pairs solved beyond that
const int kStartSteps = 15;    // Levenberg-Marquardt steps from each start of the least-squares fallback
const int kFinalSteps = 100;   // and from the best of them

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

// the translation that best fits every motion's (119) for the rotation R: (R_A^i - I) t = R t_B^i - t_A^i
Vec3d bestTranslation(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, const Matx33d& R)
{
    Mat G(3 * motions, 3, CV_64F), b(3 * motions, 1, CV_64F);
    for (int i = 0; i < motions; i++)
    {
        const Matx33d d = RA[i] - Matx33d::eye();
        const Vec3d r = R * tB[i] - tA[i];
        for (int j = 0; j < 3; j++)
        {
            for (int k = 0; k < 3; k++)
                G.at<double>(3 * i + j, k) = d(j, k);
            b.at<double>(3 * i + j) = r[j];
        }
    }
    Vec3d t;
    solve(G, b, t, DECOMP_SVD);
    return t;
}

// where noise turns the true solution and a close one (nearly parallel rotation axes) into a complex
// pair, no exact solution is left: Levenberg-Marquardt on (119) from the 24 rotations of the cube, the
// best of them refined to convergence
bool leastSquaresHandEye(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, Matx33d& RX, Vec3d& tX)
{
    static const Vec3d faces[6] = {Vec3d(0, 0, 0), Vec3d(CV_PI, 0, 0), Vec3d(CV_PI / 2, 0, 0),
                                   Vec3d(-CV_PI / 2, 0, 0), Vec3d(0, CV_PI / 2, 0), Vec3d(0, -CV_PI / 2, 0)};
    double best = HUGE_VAL;
    for (int a = 0; a < 6; a++)
        for (int q = 0; q < 4; q++)
        {
            // the face a turned to +z, then a quarter turn q about z
            Matx33d Rf, Rq;
            Rodrigues(faces[a], Rf);
            Rodrigues(Vec3d(0, 0, q * CV_PI / 2), Rq);
            Matx33d R = Rq * Rf;
            Vec3d t = bestTranslation(RA, tA, tB, motions, R);
            const double e = descendHandEye(RA, tA, tB, motions, R, t, kStartSteps);
            if (e < best)
            {
                best = e;
                RX = R;
                tX = t;
            }
        }
    if (!std::isfinite(best))
        return false;
    descendHandEye(RA, tA, tB, motions, RX, tX, kFinalSteps);
    return true;
}

// the solutions of the motions with translations of at most 1 (scaled by their largest component)
int estimateScaled(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, Matx33d* RX, Vec3d* tX)
{
    if (motions == 2)
    {
        const int n = e3q3::handEyeKnownTranslation(RA, tA, tB, RX, tX);
        if (n > 0)
            return n;
        return leastSquaresHandEye(RA, tA, tB, motions, RX[0], tX[0]) ? 1 : 0;
    }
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
    if (std::isfinite(best))
    {
        refineHandEye(RA, tA, tB, motions, RX[0], tX[0]);
        return 1;
    }
    return leastSquaresHandEye(RA, tA, tB, motions, RX[0], tX[0]) ? 1 : 0;
}

}  // namespace

int estimateHandEye(const Matx33d* RA, const Vec3d* tA, const Vec3d* tB, int motions, Matx33d* RX, Vec3d* tX)
{
    if (!e3q3::detail::independentRotationAxes(RA, motions))
        return 0;
    // the translations scaled to at most 1: their squares neither overflow nor underflow
    double scale = 0;
    for (int i = 0; i < motions; i++)
        for (int k = 0; k < 3; k++)
            scale = std::max(scale, std::max(std::abs(tA[i][k]), std::abs(tB[i][k])));
    if (!(scale > 0) || !std::isfinite(scale))
        return 0;
    std::vector<Vec3d> a(tA, tA + motions), b(tB, tB + motions);
    for (int i = 0; i < motions; i++)
    {
        a[i] *= 1 / scale;
        b[i] *= 1 / scale;
    }
    const int n = estimateScaled(RA, a.data(), b.data(), motions, RX, tX);
    int kept = 0;
    for (int s = 0; s < n; s++)
    {
        const Vec3d t = tX[s] * scale;
        if (std::isfinite(t[0]) && std::isfinite(t[1]) && std::isfinite(t[2]))  // (beyond DBL_MAX: dropped)
        {
            RX[kept] = RX[s];
            tX[kept++] = t;
        }
    }
    return kept;
}

}}}  // namespace cv::poly4::detail
