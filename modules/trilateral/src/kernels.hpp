// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_KERNELS_HPP
#define OPENCV_TRILATERAL_KERNELS_HPP

// The arguments of the tap loops of the two weighted-average stages (and of the fast mode's
// gradient smoothing), and the functions that run them on the best instruction set of the CPU.
// The loops (kernels.simd.hpp) are compiled once per instruction set and chosen per call by
// kernels.dispatch.cpp with OpenCV's CV_CPU_DISPATCH, so OPENCV_CPU_DISABLE and
// cv::setUseOptimized() select them as they select OpenCV's own code. This header is included by
// every one of those translation units: plain data only.

#include <cstddef>

namespace cv {
namespace trilateral {
namespace kernels {

/** The taps of a window that are inside the signal along the outer axes for one line, sorted by
increasing Chebyshev norm (so the taps of a square of half-width h are a prefix). */
template<typename WT>
struct TapRow
{
    const ptrdiff_t* delta;    //!< element offset of the tap
    const int* dx;             //!< its offset along the innermost axis
    const WT* logWeight;       //!< log2 of the domain weight c(zeta)
    const WT* cheb;            //!< Chebyshev norm of zeta
    const WT* zeta;            //!< D components per tap, innermost axis first
    const int* endForRadius;   //!< endForRadius[h], h = 0..maxRadius: number of taps with norm <= h
    int count;                 //!< taps in use (a prefix)
    int maxRadius;
};

/** One chunk [x0, x1) of one line of the gradient smoothing (Eqs. 4-5): out = sum w g / sum w,
w = c(zeta) exp(-|g(x+zeta) - g(x)|^2 / (2 sigma^2 C)). */
template<typename WT>
struct GradientRowArgs
{
    const WT* grad;            //!< K planes of `total` samples
    WT* out;                   //!< K planes
    const WT* valid;           //!< nullptr, or one 0/1 plane
    size_t total;
    ptrdiff_t lineStart;       //!< element index of x = 0 of the line
    int K, width, x0, x1;
    TapRow<WT> taps;
    WT rangeScale;             //!< -log2(e) / (2 sigma^2 C): the channel mean is folded in
};

/** One line of the gradient smoothing of a 2-D signal over the pairs of the half window (dy > 0,
or dy = 0 and dx > 0): each pair's weight adds to the sums of both of its samples. The sums of the
partners (line y + dy) stay in `partner` until their line is complete. */
template<typename WT>
struct GradientPairArgs
{
    const WT* grad;            //!< K planes of `total` samples; the taps' delta follow its line stride
    const WT* valid;           //!< nullptr, or one 0/1 plane laid out as a plane of `grad`
    size_t total;
    ptrdiff_t lineStart;       //!< the line's first sample in `grad` and `valid`
    WT* out;                   //!< the line's first sample in plane 0 of the result (K planes
                               //!< `outTotal` apart); nullptr: only the partners' sums are wanted
    size_t outTotal;
    int K, width, x0, x1;      //!< x0 = 0, x1 = width: whole lines
    TapRow<WT> taps;           //!< the half window's taps for this line (delta, dx, logWeight)
    WT* const* partner;        //!< partner[d]: the sums of line y + d, K + 1 rows (weights, then the
                               //!< K weighted differences, neighbour minus the sample's own
                               //!< value) of partnerStride values, column x at index x, padded so that
                               //!< columns -dxMax - 64 .. width + dxMax + 64 exist
    WT* const* tapPartner;     //!< per tap: partner[dy] + dx, its partner sums of column 0
    ptrdiff_t partnerStride;
    WT rangeScale;
};

/** One chunk [x0, x1) of one line of the detail filter (Eqs. 6-9): out = I + sum w d / sum w,
d = I(x+zeta) - (I(x) + G(x) zeta), w = c(zeta) exp(-|d|^2 / (2 sigma^2 C)) where the sample's
region radius >= |zeta|_inf, else 0. */
template<typename WT>
struct DetailRowArgs
{
    const WT* src;             //!< C planes
    const WT* grad;            //!< C*D planes of G_theta
    const WT* radius;          //!< one plane: region half-width per sample (-1: missing sample)
    WT* out;                   //!< C planes
    const WT* valid;           //!< nullptr, or one 0/1 plane
    size_t total;
    ptrdiff_t lineStart;
    int C, D, width, x0, x1;
    TapRow<WT> taps;           //!< limited to the largest radius of the chunk
    WT rangeScale;
};

/** One chunk [x0, x1) of one line of the fast mode's gradient smoothing (fast_filter.cpp): the
terms of the cells of one ring added to the running sums. A cell's tap reads mu, the cells' mean
gradient (the gradient itself for a point cell), and with moments m2, the mean squared norm over
the cell's box; S^2 = sigmaGradient^2 C. Without moments the term is Eq. 4's, w = c exp(-|mu -
g|^2 / (2 S^2)); with moments it is the expectation over the box's gradients as an isotropic
Gaussian N(mu, tau^2), tau^2 = max(m2 - |mu|^2, 0) / K: w = c f^(K/2) exp(-|mu - g|^2 / (2 (S^2 +
tau^2))), f = S^2 / (S^2 + tau^2), weighted gradient w (f mu + (1 - f) g). Every weight is further
multiplied by the tap's `valid` value (the share of the box inside the signal, or 0/1). */
template<typename WT>
struct CellRowArgs
{
    const WT* grad;            //!< K planes: the gradient (the centre of every term)
    const WT* field;           //!< K planes: the cells' mean gradients (or the gradient)
    const WT* m2;              //!< one plane: the boxes' mean squared norm; nullptr for point cells
    const WT* valid;           //!< one plane read at the tap: box share or 0/1; nullptr: all 1
    WT* sums;                  //!< K + 1 planes: the sum of weights, then the weighted gradients
    size_t total;
    ptrdiff_t lineStart;
    int K, width, x0, x1;
    TapRow<WT> taps;           //!< the ring's taps inside the signal along the outer axes (delta, dx, logWeight)
    WT S2;                     //!< sigmaGradient^2 C
};

void smoothGradientRow(const GradientRowArgs<float>& a);
void smoothGradientRow(const GradientRowArgs<double>& a);
void accumulateCellsRow(const CellRowArgs<float>& a);
void accumulateCellsRow(const CellRowArgs<double>& a);
void smoothGradientPairRow(const GradientPairArgs<float>& a);
void smoothGradientPairRow(const GradientPairArgs<double>& a);
void filterDetailRow(const DetailRowArgs<float>& a);
void filterDetailRow(const DetailRowArgs<double>& a);

}}} // namespace cv::trilateral::kernels

#endif
