// What moved between OpenCV 4 and 5, in one place: solvePnP, Rodrigues, projectPoints and the
// SOLVEPNP_* flags are declared by opencv2/calib3d.hpp in 4.x and by opencv2/geometry.hpp (module
// opencv_geometry) in 5.x. 5.x also renumbered the flags (IPPE 4, IPPE_SQUARE 5, SQPNP 6) and removed
// DLS and UPNP: code that names the flags, never their numbers, builds against both.
#ifndef OPENCV_POLY4_POSE_MODULE_HPP
#define OPENCV_POLY4_POSE_MODULE_HPP

#include <opencv2/core/version.hpp>

#if CV_VERSION_MAJOR >= 5
#include <opencv2/geometry.hpp>
#else
#include <opencv2/calib3d.hpp>
#endif

#endif
