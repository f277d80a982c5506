// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// TonemapTrilateral beside the Durand-Dorsey baseline (the same pipeline with cv::bilateralFilter
// as the base filter) and OpenCV's TonemapReinhard, on the same 1 MP CV_32FC3 HDR scene: quote the
// ratios of the medians, which come from the same process on the same machine.

#include "perf_precomp.hpp"

namespace opencv_test { namespace {

enum TonemapMethod { TONEMAP_TRILATERAL, TONEMAP_BILATERAL_BASELINE, TONEMAP_OPENCV_REINHARD };
CV_ENUM(TonemapMethods, TONEMAP_TRILATERAL, TONEMAP_BILATERAL_BASELINE, TONEMAP_OPENCV_REINHARD)

/** A linear BGR scene of 5 decades: a lamp-like disc of falling-off light, a window (a step of
2 decades), a ramp of shading across the rest, all times a textured reflectance. */
Mat hdrScene(Size size)
{
    Mat texture(size, CV_32FC1);
    RNG rng(0x70e3a9);
    rng.fill(texture, RNG::NORMAL, 0.0, 1.0);
    GaussianBlur(texture, texture, Size(), 1.5);
    texture *= 0.3;
    Mat logLum(size, CV_32FC1);
    for (int y = 0; y < size.height; y++)
        for (int x = 0; x < size.width; x++)
        {
            const float u = (x + 0.5f) / size.width, v = (y + 0.5f) / size.height;
            float l = -2.f + 1.5f * u + 0.5f * v;                      // shading ramp
            if (u > 0.6f && u < 0.9f && v > 0.1f && v < 0.5f)
                l += 2.f;                                              // window
            const float du = u - 0.25f, dv = v - 0.3f, r2 = du * du + dv * dv;
            l += 2.5f * std::exp(-r2 / 0.005f);                        // lamp
            logLum.at<float>(y, x) = l + texture.at<float>(y, x);
        }
    Mat lum;
    exp(logLum * std::log(10.0), lum);
    Mat bgr;
    merge(std::vector<Mat>{ lum * 0.9, lum, lum * 1.2 }, bgr);
    return bgr;
}

Ptr<Tonemap> createMethod(int method)
{
    if (method == TONEMAP_OPENCV_REINHARD)
        return createTonemapReinhard(2.2f);
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    if (method == TONEMAP_BILATERAL_BASELINE)
        t->setBaseFilter(TONEMAP_BASE_BILATERAL);   // sigmaSpace 2% of the size, sigmaRange 0.4
    return t;
}

typedef TestBaseWithParam<TonemapMethods> Tonemap1MP;

PERF_TEST_P(Tonemap1MP, process, TonemapMethods::all())
{
    const int method = GetParam();
    const Mat hdr = hdrScene(Size(1024, 1024));
    Ptr<Tonemap> t = createMethod(method);
    Mat ldr(hdr.size(), CV_32FC3);   // the perf framework wants its outputs allocated

    declare.in(hdr).out(ldr).time(method == TONEMAP_BILATERAL_BASELINE ? 60 : 20);

    TEST_CYCLE() t->process(hdr, ldr);

    // What a tone mapper must deliver: CV_32FC3 in [0, 1], and the lamp no longer 300 times
    // brighter than the shade beside it.
    ASSERT_EQ(ldr.type(), CV_32FC3);
    double mn, mx;
    minMaxLoc(ldr.reshape(1), &mn, &mx);
    EXPECT_GE(mn, 0.0);
    EXPECT_LE(mx, 1.0);
    const double lamp = mean(ldr(Rect(244, 295, 24, 24)))[1];
    const double shade = mean(ldr(Rect(40, 900, 24, 24)))[1];
    EXPECT_GT(shade, 0.02);
    EXPECT_LT(std::pow(lamp / shade, 2.2), 100.0);
    SANITY_CHECK_NOTHING();
}

}} // namespace
