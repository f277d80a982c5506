// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_STAGES_HPP
#define OPENCV_TRILATERAL_STAGES_HPP

// The stages of the trilateral filter on cv::Mat, one by one, for the module's tests and
// benchmarks: not installed, not part of the API, exported only so that the test binaries reach
// them. trilateralFilter() runs the same stages on internal buffers (stages_impl.hpp).

#include "opencv2/trilateral/trilateral_filter.hpp"
#include <string>

namespace cv {
namespace trilateral {
namespace stages {

/** Forward-difference gradient (§3.1): same size as src, CV_32F (CV_64F for CV_64F src), C*D
channels ordered as in TrilateralFilter::getSmoothedGradient. The last sample of an axis takes the
backward difference; components that touch a non-finite sample are 0 (where both differences are
unavailable). */
CV_EXPORTS void forwardGradient(InputArray src, OutputArray grad);

/** \f$\max G_{avg} - \min G_{avg}\f$ of Eq. 11: the gradient magnitude (root mean square over the
`channels` channels of the Euclidean norm over axes) averaged over the ball of the given radius
(>= 0), clipped to the signal. */
CV_EXPORTS double gradientSpread(InputArray grad, int channels, double radius);

/** Robust estimate of the standard deviation of white noise in a signal.

The product of [1 -2 1] second differences over all A axes of size >= 3 is computed at every sample
where it is defined (on signals of more than about 2^18 such values, on a regular sub-grid of
about that many); its median absolute value (for an even count, the upper of the two middle
values), times 1.4826 / sqrt(6^A), is the estimate. Linear structure and sums of functions of one
axis each do not contribute; other curved structure does (in 1-D, all curvature). Channels are
pooled.
*/
CV_EXPORTS double estimateNoise(InputArray src);

/** The full parameter set for a signal (§3.3 and TrilateralTuning). Fields of overrides that are
> 0 (maxRegionLevel: >= 0) replace the derived values; other fields are ignored. */
CV_EXPORTS TrilateralParams deriveParams(InputArray src, double sigmaSpace, double beta, int tuning,
                                         const TrilateralParams& overrides = TrilateralParams());

/** Bilateral smoothing of the gradient field (Eqs. 4-5): domain Gaussian of sigmaSpace over the
ball of radius windowRadius, range Gaussian of sigmaGradient (>= 0) on the norm of the gradient
difference (RMS over the `channels` channels). Samples flagged missing by the optional CV_8UC1
map `valid` take no part; their result is 0. */
CV_EXPORTS void smoothGradient(InputArray grad, OutputArray gtheta, int channels, double sigmaSpace,
                               double sigmaGradient, int windowRadius, InputArray valid = noArray());

/** Half-width of the square covered by level @p level of the min-max stack:
\f$\min(2^{level}-1, windowRadius)\f$. (The stages below clip windowRadius to the signal's diagonal,
rounded up, so a region's half-width never exceeds it.) */
CV_EXPORTS int stackLevelRadius(int level, int windowRadius);

//! The lowest level whose half-width reaches windowRadius (the highest level worth searching).
CV_EXPORTS int stackTopLevel(int windowRadius);

/** One level of the min-max stack (§3.2, Fig. 6) by the paper's recursion: per channel, the
minimum and maximum over the square of half-width stackLevelRadius(level, windowRadius) clipped
to the signal. */
CV_EXPORTS void minMaxStackLevel(InputArray field, int level, int windowRadius,
                                 OutputArray minField, OutputArray maxField);

/** Adaptive region of every sample (§3.2): CV_32SC1, the half-width of the highest stack level
(up to maxLevel) whose square keeps every component of gtheta within +-threshold of the centre
value; -1 where `valid` is zero (missing samples neither pass nor fail a test). */
CV_EXPORTS void findRegions(InputArray gtheta, double threshold, int windowRadius, int maxLevel,
                            OutputArray radius, InputArray valid = noArray());

/** Detail filtering against the plane tilted by gtheta (Eqs. 6-9): src (C channels, CV_32F or
CV_64F, the depth of gtheta), gtheta with C*D channels, CV_32SC1 region half-widths (findRegions),
range sigma sigmaRange (>= 0) on the detail (RMS over channels). */
CV_EXPORTS void filterDetail(InputArray src, InputArray gtheta, InputArray radius, OutputArray dst,
                             double sigmaSpace, double sigmaRange, int windowRadius,
                             InputArray valid = noArray());

/** The instruction sets the two weighted-average stages were compiled for, best first and
comma-separated ("AVX512_SKX, AVX2, BASELINE"), and the one they run on now: the best that the CPU
has, as cv::checkHardwareSupport says (so OPENCV_CPU_DISABLE and cv::setUseOptimized count). */
CV_EXPORTS std::string kernelPathsCompiled();
CV_EXPORTS std::string kernelPathInUse();

/** The scratch pool (scratch_pool.hpp): bytes its free blocks hold now, its limit, and a new limit
(free blocks beyond it are freed at once). */
CV_EXPORTS size_t scratchPoolHeldBytes();
CV_EXPORTS size_t scratchPoolLimit();
CV_EXPORTS void setScratchPoolLimit(size_t bytes);

/** The tone mapper's continuation of its reduced-resolution base across bends of the illumination
(TonemapTrilateral; tonemap_base.hpp, correctBendBase) with the tone mapper's constants, for the
reduced filter's sigma_c_theta `sigma` (in samples) and sigma_s `sigmaRange` (> 0): `base` (the
filtered samples) and `samples`, CV_32FC1 of one size; dst the corrected base, CV_32FC1. */
CV_EXPORTS void correctBendBase(InputArray base, InputArray samples, OutputArray dst, double sigma,
                                double sigmaRange);

}}} // namespace cv::trilateral::stages

#endif
