// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// trilateralFilter beside cv::bilateralFilter, with the same spatial sigma and window radius, on
// the same images: the ratio of the two medians is the figure to quote, since both run in the
// same process on the same machine.

#include "perf_precomp.hpp"

namespace opencv_test { namespace {

//! A noise-free piecewise-linear scene and a noisy copy, both of the given type.
struct Scene
{
    Mat clean, noisy;
};

// Tilted planes separated by sharp edges, plus a staircase, under Gaussian noise: the signal
// the trilateral filter is made for. In the planar parts the adaptive regions grow to the full
// window, the filter's costliest case; near the staircase they stay small. Values lie in [0, 1]
// (x255 for CV_8U), so the bilateral range sigma can be set in the same units.
Scene makeScene(Size size, int type)
{
    const int cn = CV_MAT_CN(type), depth = CV_MAT_DEPTH(type);
    Mat clean(size, CV_32FC(cn));
    const float aspect = (float)size.width / size.height;
    for (int y = 0; y < size.height; y++)
    {
        float* row = clean.ptr<float>(y);
        const float v = (y + 0.5f) / size.height;
        for (int x = 0; x < size.width; x++)
        {
            const float u = (x + 0.5f) / size.width;
            const float du = (u - 0.3f) * aspect, dv = v - 0.45f;
            float value = 0.2f + 0.35f * u + 0.15f * v;                // background ramp
            if (du * du + dv * dv < 0.22f * 0.22f)
                value = 0.85f - 0.4f * u + 0.1f * v;                   // disc
            else if (u > 0.62f && u < 0.8f)
                value = 0.25f + 0.5f * v;                              // vertical band
            else if (u > 0.45f && v > 0.78f)
                value = 0.2f + 0.5f * std::floor(u * 24.f) / 24.f;     // staircase
            for (int c = 0; c < cn; c++)
                row[x * cn + c] = value * (1.f - 0.2f * c) + 0.1f * c;
        }
    }
    Mat noise(size, clean.type());
    RNG rng(0x7a1a7e4a1ULL);
    rng.fill(noise, RNG::NORMAL, 0.0, 0.02);
    const double scale = depth == CV_8U ? 255.0 : 1.0;
    Scene s;
    clean.convertTo(s.clean, depth, scale);
    Mat(clean + noise).convertTo(s.noisy, depth, scale);
    return s;
}

//! The honest part of a sanity check without reference data: the result removed most of the noise.
void expectDenoised(const Scene& s, const Mat& dst)
{
    const double before = cv::norm(s.noisy, s.clean, NORM_L2), after = cv::norm(dst, s.clean, NORM_L2);
    EXPECT_LT(after, 0.5 * before) << "L2 distance to the noise-free scene: input " << before << ", output " << after;
}

typedef tuple<Size, MatType, double> Size_Type_Sigma;
//! The trilateral filter, exact or fast, against cv::bilateralFilter on the same scenes.
class TrilateralVsBilateral : public TestBaseWithParam<Size_Type_Sigma>
{
protected:
    void timeTrilateral(bool fast)
    {
        const Size size = get<0>(GetParam());
        const int type = get<1>(GetParam());
        const double sigma = get<2>(GetParam());
        const Scene scene = makeScene(size, type);
        Mat dst(size, type);

        declare.in(scene.noisy).out(dst);

        TEST_CYCLE() cv::trilateral::trilateralFilter(scene.noisy, dst, sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE, fast);

        expectDenoised(scene, dst);
        SANITY_CHECK_NOTHING();
    }
};

// VGA, 720p and 1080p, and XGA (1024x768): the size of the figures in README.md.
#define TRILATERAL_PERF_PARAMS Combine(Values(szVGA, szXGA, sz720p, sz1080p), \
                                       Values(CV_8UC1, CV_32FC1, CV_32FC3), \
                                       Values(2.0, 4.0, 8.0))

PERF_TEST_P(TrilateralVsBilateral, trilateralFilter, TRILATERAL_PERF_PARAMS)
{
    timeTrilateral(false);
}

// The fast mode (TrilateralFilter::setFast) on the same scenes.
PERF_TEST_P(TrilateralVsBilateral, trilateralFilterFast, TRILATERAL_PERF_PARAMS)
{
    timeTrilateral(true);
}

PERF_TEST_P(TrilateralVsBilateral, bilateralFilter, TRILATERAL_PERF_PARAMS)
{
    const Size size = get<0>(GetParam());
    const int type = get<1>(GetParam());
    const double sigma = get<2>(GetParam());
    const Scene scene = makeScene(size, type);
    Mat dst(size, type);
    // The trilateral filter's window: its Gaussians are truncated at windowRadius.
    Ptr<TrilateralFilter> tri = createTrilateralFilter(sigma);
    tri->filter(scene.noisy, dst);
    const int d = 2 * tri->getUsedParams().windowRadius + 1;
    // As in the trilateral_filter sample's --bench: 30 for CV_8U, else a tenth of the range (here 1).
    const double sigmaColor = CV_MAT_DEPTH(type) == CV_8U ? 30.0 : 0.1;

    declare.in(scene.noisy).out(dst);

    TEST_CYCLE() cv::bilateralFilter(scene.noisy, dst, d, sigmaColor, sigma);

    expectDenoised(scene, dst);
    SANITY_CHECK_NOTHING();
}

// Time against sigma for the exact filter, the fast mode and cv::bilateralFilter (same sigma and
// window), on 1024x768: the exact filter and the bilateral filter grow with sigma^2, the fast mode
// with log(sigma) (doc/fast_mode.md).
typedef tuple<int, double> Mode_Sigma;
typedef TestBaseWithParam<Mode_Sigma> TrilateralSigma;

PERF_TEST_P(TrilateralSigma, filter, Combine(Values(0, 1, 2), Values(2.0, 4.0, 8.0, 16.0)))
{
    const int mode = get<0>(GetParam());   // 0: exact, 1: fast, 2: cv::bilateralFilter
    const double sigma = get<1>(GetParam());
    const Scene scene = makeScene(szXGA, CV_32FC1);
    Mat dst(szXGA, CV_32FC1);
    // The trilateral filter's window (as in TrilateralVsBilateral): its Gaussians are truncated at windowRadius.
    Ptr<TrilateralFilter> tri = createTrilateralFilter(sigma);
    tri->filter(scene.noisy, dst);
    const int d = 2 * tri->getUsedParams().windowRadius + 1;

    declare.in(scene.noisy).out(dst);

    TEST_CYCLE()
    {
        if (mode == 2)
            cv::bilateralFilter(scene.noisy, dst, d, 0.1, sigma);
        else
            cv::trilateral::trilateralFilter(scene.noisy, dst, sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE, mode == 1);
    }

    expectDenoised(scene, dst);
    SANITY_CHECK_NOTHING();
}

// Time per pixel against image size, 0.3 to 16 megapixels: flat when the filter neither runs out
// of cache nor pays per-image costs (the figures in doc/fast_mode.md come from trilateral_bench
// scaling, which divides by the pixel count).
typedef tuple<Size, bool> Size_Fast;
typedef TestBaseWithParam<Size_Fast> TrilateralScaling;

PERF_TEST_P(TrilateralScaling, filter,
            Combine(Values(szVGA, szXGA, sz1080p, Size(2560, 1920), Size(4096, 3072), Size(4608, 3456)),
                    Values(false, true)))
{
    const Size size = get<0>(GetParam());
    const bool fast = get<1>(GetParam());
    const Scene scene = makeScene(size, CV_32FC1);
    Mat dst(size, CV_32FC1);

    declare.in(scene.noisy).out(dst).time(60);

    TEST_CYCLE() cv::trilateral::trilateralFilter(scene.noisy, dst, 4.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE, fast);

    expectDenoised(scene, dst);
    SANITY_CHECK_NOTHING();
}

}} // namespace
