// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_TRILATERAL_FILTER_HPP
#define OPENCV_TRILATERAL_TRILATERAL_FILTER_HPP

#include "opencv2/core.hpp"

namespace cv {
namespace trilateral {

//! @addtogroup trilateral_filter
//! @{

/** @brief How the parameters that the user does not set are derived from the signal.

Both modes start from the rules of @cite Choudhury2003 §3.3: \f$\sigma_c = \sigma_{c\theta}\f$,
\f$\sigma_{s\theta} = \beta\,(\max G_{avg} - \min G_{avg})\f$ (Eq. 11), \f$R = \sigma_s = \sigma_{s\theta}\f$.
*/
enum TrilateralTuning
{
    /** The rules of §3.3 exactly as written. Under noise of the order of \f$\sigma_{s\theta}\f$
    these rules shrink the adaptive region to a single sample and the filter stops smoothing. */
    TRILATERAL_TUNING_PAPER = 0,
    /** §3.3 with a noise floor (this module's extension, the default). A robust estimate
    \f$\hat\sigma_n\f$ of the input noise (median absolute second difference) gives lower bounds
    for \f$\sigma_{s\theta}\f$, \f$R\f$ and \f$\sigma_s\f$; where the noise is small against the
    signal's gradient variation the bounds are inactive and the result equals
    TRILATERAL_TUNING_PAPER. See TrilateralParams for the formulas. */
    TRILATERAL_TUNING_NOISE_AWARE = 1
};

/** @brief The full parameter set of the trilateral filter, as derived for one signal.

After a call, TrilateralFilter::getUsedParams returns the values that were actually used.

Noise floors of TRILATERAL_TUNING_NOISE_AWARE, with \f$D\f$ the number of spatial axes,
\f$\hat\sigma_n\f$ the estimated noise (noiseSigma: the median absolute product of [1 -2 1] second
differences over the axes, times \f$1.4826/\sqrt{6^D}\f$) and
\f$\nu = 2\sqrt{D}\,\hat\sigma_n\f$ the typical norm of the difference of two noisy forward-difference
gradients:
- \f$\sigma_{s\theta} \ge 3\nu\f$: the gradient smoothing averages noise instead of rejecting it;
- \f$R \ge \nu\f$: one noisy gradient difference does not end a region;
- \f$\sigma_s \ge 4\hat\sigma_n\f$: the detail noise (about \f$\sqrt{2}\hat\sigma_n\f$) stays inside the range Gaussian.

On piecewise-linear signals with little noise and on typical photographs the floors are below the
paper's values and the result equals TRILATERAL_TUNING_PAPER. On smooth curved 1-D signals the
noise estimate reads the curvature as noise (stages::estimateNoise), and the floors may act. On a noisy piecewise-linear 1-D signal (1200 samples, ramps of
slope 0.04, steps of 2.5-4, \f$\sigma_{c\theta} = 4\f$) the RMSE against the clean signal at noise
0.03 is 0.011 with the floors, 0.025 with the paper's rules (the regions collapse), and 0.017 for
cv::bilateralFilter at its best range sigma.
*/
struct CV_EXPORTS_W_SIMPLE TrilateralParams
{
    CV_WRAP TrilateralParams();

