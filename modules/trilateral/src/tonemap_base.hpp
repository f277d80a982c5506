// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_TONEMAP_BASE_HPP
#define OPENCV_TRILATERAL_TONEMAP_BASE_HPP

#include "opencv2/core.hpp"

// The steps of the trilateral base of TonemapTrilateral (see its doxygen), each a unit.

namespace cv {
namespace trilateral {
namespace impl {

//! sigma_c_theta of the reduced-resolution trilateral filter, in reduced samples.
constexpr double kReducedSigma = 3.0;
//! sigma_s_theta = R >= kGradientRangeFactor * sigma_s / sigma_c_theta (sigma_c_theta in samples).
constexpr double kGradientRangeFactor = 0.3;
//! sigma_s_theta >= kTextureGradientFactor * (median gradient norm of the reduced samples), and R >= that median.
constexpr double kTextureGradientFactor = 3.0;
//! The range Gaussian of the upsampling, in units of sigma_s.
constexpr double kUpsampleRangeFactor = 0.35;
//! The bilateral base's cost ceiling, as the trilateral filter's: 2^38 tap evaluations.
constexpr double kMaxBilateralTaps = 274877906944.0;
//! A cell whose plane misses the base of a 4-neighbour by more than this, in units of sigma_s, is at
//! a bend of the illumination (bendCells).
constexpr double kBendThreshold = 0.4;
//! Near a bend: the noise floor of the half-box residuals (RMS per pixel), in units of sigma_s.
constexpr double kUpsampleBoxNoise = 0.01;
//! Near a bend: the half-box test lowers a minority level's weight by at most exp(-kMinorityBoxCap).
constexpr double kMinorityBoxCap = 2.0;
//! bendCells: the bits of a cell whose plane misses a neighbour along x, along y by more than the
//! threshold, and by more than kEdgeBendFactor times it (an edge, not texture the reduction left).
constexpr uchar kBendAlongX = 1, kBendAlongY = 2, kEdgeAlongX = 4, kEdgeAlongY = 8, kCorner = kEdgeAlongX | kEdgeAlongY;
//! A bend whose miss exceeds this many times the bend threshold is an edge (bendCells).
constexpr double kEdgeBendFactor = 3.0;
//! Away from bends: the Gaussian of a plane's distance from the smooth reference (upsampleTiltedPlanes),
//! in units of the upsampling's range Gaussian.
constexpr double kUpsampleReferenceFactor = 0.25;
//! ... which lowers a plane's weight by at most exp(-kUpsampleReferenceCap).
constexpr double kUpsampleReferenceCap = 2.0;

//! A cell's sample comes from one half of its tent where that half's line fits the tent's profile
//! (along an axis) this many times better than the whole tent's line (reduceRobust).
constexpr double kBendSampleRatio = 100.0;
//! ... plus this floor, in units of sigma_s (squared: a mean squared residual).
constexpr double kBendSampleFloor = 0.0025;

//! correctBendBase: the stencil of the samples' one-sided test, in units of sigma_c_theta (in samples),
//! on each side of the cell.
constexpr double kBendBaseReach = 2.0;
//! correctBendBase: a cell's base is continued from one side only where that brings it closer to the
//! samples' one-sided value by more than this, in units of sigma_s.
constexpr double kBendBaseGain = 0.005;
//! correctBendBase: a stencil whose neighbouring samples differ by more than this, in units of
//! sigma_s, holds an edge (their range weight in the reduced filter is below 1.2%), not a bend the
//! filter rounds; it is left alone.
constexpr double kBendBaseEdge = 3.0;

//! A minority's level is the tent-weighted mean of the pixels under the cell's tent within this
//! many sigma_s of the minority's robust mean over the cell (reduceRobust).
constexpr double kMinorityLevelRadius = 0.65;

//! Milliseconds since the tick count t0 (stage times of TonemapTrilateral).
double msSince(int64 t0);

//! The reduction factor for a sigma_c_theta in pixels: round(sigma / kReducedSigma), at least 1.
int reductionFactorFor(double sigmaSpace);

//! A log-luminance image reduced by square cells (see reduceRobust).
struct ReducedLuminance
{
    Mat mean;       //!< CV_32FC1: one sample per cell
    Mat minority;   //!< CV_32FC4: mean and share of the cell above, mean and share below
    Mat slope;      //!< CV_32FC2: least-squares slope (d/dx, d/dy) of the cell's inliers, per pixel
};

/** Reduces log luminance by square cells of `factor` pixels (smaller at the right and bottom
borders). The inliers of a cell are its values within `range` of the cell's median. Each sample is
the mean of the inliers of the cell and its neighbours under a tent (linear B-spline) of half-width
`factor` around the cell's centre: a plain average would put a sample of intermediate value on
every edge, and a plain cell mean aliases texture finer than the cells into a beat of the base.

Where the tent straddles a bend of the illumination its mean mixes the two sides (a cell at the
foot of a steep ramp lies up to a third of the ramp's rise per cell above the floor), and the
reduced filter spreads that error to the neighbours. So the inliers under the tent are also
collapsed to a profile along each axis (the other axis's texture averages out) and a line fitted
to the whole profile and to each half of it, the centre included; where a half's line fits far
better (kBendSampleRatio), its value at the centre is the sample, provided it is closer than the
tent mean to the line through the tent means of the next two cells on that side (texture that a
half-profile happens to follow is smoothed out of them; a plateau or ramp beyond the bend is
continued by them). This is an ENO choice (essentially non-oscillatory: the stencil that does not
cross the bend) for the samples only; the filter itself is unchanged.

The values more than `range` above and below the median are the cell's minorities: for each, its
share of the cell (0 where there are none) and its level (0 where there are none). The level starts
as the mean of the minority's values within `range` of its own median; since the minority is cut
from the cell's pixels by value, beside a ramp narrower than a cell it may hold a single phase of
the texture, or a ramp pixel next to the plateau's. The level is then the mean, under the sample's
tent, of all the pixels within kMinorityLevelRadius * `range` of that first mean: the level of the
side the minority stands for, its texture averaged out as in the sample. */
void reduceRobust(const Mat& src, int factor, double range, ReducedLuminance& dst);

/** The trilateral filter of a CV_32FC1 signal through the filter's stages, so that the gradient
and its spread are computed once: sigma_c_theta = `sigma` (in samples), sigma_s = `sigmaRange`,
sigma_s_theta = R = max(beta (max G_avg - min G_avg), kGradientRangeFactor sigmaRange / sigma), and
sigma_s_theta >= kTextureGradientFactor g, R >= g with g the median norm of the samples' gradient
(texture that the reduction left in the samples must not split the regions).
`gtheta` receives the smoothed gradient, interleaved as TrilateralFilter::getSmoothedGradient gives
it (empty for a single sample). */
void reducedTrilateral(const Mat& lowLum, double sigma, double beta, double sigmaRange, Mat& base, Mat& gtheta);

/** The reduced-resolution base at bends of the illumination. The filter's regions are centred on
the sample (the min-max test of Eq. 10 gives a radius), and over a centred window the tilts of the
planes cancel, so where the smoothed gradient does not separate the two sides of a bend (a change
of slope below sigma_s_theta, as at the ends of a gentle ramp) the base rounds the bend over the
cells within the regions' reach: with regions of one cell, by a third of the samples' second
difference at the bend. Per axis, each cell's samples within `reach` cells on either side (each
the 1-2-1 mean of its line and the two next to it, which damps texture of the other axis that the
reduction aliased into the samples) are tested as in reduceRobust (oneSidedValue: the line of one
half, the cell included, fits kBendSampleRatio times better than the line of the whole, residuals
per degree of freedom plus `floor`), unless neighbouring ones differ by more than `edge` (a step,
which the filter's range weights cut). Where one side is straight, the cell's base becomes the
least-squares line of the base over the far half of that side (from reach / 2 to reach cells away),
continued to the cell, provided that brings it closer to the samples' line at the cell by more than
`gain`. The samples' line is first shifted by the samples' difference from the base at the far end
(the texture the filter removed). Cells are taken from the straight side towards the bend, so each
continues from cells already corrected; the x-axis first, then the y-axis on the result. Away from
bends no side is straight, or the continuation is the base's own value: the base is unchanged.
`base` and `samples` are CV_32FC1 of one size. */
Mat correctBendBase(const Mat& base, const Mat& samples, int reach, double floor, double gain, double edge);
//! correctBendBase with the tone mapper's constants, for sigma_c_theta `sigma` (in samples) and sigma_s `sigmaRange`.
Mat correctBendBase(const Mat& base, const Mat& samples, double sigma, double sigmaRange);

/** The tilt of every reduced-resolution plane, per axis, in log units per reduced sample: of the
backward and forward differences of the filtered base, G_theta and 0, the one closest to the
least-squares slope of the cell's own inlier pixels (`cellSlope`, per pixel). Next to a kink the
cell's pixels tell which side it is on, and a step's forward difference, which no pixel of either
side follows, is never taken. */
Mat planeSlopes(const Mat& lowBase, const Mat& gtheta, const Mat& cellSlope, int factor);

/** The cells at a bend of the illumination: those whose tilted plane misses the base of one of its
four neighbours by more than `threshold`. On a ramp or a plateau every plane predicts its
neighbours; texture left in the base changes them far less than sigma_s. CV_8UC1: kBendAlongX where
the plane misses a neighbour along x, plus kBendAlongY where it misses one along y, plus kEdgeAlongX
and kEdgeAlongY where it misses it by more than kEdgeBendFactor `threshold`; 0 elsewhere. */
Mat bendCells(const Mat& lowBase, const Mat& lowSlopes, double threshold);

/** Brings a reduced-resolution trilateral result back to the size of `guide`: every reduced
sample's plane is evaluated at the pixel, weighted by a cubic B-spline of the distance and a range
Gaussian (standard deviation `range`) of guide - plane; the pixel's own value takes part with
`selfWeight` (the spatial weights of the planes sum to 1). A cell's plane stands for the share of
its pixels within sigmaRange of the cell's median; its minorities take part as flat samples with
their own shares, so that a structure narrower than a cell, or the narrow side of an edge crossing
it, has samples of its own level. At the pixels that have a bend cell among their taps, each
candidate is also weighed by how well it fits the pixels of the best of the pixel's four half-boxes
(left, right, up, down; one cell deep), against the best-fitting candidate: beside a bend the plane
of the cell across it passes close to the pixel but fits neither side's pixels. At the pixels that
have edges along both axes among their taps (bendCells' kCorner), the pixel's quadrant (of the four
squares one cell deep with the pixel at a corner, the one whose pixels vary least) is tried too, and
where some candidate fits it better than any fits a half-box, it replaces the half-boxes: at the tip
of a corner every half-box reaches into one of the two edges. At the pixels with no bend cell
among their taps each plane is also weighed by a Gaussian (`referenceRange`, relative to the pixel's nearest plane,
the factor at least exp(-kUpsampleReferenceCap)) of its distance from a smooth reference, the cubic
B-spline approximation of the samples' values at the pixel: exact on ramps and plateaus, it tells
beside a gentle bend (below the bend test's threshold) the plane of a cell across the bend, which
lies within the texture of the pixel's value there, from the planes of the pixel's own side.

@param lowBase CV_32FC1 reduced-resolution base, one sample per cell of factor x factor pixels.
@param lowSlopes CV_32FC2 tilt (d/dx, d/dy) per reduced sample, in log units per reduced sample.
@param lowMinority CV_32FC4 per cell (ReducedLuminance::minority).
@param bends CV_8UC1 per cell (bendCells).
@param guide CV_32FC1 full-resolution log luminance.
@param factor reduction factor (cell size in pixels).
@param base CV_32FC1 output of the guide's size.
@param range standard deviation of the range Gaussian.
@param selfWeight weight of the pixel's own value.
@param boxNoise noise floor (RMS per pixel) of the half-box residuals.
@param referenceRange standard deviation of the Gaussian of a plane's distance from the reference.
*/
void upsampleTiltedPlanes(const Mat& lowBase, const Mat& lowSlopes, const Mat& lowMinority, const Mat& bends,
                          const Mat& guide, int factor, Mat& base, double range, double selfWeight, double boxNoise,
                          double referenceRange);

/** Trilateral base of a CV_32FC1 log-luminance image (see TonemapTrilateral): reduceRobust,
reducedTrilateral, planeSlopes, bendCells, upsampleTiltedPlanes. `reduction` is the reduction factor, 0 for
reductionFactorFor(sigmaSpace); with 1 the filter runs at full resolution, without upsampling.
Returns the factor used; `reducedMs` and `upsampleMs` receive the time of the two parts. */
int trilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double beta, double sigmaRange, int reduction,
                    double& reducedMs, double& upsampleMs);

/** Durand-Dorsey base: cv::bilateralFilter of the log luminance at full resolution, its window
clipped to the image's diagonal; a cv::Exception naming sigmaSpace above kMaxBilateralTaps. */
void bilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double sigmaRange);

}}} // namespace cv::trilateral::impl

#endif
