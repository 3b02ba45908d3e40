#include "precomp.hpp"
#include "estimator/p3p_seeds.hpp"
#include "geometry/absolute_orientation.hpp"
#include "solvers/gao_tang/p3p.hpp"

namespace cv { namespace poly4 { namespace detail {

namespace {

double imageArea(const Vec2d& a, const Vec2d& b, const Vec2d& c)
{
    return std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

}  // namespace

void p3pSeeds(const PnPEstimator& problem, const Vec4i& subset, int triangles, Scratch<PoseCandidate>& out)
{
    const Vec2d* xy = problem.rays().data();
    const Vec3d* P = problem.objectPoints();
    // triangle k leaves out subset[k]; the largest in the image first (the best conditioned)
    std::pair<double, int> byArea[4];
    for (int k = 0; k < 4; k++)
        byArea[k] = std::make_pair(-imageArea(xy[subset[(k + 1) % 4]], xy[subset[(k + 2) % 4]], xy[subset[(k + 3) % 4]]), k);
    std::sort(byArea, byArea + 4);
    for (int m = 0; m < std::min(triangles, 4); m++)
    {
        const int k = byArea[m].second;
        Vec3d object[3], rays[3], unit[3];
        for (int i = 0; i < 3; i++)
        {
            const int j = subset[(k + 1 + i) % 4];
            object[i] = P[j];
            rays[i] = Vec3d(xy[j][0], xy[j][1], 1.0);
            unit[i] = rays[i] / std::sqrt(rays[i].dot(rays[i]));
        }
        double distances[4][3];
        const int n = gao_tang::solveP3PDistances(object, rays, distances);
        for (int s = 0; s < n; s++)
        {
            const Vec3d X[3] = {distances[s][0] * unit[0], distances[s][1] * unit[1], distances[s][2] * unit[2]};
            PoseCandidate c;
            if (absoluteOrientationTriad(object, X, c.R, c.t))
                out.push_back(c);
        }
    }
}

}}}  // namespace cv::poly4::detail