    //! \f$\sigma_c = \sigma_{c\theta}\f$: standard deviation of both domain Gaussians, in samples.
    CV_PROP_RW double sigmaSpace;
    //! \f$\sigma_{s\theta}\f$: standard deviation of the range Gaussian of the gradient smoothing (Eqs. 4-5).
    CV_PROP_RW double sigmaGradient;
    //! \f$R\f$: a region may only contain samples whose smoothed gradient differs from the centre's by at most R in every component (Eq. 10).
    CV_PROP_RW double regionThreshold;
    //! \f$\sigma_s\f$: standard deviation of the range Gaussian of the detail filter (Eqs. 8-9).
    CV_PROP_RW double sigmaRange;
    //! Truncation radius of the domain Gaussians, \f$\lceil 3\sigma_c \rceil\f$, in samples; at most the
    //! signal's diagonal \f$\lceil (\sum_a (n_a-1)^2)^{1/2} \rceil\f$ (a larger ball holds no other sample).
    CV_PROP_RW int windowRadius;
    //! Highest min-max stack level searched; level k covers a square of half-width \f$\min(2^k-1, \f$ windowRadius\f$)\f$.
    CV_PROP_RW int maxRegionLevel;
    //! \f$\max G_{avg} - \min G_{avg}\f$ of Eq. 11 (gradient magnitudes averaged over a ball of radius \f$\sigma_{c\theta}\f$).
    CV_PROP_RW double gradientSpread;
    //! Robust estimate of the input noise standard deviation; 0 in TRILATERAL_TUNING_PAPER mode.
    CV_PROP_RW double noiseSigma;
};

/** @brief Applies the trilateral filter of @cite Choudhury2003 to a 1-D, 2-D or N-D signal.

The filter smooths towards a piecewise-linear signal with sharp boundaries in three stages:
-# the forward-difference gradient is smoothed by a bilateral filter (Eqs. 4-5), giving
   \f$G_\theta\f$;
-# a min-max stack of \f$G_\theta\f$ gives, per sample, the largest square (cube) neighbourhood
   in which every component of \f$G_\theta\f$ stays within \f$\pm R\f$ of its centre value
   (§3.2, Eq. 10, the paper's inscribed-square approximation);
-# the detail relative to the plane tilted by \f$G_\theta\f$,
   \f$I_\Delta(x,\zeta) = I(x+\zeta) - I(x) - G_\theta(x)\cdot\zeta\f$, is averaged with a domain
   Gaussian, a range Gaussian and the region of stage 2, and added to \f$I(x)\f$ (Eqs. 6-9).

Only \f$\sigma_{c\theta}\f$ (sigmaSpace) is set by the user; the rest is derived as described in
TrilateralTuning and TrilateralParams. Use TrilateralFilter to override derived values or to read
\f$G_\theta\f$ and the region sizes after a call.

**Signals.** The spatial axes of the signal are the axes of src whose size is greater than 1:
a 1xN or Nx1 matrix is a 1-D signal, an image is 2-D, an N-dimensional cv::Mat (dims >= 3) is
N-D. A 2-D image and the same data stored as a 1xHxW matrix therefore give the same result.
Supported depths are CV_8U, CV_16U, CV_32F and CV_64F with 1 to 4 channels; CV_64F is filtered
in double precision, the other depths in single precision, and integer results are rounded
and saturated.

**Channels.** A multi-channel signal is filtered as one vector-valued signal: all channels share
the gradient weights, the region and the detail weights, so edges do not split colours. Every
norm across channels is the root mean square over the channels, so a C-channel signal whose
channels are all equal gives, in each channel, the one-channel result. No colour space
conversion is made: filter the space you want smoothed (e.g. convert to Lab first).

**Interpretations of the paper** (each covered by a test):
- the \f$\sigma\f$ symbols that the text calls variances are standard deviations;
- the gradient is the forward difference (§3.1); at the last sample of an axis, where no forward
  neighbour exists, the backward difference is used, so a linear signal has a constant gradient
  up to the border;
- the range term of Eqs. 4-5 is the Euclidean norm of the difference of gradient vectors;
- \f$G_{avg}\f$ of Eq. 11 averages gradient magnitudes over the samples of the ball of radius
  \f$\sigma_{c\theta}\f$ that lie inside the signal;
- the stack follows the paper's recursion (level k holds the min and max of level k-1 at offsets
  0 and \f$\pm 2^{k-1}\f$), so level k covers half-width \f$2^k-1\f$, not the \f$2^{k-1}\f$ of the
  text's figure caption. The top level is clipped to the window radius, and the detail filter
  uses exactly the square that the stack checked, intersected with the ball of radius
  windowRadius;
- Eq. 10 is tested per component with "<=" (so a signal with exactly constant gradient keeps its
  full window even when R is 0);
- windows are clipped at the signal's border (samples outside do not exist; weights are
  renormalised). Reflecting the signal instead would make ramps at a border non-linear.

**Limits.** Work is bounded for every argument that passes the checks below (which throw a
cv::Exception naming the argument):
- sigmaSpace (finite, > 0): the window radius \f$\lceil 3\sigma_{c\theta} \rceil\f$ and the radius of the
  ball of Eq. 11 are clipped to the signal's diagonal; the result is the same, since a larger ball
  holds no other sample and the Gaussian keeps its sigma. The remaining cost is one window of taps
  per sample and stage: a call whose window (its bounding box, clipped to the signal) times the
  number of samples exceeds \f$2^{38}\f$ (about 2.7e11) tap evaluations is refused with a
  cv::Exception naming sigmaSpace, e.g. sigmaSpace above about 87 on a 1000x1000 image. A tiny
  sigmaSpace gives every neighbour a weight of 0: the output is the input.
- beta (in (0, 1]) and the overrides of TrilateralFilter (finite, >= 0) do not change the cost.
  A value whose square overflows acts as an infinite one (range weights of 1; for R, no region
  ends), one whose square underflows as 0 (only equal values keep a weight).
- maxRegionLevel: a level above the top one (the lowest whose half-width reaches windowRadius)
  acts as the top one, and getUsedParams reports the top one.
- The functions of cv::trilateral::stages clip their windowRadius, level and ball radius to the
  signal's diagonal in the same way.

**Non-finite samples** (NaN or +-Inf in any channel of a floating-point signal) are treated as
missing: they are copied unchanged to dst, take no part in filtering any other sample, and the
filter treats them as it treats the border.

**Fast mode** (`fast = true`, off by default): the same three stages, with the two weighted
averages taken over cells of offsets instead of every offset; see TrilateralFilter::setFast for
the method and its error.

**Tiled mode** (`tileSize > 0`): the signal is processed in tiles of tileSize samples along
every spatial axis, so that the extra memory is bounded by the tile size (plus the halo) instead
of the signal size; the result is identical to the untiled one. See TrilateralFilter::setTileSize.

**Memory.** Untiled, the extra memory peaks at about 25-29 bytes per sample for one CV_32F channel
of an image and 70-73 for three (the planar signal, the gradient, \f$G_\theta\f$ and two levels of
the min-max stack), whatever sigmaSpace; the fast mode adds about 15 per channel (box moments).
A 16-megapixel CV_32FC1 image takes 384 MiB (fast: 614 MiB); tiles of 1024 take about 67 MiB.
These buffers are kept for later calls (from the third call on signals of one size, a call
touches no fresh memory) while they hold at most OPENCV_TRILATERAL_BUFFERPOOL_LIMIT bytes, an environment
variable read once (default 128 MiB; 0 keeps nothing).

**OpenCL.** With cv::UMat for src and dst, a 2-D CV_8U, CV_16U or CV_32F image of 1 to 4
channels is filtered by OpenCL kernels where cv::ocl::useOpenCL() is true (the exact and the
fast mode; not tiled); the parameters are derived on the host from the same statistics. The
result agrees with the CPU path to rounding, except where rounding moves a sample's region
across a stack level (see the module's tests for the tolerance).

@param src input signal: CV_8U, CV_16U, CV_32F or CV_64F, 1 to 4 channels, any number of dimensions.
@param dst output signal of the same size and type as src. May be src itself (in-place).
@param sigmaSpace \f$\sigma_{c\theta}\f$, in samples: the typical size of the regions smoothed separately; must be finite and > 0.
@param beta \f$\beta\f$ of Eq. 11, in (0, 1]; the paper uses 0.15 ("values between 0.1 and 0.2 always worked best").
@param tuning one of TrilateralTuning.
@param fast use the fast approximation (TrilateralFilter::setFast) instead of the exact filter.
@param tileSize 0 (default): no tiling; > 0: the edge of the tiles, in samples (TrilateralFilter::setTileSize).
*/
CV_EXPORTS_W void trilateralFilter(InputArray src, OutputArray dst, double sigmaSpace,
                                   double beta = 0.15, int tuning = TRILATERAL_TUNING_NOISE_AWARE,
                                   bool fast = false, int tileSize = 0);

/** @brief The trilateral filter as an Algorithm: parameters with overrides, and the intermediate
maps of the last call.

Overrides: a derived value is replaced by the setting when the setting is > 0 (for
maxRegionLevel: >= 0). Setting only sigmaGradient keeps the §3.3 ties \f$R = \sigma_s = \sigma_{s\theta}\f$
with the set value (plus the noise floors in TRILATERAL_TUNING_NOISE_AWARE mode).

After filter(), getUsedParams() returns the parameters actually used, getSmoothedGradient() the
field \f$G_\theta\f$ and getRegionRadius() the half-width of the adaptive region of every sample
(the kernel radius \f$f_\theta\f$ whose mean the paper's Table 1 reports).
*/
class CV_EXPORTS_W TrilateralFilter : public Algorithm
{
public:
    /** @brief Filters src into dst; see trilateralFilter for the supported signals. */
    CV_WRAP virtual void filter(InputArray src, OutputArray dst) = 0;

