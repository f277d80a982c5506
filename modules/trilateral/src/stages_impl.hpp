// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_STAGES_IMPL_HPP
#define OPENCV_TRILATERAL_STAGES_IMPL_HPP

#include "common.hpp"
#include "signal.hpp"

// The stages on planar fields. `valid` is an empty field when every sample is finite.

namespace cv {
namespace trilateral {
namespace impl {

// gradient.cpp
template<typename WT>
void forwardGradientField(const Layout& L, const Field<WT>& src, const Field<WT>& valid, Field<WT>& grad);
template<typename WT>
double gradientSpreadField(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid, double radius);
template<typename WT>
double estimateNoiseField(const Layout& L, const Field<WT>& src, const Field<WT>& valid);

// gradient_smoothing.cpp
template<typename WT>
void smoothGradientField(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid,
                         double sigmaSpace, double sigmaGradient, int windowRadius, Field<WT>& out);

// minmax_stack.cpp
template<typename WT>
void minMaxLevelField(const Layout& L, const Field<WT>& field, const Field<WT>& valid, int level,
                      int windowRadius, Field<WT>& mn, Field<WT>& mx);
template<typename WT>
void findRegionsField(const Layout& L, const Field<WT>& gtheta, const Field<WT>& valid, double threshold,
                      int windowRadius, int maxLevel, Field<WT>& radius);

// detail_filter.cpp
template<typename WT>
void filterDetailField(const Layout& L, const Field<WT>& src, const Field<WT>& gtheta, const Field<WT>& radius,
                       const Field<WT>& valid, double sigmaSpace, double sigmaRange, int windowRadius,
                       Field<WT>& out);

// parameters.cpp
/** §3.3 and the noise floors from the measured statistics; see TrilateralParams. */
TrilateralParams deriveParamsFromStats(int dims, double sigmaSpace, double beta, int tuning,
                                       double gradientSpread, double noiseSigma, int windowRadius,
                                       const TrilateralParams& overrides);
void checkSigmaSpace(double sigmaSpace);
void checkBeta(double beta);
void checkTuning(int tuning);
// trilateral_filter.cpp
//! The filter's cost ceiling (trilateral_filter.hpp, "Limits"): a cv::Exception naming
//! sigmaSpace when the window's bounding box of taps at every sample exceeds 2^38 evaluations.
void checkWork(const Layout& L, int windowRadius, double sigmaSpace);

}}} // namespace cv::trilateral::impl

#endif
