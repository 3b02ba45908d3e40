#include "precomp.hpp"
#include "pnp_poly4.hpp"
#include "p4p_pose.hpp"
#include "refine.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

const int kSeedSubsets = 8;           // 4-subsets tried when n > 4
const int kRefinedCandidates = 4;     // candidates refined for one solution (more for solvePnPGeneric)
const double kKeepRatio = 2.0;        // solvePnPGeneric keeps rms <= kKeepRatio * best + kKeepFocal * f
const double kKeepFocal = 1e-3;

template <typename V>
double sqNorm(const V& v)
{
    return v.dot(v);
}

// Centre, principal axes and spread of the object points: collinear points (or all equal) admit a
// rotation about their line, so no unique pose; planar points have a two-fold ambiguity.
struct ObjectShape
{
    Vec3d centre, normal;
    bool collinear, planar;
};

ObjectShape objectShape(const std::vector<Vec3d>& P)
{
    ObjectShape shape;
    for (const Vec3d& p : P)
        shape.centre += p;
    shape.centre *= 1.0 / P.size();
    Matx33d S;
    for (const Vec3d& p : P)
        S += (p - shape.centre) * (p - shape.centre).t();
    Vec3d w;
    Matx33d axes;
    eigen(S, w, axes);  // descending eigenvalues, eigenvectors in rows
    shape.normal = Vec3d(axes(2, 0), axes(2, 1), axes(2, 2));
    shape.collinear = !(w[1] > 1e-12 * w[0]);
    shape.planar = !(w[2] > 1e-10 * w[0]);
    return shape;
}

bool hasCoincidentPoints(const Vec3d P[4])
{
    double scale = 0, smallest = DBL_MAX;
    for (int i = 0; i < 4; i++)
        for (int j = i + 1; j < 4; j++)
        {
            const double d = sqNorm(P[i] - P[j]);
            scale = std::max(scale, d);
            smallest = std::min(smallest, d);
        }
    return !(smallest > 1e-12 * scale);
}

// Well-spread 4-subsets: a greedy farthest-point one, then pseudo-random ones (fixed seed: the
// result does not depend on cv::theRNG()).
std::vector<Vec4i> seedSubsets(const std::vector<Vec3d>& P)
{
    const int n = static_cast<int>(P.size());
    std::vector<Vec4i> subsets;
    if (n == 4)
    {
        subsets.push_back(Vec4i(0, 1, 2, 3));
        return subsets;
    }
    Vec3d c;
    for (const Vec3d& p : P)
        c += p;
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
    return subsets;
}

bool samePose(const double a[6], const double b[6], double scale)
{
    Matx33d Ra, Rb;
    Rodrigues(Vec3d(a[0], a[1], a[2]), Ra);
    Rodrigues(Vec3d(b[0], b[1], b[2]), Rb);
    const double dt = norm(Vec3d(a[3] - b[3], a[4] - b[4], a[5] - b[5]));
    return norm(Ra - Rb, NORM_INF) < 1e-6 && dt < 1e-6 * scale;
}

// The other local minimum of a planar target (the two-fold ambiguity): the plane normal mirrored
// about the line of sight through the object centre, turned about that centre.
void flippedPlanarPose(const double params[6], const Vec3d& objectCentre, const Vec3d& objectNormal, double out[6])
{
    Matx33d R;
    Rodrigues(Vec3d(params[0], params[1], params[2]), R);
    const Vec3d t(params[3], params[4], params[5]);
    const Vec3d c = R * objectCentre + t, v = c * (1.0 / norm(c));
    const Vec3d n = R * objectNormal, n2 = 2 * n.dot(v) * v - n;
    const Vec3d axis = n.cross(n2);
    const double s = norm(axis), angle = std::atan2(s, n.dot(n2));
    Matx33d Q = Matx33d::eye();
    if (s > 1e-12)
        Rodrigues(axis * (angle / s), Q);
    const Matx33d R2 = Q * R;
    const Vec3d t2 = c - R2 * objectCentre;
    Vec3d r2;
    Rodrigues(R2, r2);
    for (int k = 0; k < 3; k++)
    {
        out[k] = r2[k];
        out[3 + k] = t2[k];
    }
}

struct Scored
{
    double params[6];
    double cost;
};

}  // namespace