    /** @brief \f$\sigma_{c\theta}\f$ in samples (> 0). */
    CV_WRAP virtual double getSigmaSpace() const = 0;
    /** @copybrief getSigmaSpace @see getSigmaSpace */
    CV_WRAP virtual void setSigmaSpace(double sigmaSpace) = 0;
    /** @brief \f$\beta\f$ of Eq. 11, in (0, 1]. */
    CV_WRAP virtual double getBeta() const = 0;
    /** @copybrief getBeta @see getBeta */
    CV_WRAP virtual void setBeta(double beta) = 0;
    /** @brief One of TrilateralTuning. */
    CV_WRAP virtual int getTuning() const = 0;
    /** @copybrief getTuning @see getTuning */
    CV_WRAP virtual void setTuning(int tuning) = 0;

    /** @brief Override of \f$\sigma_{s\theta}\f$; 0 derives it (default). */
    CV_WRAP virtual double getSigmaGradient() const = 0;
    /** @copybrief getSigmaGradient @see getSigmaGradient */
    CV_WRAP virtual void setSigmaGradient(double sigmaGradient) = 0;
    /** @brief Override of the region threshold \f$R\f$; 0 derives it (default). */
    CV_WRAP virtual double getRegionThreshold() const = 0;
    /** @copybrief getRegionThreshold @see getRegionThreshold */
    CV_WRAP virtual void setRegionThreshold(double regionThreshold) = 0;
    /** @brief Override of the detail range \f$\sigma_s\f$; 0 derives it (default). */
    CV_WRAP virtual double getSigmaRange() const = 0;
    /** @copybrief getSigmaRange @see getSigmaRange */
    CV_WRAP virtual void setSigmaRange(double sigmaRange) = 0;
    /** @brief Highest min-max stack level to search; -1 derives it from the window radius (default), 0 disables the region growth; levels above the top one act as the top one. */
    CV_WRAP virtual int getMaxRegionLevel() const = 0;
    /** @copybrief getMaxRegionLevel @see getMaxRegionLevel */
    CV_WRAP virtual void setMaxRegionLevel(int maxRegionLevel) = 0;

