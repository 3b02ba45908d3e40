// Internal: the flags this module solves itself (every other flag goes to OpenCV unchanged), and the
// solver family that seeds each.
#ifndef OPENCV_POLY4_API_MODULE_FLAGS_HPP
#define OPENCV_POLY4_API_MODULE_FLAGS_HPP

#include "opencv2/poly4.hpp"
#include "estimator/solver_family.hpp"

namespace cv { namespace poly4 { namespace detail {

inline bool isModuleFlag(int flags)
{
    return flags == SOLVEPNP_POLY4 || flags == SOLVEPNP_GAO_TANG || flags == SOLVEPNP_P3P_E3Q3;
}

//! the family of a module flag (isModuleFlag(flags))
inline SolverFamily solverFamilyOf(int flags)
{
    return flags == SOLVEPNP_GAO_TANG ? SolverFamily::GaoTang
                                      : (flags == SOLVEPNP_P3P_E3Q3 ? SolverFamily::E3Q3 : SolverFamily::LehaviOsserman);
}

}}}  // namespace cv::poly4::detail

#endif
