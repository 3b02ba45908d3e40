#ifndef OPENCV_POLY4_PRECOMP_HPP
#define OPENCV_POLY4_PRECOMP_HPP

#include "opencv2/poly4.hpp"

#include <opencv2/core.hpp>
#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

#endif