    /** @brief Whether the fast approximation is used (default false).

    **Method.** The exact filter sums over every offset \f$\zeta\f$ of the window (the ball of
    radius windowRadius) in each of its two weighted averages (Eqs. 4-5 and 8-9):
    \f$O(\sigma^D)\f$ terms per sample. The fast mode sums over cells of offsets that follow the
    min-max stack. Ring k of the stack (Chebyshev norms \f$h_{k-1}+1 .. h_k\f$,
    \f$h_k = \min(2^k - 1,\f$ windowRadius\f$)\f$) is cut along each axis into pieces of about the ring's
    width \f$h_k - h_{k-1}\f$; a cell is a product of pieces, the rings up to \f$h_1 = 1\f$ keep one
    offset per cell, and every square the stack checks is a union of cells. A cell carries the sum
    of its offsets' domain weights and is evaluated at one offset, the member nearest to its
    Gaussian-weighted centroid:
    - in the detail filter (Eqs. 8-9) the tilted-plane detail, its range weight and the region
      test are those of that offset, and a cell counts exactly when its ring lies inside the
      region;
    - in the gradient smoothing (Eqs. 4-5) the gradients of the box of about the cell's size around
      that offset are modelled as an isotropic Gaussian \f$N(\mu, \tau^2)\f$ (their mean and
      per-component variance, from box sums), whose expected range weight
      \f$(S^2/(S^2+\tau^2))^{K/2} \exp(-|\mu - g|^2 / (2(S^2+\tau^2)))\f$ and weighted gradient
      \f$(S^2\mu + \tau^2 g)/(S^2+\tau^2)\f$ times that weight are the cell's terms
      (\f$S^2 = \sigma_{s\theta}^2 C\f$, \f$K = CD\f$, g the centre's gradient). A box across an edge has a
      large variance and little weight, as the edge's samples have in the exact sum.

    In 2-D a ring has 16 cells: 73 terms per sample and average at \f$\sigma = 8\f$ instead of
    about 1800; the count grows with \f$\log \sigma\f$, the box sums with \f$\sigma\f$, and the parameter
    derivation (§3.3, the same as in the exact filter) with \f$\sigma^{D-1}\f$ per sample.

    **Error.** Per cell the detail filter replaces a weighted sum over the cell's offsets by the
    cell's weight times the term at one offset; each of its weighted sums is off by at most the
    sum, over the cells, of the cell's domain weight times the spread of the term over the cell,
    and the gradient smoothing by the error of the Gaussian model of each box. Both vanish where
    the signal is linear over the window: ramps and planes are fixed points, as in the exact
    filter, and a region of half-width 1 is filtered exactly. Elsewhere the cells sample the
    texture like a filter with fewer taps, and the region test, which is sensitive to small
    changes of \f$G_\theta\f$, moves some samples across a stack level. Measured against the exact
    filter on the log luminance of 13 HDR photographs (@ref trilateral_fast_mode), the PSNR is
    44.5 dB or more at sigmaSpace 4, 8 and 16 (50 dB or more on the 6 not used to choose the
    cells), but the fast result misses 15-54% of the exact filter's own change (the unfiltered
    input itself scores 36-57 dB there): a cheaper filter of the same family rather than the
    exact filter to rounding. Near the border a cell is counted whole or not at all.

    **Speed and memory.** At sigmaSpace 8 on 1024x768 CV_32FC1 it ran about 9 times faster
    than the exact filter and 8 times faster than cv::bilateralFilter with the same window; it
    needs about 40 bytes of extra memory per sample of one CV_32F channel (the exact filter 25). */
    CV_WRAP virtual bool getFast() const = 0;
    /** @copybrief getFast @see getFast */
    CV_WRAP virtual void setFast(bool fast) = 0;
    /** @brief The edge of the tiles in samples; 0 (default): no tiling.

    With tileSize > 0 and a signal longer than tileSize along some axis, the signal is filtered in
    tiles of tileSize samples along every spatial axis (smaller at the end of an axis), one after
    the other, each with a halo of 2 windowRadius + 1 samples (more in the fast mode, by the
    reach of its gradient boxes; up to 63 more before the tile along the innermost axis, so that
    the vector blocks of a line fall where they fall untiled): the extra memory is that of one
    tile with its halo, and the result equals the untiled one exactly. The parameters are derived
    once for the whole signal, in a first pass over tiles with a halo of sigmaSpace + 1 samples
    that yields the same noise estimate and gradient spread as the untiled filter. The tiled mode
    keeps no intermediate maps (getSmoothedGradient and getRegionRadius return empty arrays after
    a tiled call), and filtering in place (dst = src) makes a copy of src first. Tiles much
    smaller than the halo cost more in halos than in tiles: 256 to 1024 suits images. */
    CV_WRAP virtual int getTileSize() const = 0;
    /** @copybrief getTileSize @see getTileSize */
    CV_WRAP virtual void setTileSize(int tileSize) = 0;