std::vector<Poly4Solution> solvePoly4(const PnPInput& in, int maxSolutions, const double* guess)
{
    const int n = static_cast<int>(in.objectPoints.size());
    const std::vector<Vec3d>& P = in.objectPoints;
    const std::vector<Vec2d>& p = in.imagePoints;
    CameraModel cam;
    cam.set(in.cameraMatrix, in.distCoeffs);
    std::vector<Poly4Solution> solutions;
    const ObjectShape shape = objectShape(P);
    if (shape.collinear || (n == 4 && hasCoincidentPoints(P.data())))
        return solutions;

    double objectScale = 0;
    for (const Vec3d& q : P)
        objectScale = std::max(objectScale, norm(q - P[0]));
    RefineSettings refine;
    refine.maxIterations = 30;
    refine.parameterTolerance = 1e-12;

    std::vector<Scored> candidates;
    if (guess)
    {
        Scored s;
        std::copy(guess, guess + 6, s.params);
        s.cost = 0;
        candidates.push_back(s);
    }
    else
    {
        // normalized rays (x, y, 1) of the undistorted image points
        std::vector<Vec2d> xy(n);
        if (cam.distorted)
            // more iterations than cv::undistortPoints' default 5: strong distortion far off axis
            undistortPoints(p, xy, in.cameraMatrix, in.distCoeffs, noArray(), noArray(),
                            TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 50, 1e-15));
        else
            for (int i = 0; i < n; i++)
                xy[i] = Vec2d((p[i][0] - cam.cx) / cam.fx, (p[i][1] - cam.cy) / cam.fy);
        std::vector<PoseCandidate> poses;
        for (const Vec4i& s : seedSubsets(P))
        {
            Vec3d Ps[4], rays[4];
            for (int k = 0; k < 4; k++)
            {
                Ps[k] = P[s[k]];
                rays[k] = Vec3d(xy[s[k]][0], xy[s[k]][1], 1.0);
            }
            if (n > 4 && hasCoincidentPoints(Ps))
                continue;
            p4pPoseCandidates(Ps, rays, poses);
        }
        // rank by the reprojection error over all points in undistorted pixels; a pose that puts a
        // point behind the camera ranks after every pose that does not (the refinement may still
        // bring it in front: points near the camera plane are at the mercy of small errors)
        for (const PoseCandidate& c : poses)
        {
            double cost = 0;
            int behind = 0;
            for (int i = 0; i < n; i++)
            {
                const Vec3d X = c.R * P[i] + c.t;
                behind += X[2] > 0 ? 0 : 1;
                const double dx = cam.fx * (X[0] / X[2] - xy[i][0]), dy = cam.fy * (X[1] / X[2] - xy[i][1]);
                cost += dx * dx + dy * dy;
            }
            if (!std::isfinite(cost))
                continue;
            cost += behind * 1e300;  // lexicographic: fewer points behind first
            Scored s;
            Vec3d r;
            Rodrigues(c.R, r);
            for (int k = 0; k < 3; k++)
            {
                s.params[k] = r[k];
                s.params[3 + k] = c.t[k];
            }
            s.cost = cost;
            candidates.push_back(s);
        }
        std::sort(candidates.begin(), candidates.end(), [](const Scored& a, const Scored& b) { return a.cost < b.cost; });
    }

    // refine the best distinct candidates on the pixel reprojection error with the full camera model
    auto refineAndKeep = [&](const double* start) {
        Poly4Solution sol;
        std::copy(start, start + 6, sol.params);
        refinePose(P.data(), p.data(), n, cam, sol.params, refine);
        bool inFront = false;
        const double err = reprojectionSquaredError(P.data(), p.data(), n, cam, sol.params, &inFront);
        sol.rms = std::sqrt(err / (2 * n));
        if (!inFront || !std::isfinite(sol.rms))
            return;
        for (Poly4Solution& s : solutions)
            if (samePose(s.params, sol.params, objectScale))
            {
                if (sol.rms < s.rms)
                    s = sol;
                return;
            }
        solutions.push_back(sol);
    };
    const int toRefine = std::max(kRefinedCandidates, maxSolutions + 1);
    std::vector<const Scored*> started;
    for (const Scored& c : candidates)
    {
        if (static_cast<int>(started.size()) >= toRefine)
            break;
        bool seen = false;
        for (const Scored* s : started)
            seen = seen || samePose(s->params, c.params, objectScale);
        if (seen)
            continue;
        started.push_back(&c);
        refineAndKeep(c.params);
    }
    if (shape.planar)
    {
        // each planar local minimum seeds its mirror image, the other minimum of the two-fold ambiguity
        const std::vector<Poly4Solution> found = solutions;
        for (const Poly4Solution& s : found)
        {
            double flipped[6];
            flippedPlanarPose(s.params, shape.centre, shape.normal, flipped);
            refineAndKeep(flipped);
        }
    }
    std::sort(solutions.begin(), solutions.end(),
              [](const Poly4Solution& a, const Poly4Solution& b) { return a.rms < b.rms; });
    if (solutions.empty())
        return solutions;
    const double keep = kKeepRatio * solutions[0].rms + kKeepFocal * 0.5 * (cam.fx + cam.fy);
    size_t kept = 1;
    while (kept < solutions.size() && static_cast<int>(kept) < maxSolutions && solutions[kept].rms <= keep)
        kept++;
    solutions.resize(kept);
    return solutions;
}

}}}  // namespace cv::poly4::detail
