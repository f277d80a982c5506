// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Absurd but valid parameter values cost no more than the signal can hold, or are refused
// (trilateral_filter.hpp, "Limits"). Each test would hang or crash without its limit; none
// times anything: they check that the result is the one the limit promises. The transcription
// of the paper checks the same values end to end (test_paper_oracle.cpp).

#include "test_precomp.hpp"

namespace opencv_test { namespace {

//! A noisy piecewise-linear image: regions of several sizes, no two samples on one plane.
Mat testSignal(int depth, Size size = Size(32, 32))
{
    Mat img(size, CV_64F);
    RNG rng(17);
    for (int y = 0; y < img.rows; y++)
        for (int x = 0; x < img.cols; x++)
            img.at<double>(y, x) = 0.08 * std::abs(x - 12) - 0.05 * y + (x + y > 40 ? 1.0 : 0.0)
                                   + rng.gaussian(0.02);
    Mat out;
    img.convertTo(out, depth, depth == CV_8U ? 60 : 1, depth == CV_8U ? 60 : 0);
    return out;
}

bool identical(const Mat& a, const Mat& b)
{
    return a.type() == b.type() && a.size == b.size && cv::norm(a, b, NORM_INF) == 0;
}

Mat filtered(const Mat& src, double sigma, double beta = 0.15, int tuning = TRILATERAL_TUNING_NOISE_AWARE)
{
    Mat dst;
    trilateralFilter(src, dst, sigma, beta, tuning);
    return dst;
}

TEST(Trilateral_Limits, huge_sigma_space_is_clipped_to_the_signal)
{
    // The window radius stops at the diagonal; the Gaussian, flat at this scale, keeps its sigma:
    // from sigma 1e6 on its exponents are below 1e-9, so the result is that of sigma 1e6 to
    // rounding (the kernels take one exponential of the sum of the domain and range exponents,
    // and a domain exponent of 1e-9 can still move that sum's last bit).
    const Mat src = testSignal(CV_32F);
    const Mat flat = filtered(src, 1e6);
    for (double sigma : {1e9, 1e300})
    {
        Ptr<TrilateralFilter> f = createTrilateralFilter(sigma);
        Mat dst;
        f->filter(src, dst);
        EXPECT_EQ(f->getUsedParams().windowRadius, (int)std::ceil(std::hypot(31.0, 31.0))) << sigma;
        EXPECT_LE(cv::norm(dst, flat, NORM_INF), 1e-5) << sigma;
    }
    // 1-D and 3-D.
    const Mat row = testSignal(CV_64F).row(5).clone();
    Ptr<TrilateralFilter> f = createTrilateralFilter(1e300);
    Mat dst;
    f->filter(row, dst);
    EXPECT_EQ(f->getUsedParams().windowRadius, 31);
    const int sz[] = {4, 5, 6};
    Mat vol(3, sz, CV_32F);
    randu(vol, 0, 1);
    f->filter(vol, dst);
    EXPECT_EQ(f->getUsedParams().windowRadius, (int)std::ceil(std::sqrt(9.0 + 16.0 + 25.0)));
    EXPECT_LE(cv::norm(dst, filtered(vol, 1e6), NORM_INF), 1e-5);
}

TEST(Trilateral_Limits, too_much_work_is_refused)
{
    // 2000 x 2000 at sigma 1e9: the window covers the image, 6.4e13 tap evaluations per stage.
    Mat big(2000, 2000, CV_8U);
    randu(big, 0, 256);
    Mat dst;
    for (double sigma : {1e9, 1e300, 100.0})
    {
        EXPECT_THROW(trilateralFilter(big, dst, sigma), cv::Exception) << sigma;
        EXPECT_THROW(stages::deriveParams(big, sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE), cv::Exception) << sigma;
    }
    try
    {
        createTrilateralFilter(1e9)->filter(big, dst);
        ADD_FAILURE() << "no exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("sigmaSpace"), std::string::npos) << e.what();
    }
    // The same sigma on a signal that can hold it is fine.
    EXPECT_EQ(filtered(big(Rect(0, 0, 40, 30)), 1e9).size(), Size(40, 30));
}

TEST(Trilateral_Limits, tiny_sigma_space_returns_the_input)
{
    // Window radius 1 and a neighbour weight exp(-1 / (2 sigma^2)) = 0.
    for (int depth : {CV_8U, CV_32F, CV_64F})
        for (double sigma : {1e-9, 1e-300})
        {
            const Mat src = testSignal(depth);
            Ptr<TrilateralFilter> f = createTrilateralFilter(sigma);
            Mat dst;
            f->filter(src, dst);
            EXPECT_EQ(f->getUsedParams().windowRadius, 1);
            EXPECT_TRUE(identical(dst, src)) << depth << " " << sigma;
        }
}

TEST(Trilateral_Limits, tiny_beta)
{
    const Mat src = testSignal(CV_32F);
    for (double beta : {1e-9, 1e-300})
    {
        // The paper's rules: sigma_s_theta = R = sigma_s = beta * spread, far below any difference
        // of this noisy signal: every region collapses and only the centre sample keeps a weight.
        Ptr<TrilateralFilter> f = createTrilateralFilter(3.0, beta, TRILATERAL_TUNING_PAPER);
        Mat dst, radius;
        f->filter(src, dst);
        f->getRegionRadius(radius);
        EXPECT_TRUE(identical(dst, src)) << beta;
        EXPECT_EQ(countNonZero(radius), 0) << beta;
        // The default tuning: the noise floors replace the tiny values, as they replace beta = 1e-6.
        EXPECT_TRUE(identical(filtered(src, 3.0, beta), filtered(src, 3.0, 1e-6))) << beta;
    }
}

TEST(Trilateral_Limits, huge_and_tiny_overrides)
{
    const Mat src = testSignal(CV_32F);
    enum { SIGMA_GRADIENT, REGION_THRESHOLD, SIGMA_RANGE };
    auto run = [&](int which, double v, Mat* radius = nullptr) {
        Ptr<TrilateralFilter> f = createTrilateralFilter(3.0);
        if (which == SIGMA_GRADIENT) f->setSigmaGradient(v);
        if (which == REGION_THRESHOLD) f->setRegionThreshold(v);
        if (which == SIGMA_RANGE) f->setSigmaRange(v);
        Mat dst;
        f->filter(src, dst);
        if (radius)
            f->getRegionRadius(*radius);
        return dst;
    };
    for (int which : {SIGMA_GRADIENT, REGION_THRESHOLD, SIGMA_RANGE})
    {
        SCOPED_TRACE(which);
        // Squares that overflow act as infinite, squares that underflow as 0: 1e9 and 1e300 give
        // the same (single precision) result, 1e-9 and 1e-300 too.
        EXPECT_TRUE(identical(run(which, 1e9), run(which, 1e300)));
        EXPECT_TRUE(identical(run(which, 1e-9), run(which, 1e-300)));
    }
    // And each extreme means what it should: an unbounded R keeps every full window, a zero R
    // none on this noisy signal, a zero sigma_s leaves only the centre sample.
    Mat radius;
    run(REGION_THRESHOLD, 1e300, &radius);
    EXPECT_EQ(countNonZero(radius != 9), 0);   // ceil(3 * 3)
    run(REGION_THRESHOLD, 1e-300, &radius);
    EXPECT_EQ(countNonZero(radius), 0);
    EXPECT_TRUE(identical(run(SIGMA_RANGE, 1e-300), src));
}

TEST(Trilateral_Limits, max_region_level_above_the_top)
{
    const Mat src = testSignal(CV_32F);
    Ptr<TrilateralFilter> f = createTrilateralFilter(3.0);
    Mat derived, dst;
    f->filter(src, derived);
    const int top = f->getUsedParams().maxRegionLevel;
    EXPECT_EQ(top, 4);   // half-width 2^4 - 1 = 15 is the first to reach the window radius 9
    for (int level : {1000000000, INT_MAX})
    {
        f->setMaxRegionLevel(level);
        f->filter(src, dst);
        EXPECT_EQ(f->getUsedParams().maxRegionLevel, top);
        EXPECT_TRUE(identical(dst, derived));
    }
}

TEST(Trilateral_Limits, stage_arguments_are_clipped_to_the_signal)
{
    const Mat src = testSignal(CV_32F, Size(20, 16));
    const int reach = (int)std::ceil(std::hypot(19.0, 15.0));
    Mat grad;
    stages::forwardGradient(src, grad);
    EXPECT_EQ(stages::stackLevelRadius(INT_MAX, 12), 12);
    EXPECT_EQ(stages::stackTopLevel(INT_MAX), 31);

    // A level and window beyond the signal: every square is the whole signal.
    Mat mn, mx;
    stages::minMaxStackLevel(grad, INT_MAX, INT_MAX, mn, mx);
    std::vector<Mat> g, lo, hi;
    split(grad, g);
    split(mn, lo);
    split(mx, hi);
    for (int c = 0; c < 2; c++)
    {
        double gmin, gmax;
        cv::minMaxIdx(g[c], &gmin, &gmax);
        EXPECT_EQ(cv::norm(lo[c] - gmin, NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(hi[c] - gmax, NORM_INF), 0.0);
    }

    // A ball beyond the signal averages the whole signal at every sample: no spread.
    for (double radius : {1e9, 1e300})
        EXPECT_NEAR(stages::gradientSpread(grad, 1, radius), 0.0, 1e-9) << radius;

    // Flat weights over the whole signal: G_theta is the mean gradient everywhere.
    Mat G;
    stages::smoothGradient(grad, G, 1, 1e300, 1e300, INT_MAX);
    const Scalar m = cv::mean(grad);
    std::vector<Mat> gt;
    split(G, gt);
    for (int c = 0; c < 2; c++)
        EXPECT_LE(cv::norm(gt[c] - m[c], NORM_INF), 1e-5) << c;

    // Regions and detail with the window beyond the signal equal those at the signal's reach.
    stages::smoothGradient(grad, G, 1, 3.0, 0.1, 9);
    Mat rHuge, rReach, dHuge, dReach;
    stages::findRegions(G, 0.1, INT_MAX, INT_MAX, rHuge);
    stages::findRegions(G, 0.1, reach, stages::stackTopLevel(reach), rReach);
    EXPECT_TRUE(identical(rHuge, rReach));
    double rmax;
    cv::minMaxIdx(rHuge, nullptr, &rmax);
    EXPECT_LE(rmax, reach);
    stages::filterDetail(src, G, rHuge, dHuge, 1e300, 1e300, INT_MAX);
    stages::filterDetail(src, G, rReach, dReach, 1e300, 1e300, reach);
    EXPECT_TRUE(identical(dHuge, dReach));
}

}} // namespace