    /** @brief Parameters used by the last call of filter(); all zero before the first call. */
    CV_WRAP virtual TrilateralParams getUsedParams() const = 0;
    /** @brief \f$G_\theta\f$ of the last call: same size as the input signal, CV_32F (CV_64F for
    CV_64F input), C*D channels, with D the number of spatial axes. Channel c*D+a is the derivative
    of input channel c along the a-th spatial axis counted from the innermost: for an image,
    (d/dx, d/dy) per input channel. Empty before the first call. */
    CV_WRAP virtual void getSmoothedGradient(OutputArray gradient) const = 0;
    /** @brief Half-width in samples of the adaptive region of every sample of the last call: same size
    as the input signal, CV_32SC1; -1 where the input sample was not finite. */
    CV_WRAP virtual void getRegionRadius(OutputArray radius) const = 0;

    /** @brief A filter with the default parameters of createTrilateralFilter; what
    `cv::Algorithm::load<cv::trilateral::TrilateralFilter>(filename)` creates before reading. */
    static Ptr<TrilateralFilter> create();
};

/** @brief Creates a TrilateralFilter.

@param sigmaSpace \f$\sigma_{c\theta}\f$ in samples, > 0.
@param beta \f$\beta\f$ of Eq. 11, in (0, 1].
@param tuning one of TrilateralTuning.
*/
CV_EXPORTS_W Ptr<TrilateralFilter> createTrilateralFilter(double sigmaSpace = 4.0, double beta = 0.15,
                                                          int tuning = TRILATERAL_TUNING_NOISE_AWARE);

//! @}

}} // namespace cv::trilateral

#endif
