// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The fast mode keeps what the exact filter guarantees (ramps, constants, sharp steps, missing
// samples) and stays close to the exact result where it approximates it.

#include "test_precomp.hpp"
#include "test_signal_common.hpp"

#include <iostream>

namespace opencv_test { namespace {

const int kNoiseAware = TRILATERAL_TUNING_NOISE_AWARE;

void fastFilter(const Mat& src, Mat& dst, double sigma)
{
    trilateralFilter(src, dst, sigma, 0.15, kNoiseAware, true);
}

//! Tilted planes with steps between them (values in [0, 1]) and a noisy copy.
void planarScene(Size size, double noise, Mat& clean, Mat& noisy)
{
    clean.create(size, CV_32F);
    for (int y = 0; y < size.height; y++)
        for (int x = 0; x < size.width; x++)
        {
            const float u = (x + 0.5f) / size.width, v = (y + 0.5f) / size.height;
            const int piece = (int)std::floor((u + 1.5f * v) * 2.0f);
            clean.at<float>(y, x) = 0.2f + 0.25f * (piece % 3) + (piece % 2 ? 0.3f * u : -0.2f * v);
        }
    Mat n(size, CV_32F);
    RNG rng(77);
    rng.fill(n, RNG::NORMAL, 0, noise);
    noisy = clean + n;
}

TEST(Trilateral_Fast, ramp_is_a_fixed_point)
{
    struct Case { std::vector<int> sizes; std::vector<double> slope; };
    const std::vector<Case> cases = {
        {{1, 400}, {0, 0.37}},
        {{70, 90}, {0.013, -0.41}},
        {{16, 18, 20}, {0.2, -0.05, 0.7}}
    };
    for (const Case& c : cases)
        for (int depth : {CV_32F, CV_64F})
            for (double sigma : {3.0, 8.0})
            {
                SCOPED_TRACE(cv::format("dims %d depth %d sigma %g", (int)c.sizes.size(), depth, sigma));
                const Mat src = linearSignal(c.sizes, depth, c.slope, 5.0);
                Mat dst;
                fastFilter(src, dst, sigma);
                double range = 0;
                for (size_t a = 0; a < c.sizes.size(); a++)
                    range += std::abs(c.slope[a]) * (c.sizes[a] - 1);
                EXPECT_LE(maxAbsDiff(src, dst), (depth == CV_32F ? 2e-5 : 1e-11) * (range + 5.0));
            }
    const Mat ints = linearSignal({50, 60}, CV_16U, {2, 1}, 10);
    Mat out;
    fastFilter(ints, out, 5.0);
    EXPECT_EQ(maxAbsDiff(ints, out), 0.0);
}

TEST(Trilateral_Fast, step_edge_stays_sharp)
{
    Mat img(48, 80, CV_8UC1, Scalar(40));
    img.colRange(37, 80).setTo(200);
    Mat out;
    fastFilter(img, out, 6.0);
    for (int y = 0; y < img.rows; y++)
    {
        int width = 0;
        for (int x = 0; x < img.cols; x++)
        {
            const int v = out.at<uchar>(y, x);
            width += v > 40 + 16 && v < 200 - 16;
        }
        ASSERT_LE(width, 1) << "row " << y;
    }
}

TEST(Trilateral_Fast, close_to_the_exact_filter)
{
    // Noisy tilted planes with steps: the fast result stays close to the exact one and removes
    // the noise nearly as well. Where the noise is large against the steps (0.03 against 0.25:
    // the noise floors keep the regions across the steps) the two differ more (doc/fast_mode.md;
    // the figures are printed).
    // At noise 0.03 and sigma 12 the regions stop at the steps' noise floors and the exact filter
    // itself removes only a quarter of the noise.
    struct Case { double noise, sigma, psnr, worse, denoised; };
    for (const Case& c : {Case{0.01, 3.0, 45, 1.2, 0.75}, Case{0.01, 6.0, 45, 1.25, 0.75},
                          Case{0.01, 12.0, 45, 1.25, 0.75}, Case{0.03, 3.0, 40, 1.1, 0.75},
                          Case{0.03, 6.0, 38, 1.15, 0.75}, Case{0.03, 12.0, 33, 1.3, 0.95}})
    {
        SCOPED_TRACE(cv::format("noise %g sigma %g", c.noise, c.sigma));
        Mat clean, noisy;
        planarScene(Size(240, 180), c.noise, clean, noisy);
        Mat exact, fast;
        trilateralFilter(noisy, exact, c.sigma);
        fastFilter(noisy, fast, c.sigma);
        double mn, mx;
        minMaxLoc(exact, &mn, &mx);
        const double psnr = 20 * std::log10((mx - mn) / rmse(fast, exact));
        std::cout << cv::format("noise %.2f sigma %4.1f: PSNR fast vs exact %.1f dB, RMSE to clean: fast %.4f, "
                                "exact %.4f, input %.4f\n", c.noise, c.sigma, psnr, rmse(fast, clean),
                                rmse(exact, clean), rmse(noisy, clean));
        EXPECT_GE(psnr, c.psnr);
        EXPECT_LT(rmse(fast, clean), c.worse * rmse(exact, clean));
        EXPECT_LT(rmse(fast, clean), c.denoised * rmse(noisy, clean));
    }
}

TEST(Trilateral_Fast, equals_the_exact_filter_within_the_dense_rings)
{
    // A window of radius 1 lies in the rings the fast mode keeps one offset per cell: the same
    // taps; only the order of the operations of the gradient's range term differs.
    Mat clean, noisy;
    planarScene(Size(60, 50), 0.02, clean, noisy);
    Mat exact, fast;
    trilateralFilter(noisy, exact, 0.3);
    fastFilter(noisy, fast, 0.3);
    EXPECT_LE(maxAbsDiff(exact, fast), 1e-5);
}

TEST(Trilateral_Fast, colour_and_missing_samples)
{
    Mat clean, noisy;
    planarScene(Size(90, 70), 0.02, clean, noisy);
    Mat colour;
    merge(std::vector<Mat>{noisy, noisy * 0.5 + 0.2, noisy * 0.8}, colour);
    colour.at<Vec3f>(20, 30)[2] = std::numeric_limits<float>::quiet_NaN();
    Mat exact, fast;
    trilateralFilter(colour, exact, 4.0);
    fastFilter(colour, fast, 4.0);
    EXPECT_TRUE(cvIsNaN(fast.at<Vec3f>(20, 30)[2]));
    EXPECT_EQ(fast.at<Vec3f>(20, 30)[0], colour.at<Vec3f>(20, 30)[0]);
    exact.at<Vec3f>(20, 30) = fast.at<Vec3f>(20, 30) = Vec3f(0, 0, 0);
    double mn, mx;
    minMaxLoc(exact.reshape(1), &mn, &mx);
    EXPECT_GE(20 * std::log10((mx - mn) / rmse(fast, exact)), 40.0);
    // The algorithm takes the same path as the free function.
    Ptr<TrilateralFilter> f = createTrilateralFilter(4.0);
    EXPECT_FALSE(f->getFast());
    f->setFast(true);
    Mat viaAlgorithm;
    f->filter(colour, viaAlgorithm);
    viaAlgorithm.at<Vec3f>(20, 30) = Vec3f(0, 0, 0);
    EXPECT_EQ(maxAbsDiff(viaAlgorithm, fast), 0.0);
}

}} // namespace
