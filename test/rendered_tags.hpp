// Test and benchmark data: a square tag rendered under a known pose.
#ifndef OPENCV_POLY4_TEST_RENDERED_TAGS_HPP
#define OPENCV_POLY4_TEST_RENDERED_TAGS_HPP

#include <opencv2/core.hpp>
#include <opencv2/poly4/pose_module.hpp>  // Rodrigues (calib3d in OpenCV 4, geometry in 5)
#include <opencv2/imgproc.hpp>

namespace poly4_data {

using namespace cv;

// A 36h11-like tag (10 x 10 cells: a light margin, the dark border, random bits) of side `size`
// (the border's outer edge) under the pose (rvec, tvec), rendered 4x supersampled through the
// plane's homography, then area-averaged, blurred and given sensor noise.
inline Mat renderTag(double size, const Matx33d& K, const Vec3d& rvec, const Vec3d& tvec, RNG& rng, double noise)
{
    const int cellPx = 40, cells = 10;
    Mat bitmap(cells * cellPx, cells * cellPx, CV_8U, Scalar(235));
    bitmap(Rect(cellPx, cellPx, 8 * cellPx, 8 * cellPx)).setTo(25);
    for (int r = 2; r < 8; r++)
        for (int c = 2; c < 8; c++)
            if (rng.uniform(0, 2))
                bitmap(Rect(c * cellPx, r * cellPx, cellPx, cellPx)).setTo(235);
    // bitmap pixel (u, v) -> tag point ((u + 0.5) / cellPx - 5) * size / 8, likewise y; then K [r1 r2 t]
    const double s = size / 8 / cellPx, o = -5 * size / 8 + 0.5 * s;
    const Matx33d A(s, 0, o, 0, s, o, 0, 0, 1);
    Matx33d R;
    Rodrigues(rvec, R);
    const Matx33d Rt(R(0, 0), R(0, 1), tvec[0], R(1, 0), R(1, 1), tvec[1], R(2, 0), R(2, 1), tvec[2]);
    const int ss = 4, width = 640, height = 480;
    const Matx33d S(ss, 0, (ss - 1) / 2.0, 0, ss, (ss - 1) / 2.0, 0, 0, 1);  // pixel centres of the 4x image
    Mat big;
    warpPerspective(bitmap, big, Mat(S * K * Rt * A), Size(width * ss, height * ss), INTER_LINEAR, BORDER_CONSTANT,
                    Scalar(128));
    Mat image;
    resize(big, image, Size(width, height), 0, 0, INTER_AREA);
    GaussianBlur(image, image, Size(0, 0), 0.7);
    Mat n(image.size(), CV_32F);
    rng.fill(n, RNG::NORMAL, 0, noise);
    image.convertTo(image, CV_32F);
    image += n;
    image.convertTo(image, CV_8U);
    return image;
}

}  // namespace poly4_data

#endif
