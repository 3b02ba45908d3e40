#ifndef OPENCV_POLY4_PRECOMP_HPP
#define OPENCV_POLY4_PRECOMP_HPP

#include "opencv2/poly4.hpp"

#include <opencv2/core.hpp>
#include "opencv2/poly4/pose_module.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#endif
