// Internal: the TinySolver refinement compiled once per instruction set (refine_tiny.impl.hpp);
// the dispatch table (dispatch/kernel_table.cpp) chooses.
#ifndef OPENCV_POLY4_REFINE_TINY_HPP
#define OPENCV_POLY4_REFINE_TINY_HPP

#include "refine/refine.hpp"

namespace cv { namespace poly4 { namespace detail {

int refineTinyBaseline(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, Matx33d& R, Vec3d& t,
                       const RefineSettings& s, double* squaredError, bool* stopped);
#ifdef POLY4_HAVE_AVX2
int refineTinyAvx2(const Vec3d* P, const Vec2d* p, int n, const CameraModel& cam, Matx33d& R, Vec3d& t,
                   const RefineSettings& s, double* squaredError, bool* stopped);
#endif

}}}  // namespace cv::poly4::detail

#endif
