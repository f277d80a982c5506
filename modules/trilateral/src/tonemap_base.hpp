// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_TONEMAP_BASE_HPP
#define OPENCV_TRILATERAL_TONEMAP_BASE_HPP

#include "opencv2/core.hpp"

namespace cv {
namespace trilateral {
namespace impl {

//! sigma_c_theta of the reduced-resolution trilateral filter, in reduced samples.
constexpr double kReducedSigma = 3.0;
//! sigma_s_theta = R >= kGradientRangeFactor * sigma_s / sigma_c_theta (sigma_s per reduced sample).
constexpr double kGradientRangeFactor = 3.0;

//! Milliseconds since the tick count t0 (stage times of TonemapTrilateral).
double msSince(int64 t0);

/** Trilateral base of a CV_32FC1 log-luminance image (see TonemapTrilateral). Returns the reduction
factor (1: the filter ran at full resolution, without upsampling); `reducedMs` and `upsampleMs`
receive the time of the two parts. */
int trilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double beta, double sigmaRange,
                    double& reducedMs, double& upsampleMs);

/** Durand-Dorsey base: cv::bilateralFilter of the log luminance at full resolution. */
void bilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double sigmaRange);

/** Brings a reduced-resolution trilateral result back to the size of `guide`: every reduced
sample's plane is evaluated at the pixel, weighted by a cubic B-spline of the distance and a range
Gaussian of guide - plane; the pixel's own value takes part with `selfWeight` (the spatial
weights of the planes sum to 1). A cell's plane stands for the share of its pixels within
sigmaRange of the cell's median; the values above and below take part as flat samples with their
own shares, so that a structure narrower than a cell, or the narrow side of an edge crossing it,
has samples of its own level (without them it takes the far side's plane: a rim one or two pixels
wide along thin branches against the sky).

@param lowBase CV_32FC1 reduced-resolution base, one sample per cell of factor x factor pixels.
@param lowSlopes CV_32FC2 tilt (d/dx, d/dy) per reduced sample, in log units per reduced sample.
@param lowMinority CV_32FC4 per cell: mean and share of the values more than sigmaRange above the
cell's median, mean and share of those more than sigmaRange below it.
@param guide CV_32FC1 full-resolution log luminance.
@param factor reduction factor (cell size in pixels).
@param base CV_32FC1 output of the guide's size.
*/
void upsampleTiltedPlanes(const Mat& lowBase, const Mat& lowSlopes, const Mat& lowMinority, const Mat& guide,
                          int factor, Mat& base, double sigmaRange, double selfWeight);

}}} // namespace cv::trilateral::impl

#endif
