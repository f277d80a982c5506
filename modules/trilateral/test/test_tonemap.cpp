// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// TonemapTrilateral: the cv::Tonemap contract, persistence, the defined results for unclean HDR
// input, bad arguments, and the accuracy of the base layer against the bilateral baseline.

#include "test_precomp.hpp"
#include "opencv2/photo.hpp"

#include <iostream>

namespace opencv_test { namespace {

/** A synthetic HDR scene, log10 illumination times log10 reflectance (both returned): on the
left a ramp of `ramp` decades, then a step of 1.5 decades to a plateau; the bottom third is
shaded by a second ramp. The reflectance is a smooth random texture of 0.12 decades rms. */
Mat illuminatedScene(Size size, double ramp, Mat* illumination = nullptr, Mat* reflectance = nullptr)
{
    const int W = size.width, H = size.height;
    Mat illum(size, CV_32FC1);
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
        {
            float l = x < W / 2 ? (float)(-1.0 + ramp * x / (W / 2)) : (float)(-1.0 + ramp + 1.5);
            if (y > H * 2 / 3)
                l -= 0.8f * (y - H * 2 / 3) / (H / 3.f);
            illum.at<float>(y, x) = l;
        }
    Mat refl(size, CV_32FC1);
    RNG rng(7);
    rng.fill(refl, RNG::NORMAL, 0, 1);
    GaussianBlur(refl, refl, Size(), 1.5);
    Scalar m, s;
    meanStdDev(refl, m, s);
    refl = (refl - m[0]) * (0.12 / s[0]);
    Mat lin;
    exp((illum + refl) * std::log(10.0), lin);
    // A colour cast, so that the colour ratios matter.
    Mat bgr;
    merge(std::vector<Mat>{ lin * 0.8, lin, lin * 1.3 }, bgr);
    if (illumination)
        *illumination = illum;
    if (reflectance)
        *reflectance = refl;
    return bgr;
}

Mat tonemap(const Mat& src, const Ptr<Tonemap>& t)
{
    Mat dst;
    t->process(src, dst);
    return dst;
}

double maxDiff(const Mat& a, const Mat& b)
{
    return cv::norm(a, b, NORM_INF);
}

//! Log10 of Rec. 709 luminance of a linear BGR image.
Mat log10Luminance(const Mat& bgr)
{
    std::vector<Mat> c;
    split(bgr, c);
    Mat Y = 0.0722 * c[0] + 0.7152 * c[1] + 0.2126 * c[2];
    Mat l;
    cv::log(cv::max(Y, 1e-20), l);
    return l / std::log(10.0);
}

TEST(Trilateral_Tonemap, works_through_the_base_class)
{
    Mat illum, refl;
    const Mat hdr = illuminatedScene(Size(256, 192), 2.0, &illum, &refl);
    Ptr<Tonemap> t = createTonemapTrilateral();
    Mat ldr = tonemap(hdr, t);
    ASSERT_EQ(ldr.type(), CV_32FC3);
    ASSERT_EQ(ldr.size(), hdr.size());
    double mn, mx;
    minMaxLoc(ldr.reshape(1), &mn, &mx);
    EXPECT_GE(mn, 0.0);
    EXPECT_LE(mx, 1.0);
    EXPECT_TRUE(checkRange(ldr));

    // Display-linear log luminance of the result: the illumination is compressed, the texture kept.
    Mat linear;
    cv::pow(ldr, t->getGamma(), linear);
    const Mat out = log10Luminance(linear);
    const Mat in = log10Luminance(hdr);
    const Rect dark(10, 10, 40, 100), bright(200, 10, 40, 100);
    const double inRange = mean(in(bright))[0] - mean(in(dark))[0];
    const double outRange = mean(out(bright))[0] - mean(out(dark))[0];
    EXPECT_GT(inRange, 3.0);
    EXPECT_LT(outRange, 0.5 * inRange);
    Scalar mIn, sIn, mOut, sOut;
    Mat hiIn, hiOut;   // texture: the image minus a blur
    GaussianBlur(in, hiIn, Size(), 4.0);
    GaussianBlur(out, hiOut, Size(), 4.0);
    meanStdDev((in - hiIn)(dark), mIn, sIn);
    meanStdDev((out - hiOut)(dark), mOut, sOut);
    EXPECT_GT(sOut[0], 0.8 * sIn[0]) << "texture in the dark part lost: " << sOut[0] << " vs " << sIn[0];

    // In place, as cv::Tonemap allows.
    Mat inPlace = hdr.clone();
    t->process(inPlace, inPlace);
    EXPECT_EQ(maxDiff(inPlace, ldr), 0.0);

    // The Tonemap interface's gamma is the one applied.
    t->setGamma(1.0f);
    EXPECT_EQ(t->getGamma(), 1.0f);
    Mat ldr1 = tonemap(hdr, t), expected;
    cv::pow(ldr1, 1.0 / 2.2, expected);
    EXPECT_LT(maxDiff(expected, ldr), 1e-4);
}

TEST(Trilateral_Tonemap, parameters_survive_FileStorage)
{
    Ptr<TonemapTrilateral> a = createTonemapTrilateral(1.8f, 3.5f, 0.9f, 6.0f, 0.2f);
    a->setSigmaRange(0.3f);
    a->setBaseFilter(TONEMAP_BASE_BILATERAL);
    a->setReductionFactor(2);
    FileStorage out("tonemap.yml", FileStorage::WRITE | FileStorage::MEMORY);
    out << "tonemap" << "{";
    a->write(out);
    out << "}";
    const std::string text = out.releaseAndGetString();

    Ptr<Tonemap> b = createTonemapTrilateral();
    FileStorage in(text, FileStorage::READ | FileStorage::MEMORY);
    b->read(in["tonemap"]);
    Ptr<TonemapTrilateral> c = b.dynamicCast<TonemapTrilateral>();
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c->getGamma(), 1.8f);
    EXPECT_EQ(c->getContrast(), 3.5f);
    EXPECT_EQ(c->getSaturation(), 0.9f);
    EXPECT_EQ(c->getSigmaSpace(), 6.0f);
    EXPECT_EQ(c->getBeta(), 0.2f);
    EXPECT_EQ(c->getSigmaRange(), 0.3f);
    EXPECT_EQ(c->getBaseFilter(), (int)TONEMAP_BASE_BILATERAL);
    EXPECT_EQ(c->getReductionFactor(), 2);
    const Mat hdr = illuminatedScene(Size(96, 64), 2.0);
    EXPECT_EQ(maxDiff(tonemap(hdr, a), tonemap(hdr, b)), 0.0);

