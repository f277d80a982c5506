// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_FAST_KERNELS_HPP
#define OPENCV_TRILATERAL_FAST_KERNELS_HPP

// The arguments of the fast mode's inner loop (fast_kernels.simd.hpp). Plain data only: the
// header is included by code compiled for different instruction sets.

#include <cstddef>

namespace cv {
namespace trilateral {
namespace impl {
namespace fastk {

/** One chunk [x0, x1) of one line: the terms of the taps of one ring added to the sums. */
template<typename WT>
struct RingRowArgs
{
    const WT* grad;          //!< K planes: the gradient (the centre of every term)
    const WT* field;         //!< K planes: the cells' mean gradients (or the gradient)
    const WT* m2;            //!< one plane: the boxes' mean squared norm; nullptr for point cells
    const WT* frac;          //!< one plane: the share of a cell's box that exists; nullptr: all
    WT* sums;                //!< K + 1 planes: the sum of weights, then the weighted gradients
    size_t total;
    ptrdiff_t lineStart;
    int K, width, x0, x1;
    const ptrdiff_t* delta;  //!< the taps inside the signal along the outer axes for this line
    const int* dx;
    const WT* weight;
    int count;
    WT S2;                   //!< sigmaGradient^2 * C
};

#define TRILATERAL_FAST_DECLARE(ns) \
    namespace ns { \
    void ringRow32f(const RingRowArgs<float>& a); \
    void ringRow64f(const RingRowArgs<double>& a); \
    }
TRILATERAL_FAST_DECLARE(baseline)
TRILATERAL_FAST_DECLARE(avx2)
#undef TRILATERAL_FAST_DECLARE

}}}} // namespace cv::trilateral::impl::fastk

#endif
