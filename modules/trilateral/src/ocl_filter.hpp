// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_OCL_FILTER_HPP
#define OPENCV_TRILATERAL_OCL_FILTER_HPP

// The OpenCL path (T-API) of the trilateral filter, and what the sources need of OpenCV's OpenCL
// support in both builds.

#include "opencv2/core.hpp"

// HAVE_OPENCL and CV_OCL_RUN_ come from OpenCV's configuration header (cvconfig.h), which
// OpenCV's own build provides; the standalone build finds the installed one
// (TRILATERAL_HAVE_CVCONFIG) or builds without the OpenCL path.
#if defined(__OPENCV_BUILD) || defined(TRILATERAL_HAVE_CVCONFIG)
#include "opencv2/core/opencl/ocl_defs.hpp"
#else
#define CV_OCL_RUN_(condition, func, ...)
#endif

namespace cv {
namespace trilateral {
namespace impl {

/** Filters a 2-D image of 2 x 2 samples or more (CV_8U, CV_16U or CV_32F, 1 to 4 channels) with the
parameters P by the OpenCL kernels; false (and nothing written) when the image or the device does
not suit. gradient and radius, when given, receive G_theta (CV_32FC(2 C)) and the region radius
(CV_32SC1), as the Algorithm keeps them. */
bool oclTrilateralFilter(InputArray src, OutputArray dst, const TrilateralParams& P, bool fast, UMat* gradient,
                         UMat* radius);

}}} // namespace cv::trilateral::impl

#endif
