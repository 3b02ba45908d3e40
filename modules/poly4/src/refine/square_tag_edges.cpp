// The work of refineSquareTagPose (api/square_tag.cpp): a square tag's pose fitted to the image of its
// border's outer edge (see opencv2/poly4.hpp for what it does and why).
#include "precomp.hpp"
#include "refine/square_tag_edges.hpp"
#include "geometry/camera_model.hpp"
#include "geometry/normal_equations.hpp"
#include "geometry/rotation.hpp"

#include <ceres/jet.h>
#include <ceres/rotation.h>

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kSamplesPerSide = 24;     // along the middle 80% of each side
const double kMaxSearchPx = 3.0;   // half-width of the step search, pixels (0.35 cell below that)
const int kRounds = 3;             // measure-and-fit rounds at most
const int kMaxStepsPerRound = 2;   // Gauss-Newton steps per round at most ...
const double kSettledStepPx = 0.05; // ... the next only after a step that moved a corner this far (pixels)
const double kSettledRoundPx = 0.01; // the rounds end early after one that moved no corner this far (pixels)

// pixels between the samples of an edge's profile: the window over kProfileHalf, within these bounds
// (a wide window at the coarse step, a narrow one, on a small tag, at the fine step)
const double kFineProfileStep = 0.25, kCoarseProfileStep = 0.5;
const int kProfileHalf = 6;
const int kMaxProfile = 2 * kProfileHalf + 1;  // samples of a profile at most

// llround's result (half away from zero) for |v| < 2^52, inline: the truncation, then the exact
// fraction it dropped
int64_t roundToInteger(double v)
{
    int64_t i = static_cast<int64_t>(v);
    const double dropped = v - static_cast<double>(i);
    i += dropped >= 0.5 ? 1 : (dropped <= -0.5 ? -1 : 0);
    return i;
}

// `count` samples of the image, bilinearly interpolated, along p + tau n for tau = (i - count / 2) *
// step; false when the segment leaves the image (its ends inside: every sample inside). The
// samples are evenly spaced.
bool sampleProfile(const Mat& gray, const Point2d& p, const Point2d& n, int count, double step, double* I)
{
    const double reach = (count / 2) * step;
    const double x0 = p.x - reach * n.x, y0 = p.y - reach * n.y, x1 = p.x + reach * n.x, y1 = p.y + reach * n.y;
    const double xMax = gray.cols - 1, yMax = gray.rows - 1;
    // (NaN fails every comparison: outside)
    if (!(x0 >= 0 && y0 >= 0 && x0 < xMax && y0 < yMax && x1 >= 0 && y1 >= 0 && x1 < xMax && y1 < yMax))
        return false;
    // positions in fixed point (16 fractional bits, 1.5e-5 px), stepped; the bilinear weights are their
    // fractions, exact in double: every product and sum below is exact (8-bit pixels times 16-bit
    // weights, twice), so the sample is the exact bilinear value at the fixed-point position
    const double kOne = 65536.0, kFraction = 1.0 / kOne;
    int64_t X = roundToInteger(x0 * kOne), Y = roundToInteger(y0 * kOne);
    const int64_t DX = roundToInteger(step * n.x * kOne), DY = roundToInteger(step * n.y * kOne);
    const size_t stride = gray.step[0];
    const int64_t lastX = gray.cols - 2, lastY = gray.rows - 2;
    for (int i = 0; i < count; i++, X += DX, Y += DY)
    {
        const int64_t xi = std::max<int64_t>(0, std::min(X >> 16, lastX)), yi = std::max<int64_t>(0, std::min(Y >> 16, lastY));
        const double fx = static_cast<double>(X & 0xFFFF) * kFraction, fy = static_cast<double>(Y & 0xFFFF) * kFraction;
        const uchar* r0 = gray.data + yi * stride + xi;
        const uchar* r1 = r0 + stride;
        const double top = r0[0] + fx * (r0[1] - r0[0]), bottom = r1[0] + fx * (r1[1] - r1[0]);
        I[i] = top + fy * (bottom - top);
    }
    return true;
}

// the tag's corners in its frame (x right, y down), in the order of the sides that join them
void tagCorners(double halfSize, Point3d corner[4])
{
    corner[0] = Point3d(-halfSize, halfSize, 0);
    corner[1] = Point3d(halfSize, halfSize, 0);
    corner[2] = Point3d(halfSize, -halfSize, 0);
    corner[3] = Point3d(-halfSize, -halfSize, 0);
}

