// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_TONEMAP_HPP
#define OPENCV_TRILATERAL_TONEMAP_HPP

#include "opencv2/core.hpp"
#include "opencv2/photo.hpp"

namespace cv {
namespace trilateral {

//! @addtogroup trilateral_tonemap
//! @{

//! The edge-preserving filter that splits log luminance into base and detail.
enum TonemapBaseFilter
{
    /** The trilateral filter @cite Choudhury2003 at reduced resolution, brought back to full
    resolution through its tilted planes (see TonemapTrilateral). The default. */
    TONEMAP_BASE_TRILATERAL = 0,
    /** cv::bilateralFilter of the log luminance at full resolution, the base of @cite Durand2002 :
    sigmaSpace as \f$\sigma_{space}\f$, sigmaRange as \f$\sigma_{color}\f$, OpenCV's window
    (radius \f$1.5\,\sigma_{space}\f$). The rest of the pipeline is the same, which makes it the
    baseline that isolates the filter. Its cost grows with \f$\sigma_{space}^2\f$ per pixel, and it
    leaves halos beside high-contrast edges and illumination ramps. */
    TONEMAP_BASE_BILATERAL = 1
};

/** @brief Base/detail contrast reduction with the trilateral filter (@cite Choudhury2003 §4.1,
Fig. 3), in OpenCV's cv::Tonemap slot.

The log luminance of the image is split into a base, the trilateral filter's piecewise-linear
estimate of the illumination, and a detail layer (log luminance minus base) that holds texture
and reflectance. The base is compressed to a target contrast, the detail is kept, and colour is
restored from the input's colour ratios with a saturation exponent @cite Fattal2002 :
\f[
\ell = \log_{10}\frac{Y}{Y_{med}},\qquad
\ell_c = k\,(B - B_{hi}) + (\ell - B),\qquad
k = \min\!\left(1,\ \frac{contrast}{\ln 10\,(B_{hi} - B_{lo})}\right),
\f]
\f[
C_{out} = \min\!\left(1,\ \left(\frac{C}{Y}\right)^{s} h\!\left(10^{\,\ell_c - w}\right)\right)^{1/\gamma},
\f]
with \f$Y\f$ the Rec. 709 luminance of the linear input (0.0722 B + 0.7152 G + 0.2126 R),
\f$Y_{med}\f$ its median over the pixels of positive luminance, \f$B_{lo}\f$ and \f$B_{hi}\f$ the
1st and 99th percentiles of the base, and \f$s\f$ the saturation. The base is never expanded
(\f$k \le 1\f$). Exposure: \f$w\f$ puts the median of \f$\ell_c\f$ at mid grey (0.18), unless
more than 3% of the pixels would then be brighter than white, in which case the 97th percentile
of \f$\ell_c\f$ is white; the shoulder \f$h(y) = y\f$ for \f$y \le 0.6\f$ and
\f$1 - 0.4\,e^{-(y - 0.6)/0.4}\f$ above rolls highlights off towards white instead of
clipping them (it continues the identity with slope 1).

**Ranges in log-luminance units.** The rules of @cite Choudhury2003 §3.3 tie the detail range
to the gradient range, \f$\sigma_s = \sigma_{s\theta}\f$; on log luminance they give a few
hundredths of a decade, below the contrast of ordinary texture, so texture would stay in the base
and be compressed with the illumination. Here \f$\sigma_s\f$ is set in decades of luminance
(sigmaRange, default 0.4 as in @cite Durand2002): steps larger than it (illumination edges) go to
the base, smaller variation (texture) to the detail. The gradient range and the region threshold,
in log10 units per sample of the filtered (reduced) image, are
\f$\sigma_{s\theta} = R = \max(\beta\,(\max G_{avg} - \min G_{avg}),\ 0.3\,\sigma_s/\sigma_c)\f$,
with \f$\sigma_c\f$ in the same samples (Eq. 11, bounded below by the gradient change that
texture of contrast \f$0.3\,\sigma_s\f$ makes across \f$\sigma_c\f$), and further
\f$\sigma_{s\theta} \ge 3g\f$, \f$R \ge g\f$ with \f$g\f$ the median norm of the samples'
gradient, the typical gradient of the texture that the reduction leaves in them (as the noise floor
of TRILATERAL_TUNING_NOISE_AWARE). The bounds keep the regions from splitting on texture; they are
low enough that the bend at the end of a ramp ends a region, so that the base keeps the corner
instead of rounding it as a bilateral filter does.

**Reduced resolution.** The filter costs the area of its window per pixel, and a base needs a
window of a few percent of the image. As @cite Durand2002 proposed, the base is computed on a
reduced image, here reduced by the integer factor \f$f = \mathrm{round}(\sigma_{c\theta}/3)\f$
(setReductionFactor overrides it) so that \f$\sigma_{c\theta}\f$ spans about 3 samples. The
inliers of a cell are its values within \f$\sigma_s\f$ of the cell's median; each sample is the
mean of the inliers under a tent of half-width \f$f\f$ around the cell's centre, so that no
sample mixes the two sides of an edge and texture finer than the cells does not alias into the
base. Where the tent straddles a bend of the illumination (the foot or top of a steep ramp) its
mean mixes the two sides, and the filter would spread that error to the neighbouring samples; so
the inliers under the tent are also collapsed to a profile along each axis, a line is fitted to
the whole profile and to each half of it (the centre included), and where a half's line fits more
than 100 times better (residuals per degree of freedom) and its value at the centre is closer than
the tent mean to the line through the next two samples on that side, that value is the sample (an
ENO choice: the stencil that does not cross the bend). The filter's regions (Eq. 10) are centred
on the sample, and over a centred window the tilts of the planes cancel, so at a bend whose change
of slope the smoothed gradient does not separate (the foot or top of a gentle ramp) the filtered
base rounds the bend like a linear filter. So the same one-sided test is applied to the filtered
samples along each axis (those within \f$2\,\sigma_{c\theta}\f$ on either side, the sample's line
and the two beside it weighted 1, 2, 1, left
alone where neighbouring samples differ by more than \f$3\,\sigma_s\f$, an edge): where one side
is straight, the sample's base becomes the least-squares line of the base over the far half of that
side, continued to it, if that is closer to the samples' line (less the texture the filter removed)
by more than \f$0.005\,\sigma_s\f$; the cells are taken from the straight side towards the
bend. The trilateral filter's result is brought back to full resolution through its own model:
every reduced sample j contributes its tilted plane \f$P_j(x) = B_j + g_j\cdot(x - x_j)\f$,
evaluated at the pixel x and weighted by a cubic B-spline of the distance (the 4 x 4 nearest
samples), by the share of its cell's pixels within \f$\sigma_s\f$ of the median, and by
\f$\exp(-(\ell(x) - P_j(x))^2 / 2\sigma_u^2)\f$ with \f$\sigma_u = 0.35\,\sigma_s\f$, in the
manner of joint bilateral upsampling @cite Kopf2007 . The tilt \f$g_j\f$ is, per axis, the one of
the backward and forward differences of the filtered base, \f$G_\theta\f$ and 0 that is closest to
the least-squares slope of the cell's own inlier pixels: on a ramp all agree and the plane follows
the ramp to its ends; in the cell before a bend or a step the cell's pixels pick the difference
towards their own side, so the plane does not reach across. The narrow \f$\sigma_u\f$ lets a
pixel beside a steep ramp take the plane of its own side rather than a blend with the ramp's. The
pixels of the cell more than \f$\sigma_s\f$ above the median, and those more than \f$\sigma_s\f$
below it, take part as two more, flat samples, weighted by their share of the cell, the same
B-spline and the same range Gaussian. Each level is the mean, under the cell's tent, of the pixels
within \f$0.65\,\sigma_s\f$ of the mean of the minority's values within \f$\sigma_s\f$ of its
own median: a minority is cut from the cell's pixels by value, so beside a ramp narrower than a
cell it may hold one phase of the texture, or a ramp pixel with the plateau's, and its plain mean
would miss the plateau it stands for by a good part of the texture's contrast. A structure
narrower than a cell that stands out by more than \f$\sigma_s\f$ (a branch against the sky, the
lead of a stained-glass window) is thereby split by the range scale like any other step, part of
it into the base, as a full-resolution range filter would. The pixel's own
value takes part with the weight of the centre tap of the full-resolution filter,
\f$1/(2\pi\sigma_{c\theta}^2)\f$, so that a pixel unlike every nearby sample stays its own base.

**Near bends.** Beside a bend of the illumination (the foot or the top of a ramp, a ridge) the
plane of the cell over the bend passes within the texture of the pixels on either side, so the range
Gaussian cannot tell it from the plane of the pixel's own side, and a band appears. A cell is at a
bend when its plane misses the filtered base of one of its four neighbours by more than
\f$0.4\,\sigma_s\f$. At every pixel with such a cell among its 4 x 4 samples, each candidate is
further weighted by how well it fits the pixels of the best of the pixel's four half-boxes (left,
right, up, down: one cell deep from the pixel, two cells and a pixel across): with \f$e\f$ its mean
squared residual over that box, \f$e_0\f$ the smallest of all candidates and \f$n\f$ the pixels of a
box, by \f$\exp(-n\,(e - e_0) / 2(e_0 + (0.01\,\sigma_s)^2))\f$, a likelihood ratio with the best
candidate's residual standing for the texture. The plane of the pixel's own side fits the box on
that side; the plane over the bend fits none. For the minority levels the factor is at least
\f$e^{-2}\f$, so that a structure narrower than a half-box, which no candidate fits over a box,
keeps its own level. At a corner every half-box of a pixel near its tip reaches into one of the two
edges, so where the pixel has among its samples cells whose planes miss a neighbour by more than
three times that threshold along x and along y, the pixel's quadrant (the square one cell deep and
a pixel wide whose pixels vary least, the pixel at one corner) is tried too: where a candidate fits
it better than any candidate fits a half-box, the quadrant takes the half-boxes' place in the
factor above. Away from bends each plane is instead further weighted by
\f$\exp(-\min(2, (r - r_0) / 2\sigma_r^2))\f$, with \f$r\f$ its squared distance at the pixel from
the cubic B-spline approximation of the samples' values (the same 4 x 4 weights, without the tilts),
\f$r_0\f$ the smallest over the pixel's planes and \f$\sigma_r = 0.25 \cdot 0.35\,\sigma_s\f$: that
approximation is exact on ramps and plateaus, and beside a bend too gentle for the test above it
lies with the pixel's own side, while the plane of a cell across the bend, continued past it, lies
within the texture of the pixel's value but off it.
With \f$f = 1\f$ (\f$\sigma_{c\theta}\f$ below 4.5 pixels, or setReductionFactor(1)) the filter
runs at full resolution.

**Where this departs from §4.1.** The paper filters the log luminance at full resolution with
the rules of §3.3. Here: the range scales are in decades as above; the filter runs on the reduced
image, and the reduction (tent, inliers, one-sided samples at bends, minorities), the one-sided
continuation of the filtered base at bends and the upsampling (its tilts, minority samples and
range scale) are this module's; the gradient range has the lower bounds above. On synthetic scenes
with striped texture (test_tonemap_halo.cpp prints the table) steps leave bands below 0.5% of the
compressed contrast; ramps, ridges and valleys from 6 to 384 px wide, of 2 to 5 decades, at most
0.20 times the bands of a bilateral base at 1 MP and at 0.26 MP (or under 0.5%); corners of 3
decades 0.06 to 0.14 times. How well a ramp narrower than a few cells is followed depends on where
it falls in the cells (one position of seven of a 5-decade ramp over 24 px at 1 MP: 0.56 times).
Under a texture of band-pass noise (scripts/halo_scenes.py) gentle ramps are rounded as by a
linear filter, with bands up to 1.6 times the bilateral base's: the one-sided test does not see
the bend through the noise left in the samples. The half-box and quadrant tests near bends and the
reference weight away from them are this module's as well.

**Input.** CV_32FC3 linear BGR as for the other cv::Tonemap classes; CV_32FC1 (luminance only)
and CV_32FC4 (BGRA, alpha ignored) are accepted too. The output is CV_32FC3 in [0, 1] (three
equal channels for a one-channel input). Real HDR files are not clean; each case has a defined
result:
- negative values (lossy EXR) and NaN count as 0, +Inf as the largest finite value of the image
  (-Inf is negative);
- multiplying the input by a positive constant does not change the output (luminance is taken
  relative to its median; for powers of two the result is bit-exact);
- luminance below \f$10^{-8}\f$ of the median is raised to it before the logarithm, and a pixel
  whose channels are all 0 is black;
- an image without a pixel of positive luminance gives a black output.

**Limits.** Work is bounded for every parameter the setters accept. A reduction factor beyond the
image's size acts as its size (the base is filtered on one sample). A sigmaSpace far beyond the
image's size costs nothing more with the default reduction (the factor grows with it, up to the
image's size); at full resolution (reductionFactor 1) it is clipped as by trilateralFilter, which
refuses a call beyond its ceiling of tap evaluations with a cv::Exception naming sigmaSpace, and
TONEMAP_BASE_BILATERAL clips cv::bilateralFilter's window to the image's diagonal and refuses a
window that, at every pixel, exceeds 2^38 tap evaluations in the same way. The other
parameters do not change the cost.
*/
class CV_EXPORTS_W TonemapTrilateral : public Tonemap
{
public:
    /** @brief Target contrast of the compressed base, as the natural logarithm of the ratio of its
    99th to its 1st percentile (the unit of cv::xphoto::TonemapDurand's contrast); > 0. The default
    4 is about 55:1. */
    CV_WRAP virtual float getContrast() const = 0;
    /** @copybrief getContrast @see getContrast */
    CV_WRAP virtual void setContrast(float contrast) = 0;

