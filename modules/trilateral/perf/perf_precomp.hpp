// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_PERF_PRECOMP_HPP
#define OPENCV_TRILATERAL_PERF_PRECOMP_HPP

// OpenCV's perf framework: the perf tests exist only in the build inside OpenCV's tree.
#include "opencv2/ts.hpp"
#include "opencv2/core.hpp"
#include "opencv2/imgproc.hpp"
#include "opencv2/photo.hpp"
#include "opencv2/trilateral.hpp"

namespace opencv_test {
using namespace perf;
using namespace cv::trilateral;
} // namespace opencv_test

#endif