// An edge observation: a point of the border's outer edge in the tag frame, the image normal of the
// edge there (pointing into the tag), and the measured edge position along it.
struct EdgeSample
{
    Point3d object;
    Point2d normal, measured;
};

// The step's position along the normal through `p`: near the strongest light-to-dark derivative in
// [-window, window], where the profile crosses the mid level of its light end and its dark end
// (linear interpolation between samples); false without a clear step (low contrast, or the
// strongest derivative at the window's edge).
bool locateEdge(const Mat& gray, const Point2d& p, const Point2d& n, double window, double& offset)
{
    const double step = std::min(kCoarseProfileStep, std::max(kFineProfileStep, window / kProfileHalf));
    const int count = std::min(kMaxProfile, 2 * (int)std::ceil(window / step) + 1);
    double I[kMaxProfile];
    if (!sampleProfile(gray, p, n, count, step, I))
        return false;
    int best = -1;
    double bestDrop = 0;
    for (int i = 1; i + 1 < count; i++)
    {
        const double drop = I[i - 1] - I[i + 1];  // light outside, dark inside: positive
        if (drop > bestDrop)
        {
            bestDrop = drop;
            best = i;
        }
    }
    const double contrast = *std::max_element(I, I + count) - *std::min_element(I, I + count);
    if (best < 2 || best > count - 3 || contrast < 20 || bestDrop < 0.2 * contrast * 2 * step)
        return false;
    // the crossing of the mid level between the light and the dark plateau next to the step
    const int q = std::max(1, count / 4);
    double light = 0, dark = 0;
    for (int i = 0; i < q; i++)
    {
        light += I[i];
        dark += I[count - 1 - i];
    }
    const double mid = 0.5 * (light + dark) / q;
    int i = best;
    while (i > 0 && I[i] < mid)
        i--;
    while (i + 1 < count && I[i + 1] >= mid)
        i++;
    if (i + 1 >= count || !(I[i] >= mid && I[i + 1] < mid))
        return false;
    const double frac = (I[i] - mid) / (I[i] - I[i + 1]);
    offset = ((i - count / 2) + frac) * step;
    return true;
}

// The pixel of the tag point P under the pose (R, t); false behind the camera.
bool projectTagPoint(const CameraModel& model, const Matx33d& R, const Vec3d& t, const Point3d& P, Point2d& uv)
{
    const Vec3d X = R * Vec3d(P.x, P.y, P.z) + t;
    if (!(X[2] > 0))
        return false;
    double p[2];
    projectCameraPoint(model, X.val, p);
    uv = Point2d(p[0], p[1]);
    return true;
}

std::vector<EdgeSample> measureEdges(const Mat& gray, double tagSize, int borderCells, const CameraModel& model,
                                     const Vec3d& rvec, const Vec3d& tvec)
{
    const double cell = tagSize / borderCells;
    Point3d corner[4];
    tagCorners(tagSize / 2, corner);
    const Matx33d R = rotationOf(rvec.val);
    std::vector<EdgeSample> samples;
    for (int e = 0; e < 4; e++)
    {
        const Point3d a = corner[e], b = corner[(e + 1) % 4];
        const Point3d mid = 0.5 * (a + b);
        const Point3d inward = -mid * (1.0 / norm(mid));
        for (int i = 0; i < kSamplesPerSide; i++)
        {
            const double u = 0.1 + 0.8 * (i + 0.5) / kSamplesPerSide;
            const Point3d P = a + u * (b - a);
            Point2d p, in, out;
            if (!projectTagPoint(model, R, tvec, P, p) || !projectTagPoint(model, R, tvec, P + 0.25 * cell * inward, in) ||
                !projectTagPoint(model, R, tvec, P - 0.25 * cell * inward, out))
                continue;
            Point2d n = in - out;
            const double halfCellPx = norm(n);  // the image length of half a cell across the edge
            if (!(halfCellPx > 1e-6))
                continue;
            n *= 1.0 / halfCellPx;
            double offset;
            if (locateEdge(gray, p, n, std::min(kMaxSearchPx, 0.7 * halfCellPx), offset))
                samples.push_back({P, n, p + offset * n});
        }
    }
    return samples;
}