    /** @brief Saturation: the exponent of the colour ratios C/Y (1 keeps the input's ratios,
    0 gives grey); >= 0. The default 0.7 offsets the look of exaggerated colour that compressing
    luminance while keeping the ratios gives. */
    CV_WRAP virtual float getSaturation() const = 0;
    /** @copybrief getSaturation @see getSaturation */
    CV_WRAP virtual void setSaturation(float saturation) = 0;

    /** @brief \f$\sigma_{c\theta}\f$ of the base filter in pixels of the input; 0 (default) adapts it
    to the image: 2% of its larger side, at least 1 pixel (@cite Durand2002 's choice). */
    CV_WRAP virtual float getSigmaSpace() const = 0;
    /** @copybrief getSigmaSpace @see getSigmaSpace */
    CV_WRAP virtual void setSigmaSpace(float sigmaSpace) = 0;

    /** @brief \f$\beta\f$ of @cite Choudhury2003 Eq. 11, in (0, 1]: the gradient range
    \f$\sigma_{s\theta}\f$ and the region threshold \f$R\f$ of the trilateral base are at least
    \f$\beta\f$ times the spread of the averaged gradient magnitude (see TonemapTrilateral). */
    CV_WRAP virtual float getBeta() const = 0;
    /** @copybrief getBeta @see getBeta */
    CV_WRAP virtual void setBeta(float beta) = 0;