    // A file from another algorithm, or with a bad value, is refused like a bad argument.
    FileStorage other("a.yml", FileStorage::WRITE | FileStorage::MEMORY);
    other << "tonemap" << "{";
    createTonemapDrago()->write(other);
    other << "}";
    FileStorage otherIn(other.releaseAndGetString(), FileStorage::READ | FileStorage::MEMORY);
    EXPECT_THROW(b->read(otherIn["tonemap"]), cv::Exception);
    std::string bad = text;
    const size_t pos = bad.find("gamma: ");
    ASSERT_NE(pos, std::string::npos);
    bad.replace(pos, bad.find('\n', pos) - pos, "gamma: -1.");
    FileStorage badIn(bad, FileStorage::READ | FileStorage::MEMORY);
    EXPECT_THROW(b->read(badIn["tonemap"]), cv::Exception);
}

TEST(Trilateral_Tonemap, output_does_not_depend_on_the_scale_of_the_input)
{
    const Mat hdr = illuminatedScene(Size(200, 150), 3.0);
    for (int baseFilter : { (int)TONEMAP_BASE_TRILATERAL, (int)TONEMAP_BASE_BILATERAL })
    {
        Ptr<TonemapTrilateral> t = createTonemapTrilateral();
        t->setBaseFilter(baseFilter);
        const Mat ref = tonemap(hdr, t);
        Mat baseRef, base;
        t->getBaseLayer(baseRef);
        // A power of two leaves every floating-point ratio exact: the same bits.
        EXPECT_EQ(maxDiff(tonemap(hdr * 1024.0, t), ref), 0.0) << "baseFilter " << baseFilter;
        t->getBaseLayer(base);
        EXPECT_LT(maxDiff(base, baseRef + Scalar::all(std::log10(1024.0))), 1e-5);
        EXPECT_EQ(maxDiff(tonemap(hdr * (1.0 / 65536), t), ref), 0.0) << "baseFilter " << baseFilter;
        // Other factors round differently in the last bit of the input only.
        EXPECT_LT(maxDiff(tonemap(hdr * 1000.0, t), ref), 1e-3) << "baseFilter " << baseFilter;
        EXPECT_LT(maxDiff(tonemap(hdr * 3.7e-5, t), ref), 1e-3) << "baseFilter " << baseFilter;
    }
}

TEST(Trilateral_Tonemap, negative_and_nan_values_count_as_zero)
{
    Mat hdr = illuminatedScene(Size(120, 90), 2.0);
    Mat dirty = hdr.clone(), clean = hdr.clone();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (int i = 0; i < 40; i++)
    {
        const int y = (i * 37) % hdr.rows, x = (i * 53) % hdr.cols, c = i % 3;
        dirty.at<Vec3f>(y, x)[c] = i % 2 ? nan : -0.5f * (i + 1);
        clean.at<Vec3f>(y, x)[c] = 0.f;
    }
    dirty.at<Vec3f>(5, 5) = Vec3f(nan, nan, nan);
    clean.at<Vec3f>(5, 5) = Vec3f(0, 0, 0);
    dirty.at<Vec3f>(6, 7) = Vec3f(-1.f, -2.f, -3.f);
    clean.at<Vec3f>(6, 7) = Vec3f(0, 0, 0);
    Ptr<Tonemap> t = createTonemapTrilateral();
    const Mat a = tonemap(dirty, t), b = tonemap(clean, t);
    EXPECT_TRUE(checkRange(a));
    EXPECT_EQ(maxDiff(a, b), 0.0);
    // A pixel whose channels are all 0 is black.
    EXPECT_EQ(a.at<Vec3f>(5, 5), Vec3f(0, 0, 0));
    EXPECT_EQ(a.at<Vec3f>(6, 7), Vec3f(0, 0, 0));
}

TEST(Trilateral_Tonemap, infinity_counts_as_the_largest_finite_value)
{
    Mat hdr = illuminatedScene(Size(120, 90), 2.0);
    double mx;
    minMaxLoc(hdr.reshape(1), nullptr, &mx);
    Mat dirty = hdr.clone(), clean = hdr.clone();
    const float inf = std::numeric_limits<float>::infinity();
    dirty.at<Vec3f>(40, 60) = Vec3f(inf, inf, inf);
    clean.at<Vec3f>(40, 60) = Vec3f::all((float)mx);
    dirty.at<Vec3f>(41, 60)[1] = inf;
    clean.at<Vec3f>(41, 60)[1] = (float)mx;
    dirty.at<Vec3f>(42, 60)[2] = -inf;
    clean.at<Vec3f>(42, 60)[2] = 0.f;
    Ptr<Tonemap> t = createTonemapTrilateral();
    const Mat a = tonemap(dirty, t);
    EXPECT_TRUE(checkRange(a));
    EXPECT_EQ(maxDiff(a, tonemap(clean, t)), 0.0);
}

TEST(Trilateral_Tonemap, black_pixels_and_black_images)
{
    Mat hdr = illuminatedScene(Size(120, 90), 2.0);
    hdr(Rect(10, 20, 15, 10)).setTo(Scalar::all(0));
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    Mat ldr = tonemap(hdr, t);
    EXPECT_TRUE(checkRange(ldr));
    EXPECT_EQ(cv::norm(ldr(Rect(10, 20, 15, 10)), NORM_INF), 0.0);
    EXPECT_GT(mean(ldr)[1], 0.1);

    // Nothing lit: a black result and a zero base, no NaN.
    Mat zero = Mat::zeros(40, 50, CV_32FC3), base;
    ldr = tonemap(zero, t);
    ASSERT_EQ(ldr.type(), CV_32FC3);
    EXPECT_EQ(cv::norm(ldr, NORM_INF), 0.0);
    t->getBaseLayer(base);
    EXPECT_EQ(base.size(), zero.size());
    EXPECT_EQ(cv::norm(base, NORM_INF), 0.0);
    Mat negative(40, 50, CV_32FC3, Scalar::all(-1.0));
    EXPECT_EQ(cv::norm(tonemap(negative, t), NORM_INF), 0.0);
}

TEST(Trilateral_Tonemap, one_and_four_channel_input)
{
    const Mat hdr = illuminatedScene(Size(120, 90), 2.0);
    std::vector<Mat> c;
    split(hdr, c);
    Ptr<Tonemap> t = createTonemapTrilateral();

    // Luminance only: three equal channels, as for a grey BGR image.
    const Mat grey = c[1];
    const Mat a = tonemap(grey, t);
    ASSERT_EQ(a.type(), CV_32FC3);
    std::vector<Mat> ac;
    split(a, ac);
    EXPECT_EQ(maxDiff(ac[0], ac[1]), 0.0);
    EXPECT_EQ(maxDiff(ac[0], ac[2]), 0.0);
    Mat greyBgr;
    merge(std::vector<Mat>{ grey, grey, grey }, greyBgr);
    EXPECT_LT(maxDiff(a, tonemap(greyBgr, t)), 1e-4);

    // BGRA: alpha is ignored.
    Mat alpha(hdr.size(), CV_32FC1);
    randu(alpha, -5.f, 5.f);
    Mat bgra;
    merge(std::vector<Mat>{ c[0], c[1], c[2], alpha }, bgra);
    EXPECT_EQ(maxDiff(tonemap(bgra, t), tonemap(hdr, t)), 0.0);
}

TEST(Trilateral_Tonemap, bad_arguments_throw)
{
    const float nan = std::numeric_limits<float>::quiet_NaN();
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    EXPECT_THROW(t->setGamma(0.f), cv::Exception);
    EXPECT_THROW(t->setGamma(nan), cv::Exception);
    EXPECT_THROW(t->setContrast(-1.f), cv::Exception);
    EXPECT_THROW(t->setContrast(0.f), cv::Exception);
    EXPECT_THROW(t->setSaturation(-0.1f), cv::Exception);
    EXPECT_THROW(t->setSigmaSpace(-2.f), cv::Exception);
    EXPECT_THROW(t->setSigmaSpace(std::numeric_limits<float>::infinity()), cv::Exception);
    EXPECT_THROW(t->setBeta(0.f), cv::Exception);
    EXPECT_THROW(t->setBeta(1.5f), cv::Exception);
    EXPECT_THROW(t->setSigmaRange(0.f), cv::Exception);
    EXPECT_THROW(t->setSigmaRange(nan), cv::Exception);
    EXPECT_THROW(t->setBaseFilter(2), cv::Exception);
    EXPECT_THROW(t->setReductionFactor(-1), cv::Exception);
    EXPECT_THROW(createTonemapTrilateral(-2.2f), cv::Exception);
    EXPECT_THROW(createTonemapTrilateral(2.2f, 4.f, 0.7f, 0.f, 2.f), cv::Exception);
    // A failed setter leaves the value as it was.
    EXPECT_EQ(t->getGamma(), 2.2f);
    EXPECT_EQ(t->getBeta(), 0.15f);

    Mat dst;
    EXPECT_THROW(t->process(Mat(), dst), cv::Exception);
    EXPECT_THROW(t->process(Mat(10, 10, CV_8UC3, Scalar::all(100)), dst), cv::Exception);
    EXPECT_THROW(t->process(Mat(10, 10, CV_64FC3, Scalar::all(1)), dst), cv::Exception);
    EXPECT_THROW(t->process(Mat(10, 10, CV_32FC2, Scalar::all(1)), dst), cv::Exception);
    const int sizes[] = { 4, 5, 6 };
    EXPECT_THROW(t->process(Mat(3, sizes, CV_32FC3, Scalar::all(1)), dst), cv::Exception);
}

TEST(Trilateral_Tonemap, defaults_and_reporting)
{
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    EXPECT_EQ(t->getGamma(), 2.2f);
    EXPECT_EQ(t->getContrast(), 4.f);
    EXPECT_EQ(t->getSaturation(), 0.7f);
    EXPECT_EQ(t->getSigmaSpace(), 0.f);
    EXPECT_EQ(t->getBeta(), 0.15f);
    EXPECT_EQ(t->getSigmaRange(), 0.4f);
    EXPECT_EQ(t->getBaseFilter(), (int)TONEMAP_BASE_TRILATERAL);
    EXPECT_EQ(t->getReductionFactor(), 0);
    EXPECT_EQ(t->getUsedReductionFactor(), 0);
    EXPECT_EQ(t->getDefaultName(), "opencv_trilateral_TonemapTrilateral");
    Mat base;
    t->getBaseLayer(base);
    EXPECT_TRUE(base.empty());
    EXPECT_EQ(t->getUsedSigmaSpace(), 0.f);

    const Mat hdr = illuminatedScene(Size(300, 120), 2.0);
    Mat dst;
    const int64 t0 = getTickCount();
    t->process(hdr, dst);
    const double wallMs = (getTickCount() - t0) * 1000.0 / getTickFrequency();
    EXPECT_FLOAT_EQ(t->getUsedSigmaSpace(), 6.f);   // 2% of the larger side
    EXPECT_EQ(t->getUsedReductionFactor(), 2);       // round(6 / 3)
    std::vector<String> names;
    std::vector<double> ms;
    t->getStageTimes(names, ms);
    ASSERT_EQ(names.size(), 4u);   // luminance, reduced filter, upsampling, compression
    ASSERT_EQ(ms.size(), names.size());
    // Milliseconds of disjoint parts of the call: non-negative, together no more than the call's
    // own wall time measured around it (a stage in other units, or counted twice, exceeds it).
    double sum = 0;
    for (double v : ms)
    {
        EXPECT_GE(v, 0.0);
        sum += v;
    }
    EXPECT_LE(sum, wallMs);
    t->getBaseLayer(base);
    EXPECT_EQ(base.type(), CV_32FC1);
    EXPECT_EQ(base.size(), hdr.size());
}

TEST(Trilateral_Tonemap, tiny_images_and_large_sigma)
{
    // A single pixel, one row, one column, and a sigma far larger than the image (a 1x1 reduced image).
    const Mat hdr = illuminatedScene(Size(120, 90), 2.0);
    const Mat cases[] = { hdr(Rect(7, 7, 1, 1)), hdr.row(40), hdr.col(70), hdr(Rect(0, 0, 3, 2)), hdr };
    for (float sigma : { 0.f, 2.f, 500.f })
        for (const Mat& img : cases)
        {
            Ptr<TonemapTrilateral> t = createTonemapTrilateral();
            t->setSigmaSpace(sigma);
            t->setReductionFactor(sigma == 2.f ? 1000000 : 0);   // any factor: at most one sample
            Mat ldr, base;
            ASSERT_NO_THROW(t->process(img, ldr)) << img.size() << " sigma " << sigma;
            ASSERT_EQ(ldr.size(), img.size());
            EXPECT_TRUE(checkRange(ldr, true, nullptr, 0.0, 1.0 + 1e-6)) << img.size() << " sigma " << sigma;
            t->getBaseLayer(base);
            EXPECT_TRUE(checkRange(base)) << img.size() << " sigma " << sigma;
        }
}

TEST(Trilateral_Tonemap, same_result_for_any_number_of_threads)
{
    const Mat hdr = illuminatedScene(Size(256, 160), 3.0);
    Ptr<Tonemap> t = createTonemapTrilateral();
    const Mat many = tonemap(hdr, t);
    const int threads = getNumThreads();
    setNumThreads(1);
    const Mat one = tonemap(hdr, t);
    setNumThreads(threads);
    EXPECT_EQ(maxDiff(one, many), 0.0);
}

// The tilted planes reproduce what the trilateral filter models exactly: a ramp of illumination,
// and a step between flat regions, both with no detail left over (no halo, no blur).
TEST(Trilateral_Tonemap, base_follows_ramps_and_steps)
{
    const Size size(320, 200);
    Mat ramp(size, CV_32FC1), step(size, CV_32FC1);
    for (int y = 0; y < size.height; y++)
        for (int x = 0; x < size.width; x++)
        {
            ramp.at<float>(y, x) = (float)(-2.0 + 0.012 * x + 0.006 * y);
            step.at<float>(y, x) = x < 150 ? -1.f : 1.f;
        }
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    for (const Mat& l : { ramp, step })
    {
        Mat lin, dst, base;
        exp(l * std::log(10.0), lin);
        t->process(lin, dst);
        t->getBaseLayer(base);
        EXPECT_LT(maxDiff(base, l), 2e-3);
    }
}

// sigmaRange splits base from detail also for structures narrower than the reduced cells (7 pixels
// here): a 2-pixel line that stands out by a decade, more than sigmaRange, takes part of its step
// into the base, as in a full-resolution range filter (the bilateral base takes 0.19 decades here);
// a line of 0.2 decades is texture and stays in the detail. The base does not spread beside the line.
TEST(Trilateral_Tonemap, thin_structures_follow_the_range_scale)
{
    for (float level : { -1.f, 1.f, 0.2f })
    {
        Mat l(256, 256, CV_32FC1, Scalar::all(0));
        l(Rect(128, 0, 2, 256)).setTo(level);
        l(Rect(0, 0, 64, 256)).setTo(-3.f);   // a dark region, so that the base is compressed
        Mat lin, dst, base;
        exp(l * std::log(10.0), lin);
        Ptr<TonemapTrilateral> t = createTonemapTrilateral(2.2f, 4.f, 0.7f, 21.f);
        t->process(lin, dst);
        t->getBaseLayer(base);
        const float background = base.at<float>(128, 100);
        const float line = base.at<float>(128, 128) - background;
        const float beside = base.at<float>(128, 122) - background;
        if (std::abs(level) > t->getSigmaRange())
        {
            EXPECT_GT(line / level, 0.3f) << "level " << level;
            EXPECT_LT(std::abs(beside), 0.03f) << "level " << level;
        }
        else
            EXPECT_LT(std::abs(line), 0.02f) << "level " << level;
    }
}

/** Illumination recovered by the base layer of the synthetic scene: RMS error, and the halo
measure, the largest error of the column means in a band of 80 pixels around the step (an error
that is the same along the edge, so that it shows as a band in the picture). */
struct BaseError
{
    double rms, halo;
};

BaseError baseError(const Mat& hdr, const Mat& illumination, int baseFilter, float sigma)
{
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    t->setBaseFilter(baseFilter);
    t->setSigmaSpace(sigma);
    Mat dst, base;
    t->process(hdr, dst);
    t->getBaseLayer(base);
    // The scene's texture has zero mean in log10 and its colour cast changes the luminance by a
    // constant factor: compare the base with the illumination up to that constant.
    Mat err = base - illumination;
    err -= Scalar::all(mean(err)[0]);
    BaseError e;
    e.rms = cv::norm(err, NORM_L2) / std::sqrt((double)err.total());
    const int W = hdr.cols, H = hdr.rows;
    Mat colMean;
    reduce(err(Rect(W / 2 - 40, 0, 80, H * 2 / 3)), colMean, 0, REDUCE_AVG);
    e.halo = cv::norm(colMean, NORM_INF);
    return e;
}

TEST(Trilateral_Tonemap, base_recovers_illumination_better_than_bilateral)
{
    Mat illumination;
    const Mat hdr = illuminatedScene(Size(512, 384), 4.0, &illumination);
    for (float sigma : { 0.f, 20.f })
    {
        const BaseError tri = baseError(hdr, illumination, TONEMAP_BASE_TRILATERAL, sigma);
        const BaseError bil = baseError(hdr, illumination, TONEMAP_BASE_BILATERAL, sigma);
        std::cout << "sigmaSpace " << (sigma > 0 ? sigma : 0.02f * 512) << " px: base vs log10 illumination, "
                  << "RMS trilateral " << tri.rms << " bilateral " << bil.rms
                  << "; halo beside the step trilateral " << tri.halo << " bilateral " << bil.halo << std::endl;
        EXPECT_LT(tri.rms, 0.03);
        EXPECT_LT(tri.rms, bil.rms);
        EXPECT_LT(tri.halo, 0.03);
        EXPECT_LT(tri.halo, 0.5 * bil.halo);
    }
}

TEST(Trilateral_Tonemap, real_hdr_images)
{
    const std::string dir = sharedDataDir();
    if (dir.empty())
        GTEST_SKIP() << "evaluation data not found (set TRILATERAL_SHARED_DIR)";
    for (const char* name : { "memorial_o876.hdr", "polyhaven_studio_small_03_1k.hdr" })
    {
        const Mat hdr = imread(dir + "/data/hdr/" + name, IMREAD_UNCHANGED);
        ASSERT_FALSE(hdr.empty()) << name;
        Ptr<Tonemap> t = createTonemapTrilateral();
        const Mat ldr = tonemap(hdr, t);
        ASSERT_TRUE(checkRange(ldr)) << name;
        double mn, mx;
        minMaxLoc(ldr.reshape(1), &mn, &mx);
        EXPECT_GE(mn, 0.0) << name;
        EXPECT_LE(mx, 1.0) << name;
        // Exposed for a display: mid-tones in the middle, and little of the image white or black.
        Mat grey, grey8;
        cvtColor(ldr, grey, COLOR_BGR2GRAY);
        grey.convertTo(grey8, CV_8U, 255);
        const double m = mean(grey8)[0];
        EXPECT_GT(m, 80.0) << name;
        EXPECT_LT(m, 160.0) << name;
        EXPECT_LT(countNonZero(grey8 >= 254) / (double)grey8.total(), 0.02) << name;
        EXPECT_LT(countNonZero(grey8 <= 2) / (double)grey8.total(), 0.02) << name;
    }
}

}} // namespace opencv_test::namespace
