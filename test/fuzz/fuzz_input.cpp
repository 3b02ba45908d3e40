#include "fuzz_input.hpp"

#include <opencv2/poly4/pose_module.hpp>

namespace poly4_fuzz {

cv::Mat pointArray(FuzzInput& in, const std::vector<double>& values, int count, int dims)
{
    static const int layouts[16] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 2, 4, 3, 5};  // mostly N x dims
    const int layout = layouts[in.pick(16)], typeChoice = in.pick(16);
    const int depth = typeChoice < 8 ? CV_64F : typeChoice < 15 ? CV_32F : (in.pick(2) ? CV_32S : CV_8U);
    cv::Mat m(count, dims, CV_64F);
    for (int i = 0; i < count * dims; i++)
        m.at<double>(i / dims, i % dims) = values[i];
    cv::Mat typed;
    m.convertTo(typed, depth);
    switch (layout)
    {
    case 0: return typed;                                    // N x dims
    case 1: return typed.reshape(dims, count);               // N x 1, dims channels
    case 2: return typed.reshape(dims, 1);                   // 1 x N, dims channels
    case 3: return typed.t();                                // dims x N (refused unless N == dims)
    case 4:
    {
        cv::Mat big(count + 2, dims + 3, depth, cv::Scalar(7));
        typed.copyTo(big(cv::Rect(1, 1, dims, count)));
        return big(cv::Rect(1, 1, dims, count));             // a ROI: not continuous
    }
    default: return typed.reshape(1, 1);                     // 1 x (N dims), one channel
    }
}

namespace {

// the object points of a scene of `kind` 1-5: points in a box (scaled for kind 1), coplanar (2),
// collinear up to a tiny offset (3), coincident pairs (4)
void sceneObject(FuzzInput& in, int kind, double scale, int count, std::vector<double>& object)
{
    for (int i = 0; i < count; i++)
    {
        const double x = in.unit(), y = in.unit(), z = in.unit();
        const cv::Vec3d uvw(x, y, z);
        const double u = uvw[0];
        double X[3] = {uvw[0], uvw[1], uvw[2]};
        if (kind == 2)        // coplanar
            X[2] = 0;
        else if (kind == 3)   // collinear, up to a tiny offset
            X[1] = X[2] = 1e-9 * in.pick(3) * u;
        else if (kind == 4)   // coincident pairs
            if (i % 2 == 1)
                for (int k = 0; k < 3; k++)
                    X[k] = object[3 * (i - 1) + k] / scale;
        for (int k = 0; k < 3; k++)
            object[3 * i + k] = scale * X[k];
    }
}

// the image of the object at a random pose in front of the camera (10^4 times further for kind 5),
// with noise
void sceneImage(FuzzInput& in, int kind, double scale, int count, const std::vector<double>& object,
                const cv::Matx33d& K, std::vector<double>& image)
{
    const double rx = in.unit(), ry = in.unit(), rz = in.unit();
    const cv::Vec3d rvec(rx, ry, rz);
    const double tx = 0.1 * in.unit(), ty = 0.1 * in.unit();
    const cv::Vec3d tvec(tx, ty, scale * (3 + in.pick(5)) + (kind == 5 ? 1e4 * scale : 0));
    std::vector<cv::Point3d> P(count);
    for (int i = 0; i < count; i++)
        P[i] = cv::Point3d(object[3 * i], object[3 * i + 1], object[3 * i + 2]);
    std::vector<cv::Point2d> p;
    if (count > 0 && cv::checkRange(rvec) && cv::checkRange(tvec) && cv::checkRange(cv::Mat(P).reshape(1)) &&
        std::isfinite(K(0, 0)))
        cv::projectPoints(P, rvec, tvec, K, cv::noArray(), p);
    const double noise = in.pick(4) * 0.5;
    for (int i = 0; i < (int)p.size(); i++)
    {
        image[2 * i] = p[i].x + noise * (in.byte() / 128.0 - 1);
        image[2 * i + 1] = p[i].y + noise * (in.byte() / 128.0 - 1);  // (a statement each: in order)
    }
}

}  // namespace

void sceneValues(FuzzInput& in, int count, std::vector<double>& object, std::vector<double>& image, cv::Matx33d& K)
{
    object.assign(3 * count, 0.0);
    image.assign(2 * count, 0.0);
    const double f = in.pick(4) == 0 ? in.number() : 200 + 100 * in.pick(10);
    K = cv::Matx33d(f, 0, 320, 0, f, 240, 0, 0, 1);
    const int kind = in.pick(8);
    if (kind == 0)  // raw numbers
    {
        for (double& v : object)
            v = in.number();
        for (double& v : image)
            v = in.number();
        return;
    }
    // a scene: points in a box, some degenerate shape, a pose in front of the camera, noise
    const double scale = kind == 1 ? std::pow(10.0, in.pick(17) - 8) : 1.0;
    sceneObject(in, kind, scale, count, object);
    sceneImage(in, kind, scale, count, object, K, image);
}

cv::Mat cameraMatrix(FuzzInput& in, const cv::Matx33d& K)
{
    cv::Mat m(K);
    switch (in.pick(12))
    {
    case 0: return cv::Mat(K).reshape(1, 1);     // 1 x 9
    case 1:
    {
        const int r = in.pick(3), c = in.pick(3);
        m.at<double>(r, c) = in.number();
        return m;
    }
    case 2: return cv::Mat(2, 3, CV_64F, cv::Scalar(1));
    case 3: { cv::Mat f; m.convertTo(f, CV_32F); return f; }
    default: return m;
    }
}

cv::Mat distortion(FuzzInput& in)
{
    const int n = in.pick(4) == 0 ? in.pick(16) : (in.pick(2) ? 0 : 5);
    cv::Mat d(1, n, CV_64F);
    for (int i = 0; i < n; i++)
        d.at<double>(i) = in.pick(4) == 0 ? in.number() : 0.01 * (in.byte() / 128.0 - 1);
    if (in.pick(8) == 0 && !d.empty())
        d = d.t();
    return d;
}

}  // namespace poly4_fuzz
