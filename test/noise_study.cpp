#include "noise_study.hpp"

#include <opencv2/poly4.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace poly4_study {

using namespace cv;

namespace {

Matx33d randomRotation(RNG& rng)
{
    // a uniform unit quaternion
    Vec4d q(rng.gaussian(1), rng.gaussian(1), rng.gaussian(1), rng.gaussian(1));
    q *= 1.0 / cv::norm(q);
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    return Matx33d(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                   2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                   2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
}

double rotationErrorDeg(const Matx33d& A, const Matx33d& B)
{
    const Matx33d D = A * B.t();
    const double c = std::max(-1.0, std::min(1.0, (D(0, 0) + D(1, 1) + D(2, 2) - 1) / 2));
    return std::acos(c) * 180.0 / CV_PI;
}

}  // namespace

const char* sceneName(Scene scene)
{
    return scene == SCENE_NONPLANAR ? "non-planar"
         : scene == SCENE_PLANAR    ? "planar"
         : scene == SCENE_TAG       ? "planar tag"
                                    : "planar tag, far (depth 15-40)";
}

double percentile(std::vector<double> v, double q)
{
    if (v.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * v.size())) - (q > 0 ? 1 : 0));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
}

std::vector<MethodStats> runNoiseStudy(Scene scene, double noisePx, int cases, unsigned long long seed)
{
    std::vector<MethodStats> methods = {{"POLY4", poly4::SOLVEPNP_POLY4, {}, {}, 0},
                                        {"GAO_TANG", poly4::SOLVEPNP_GAO_TANG, {}, {}, 0},
                                        {"AP3P", SOLVEPNP_AP3P, {}, {}, 0},
                                        {"SQPNP", SOLVEPNP_SQPNP, {}, {}, 0},
                                        {"EPNP", SOLVEPNP_EPNP, {}, {}, 0}};
    if (scene != SCENE_NONPLANAR)
        methods.push_back({"IPPE", SOLVEPNP_IPPE, {}, {}, 0});
    const bool tag = scene == SCENE_TAG || scene == SCENE_FAR_TAG;
    if (tag)
        methods.push_back({"IPPE_SQUARE", SOLVEPNP_IPPE_SQUARE, {}, {}, 0});
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    RNG rng(seed);
    const double inf = std::numeric_limits<double>::infinity();
    for (int c = 0; c < cases; c++)
    {
        std::vector<Point3d> obj(4);
        if (tag)
            obj = {{-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
        else
            for (Point3d& p : obj)
                p = Point3d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0),
                            scene == SCENE_PLANAR ? 0.0 : rng.uniform(-1.0, 1.0));
        const Matx33d R = randomRotation(rng);
        const double depth = scene == SCENE_FAR_TAG ? rng.uniform(15.0, 40.0) : rng.uniform(4.0, 8.0);
        const Vec3d t(rng.uniform(-0.3, 0.3) * depth, rng.uniform(-0.2, 0.2) * depth, depth);
        Vec3d rvecTrue;
        Rodrigues(R, rvecTrue);
        std::vector<Point2d> img;
        projectPoints(obj, rvecTrue, t, K, noArray(), img);
        for (Point2d& p : img)
            p += Point2d(rng.gaussian(noisePx), rng.gaussian(noisePx));
        for (MethodStats& m : methods)
        {
            Mat rvec, tvec;
            bool ok = false;
            const int64 start = getTickCount();
            try
            {
                ok = poly4::solvePnP(obj, img, K, noArray(), rvec, tvec, false, m.flag);
            }
            catch (const cv::Exception&)
            {
                ok = false;
            }
            m.seconds += static_cast<double>(getTickCount() - start) / getTickFrequency();
            if (!ok)
            {
                m.rms.push_back(inf);
                m.rotation.push_back(inf);
                continue;
            }
            std::vector<Point2d> proj;
            projectPoints(obj, rvec, tvec, K, noArray(), proj);
            m.rms.push_back(cv::norm(proj, img, NORM_L2) / std::sqrt(2.0 * obj.size()));
            Matx33d Rest;
            Rodrigues(rvec, Rest);
            m.rotation.push_back(rotationErrorDeg(Rest, R));
        }
    }
    return methods;
}

}  // namespace poly4_study
