// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// §3.3: every parameter but sigma_c_theta is derived from the signal, plus this module's noise
// floor (TRILATERAL_TUNING_NOISE_AWARE).

#include "precomp.hpp"
#include "stages_impl.hpp"

namespace cv {
namespace trilateral {

TrilateralParams::TrilateralParams()
    : sigmaSpace(0), sigmaGradient(0), regionThreshold(0), sigmaRange(0), windowRadius(0),
      maxRegionLevel(-1), gradientSpread(0), noiseSigma(0)
{
}

namespace impl {

void checkSigmaSpace(double sigmaSpace)
{
    CV_Check(sigmaSpace, isFinite(sigmaSpace) && sigmaSpace > 0, "sigmaSpace must be finite and > 0");
}

void checkBeta(double beta)
{
    CV_Check(beta, isFinite(beta) && beta > 0 && beta <= 1, "beta must be in (0, 1]");
}

void checkTuning(int tuning)
{
    CV_Check(tuning, tuning == TRILATERAL_TUNING_PAPER || tuning == TRILATERAL_TUNING_NOISE_AWARE,
             "tuning must be TRILATERAL_TUNING_PAPER or TRILATERAL_TUNING_NOISE_AWARE");
}

void checkTileSize(int tileSize)
{
    CV_CheckGE(tileSize, 0, "tileSize must be >= 0 (0: no tiling)");
}

TrilateralParams deriveParamsFromStats(int dims, double sigmaSpace, double beta, int tuning,
                                       double gradientSpread, double noiseSigma, int windowRadius,
                                       const TrilateralParams& overrides)
{
    TrilateralParams p;
    p.sigmaSpace = sigmaSpace;
    p.windowRadius = windowRadius;
    p.gradientSpread = gradientSpread;
    const bool noiseAware = tuning == TRILATERAL_TUNING_NOISE_AWARE;
    p.noiseSigma = noiseAware ? noiseSigma : 0.0;

    // Eq. 11 and the ties R = sigma_s = sigma_s_theta; an explicit sigmaGradient replaces the base.
    const double base = overrides.sigmaGradient > 0 ? overrides.sigmaGradient : beta * gradientSpread;

    // Noise floors (zero in paper mode). A forward-difference gradient component carries noise of
    // variance 2 sigma_n^2, so the difference of two gradient vectors has a norm of about
    // nu = 2 sqrt(D) sigma_n. The gradient stage must average such differences rather than reject
    // them (3 nu); the region threshold must not split a region on one of them (nu); the detail of
    // a sample against the plane through another carries about sqrt(2) sigma_n, and
    // sigma_s = 4 sigma_n keeps it inside the range Gaussian. The factors were chosen on noisy
    // piecewise-linear 1-D and 2-D signals (see the accuracy tests); where sigma_n is small against
    // the signal's gradient variation, the floors stay below the paper's values and change nothing.
    const double nu = 2.0 * std::sqrt((double)dims) * p.noiseSigma;
    const double floorGradient = 3.0 * nu;
    const double floorRegion = nu;
    const double floorRange = 4.0 * p.noiseSigma;

    p.sigmaGradient = overrideOrAtLeast(overrides.sigmaGradient, base, floorGradient);
    p.regionThreshold = overrideOrAtLeast(overrides.regionThreshold, base, floorRegion);
    p.sigmaRange = overrideOrAtLeast(overrides.sigmaRange, base, floorRange);
    const int top = stages::stackTopLevel(windowRadius);
    p.maxRegionLevel = overrides.maxRegionLevel >= 0 ? std::min(overrides.maxRegionLevel, top) : top;
    return p;
}

} // namespace impl
}} // namespace cv::trilateral