    /** @brief \f$\sigma_s\f$, the range of the base filter in decades of luminance (log10 units);
    > 0. Contrast steps larger than this go to the base. For TONEMAP_BASE_BILATERAL it is
    cv::bilateralFilter's sigmaColor. */
    CV_WRAP virtual float getSigmaRange() const = 0;
    /** @copybrief getSigmaRange @see getSigmaRange */
    CV_WRAP virtual void setSigmaRange(float sigmaRange) = 0;

    /** @brief Reduction factor of the trilateral base: the base is filtered on an image reduced by
    this integer factor and brought back through its tilted planes (see TonemapTrilateral); 1
    filters at full resolution (slow for large sigmas: the cost grows with
    \f$\sigma_{c\theta}^2\f$ per pixel); 0 (default) chooses
    \f$\mathrm{round}(\sigma_{c\theta}/3)\f$; >= 0. Ignored by TONEMAP_BASE_BILATERAL. */
    CV_WRAP virtual int getReductionFactor() const = 0;
    /** @copybrief getReductionFactor @see getReductionFactor */
    CV_WRAP virtual void setReductionFactor(int factor) = 0;

    /** @brief The reduction factor used by the last call of process() (1: full resolution); 0
    before the first call, for TONEMAP_BASE_BILATERAL and for an image without a lit pixel. */
    CV_WRAP virtual int getUsedReductionFactor() const = 0;