// One Gauss-Newton step on the normal distances of the projected edge points to the measured ones,
// with Huber weights (1 px): R <- exp([w]x) R, t <- t + dt. The rotation is updated on the left, so
// that a point's derivative is the projection's (a Jet in the camera point alone) times [-(R P)x | I].
// False where a point is behind the camera or the normal equations are singular.
bool gaussNewtonStep(const std::vector<EdgeSample>& samples, const CameraModel& model, Matx33d& R, Vec3d& t)
{
    typedef ceres::Jet<double, 3> Jet3;
    double N[6][6] = {}, g[6] = {};  // (N's upper triangle)
    for (const EdgeSample& s : samples)
    {
        const Vec3d Y = R * Vec3d(s.object.x, s.object.y, s.object.z);
        const Jet3 X[3] = {Jet3(Y[0] + t[0], 0), Jet3(Y[1] + t[1], 1), Jet3(Y[2] + t[2], 2)};
        if (!(X[2].a > 0))
            return false;
        Jet3 uv[2];
        projectCameraPoint(model, X, uv);
        const Jet3 res = s.normal.x * (uv[0] - s.measured.x) + s.normal.y * (uv[1] - s.measured.y);
        const Vec3d a(res.v[0], res.v[1], res.v[2]);  // d res / d X
        const Vec3d dw = Y.cross(a);
        const double row[6] = {dw[0], dw[1], dw[2], a[0], a[1], a[2]};
        const double w = std::abs(res.a) <= 1.0 ? 1.0 : 1.0 / std::abs(res.a);
        for (int i = 0; i < 6; i++)
        {
            const double weighted = w * row[i];
            for (int j = i; j < 6; j++)
                N[i][j] += weighted * row[j];
            g[i] += weighted * res.a;
        }
    }
    double delta[6];
    if (!solveNormalEquations<6>(N, g, delta))
        return false;
    const double dw[3] = {delta[0], delta[1], delta[2]};
    R = rotationOf(dw) * R;
    t += Vec3d(delta[3], delta[4], delta[5]);
    return true;
}

// the largest image motion of the tag's corners between two poses (pixels; infinite where a corner is
// behind the camera)
double cornerMotion(const CameraModel& model, double halfSize, const Matx33d& R0, const Vec3d& t0, const Matx33d& R1,
                    const Vec3d& t1)
{
    Point3d corner[4];
    tagCorners(halfSize, corner);
    double motion = 0;
    for (const Point3d& c : corner)
    {
        Point2d a, b;
        if (!projectTagPoint(model, R0, t0, c, a) || !projectTagPoint(model, R1, t1, c, b))
            return HUGE_VAL;
        motion = std::max(motion, norm(a - b));
    }
    return motion;
}

// Gauss-Newton steps on the edge points measured at (rvec, tvec): one, and up to kMaxStepsPerRound
// while a step moves a corner by more than kSettledStepPx (a step that small leaves the next one
// below the measurement's noise: the next round measures again)
void fitPose(const std::vector<EdgeSample>& samples, const CameraModel& model, double halfSize, Vec3d& rvec,
             Vec3d& tvec)
{
    Matx33d R = rotationOf(rvec.val);
    for (int it = 0; it < kMaxStepsPerRound; it++)
    {
        const Matx33d R0 = R;
        const Vec3d t0 = tvec;
        if (!gaussNewtonStep(samples, model, R, tvec) || !(cornerMotion(model, halfSize, R0, t0, R, tvec) > kSettledStepPx))
            break;
    }
    rotationVectorOf(R, rvec.val);
}

}  // namespace

bool refineSquareTagEdges(const Mat& gray, double tagSize, int borderCells, const CameraModel& model, Vec3d& r, Vec3d& t)
{
    for (int round = 0; round < kRounds; round++)
    {
        const std::vector<EdgeSample> samples = measureEdges(gray, tagSize, borderCells, model, r, t);
        if (samples.size() < (size_t)kSamplesPerSide)
            return false;
        const Vec3d r0 = r, t0 = t;
        fitPose(samples, model, tagSize / 2, r, t);
        const bool settled = cornerMotion(model, tagSize / 2, rotationOf(r0.val), t0, rotationOf(r.val), t) < kSettledRoundPx;
        if (settled)
            break;
    }
    return checkRange(r) && checkRange(t) && t[2] > 0;
}

}}}  // namespace cv::poly4::detail
