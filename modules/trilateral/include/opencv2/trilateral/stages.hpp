// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_STAGES_HPP
#define OPENCV_TRILATERAL_STAGES_HPP

#include "opencv2/trilateral/trilateral_filter.hpp"

namespace cv {
namespace trilateral {
//! The stages of the trilateral filter as separate units, for tests, debugging and research.
//! trilateralFilter() runs them on internal buffers without these conversions.
namespace stages {

//! @addtogroup trilateral_stages
//! @{

/** @brief Forward-difference gradient (§3.1).

@param src signal as accepted by trilateralFilter (C channels, D spatial axes).
@param grad CV_32F (CV_64F for CV_64F src), same size as src, C*D channels ordered as in
TrilateralFilter::getSmoothedGradient. The last sample of an axis takes the backward difference;
components that touch a non-finite sample are 0 (where both differences are unavailable).
*/
CV_EXPORTS void forwardGradient(InputArray src, OutputArray grad);

/** @brief \f$\max G_{avg} - \min G_{avg}\f$ of Eq. 11: the gradient magnitude (root mean square over
channels of the Euclidean norm over axes) averaged over the ball of the given radius, clipped to the
signal.

@param grad gradient as computed by forwardGradient.
@param channels C, the number of channels of the signal the gradient was taken of.
@param radius radius of the averaging ball in samples (>= 0).
*/
CV_EXPORTS double gradientSpread(InputArray grad, int channels, double radius);

/** @brief Robust estimate of the standard deviation of white noise in a signal.

The product of [1 -2 1] second differences over all A axes of size >= 3 is computed at every sample
where it is defined (on signals of more than about 2^18 such values, on a regular sub-grid of
about that many); its median absolute value (for an even count, the upper of the two middle
values), times 1.4826 / sqrt(6^A), is the estimate. Linear structure and sums of functions of one
axis each do not contribute; other curved structure does (in 1-D, all curvature). Channels are
pooled.
*/
CV_EXPORTS double estimateNoise(InputArray src);

/** @brief Derives the full parameter set for a signal (§3.3 and TrilateralTuning). Fields of
overrides that are > 0 (maxRegionLevel: >= 0) replace the derived values; other fields of
overrides are ignored. */
CV_EXPORTS TrilateralParams deriveParams(InputArray src, double sigmaSpace, double beta, int tuning,
                                         const TrilateralParams& overrides = TrilateralParams());

/** @brief Bilateral smoothing of the gradient field (Eqs. 4-5).

Domain: Gaussian of sigmaSpace over the ball of radius windowRadius; range: Gaussian of
sigmaGradient on the norm of the gradient difference (RMS over the channels). Samples whose
gradient is flagged missing by @p valid take no part.

@param grad gradient field (C*D channels, CV_32F or CV_64F).
@param gtheta output \f$G_\theta\f$, same size and type as grad.
@param channels C.
@param sigmaSpace domain sigma.
@param sigmaGradient range sigma, >= 0.
@param windowRadius radius of the domain ball, >= 0.
@param valid optional CV_8UC1 map of the signal's size, non-zero where the signal is finite.
*/
CV_EXPORTS void smoothGradient(InputArray grad, OutputArray gtheta, int channels, double sigmaSpace,
                               double sigmaGradient, int windowRadius, InputArray valid = noArray());

/** @brief Half-width of the square covered by level @p level of the min-max stack:
\f$\min(2^{level}-1, windowRadius)\f$. (The stages below clip windowRadius to the signal's diagonal,
rounded up, so a region's half-width never exceeds it.) */
CV_EXPORTS int stackLevelRadius(int level, int windowRadius);

/** @brief The lowest level whose half-width reaches windowRadius (the highest level worth searching). */
CV_EXPORTS int stackTopLevel(int windowRadius);

/** @brief Computes one level of the min-max stack (§3.2, Fig. 6) by the paper's recursion.

@param field CV_32F or CV_64F field, any number of channels; each channel is handled separately.
@param level stack level (0 returns the field itself).
@param windowRadius clips the half-width of the top level, see stackLevelRadius.
@param minField per-channel minimum over the square of half-width stackLevelRadius(level) clipped to the signal.
@param maxField per-channel maximum over the same square.
*/
CV_EXPORTS void minMaxStackLevel(InputArray field, int level, int windowRadius,
                                 OutputArray minField, OutputArray maxField);

/** @brief Adaptive region of every sample (§3.2): the half-width of the highest stack level whose
square keeps every component of @p gtheta within +-threshold of the centre value.

@param gtheta smoothed gradient field (any number of channels, CV_32F or CV_64F).
@param threshold R.
@param windowRadius radius of the filter window.
@param maxLevel highest level to search.
@param radius output CV_32SC1 of the signal's size; -1 where @p valid is zero.
@param valid optional CV_8UC1 validity map; invalid samples neither pass nor fail a test.
*/
CV_EXPORTS void findRegions(InputArray gtheta, double threshold, int windowRadius, int maxLevel,
                            OutputArray radius, InputArray valid = noArray());

/** @brief Detail filtering against the tilted plane (Eqs. 6-9).

@param src signal (C channels; CV_32F or CV_64F, the depth of gtheta).
@param gtheta smoothed gradient, C*D channels.
@param radius CV_32SC1 region half-widths (findRegions).
@param dst output, same size and type as src.
@param sigmaSpace domain sigma.
@param sigmaRange range sigma on the detail (RMS over channels), >= 0.
@param windowRadius radius of the domain ball.
@param valid optional CV_8UC1 validity map.
*/
CV_EXPORTS void filterDetail(InputArray src, InputArray gtheta, InputArray radius, OutputArray dst,
                             double sigmaSpace, double sigmaRange, int windowRadius,
                             InputArray valid = noArray());

//! @}

}}} // namespace cv::trilateral::stages

#endif
