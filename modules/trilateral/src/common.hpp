// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_COMMON_HPP
#define OPENCV_TRILATERAL_COMMON_HPP

// The small helpers that the image filter, the tone mapper and the mesh filter share.

#include "opencv2/core.hpp"
#include <algorithm>
#include <cmath>
#include <vector>

namespace cv {
namespace trilateral {
namespace impl {

//! log2(e): the kernels evaluate a Gaussian weight exp(y) as 2^(y log2(e)), one power of 2 per tap.
const double kLog2e = 1.4426950408889634074;

//! Neither NaN nor an infinity.
inline bool isFinite(double v) { return cvIsNaN(v) == 0 && cvIsInf(v) == 0; }

/** -1 / (2 sigma^2 n): the factor of a squared distance summed over n components in the exponent
of a Gaussian of standard deviation sigma (the mean over the components). A zero sigma gives a
large finite factor, so that only exactly equal values keep a weight. */
inline double negInvTwoSigma2(double sigma, int n)
{
    const double v = 2.0 * sigma * sigma * n;
    return v > 1e-30 ? -1.0 / v : -1e30;
}

//! A parameter the user may set: the override where it is > 0, else the derived value, at least floor.
inline double overrideOrAtLeast(double override, double derived, double floor)
{
    return override > 0 ? override : std::max(derived, floor);
}

/** The value of rank round(p (n - 1)) of v (nearest rank; p in [0, 1], p = 0.5 the median, the
upper one for even n), by partial sorting: reorders v. 0 for an empty v. */
template<typename T>
T quantile(std::vector<T>& v, double p)
{
    if (v.empty())
        return T(0);
    const size_t k = (size_t)std::llround(p * (double)(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + (ptrdiff_t)k, v.end());
    return v[k];
}

}}} // namespace cv::trilateral::impl

#endif
