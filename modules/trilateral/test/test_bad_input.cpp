// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Bad arguments get a cv::Exception whose message names the argument.

#include "test_precomp.hpp"

namespace opencv_test { namespace {

template<typename F>
void expectErrorMentioning(F f, const std::string& word)
{
    try
    {
        f();
        ADD_FAILURE() << "no cv::Exception; expected one mentioning '" << word << "'";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

TEST(Trilateral_BadInput, empty_source)
{
    Mat empty, dst;
    expectErrorMentioning([&] { trilateralFilter(empty, dst, 4.0); }, "src");
    expectErrorMentioning([&] { createTrilateralFilter()->filter(empty, dst); }, "src");
    expectErrorMentioning([&] { stages::forwardGradient(empty, dst); }, "src");
    expectErrorMentioning([&] { stages::estimateNoise(empty); }, "src");
}

TEST(Trilateral_BadInput, unsupported_depth_and_channels)
{
    Mat dst;
    for (int type : {CV_8SC1, CV_16SC1, CV_32SC1, CV_16FC1})
    {
        Mat src(8, 8, type, Scalar(1));
        expectErrorMentioning([&] { trilateralFilter(src, dst, 2.0); }, "depth");
    }
    Mat five(8, 8, CV_32FC(5));
    five.setTo(1.0);
    expectErrorMentioning([&] { trilateralFilter(five, dst, 2.0); }, "channels");
}

TEST(Trilateral_BadInput, tile_size)
{
    Mat src(8, 8, CV_32F, Scalar(1)), dst;
    for (int t : {-1, -100, INT_MIN})
    {
        expectErrorMentioning([&] { trilateralFilter(src, dst, 2.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE, false, t); },
                              "tileSize");
        expectErrorMentioning([&] { createTrilateralFilter()->setTileSize(t); }, "tileSize");
    }
}

TEST(Trilateral_BadInput, sigma_space)
{
    Mat src(8, 8, CV_32F, Scalar(1)), dst;
    for (double s : {0.0, -1.0, kNaN, kInf, -kInf})
    {
        expectErrorMentioning([&] { trilateralFilter(src, dst, s); }, "sigmaSpace");
        expectErrorMentioning([&] { createTrilateralFilter(s); }, "sigmaSpace");
        expectErrorMentioning([&] { createTrilateralFilter()->setSigmaSpace(s); }, "sigmaSpace");
    }
}

TEST(Trilateral_BadInput, beta_and_tuning)
{
    Mat src(8, 8, CV_32F, Scalar(1)), dst;
    for (double b : {0.0, -0.1, 1.0001, 2.0, 1e9, 1e300, kNaN, kInf})
    {
        expectErrorMentioning([&] { trilateralFilter(src, dst, 2.0, b); }, "beta");
        expectErrorMentioning([&] { createTrilateralFilter()->setBeta(b); }, "beta");
    }
    trilateralFilter(src, dst, 2.0, 1.0);   // the closed end of (0, 1] is allowed
    for (int t : {-1, 2, 99})
    {
        expectErrorMentioning([&] { trilateralFilter(src, dst, 2.0, 0.15, t); }, "tuning");
        expectErrorMentioning([&] { createTrilateralFilter()->setTuning(t); }, "tuning");
    }
}

TEST(Trilateral_BadInput, overrides)
{
    Ptr<TrilateralFilter> f = createTrilateralFilter();
    for (double v : {-1.0, kNaN, kInf})
    {
        expectErrorMentioning([&] { f->setSigmaGradient(v); }, "sigmaGradient");
        expectErrorMentioning([&] { f->setRegionThreshold(v); }, "regionThreshold");
        expectErrorMentioning([&] { f->setSigmaRange(v); }, "sigmaRange");
    }
    expectErrorMentioning([&] { f->setMaxRegionLevel(-2); }, "maxRegionLevel");
    // The setters kept their values: the filter still runs with the defaults.
    EXPECT_EQ(f->getSigmaGradient(), 0.0);
    EXPECT_EQ(f->getMaxRegionLevel(), -1);
    TrilateralParams o;
    o.sigmaRange = -3;
    Mat src(8, 8, CV_32F, Scalar(1));
    expectErrorMentioning([&] { stages::deriveParams(src, 2.0, 0.15, TRILATERAL_TUNING_PAPER, o); }, "sigmaRange");
}

TEST(Trilateral_BadInput, stage_arguments)
{
    Mat img(10, 12, CV_32F, Scalar(1)), grad, g, r, dst, mn, mx;
    stages::forwardGradient(img, grad);
    ASSERT_EQ(grad.channels(), 2);
    expectErrorMentioning([&] { stages::smoothGradient(grad, g, 2, 2.0, 0.1, 6); }, "grad");           // 2 channels x 2 axes != 2
    expectErrorMentioning([&] { stages::smoothGradient(grad, g, 1, 2.0, -0.1, 6); }, "sigmaGradient");
    expectErrorMentioning([&] { stages::smoothGradient(grad, g, 1, 0.0, 0.1, 6); }, "sigmaSpace");
    expectErrorMentioning([&] { stages::smoothGradient(grad, g, 1, 2.0, 0.1, -1); }, "windowRadius");
    Mat grad8;
    grad.convertTo(grad8, CV_8U);
    expectErrorMentioning([&] { stages::smoothGradient(grad8, g, 1, 2.0, 0.1, 6); }, "grad");
    expectErrorMentioning([&] { stages::findRegions(grad, -1.0, 6, 3, r); }, "threshold");
    expectErrorMentioning([&] { stages::findRegions(grad, 0.1, 6, -1, r); }, "maxLevel");
    expectErrorMentioning([&] { stages::minMaxStackLevel(grad, -1, 6, mn, mx); }, "level");
    Mat badValid(5, 5, CV_8U, Scalar(1));
    expectErrorMentioning([&] { stages::findRegions(grad, 0.1, 6, 3, r, badValid); }, "valid");
    stages::findRegions(grad, 0.1, 6, 3, r);
    Mat rFloat;
    r.convertTo(rFloat, CV_32F);
    expectErrorMentioning([&] { stages::filterDetail(img, grad, rFloat, dst, 2.0, 0.1, 6); }, "radius");
    expectErrorMentioning([&] { stages::filterDetail(img, grad, r(Rect(0, 0, 5, 5)), dst, 2.0, 0.1, 6); }, "radius");
    expectErrorMentioning([&] { stages::filterDetail(img, grad.colRange(0, 6), r, dst, 2.0, 0.1, 6); }, "gtheta");
    expectErrorMentioning([&] { stages::gradientSpread(grad, 1, -2.0); }, "radius");
}

TEST(Trilateral_BadInput, read_rejects_bad_files)
{
    FileStorage fs(".yml", FileStorage::WRITE | FileStorage::MEMORY);
    fs << "filter" << "{" << "name" << "something.else" << "}";
    const std::string text = fs.releaseAndGetString();
    FileStorage in(text, FileStorage::READ | FileStorage::MEMORY);
    Ptr<TrilateralFilter> f = createTrilateralFilter();
    EXPECT_THROW(f->read(in["filter"]), cv::Exception);

    FileStorage fs2(".yml", FileStorage::WRITE | FileStorage::MEMORY);
    fs2 << "filter" << "{" << "name" << f->getDefaultName() << "sigmaSpace" << 4.0 << "beta" << 3.0
        << "tuning" << 1 << "sigmaGradient" << 0.0 << "regionThreshold" << 0.0 << "sigmaRange" << 0.0 << "}";
    FileStorage in2(fs2.releaseAndGetString(), FileStorage::READ | FileStorage::MEMORY);
    expectErrorMentioning([&] { f->read(in2["filter"]); }, "beta");
}

}} // namespace