    /** @brief One of TonemapBaseFilter. */
    CV_WRAP virtual int getBaseFilter() const = 0;
    /** @copybrief getBaseFilter @see getBaseFilter */
    CV_WRAP virtual void setBaseFilter(int baseFilter) = 0;

    /** @brief The base layer B of the last call of process(): CV_32FC1 of the image's size, in
    log10 units of the input's luminance (so a constant factor on the input shifts it by its
    log10). Empty before the first call. */
    CV_WRAP virtual void getBaseLayer(OutputArray base) const = 0;

    /** @brief \f$\sigma_{c\theta}\f$ in pixels used by the last call (the adapted value when
    sigmaSpace is 0); 0 before the first call. */
    CV_WRAP virtual float getUsedSigmaSpace() const = 0;

    /** @brief Wall-clock time of each stage of the last call of process(), in milliseconds, with
    the stages' names (luminance, base filter, upsampling when the base was reduced, compression
    with colour and gamma). */
    CV_WRAP virtual void getStageTimes(CV_OUT std::vector<String>& names,
                                       CV_OUT std::vector<double>& milliseconds) const = 0;

    /** @brief A tone mapper with the default parameters of createTonemapTrilateral; what
    `cv::Algorithm::load<cv::trilateral::TonemapTrilateral>(filename)` creates before reading. */
    static Ptr<TonemapTrilateral> create();
};

/** @brief Creates a TonemapTrilateral.

@param gamma gamma of the output, > 0; the default 2.2 suits most displays (see cv::createTonemap).
@param contrast target contrast of the base, natural log of a ratio (see TonemapTrilateral::getContrast), > 0.
@param saturation exponent of the colour ratios, >= 0.
@param sigmaSpace \f$\sigma_{c\theta}\f$ in pixels, >= 0; 0 adapts it to the image.
@param beta \f$\beta\f$ of Eq. 11, in (0, 1].
*/
CV_EXPORTS_W Ptr<TonemapTrilateral> createTonemapTrilateral(float gamma = 2.2f, float contrast = 4.0f,
                                                            float saturation = 0.7f, float sigmaSpace = 0.0f,
                                                            float beta = 0.15f);

//! @}

}} // namespace cv::trilateral

#endif
