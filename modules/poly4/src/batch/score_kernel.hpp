// Internal: the truncated (MSAC) reprojection cost of one pose over many points, one kernel per
// instruction set (the RANSAC's score). Kept free of OpenCV headers, like p4p_kernel.hpp (the
// per-instruction-set translation units include it).
#ifndef OPENCV_POLY4_BATCH_SCORE_KERNEL_HPP
#define OPENCV_POLY4_BATCH_SCORE_KERNEL_HPP

namespace cv { namespace poly4 { namespace detail {

/** Points [begin, end) in structure-of-arrays layout: object points (X, Y, Z) and normalized rays
(u, v). For the pose (R row-major, t) a point's error is e^2 = (fx (x/z - u))^2 + (fy (y/z - v))^2 at
its camera-frame point (x, y, z). Outputs: cost = sum of min(e^2, threshold2), where a point behind
the camera (z <= 0) or with a NaN error costs threshold2; inliers = the points with z > 0 and
e^2 < threshold2; errors2 (if not null) gets point i's e^2 at errors2[i - begin], +inf behind the
camera. */
struct MsacKernelArgs
{
    const double *X, *Y, *Z, *u, *v;
    int begin, end;
    double R[9], t[3];
    double fx, fy, threshold2;
    double* errors2;  //!< optional output, from begin on
    double cost;   //!< output
    int inliers;   //!< output
};

void msacKernelScalar(MsacKernelArgs& args);
void msacKernelSimd128(MsacKernelArgs& args);
void msacKernelAvx2(MsacKernelArgs& args);
void msacKernelAvx512(MsacKernelArgs& args);
void msacKernelAvx512x256(MsacKernelArgs& args);

}}}  // namespace cv::poly4::detail

#endif
