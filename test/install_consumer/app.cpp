#include <opencv2/poly4.hpp>

#include <cstdio>

int main()
{
    const std::vector<cv::Point3d> obj = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 3}};
    const cv::Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    std::vector<cv::Point2d> img;
    cv::projectPoints(obj, cv::Vec3d(0.1, -0.2, 0.3), cv::Vec3d(0.2, 0.1, 8), K, cv::noArray(), img);
    cv::Vec3d rvec, tvec;
    if (!cv::poly4::solvePnP(obj, img, K, cv::noArray(), rvec, tvec, false, cv::poly4::SOLVEPNP_POLY4))
        return 1;
    const double err = cv::norm(rvec - cv::Vec3d(0.1, -0.2, 0.3)) + cv::norm(tvec - cv::Vec3d(0.2, 0.1, 8));
    std::printf("installed opencv_poly4: pose error %g\n", err);
    return err < 1e-8 ? 0 : 1;
}
