// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_STAGES_IMPL_HPP
#define OPENCV_TRILATERAL_STAGES_IMPL_HPP

#include "common.hpp"
#include "signal.hpp"
#include "tiling.hpp"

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

/** Lowers mn and raises mx to the min and max of G_avg (Eq. 11, ball of `radius`) over the samples
of `core` (coordinates of L, the layout of the gradient field). The prefix sums along every line
start from carryIn (one value per line; nullptr: 0); carryOut, when given, receives them at
x = carryAt, for the next box along the innermost axis. */
template<typename WT>
void gradientAverageRange(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid,
                          double radius, const Box& core, const PrefixCarry* carryIn, int carryAt,
                          PrefixCarry* carryOut, double& mn, double& mx);

/** Where estimateNoise looks: the second-difference stencil and the sub-grid of samples, fixed by
the whole signal's Layout, so that boxes of it contribute exactly the samples of the whole. */
struct NoisePlan
{
    std::vector<int> axes;                    //!< axes of size >= 3
    std::vector<std::vector<int> > offsets;   //!< stencil taps, one offset per axis
    std::vector<double> weights;
    int sx = 1;                               //!< stride along the innermost axis
    size_t sl = 1;                            //!< stride between sampled lines
    bool innerUsed = false;                   //!< whether the innermost axis is in axes

    static NoisePlan of(const Layout& L, int channels);
};

/** Appends the absolute stencil responses at the plan's samples that lie in `core` (global
coordinates of G, the whole signal's Layout); src and valid cover `box`, whose Layout is L. */
template<typename WT>
void noiseSamples(const NoisePlan& plan, const Layout& G, const Layout& L, const Box& box, const Box& core,
                  const Field<WT>& src, const Field<WT>& valid, std::vector<float>& values);

//! The noise estimate from all the samples of a plan (reorders values).
double noiseFromSamples(const NoisePlan& plan, std::vector<float>& values);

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
template<typename WT> struct Window;
/** filterDetailField over the taps of `window`: the exact filter's, or the fast mode's cells. */
template<typename WT>
void filterDetailOverWindow(const Layout& L, const Field<WT>& src, const Field<WT>& gtheta, const Field<WT>& radius,
                            const Field<WT>& valid, const Window<WT>& window, double sigmaRange, Field<WT>& out);

// parameters.cpp
/** §3.3 and the noise floors from the measured statistics; see TrilateralParams. */
TrilateralParams deriveParamsFromStats(int dims, double sigmaSpace, double beta, int tuning,
                                       double gradientSpread, double noiseSigma, int windowRadius,
                                       const TrilateralParams& overrides);
void checkSigmaSpace(double sigmaSpace);
void checkBeta(double beta);
void checkTuning(int tuning);
void checkTileSize(int tileSize);
// trilateral_filter.cpp
//! The filter's cost ceiling (trilateral_filter.hpp, "Limits"): a cv::Exception naming
//! sigmaSpace when the window's bounding box of taps at every sample exceeds 2^38 evaluations.
void checkWork(const Layout& L, int windowRadius, double sigmaSpace);

}}} // namespace cv::trilateral::impl

#endif
