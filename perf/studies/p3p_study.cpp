// P3P on noise-free random scenes: how often each solver returns the true pose among its solutions,
// and the log10 histogram of the error of its best solution, side by side on the same scenes: E3Q3's
// P3P (poly4::e3q3::solveP3P, and solveP3PBatch: the current path's kernel), OpenCV's P3P and AP3P
// (cv::solveP3P, K = I), and, built with -DPOLY4_POSELIB_SOURCE_DIR, PoseLib's p3p (Ding et al. 2023)
// and p3p_lambdatwist.
//
// The scenes are those of the tests: three points in [-1, 1]^3 at a random pose 4-8 units away. The
// error of a pose is max(max |R - R_true|, |t - t_true| / |t_true|); "found" means below 1e-6.
//
//   poly4_p3p_study [scenes=100000]
#include <opencv2/poly4/pose_module.hpp>
#include <opencv2/poly4.hpp>

#include "random_quads.hpp"

#ifdef POLY4_HAVE_POSELIB
#include <PoseLib/solvers/p3p.h>
#include <PoseLib/solvers/p3p_lambdatwist.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace cv;

struct Scene
{
    Matx33d R;
    Vec3d t;
    Vec3d X[3], rays[3];
};

typedef std::function<std::vector<std::pair<Matx33d, Vec3d>>(const Scene&)> Solver;

double poseError(const Matx33d& R, const Vec3d& t, const Scene& s)
{
    return std::max(norm(R - s.R, NORM_INF), norm(t - s.t) / norm(s.t));
}

std::vector<std::pair<Matx33d, Vec3d>> e3q3(const Scene& s)
{
    Matx33d R[4];
    Vec3d t[4];
    const int k = poly4::e3q3::solveP3P(s.X, s.rays, R, t);
    std::vector<std::pair<Matx33d, Vec3d>> out;
    for (int i = 0; i < k; i++)
        out.push_back({R[i], t[i]});
    return out;
}

// the batch kernel of the current instruction-set path (poly4::solveP3PBatch) on the one triple
std::vector<std::pair<Matx33d, Vec3d>> e3q3Batch(const Scene& s)
{
    Mat X(1, 9, CV_64F), L(1, 9, CV_64F), poses, counts;
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
        {
            X.at<double>(0, 3 * i + k) = s.X[i][k];
            L.at<double>(0, 3 * i + k) = s.rays[i][k];
        }
    poly4::solveP3PBatch(X, L, poses, counts);
    std::vector<std::pair<Matx33d, Vec3d>> out;
    for (int i = 0; i < counts.at<int>(0); i++)
        out.push_back({Matx33d(poses.ptr<double>(0) + 12 * i), Vec3d(poses.ptr<double>(0) + 12 * i + 9)});
    return out;
}

Solver opencv(int flag)
{
    return [flag](const Scene& s) {
        std::vector<Point3d> object(s.X, s.X + 3);
        std::vector<Point2d> image;
        for (const Vec3d& r : s.rays)
            image.push_back(Point2d(r[0], r[1]));
        std::vector<Mat> rv, tv;
        const int k = cv::solveP3P(object, image, Matx33d::eye(), noArray(), rv, tv, flag);
        std::vector<std::pair<Matx33d, Vec3d>> out;
        for (int i = 0; i < k; i++)
        {
            Matx33d R;
            Rodrigues(rv[i], R);
            out.push_back({R, Vec3d(tv[i])});
        }
        return out;
    };
}

#ifdef POLY4_HAVE_POSELIB
template <int (*P3P)(const std::vector<Eigen::Vector3d>&, const std::vector<Eigen::Vector3d>&,
                     std::vector<poselib::CameraPose>*)>
std::vector<std::pair<Matx33d, Vec3d>> poselibSolver(const Scene& s)
{
    std::vector<Eigen::Vector3d> x, X;
    for (int i = 0; i < 3; i++)
    {
        x.push_back(Eigen::Vector3d(s.rays[i][0], s.rays[i][1], 1).normalized());
        X.push_back(Eigen::Vector3d(s.X[i][0], s.X[i][1], s.X[i][2]));
    }
    std::vector<poselib::CameraPose> poses;
    P3P(x, X, &poses);
    std::vector<std::pair<Matx33d, Vec3d>> out;
    for (const poselib::CameraPose& p : poses)
    {
        const Eigen::Matrix3d R = p.R();
        Matx33d Rc;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                Rc(i, j) = R(i, j);
        out.push_back({Rc, Vec3d(p.t[0], p.t[1], p.t[2])});
    }
    return out;
}
#endif

}  // namespace

int main(int argc, char** argv)
{
    const int scenes = argc > 1 ? std::atoi(argv[1]) : 100000;
    std::vector<std::pair<std::string, Solver>> solvers = {
        {"E3Q3", e3q3}, {"E3Q3 batch", e3q3Batch}, {"cv P3P", opencv(SOLVEPNP_P3P)}, {"cv AP3P", opencv(SOLVEPNP_AP3P)}};
#ifdef POLY4_HAVE_POSELIB
    solvers.push_back({"PoseLib p3p", poselibSolver<poselib::p3p>});
    solvers.push_back({"PoseLib lambdatwist", poselibSolver<poselib::p3p_lambdatwist>});
#endif
    const int bins = 17;  // log10 of the best error: <= -16, -15, ..., -1, and >= 0 (or no solution)
    std::vector<std::vector<long>> histogram(solvers.size(), std::vector<long>(bins, 0));
    std::vector<long> found(solvers.size(), 0), solutions(solvers.size(), 0);
    RNG rng(2026);
    for (int n = 0; n < scenes; n++)
    {
        Scene s;
        poly4_data::randomPose(rng, s.R, s.t);
        for (int i = 0; i < 3; i++)
        {
            s.X[i] = poly4_data::randomPoint(rng);
            const Vec3d c = s.R * s.X[i] + s.t;
            s.rays[i] = c / c[2];
        }
        for (size_t k = 0; k < solvers.size(); k++)
        {
            double best = HUGE_VAL;
            const auto poses = solvers[k].second(s);
            solutions[k] += static_cast<long>(poses.size());
            for (const auto& p : poses)
                best = std::min(best, poseError(p.first, p.second, s));
            found[k] += best <= 1e-6;
            const int bin = best > 0 ? static_cast<int>(std::floor(std::log10(best))) + 16 : 0;
            histogram[k][std::max(0, std::min(bins - 1, bin))]++;
        }
    }
    std::printf("%d noise-free scenes\n\n| solver | true pose found (error <= 1e-6) | solutions per scene |\n|---|---|---|\n", scenes);
    for (size_t k = 0; k < solvers.size(); k++)
        std::printf("| %s | %.4f%% (%ld missed) | %.3f |\n", solvers[k].first.c_str(), 100.0 * found[k] / scenes,
                    scenes - found[k], double(solutions[k]) / scenes);
    std::printf("\nlog10 of the best solution's error (scenes per bin; the last bin: >= 1, or no solution)\n\n| log10 |");
    for (const auto& s : solvers)
        std::printf(" %s |", s.first.c_str());
    std::printf("\n|---|");
    for (size_t k = 0; k < solvers.size(); k++)
        std::printf("---|");
    std::printf("\n");
    for (int b = 0; b < bins; b++)
    {
        std::printf("| %s%d |", b == 0 ? "<= " : (b == bins - 1 ? ">= " : ""), b - 16);
        for (size_t k = 0; k < solvers.size(); k++)
            std::printf(" %ld |", histogram[k][b]);
        std::printf("\n");
    }
    return 0;
}
