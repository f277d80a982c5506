// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Properties of the trilateral filter that the paper claims or that users rely on.

#include "test_precomp.hpp"
#include "test_signal_common.hpp"

namespace opencv_test { namespace {

// The 1-D test signal of Fig. 5's kind: ramps of slope 0.04, a ridge, a corner, a valley and steps.
Mat piecewiseLinear1D()
{
    const int N = 1200;
    Mat s(1, N, CV_32F);
    for (int i = 0; i < N; i++)
    {
        double v;
        if (i < 200) v = 0.04 * i;                        // ramp up
        else if (i < 400) v = 8 - 0.04 * (i - 200);       // ridge at 200
        else if (i < 550) v = 2.5;                        // step of 2.5 at 400, flat
        else if (i < 700) v = 2.5 - 0.04 * (i - 550);     // corner at 550
        else if (i < 850) v = -3.5 + 0.04 * (i - 700);    // valley at 700
        else if (i < 1000) v = -0.5 + 0.03 * (i - 850);   // step of -3 at 850
        else v = 4.0 - 0.04 * (i - 1000);                 // step of 2.5 at 1000
        s.at<float>(i) = (float)v;
    }
    return s;
}

Mat addNoise(const Mat& clean, double sigma, uint64 seed)
{
    Mat n(clean.size(), clean.type());
    RNG rng(seed);
    rng.fill(n, RNG::NORMAL, 0, sigma);
    return clean + n;
}

double bestBilateralRmse(const Mat& noisy, const Mat& clean, double sigmaSpace, double* bestSigmaColor = nullptr)
{
    double best = DBL_MAX;
    for (double sc : {0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 3.2})
    {
        Mat b;
        bilateralFilter(noisy, b, 2 * (int)std::ceil(3 * sigmaSpace) + 1, sc, sigmaSpace);
        const double e = rmse(b, clean);
        if (e < best)
        {
            best = e;
            if (bestSigmaColor) *bestSigmaColor = sc;
        }
    }
    return best;
}

TEST(Trilateral_Filter, ramp_is_a_fixed_point)
{
    struct Case { std::vector<int> sizes; std::vector<double> slope; };
    const std::vector<Case> cases = {
        {{1, 300}, {0, 0.37}},            // 1xN
        {{257, 1}, {-1.9, 0}},            // Nx1
        {{64, 80}, {0.013, -0.41}},       // any slope
        {{40, 50}, {3.0, 2.0}},           // steep
        {{12, 14, 16}, {0.2, -0.05, 0.7}} // 3-D
    };
    for (const Case& c : cases)
        for (int depth : {CV_32F, CV_64F})
            for (double sigma : {2.0, 4.0})
            {
                SCOPED_TRACE(cv::format("dims %d depth %d sigma %g", (int)c.sizes.size(), depth, sigma));
                const Mat src = linearSignal(c.sizes, depth, c.slope, 5.0);
                Mat dst;
                trilateralFilter(src, dst, sigma);
                double range = 0;
                for (size_t a = 0; a < c.sizes.size(); a++)
                    range += std::abs(c.slope[a]) * (c.sizes[a] - 1);
                EXPECT_LE(maxAbsDiff(src, dst), (depth == CV_32F ? 2e-5 : 1e-11) * (range + 5.0));
            }
}

TEST(Trilateral_Filter, bilateral_filter_bends_a_ramp_the_trilateral_does_not)
{
    const Mat src = linearSignal({64, 80}, CV_32F, {0.013, -0.41}, 50.0);
    Mat tri, bil;
    trilateralFilter(src, tri, 4.0);
    bilateralFilter(src, bil, 25, 10.0, 4.0);
    // The bilateral filter averages a one-sided window at the border: its error there is a good
    // part of the slope times the window radius; the trilateral filter's is rounding.
    EXPECT_GT(maxAbsDiff(src, bil), 0.5);
    EXPECT_LT(maxAbsDiff(src, tri), 1e-3);
}

TEST(Trilateral_Filter, integer_ramp_is_a_fixed_point)
{
    for (int depth : {CV_8U, CV_16U})
    {
        const Mat src = linearSignal({50, 60}, depth, {2, 1}, 10);   // integer slopes are exact
        Mat dst;
        trilateralFilter(src, dst, 3.0);
        EXPECT_EQ(maxAbsDiff(src, dst), 0.0) << "depth " << depth;
    }
}

TEST(Trilateral_Filter, constant_signal_is_unchanged)
{
    for (int depth : {CV_8U, CV_16U, CV_32F, CV_64F})
        for (int cn = 1; cn <= 4; cn++)
        {
            Mat src(23, 31, CV_MAKETYPE(depth, cn), Scalar(7, 100, 3, 250));
            Mat dst;
            trilateralFilter(src, dst, 2.5);
            EXPECT_EQ(maxAbsDiff(src, dst), 0.0) << "depth " << depth << " channels " << cn;
        }
    int sz[] = {6, 7, 8};
    Mat vol(3, sz, CV_32FC2, Scalar(-1.5, 2.25)), out;
    trilateralFilter(vol, out, 1.5);
    EXPECT_EQ(maxAbsDiff(vol, out), 0.0);
}

TEST(Trilateral_Filter, step_edge_stays_sharp)
{
    // A step of height 1 between two flat sides with mild noise, sigma 4 (window radius 12).
    Mat clean(1, 200, CV_32F, Scalar(0));
    clean.colRange(100, 200).setTo(1.0);
    const Mat noisy = addNoise(clean, 0.01, 5);
    Mat tri, bil;
    trilateralFilter(noisy, tri, 4.0);
    // Samples strictly between 10% and 90% of the step: the edge is at most one sample wide.
    int transition = 0;
    for (int i = 0; i < 200; i++)
    {
        const float v = tri.at<float>(i);
        transition += v > 0.1f && v < 0.9f;
    }
    EXPECT_LE(transition, 1);
    // Away from the step both sides are smoothed to their level.
    EXPECT_LT(cv::norm(tri.colRange(0, 98), NORM_INF), 0.02);
    EXPECT_LT(cv::norm(tri.colRange(102, 200) - 1.0, NORM_INF), 0.02);
    // And the noise is reduced on both sides.
    EXPECT_LT(rmse(tri, clean), 0.5 * rmse(noisy, clean));

    // 2-D: a vertical step edge keeps its 10-90% width at one pixel on every row.
    Mat img(40, 60, CV_8UC1, Scalar(40));
    img.colRange(30, 60).setTo(200);
    Mat out;
    trilateralFilter(img, out, 4.0);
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

TEST(Trilateral_Filter, beats_bilateral_on_noisy_piecewise_linear_signal)
{
    // Fig. 5: the trilateral filter approximates ramps, corners and steps where the bilateral
    // filter (same spatial sigma and window, best of seven range sigmas) smooths corners and
    // ramps poorly. The RMSE against the clean signal is printed; with this seed:
    //   noise 0.01: paper 0.0040, default 0.0041, bilateral 0.0107
    //   noise 0.03: paper 0.0248, default 0.0112, bilateral 0.0169 (the paper's regions collapse)
    //   noise 0.05: paper 0.0488, default 0.0174, bilateral 0.0208
    const Mat clean = piecewiseLinear1D();
    const double sigma = 4.0;
    for (double noise : {0.01, 0.03, 0.05})
    {
        const Mat noisy = addNoise(clean, noise, 1000);
        Mat tri, paper;
        trilateralFilter(noisy, tri, sigma);
        trilateralFilter(noisy, paper, sigma, 0.15, TRILATERAL_TUNING_PAPER);
        const double et = rmse(tri, clean), ep = rmse(paper, clean), eb = bestBilateralRmse(noisy, clean, sigma);
        std::cout << cv::format("noise %.2f: RMSE paper %.4f, default %.4f, bilateral %.4f", noise, ep, et, eb) << std::endl;
        if (noise < 0.02)
        {
            EXPECT_LT(ep, 0.6 * eb);   // the paper's claim holds at low noise
            EXPECT_LT(et, 0.6 * eb);
        }
        else
        {
            EXPECT_LT(et, 0.9 * eb);
            EXPECT_LT(et, 0.6 * ep);
        }
    }
}

TEST(Trilateral_Filter, regions_stop_at_ridges_and_valleys)
{
    // §3.2: the adaptive region keeps the tilted window from reaching across a ridge, where G_theta
    // changes sign. Measured on the clean signal: radius 3 at the ridge and the valley, 12 (the
    // window radius) mid-ramp; RMSE within 6 samples of the corners 0.0120 with the regions,
    // 0.0156 with the region test disabled.
    const Mat clean = piecewiseLinear1D();
    Ptr<TrilateralFilter> f = createTrilateralFilter(4.0);
    Mat out, radius;
    f->filter(clean, out);
    f->getRegionRadius(radius);
    const int full = f->getUsedParams().windowRadius;
    ASSERT_EQ(full, 12);
    EXPECT_LE(radius.at<int>(200), 3);
    EXPECT_LE(radius.at<int>(700), 3);
    EXPECT_EQ(radius.at<int>(100), full);
    EXPECT_EQ(radius.at<int>(300), full);
    EXPECT_EQ(radius.at<int>(475), full);

    Ptr<TrilateralFilter> open = createTrilateralFilter(4.0);
    open->setRegionThreshold(1e6);
    Mat unlimited;
    open->filter(clean, unlimited);
    double eRegion = 0, eOpen = 0;
    for (int c : {200, 550, 700})
        for (int i = c - 6; i <= c + 6; i++)
        {
            eRegion += std::pow(out.at<float>(i) - clean.at<float>(i), 2);
            eOpen += std::pow(unlimited.at<float>(i) - clean.at<float>(i), 2);
        }
    EXPECT_LT(eRegion, 0.85 * 0.85 * eOpen);
}

TEST(Trilateral_Filter, noise_floor_is_inactive_at_low_noise)
{
    // Where the noise is small against the signal's gradient variation, the default tuning gives
    // exactly the paper's result, though it does estimate the noise (so the floors are computed
    // and compared, not skipped).
    const Mat noisy = addNoise(piecewiseLinear1D(), 0.002, 3);
    const TrilateralParams p = stages::deriveParams(noisy, 4.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE);
    EXPECT_NEAR(p.noiseSigma, 0.002, 0.0004);
    Mat a, b;
    trilateralFilter(noisy, a, 4.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE);
    trilateralFilter(noisy, b, 4.0, 0.15, TRILATERAL_TUNING_PAPER);
    EXPECT_EQ(maxAbsDiff(a, b), 0.0);

    // A photograph: a crop of the CC0 HDR image of the samples, tone mapped to 8 bits. Its
    // quantisation reads as noise of about a quarter level, far below its gradient variation.
    Mat hdr = imread(cv::format("%s/../../../samples/data/studio_small_03_1k.hdr",
                                std::string(__FILE__).substr(0, std::string(__FILE__).rfind('/')).c_str()),
                     IMREAD_UNCHANGED);
    if (hdr.empty())
        GTEST_SKIP() << "samples/data/studio_small_03_1k.hdr not found";
    Mat ldr, photo;
    cv::pow(hdr(Rect(300, 100, 160, 160)) * (0.25 / cv::mean(hdr)[1]), 1 / 2.2, ldr);
    ldr.convertTo(photo, CV_8U, 255);
    const TrilateralParams q = stages::deriveParams(photo, 3.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE);
    EXPECT_GT(q.noiseSigma, 0.1);
    trilateralFilter(photo, a, 3.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE);
    trilateralFilter(photo, b, 3.0, 0.15, TRILATERAL_TUNING_PAPER);
    EXPECT_EQ(maxAbsDiff(a, b), 0.0);
    EXPECT_GT(cv::countNonZero(a.reshape(1, 1) != photo.reshape(1, 1)), (int)photo.total() / 2);   // it filtered
}

TEST(Trilateral_Filter, noise_floors_keep_the_regions)
{
    // The floors follow the estimated noise, which follows the true one; and they do what they
    // are for: at noise of the order of the paper's sigma_s_theta its regions collapse, the
    // default tuning's do not. (The floors' formulas are checked against the header's
    // definition in test_paper_oracle.cpp.)
    const Mat clean = piecewiseLinear1D();
    for (double noise : {0.03, 0.05})
    {
        SCOPED_TRACE(noise);
        const Mat noisy = addNoise(clean, noise, 3);
        Ptr<TrilateralFilter> def = createTrilateralFilter(4.0), paper = createTrilateralFilter(4.0, 0.15, TRILATERAL_TUNING_PAPER);
        Mat out, rDefault, rPaper;
        def->filter(noisy, out);
        def->getRegionRadius(rDefault);
        paper->filter(noisy, out);
        paper->getRegionRadius(rPaper);
        const TrilateralParams p = def->getUsedParams();
        EXPECT_NEAR(p.noiseSigma, noise, 0.1 * noise);
        EXPECT_GT(p.sigmaGradient, 0.15 * p.gradientSpread);   // the floor is what acts
        EXPECT_LT(countNonZero(rDefault == 0), 0.05 * clean.total());
        if (noise > 0.04)
        {
            EXPECT_GT(countNonZero(rPaper == 0), 0.4 * clean.total());
        }
    }
}

TEST(Trilateral_Filter, same_result_for_one_and_many_threads)
{
    const int saved = getNumThreads();
    // Wider than two work chunks, with ramps, steps and noise, so that every stage works across
    // the chunk boundaries.
    Mat img(12, 2200, CV_32FC3);
    for (int y = 0; y < img.rows; y++)
        for (int x = 0; x < img.cols; x++)
            img.at<Vec3f>(y, x) = Vec3f(0.01f * (x % 300) + 0.02f * y, (x / 170) % 2 ? 1.f : 0.f, 0.005f * std::abs(x - 1024));
    img = addNoise(img, 0.01, 8);
    int sz[] = {9, 30, 40};
    Mat vol(3, sz, CV_16UC1);
    randu(vol, 0, 60000);
    Mat sig1(1, 5000, CV_64F);
    randu(sig1, -1, 1);
    std::vector<Mat> one, many;
    for (int threads : {1, 4})
    {
        setNumThreads(threads);
        std::vector<Mat>& out = threads == 1 ? one : many;
        for (const Mat& m : {img, vol, sig1})
        {
            Mat d;
            trilateralFilter(m, d, 3.0);
            out.push_back(d);
        }
    }
    setNumThreads(saved);
    for (size_t i = 0; i < one.size(); i++)
        EXPECT_EQ(maxAbsDiff(one[i], many[i]), 0.0) << "signal " << i;
    // The filter did change the wide image (its regions are neither collapsed nor empty).
    Mat change = cv::abs(one[0] - img);
    EXPECT_GT(countNonZero(change.reshape(1, 1) > 1e-4), (int)img.total());
}

TEST(Trilateral_Filter, image_equals_single_slice_volume)
{
    Mat img(37, 45, CV_32FC2);
    randu(img, 0, 10);
    Mat out2d;
    trilateralFilter(img, out2d, 2.0);
    for (const std::vector<int>& shape : {std::vector<int>{1, 37, 45}, std::vector<int>{37, 1, 45}})
    {
        Mat vol((int)shape.size(), shape.data(), img.type(), img.data);
        Mat out3d;
        trilateralFilter(vol, out3d, 2.0);
        ASSERT_EQ(out3d.dims, 3);
        EXPECT_EQ(maxAbsDiff(Mat(37, 45, img.type(), out3d.data), out2d), 0.0);
    }
}

TEST(Trilateral_Filter, row_and_column_signals_agree)
{
    Mat row(1, 300, CV_32F);
    randu(row, 0, 1);
    Mat col = row.t(), outRow, outCol;
    trilateralFilter(row, outRow, 3.0);
    trilateralFilter(col, outCol, 3.0);
    EXPECT_EQ(maxAbsDiff(outRow, outCol.t()), 0.0);
}

TEST(Trilateral_Filter, equal_channels_give_the_one_channel_result)
{
    Mat gray(40, 50, CV_32F);
    randu(gray, 0, 1);
    GaussianBlur(gray, gray, Size(0, 0), 1.5);
    Mat out1;
    trilateralFilter(gray, out1, 3.0);
    for (int cn = 2; cn <= 4; cn++)
    {
        std::vector<Mat> planes(cn, gray);
        Mat multi, outN;
        merge(planes, multi);
        trilateralFilter(multi, outN, 3.0);
        std::vector<Mat> outPlanes;
        split(outN, outPlanes);
        for (int c = 0; c < cn; c++)
            EXPECT_LE(maxAbsDiff(outPlanes[c], out1), 1e-5) << cn << " channels, channel " << c;
    }
}

TEST(Trilateral_Filter, channels_share_weights)
{
    // An edge present in one channel only stops the smoothing of the other channel too: the
    // channels form one vector signal.
    Mat a(1, 100, CV_32F, Scalar(0)), b(1, 100, CV_32F);
    a.colRange(50, 100).setTo(1.0);
    RNG rng(11);
    rng.fill(b, RNG::NORMAL, 0.5, 0.05);
    Mat both, out;
    merge(std::vector<Mat>{a, b}, both);
    trilateralFilter(both, out, 4.0);
    std::vector<Mat> planes;
    split(out, planes);
    Mat bAlone;
    trilateralFilter(b, bAlone, 4.0);
    // Channel b alone is smoothed across x = 50; jointly, the samples beside the edge of a keep
    // apart: the difference of b's means on the two sides is larger.
    const double jointGap = std::abs(planes[1].at<float>(49) - planes[1].at<float>(50));
    const double aloneGap = std::abs(bAlone.at<float>(49) - bAlone.at<float>(50));
    EXPECT_GT(jointGap, aloneGap + 0.01);
}

TEST(Trilateral_Filter, roi_input_equals_its_copy)
{
    Mat big(60, 80, CV_8UC3);
    randu(big, 0, 255);
    Mat roi = big(Rect(7, 5, 50, 40));
    ASSERT_FALSE(roi.isContinuous());
    Mat a, b;
    trilateralFilter(roi, a, 2.0);
    trilateralFilter(roi.clone(), b, 2.0);
    EXPECT_EQ(maxAbsDiff(a, b), 0.0);
}

TEST(Trilateral_Filter, in_place)
{
    for (int type : {CV_32FC1, CV_8UC3, CV_64FC2})
    {
        Mat src(30, 40, type);
        randu(src, 0, 100);
        Mat expected;
        trilateralFilter(src, expected, 2.0);
        Mat inplace = src.clone();
        trilateralFilter(inplace, inplace, 2.0);
        EXPECT_EQ(maxAbsDiff(inplace, expected), 0.0) << typeToString(type);
    }
}

TEST(Trilateral_Filter, tiny_signals)
{
    // Smaller than the window, down to a single sample: same shape, sensible values.
    Mat one(1, 1, CV_32F, Scalar(3.5)), out;
    trilateralFilter(one, out, 4.0);
    EXPECT_EQ(out.at<float>(0), 3.5f);
    const Mat two = linearSignal({2, 2}, CV_32F, {1, 2}, 0);
    trilateralFilter(two, out, 4.0);
    EXPECT_LE(maxAbsDiff(two, out), 1e-5);
    const Mat three = linearSignal({3, 1}, CV_64F, {0.5, 0}, 1);
    trilateralFilter(three, out, 10.0);
    EXPECT_LE(maxAbsDiff(three, out), 1e-12);
    Mat noisy(3, 4, CV_8UC1);
    randu(noisy, 0, 255);
    trilateralFilter(noisy, out, 4.0);
    EXPECT_EQ(out.size(), noisy.size());
    double mn, mx, omn, omx;
    minMaxLoc(noisy, &mn, &mx);
    minMaxLoc(out, &omn, &omx);
    EXPECT_GE(omn, mn);   // a weighted average of planes through the data stays near the data
    EXPECT_LE(omx, mx + 1);
}

TEST(Trilateral_Filter, non_finite_samples_are_missing)
{
    Mat src(40, 50, CV_32FC1);
    randu(src, 0, 1);
    GaussianBlur(src, src, Size(0, 0), 2.0);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    Mat bad = src.clone();
    bad.at<float>(10, 10) = nan;
    bad.at<float>(30, 5) = inf;
    bad.at<float>(0, 49) = -inf;
    Ptr<TrilateralFilter> f = createTrilateralFilter(2.0);
    // Fixed parameters, so that far-away samples can be compared exactly.
    f->setSigmaGradient(0.01);
    f->setRegionThreshold(0.01);
    f->setSigmaRange(0.05);
    Mat out, ref, radius;
    f->filter(bad, out);
    f->getRegionRadius(radius);
    f->filter(src, ref);
    EXPECT_TRUE(cvIsNaN(out.at<float>(10, 10)));
    EXPECT_EQ(out.at<float>(30, 5), inf);
    EXPECT_EQ(out.at<float>(0, 49), -inf);
    EXPECT_EQ(radius.at<int>(10, 10), -1);
    int nonFinite = 0, farDiffer = 0;
    const int reach = 2 * (f->getUsedParams().windowRadius + 1);   // gradient, then detail window
    for (int y = 0; y < src.rows; y++)
        for (int x = 0; x < src.cols; x++)
        {
            const float v = out.at<float>(y, x);
            nonFinite += !std::isfinite(v);
            const bool far = std::max(std::abs(y - 10), std::abs(x - 10)) > reach &&
                             std::max(std::abs(y - 30), std::abs(x - 5)) > reach &&
                             std::max(std::abs(y - 0), std::abs(x - 49)) > reach;
            if (far)
                farDiffer += std::abs(v - ref.at<float>(y, x)) > 1e-6f;
        }
    EXPECT_EQ(nonFinite, 3);   // only where they were
    EXPECT_EQ(farDiffer, 0);   // and nothing changes beyond the windows that saw them
}

TEST(Trilateral_Filter, all_samples_missing)
{
    Mat src(5, 6, CV_64FC2, Scalar(std::numeric_limits<double>::quiet_NaN(), 1.0)), out;
    trilateralFilter(src, out, 2.0);
    std::vector<Mat> planes;
    split(out, planes);
    EXPECT_EQ(countNonZero(planes[1] == 1.0), 30);   // copied unchanged
}

}} // namespace
