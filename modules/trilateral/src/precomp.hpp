// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_PRECOMP_HPP
#define OPENCV_TRILATERAL_PRECOMP_HPP

#ifndef __OPENCV_BUILD
#include "cpu_dispatch_standalone.hpp"   // first: it sets what OpenCV's headers read
#endif

#include "opencv2/core.hpp"
#include "opencv2/core/utility.hpp"
#include "opencv2/trilateral.hpp"
#include "common.hpp"
#include "stages.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#endif
