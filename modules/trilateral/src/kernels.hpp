// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_KERNELS_HPP
#define OPENCV_TRILATERAL_KERNELS_HPP

// The inner loops of the two weighted-average stages. This header is included by translation
// units compiled for different instruction sets (kernels_*.cpp), so it declares plain data only
// and includes no OpenCV header: an inline function instantiated there with AVX2 code could
// otherwise be picked by the linker for callers on any CPU.

#include <cstddef>

namespace cv {
namespace trilateral {
namespace kernels {

/** The taps of a window that are inside the signal along the outer axes for one line, sorted by
increasing Chebyshev norm (so the taps of a square of half-width h are a prefix). */
template<typename WT>
struct TapRow
{
    const ptrdiff_t* delta;  //!< element offset of the tap
    const int* dx;           //!< its offset along the innermost axis
    const WT* weight;        //!< domain weight c(zeta)
    const WT* cheb;          //!< Chebyshev norm of zeta
    const WT* zeta;          //!< D components per tap, innermost axis first
    int count;
};

/** One chunk [x0, x1) of one line of the gradient smoothing (Eqs. 4-5). */
template<typename WT>
struct GradientRowArgs
{
    const WT* grad;          //!< K planes of `total` samples
    WT* out;                 //!< K planes
    const WT* valid;         //!< nullptr, or one 0/1 plane
    WT* scratch;             //!< (K + 1) * (x1 - x0) elements
    size_t total;
    ptrdiff_t lineStart;     //!< element index of x = 0 of the line
    int K, width, x0, x1;
    TapRow<WT> taps;
    WT negInvTwoSigma2;      //!< -1 / (2 sigma^2 C): the channel mean is folded in
};

/** One chunk [x0, x1) of one line of the detail filter (Eqs. 6-9). */
template<typename WT>
struct DetailRowArgs
{
    const WT* src;           //!< C planes
    const WT* grad;          //!< C*D planes of G_theta
    const WT* radius;        //!< one plane: region half-width per sample
    WT* out;                 //!< C planes
    const WT* valid;         //!< nullptr, or one 0/1 plane
    WT* scratch;             //!< (C + 1) * (x1 - x0) elements
    size_t total;
    ptrdiff_t lineStart;
    int C, D, width, x0, x1;
    TapRow<WT> taps;         //!< limited to the largest radius of the chunk
    WT negInvTwoSigma2;
};

template<typename WT>
struct KernelTable
{
    void (*smoothGradientRow)(const GradientRowArgs<WT>&);
    void (*filterDetailRow)(const DetailRowArgs<WT>&);
    const char* isa;
    bool compiled;           //!< false when the build did not enable this instruction set
};

#define TRILATERAL_DECLARE_KERNELS(ns) \
    namespace ns { \
    KernelTable<float> table32f(); \
    KernelTable<double> table64f(); \
    }

TRILATERAL_DECLARE_KERNELS(baseline)
TRILATERAL_DECLARE_KERNELS(avx2)
TRILATERAL_DECLARE_KERNELS(avx512)

/** The best table for this CPU (respects OPENCV_CPU_DISABLE via cv::checkHardwareSupport). */
template<typename WT> const KernelTable<WT>& table();

}}} // namespace cv::trilateral::kernels

#endif
