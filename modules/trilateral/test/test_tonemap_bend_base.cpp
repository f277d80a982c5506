// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The tone mapper's continuation of its reduced-resolution base across bends (stages::correctBendBase):
// a rounded bend is restored, texture and steps are left alone, bad input is refused.

#include "test_precomp.hpp"

namespace opencv_test { namespace {

const double kSigma = 3.0, kSigmaRange = 0.4;   // the reduced filter's sigma (samples) and sigma_s

//! Rows of identical samples: 0 up to column `knee`, then rising by `slope` per sample.
Mat bendSamples(Size size, int knee, double slope)
{
    Mat s(size, CV_32FC1);
    for (int x = 0; x < size.width; x++)
        s.col(x).setTo(x <= knee ? 0.0 : slope * (x - knee));
    return s;
}

//! The rounding of the reduced filter at a bend its gradient smoothing does not separate: the mean
//! of a sample and its two neighbours along x (its regions are one cell on either side there).
Mat roundAlongX(const Mat& samples)
{
    Mat b;
    blur(samples, b, Size(3, 1), Point(-1, -1), BORDER_REPLICATE);
    return b;
}

double maxAbsDiff(const Mat& a, const Mat& b)
{
    return cv::norm(a, b, NORM_INF);
}

TEST(Trilateral_TonemapBendBase, restores_a_rounded_bend)
{
    // The gentle ramp of the halo test at 1024 px: 0.055 decades per sample, 3 x sigma_s_theta of
    // that scene (0.073) above the change of slope.
    const Mat samples = bendSamples(Size(48, 9), 24, 0.055);
    const Mat base = roundAlongX(samples);
    Mat dst;
    stages::correctBendBase(base, samples, dst, kSigma, kSigmaRange);
    ASSERT_EQ(dst.type(), CV_32FC1);
    ASSERT_EQ(dst.size(), base.size());
    const Rect inner(2, 0, 44, 9);   // the replicated border rounds nothing at the ends
    const double before = maxAbsDiff(base(inner), samples(inner)), after = maxAbsDiff(dst(inner), samples(inner));
    EXPECT_GT(before, 0.018);
    EXPECT_LT(after, 0.1 * before) << "before " << before;
}

TEST(Trilateral_TonemapBendBase, follows_the_bend_along_y_too)
{
    const Mat samples = bendSamples(Size(48, 9), 24, 0.055).t();
    Mat base;
    blur(samples, base, Size(1, 3), Point(-1, -1), BORDER_REPLICATE);
    Mat dst;
    stages::correctBendBase(base, samples, dst, kSigma, kSigmaRange);
    const Rect inner(0, 2, 9, 44);
    EXPECT_LT(maxAbsDiff(dst(inner), samples(inner)), 0.1 * maxAbsDiff(base(inner), samples(inner)));
}

TEST(Trilateral_TonemapBendBase, leaves_texture_and_steps_alone)
{
    // Texture on a plateau: no side of any stencil is straight, and the filtered base stays.
    RNG rng(3);
    Mat samples(Size(40, 30), CV_32FC1);
    rng.fill(samples, RNG::UNIFORM, -0.05, 0.05);
    Mat base;
    GaussianBlur(samples, base, Size(), 1.5);
    Mat dst;
    stages::correctBendBase(base, samples, dst, kSigma, kSigmaRange);
    EXPECT_EQ(maxAbsDiff(dst, base), 0.0);

    // A step of 3 decades (7.5 sigma_s): an edge, which the filter's range weights cut.
    Mat step(Size(48, 9), CV_32FC1, Scalar::all(0));
    step.colRange(24, 48).setTo(3.0);
    const Mat rounded = roundAlongX(step);
    stages::correctBendBase(rounded, step, dst, kSigma, kSigmaRange);
    EXPECT_EQ(maxAbsDiff(dst, rounded), 0.0);
}

TEST(Trilateral_TonemapBendBase, bad_arguments_throw)
{
    const Mat samples = bendSamples(Size(16, 4), 8, 0.05), base = roundAlongX(samples);
    Mat dst;
    Mat wrongType;
    samples.convertTo(wrongType, CV_64F);
    EXPECT_THROW(stages::correctBendBase(wrongType, samples, dst, kSigma, kSigmaRange), cv::Exception);
    EXPECT_THROW(stages::correctBendBase(base, wrongType, dst, kSigma, kSigmaRange), cv::Exception);
    EXPECT_THROW(stages::correctBendBase(base, samples.colRange(0, 8), dst, kSigma, kSigmaRange), cv::Exception);
    EXPECT_THROW(stages::correctBendBase(base, samples, dst, 0.0, kSigmaRange), cv::Exception);
    EXPECT_THROW(stages::correctBendBase(base, samples, dst, kSigma, -1.0), cv::Exception);
    EXPECT_THROW(stages::correctBendBase(base, samples, dst, std::numeric_limits<double>::quiet_NaN(), kSigmaRange),
                 cv::Exception);
}

}} // namespace
