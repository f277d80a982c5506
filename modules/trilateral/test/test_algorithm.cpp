// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// TrilateralFilter as an Algorithm: parameters, persistence, overrides and the maps of a call.

#include "test_precomp.hpp"

namespace opencv_test { namespace {

Mat testImage()
{
    Mat img(48, 64, CV_32FC1);
    RNG rng(3);
    rng.fill(img, RNG::UNIFORM, 0, 1);
    GaussianBlur(img, img, Size(0, 0), 2.0);
    img.colRange(32, 64) += 2.0;   // a step for the regions to stop at
    return img;
}

TEST(Trilateral_Algorithm, free_function_and_class_agree)
{
    const Mat img = testImage();
    Mat a, b;
    trilateralFilter(img, a, 3.0, 0.12, TRILATERAL_TUNING_PAPER);
    Ptr<TrilateralFilter> f = createTrilateralFilter(3.0, 0.12, TRILATERAL_TUNING_PAPER);
    f->filter(img, b);
    EXPECT_EQ(cv::norm(a, b, NORM_INF), 0.0);
    EXPECT_EQ(f->getSigmaSpace(), 3.0);
    EXPECT_EQ(f->getBeta(), 0.12);
    EXPECT_EQ(f->getTuning(), (int)TRILATERAL_TUNING_PAPER);
}

TEST(Trilateral_Algorithm, used_params_and_maps)
{
    const Mat img = testImage();
    Ptr<TrilateralFilter> f = createTrilateralFilter(3.0);
    EXPECT_EQ(f->getUsedParams().windowRadius, 0);   // nothing filtered yet
    Mat g, r, dst;
    f->getSmoothedGradient(g);
    EXPECT_TRUE(g.empty());
    f->filter(img, dst);
    const TrilateralParams used = f->getUsedParams();
    const TrilateralParams derived = stages::deriveParams(img, 3.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE);
    EXPECT_EQ(used.sigmaGradient, derived.sigmaGradient);
    EXPECT_EQ(used.regionThreshold, derived.regionThreshold);
    EXPECT_EQ(used.sigmaRange, derived.sigmaRange);
    EXPECT_EQ(used.windowRadius, 9);
    EXPECT_EQ(used.maxRegionLevel, 4);

    f->getSmoothedGradient(g);
    ASSERT_EQ(g.type(), CV_32FC2);
    ASSERT_EQ(g.size(), img.size());
    // G_theta is (d/dx, d/dy): on the step column it points along x.
    const Vec2f atStep = g.at<Vec2f>(24, 31);
    EXPECT_GT(atStep[0], 1.0f);
    EXPECT_LT(std::abs(atStep[1]), 0.2f);

    f->getRegionRadius(r);
    ASSERT_EQ(r.type(), CV_32SC1);
    double mn, mx;
    minMaxLoc(r, &mn, &mx);
    EXPECT_GE(mn, 0);
    EXPECT_LE(mx, used.windowRadius);
    // Beside the step the region cannot reach across it.
    EXPECT_LE(r.at<int>(24, 30), 1);
    EXPECT_GT(mean(r)[0], 2.0);
}

TEST(Trilateral_Algorithm, overrides_replace_derived_values)
{
    const Mat img = testImage();
    Ptr<TrilateralFilter> f = createTrilateralFilter(2.0);
    f->setSigmaGradient(0.3);
    Mat dst;
    f->filter(img, dst);
    // The paper's ties follow the override.
    EXPECT_EQ(f->getUsedParams().sigmaGradient, 0.3);
    EXPECT_GE(f->getUsedParams().regionThreshold, 0.3);
    EXPECT_GE(f->getUsedParams().sigmaRange, 0.3);
    f->setRegionThreshold(0.05);
    f->setSigmaRange(0.07);
    f->setMaxRegionLevel(1);
    f->filter(img, dst);
    EXPECT_EQ(f->getUsedParams().regionThreshold, 0.05);
    EXPECT_EQ(f->getUsedParams().sigmaRange, 0.07);
    EXPECT_EQ(f->getUsedParams().maxRegionLevel, 1);
    Mat r;
    f->getRegionRadius(r);
    double mx;
    minMaxLoc(r, nullptr, &mx);
    EXPECT_LE(mx, 1);

    // Level 0 leaves only the centre sample in every window: the output is the input.
    f->setMaxRegionLevel(0);
    f->filter(img, dst);
    EXPECT_EQ(cv::norm(img, dst, NORM_INF), 0.0);
}

TEST(Trilateral_Algorithm, write_read_round_trip)
{
    Ptr<TrilateralFilter> f = createTrilateralFilter(5.5, 0.18, TRILATERAL_TUNING_PAPER);
    f->setSigmaGradient(0.25);
    f->setRegionThreshold(0.125);
    f->setSigmaRange(2.0);
    f->setMaxRegionLevel(3);
    f->setFast(true);
    f->setTileSize(300);
    FileStorage fs(".yml", FileStorage::WRITE | FileStorage::MEMORY);
    fs << "trilateral" << "{";
    f->write(fs);
    fs << "}";
    const std::string text = fs.releaseAndGetString();
    FileStorage in(text, FileStorage::READ | FileStorage::MEMORY);
    Ptr<TrilateralFilter> g = createTrilateralFilter();
    g->read(in["trilateral"]);
    EXPECT_EQ(g->getSigmaSpace(), 5.5);
    EXPECT_EQ(g->getBeta(), 0.18);
    EXPECT_EQ(g->getTuning(), (int)TRILATERAL_TUNING_PAPER);
    EXPECT_EQ(g->getSigmaGradient(), 0.25);
    EXPECT_EQ(g->getRegionThreshold(), 0.125);
    EXPECT_EQ(g->getSigmaRange(), 2.0);
    EXPECT_EQ(g->getMaxRegionLevel(), 3);
    EXPECT_TRUE(g->getFast());
    EXPECT_EQ(g->getTileSize(), 300);
    EXPECT_EQ(g->getDefaultName(), "opencv_trilateral_TrilateralFilter");
    // A file written before the fast and tiled modes leaves them at the defaults of a new filter.
    FileStorage old("%YAML:1.0\nf: { name: opencv_trilateral_TrilateralFilter, sigmaSpace: 2., beta: 0.15, "
                    "tuning: 1, sigmaGradient: 0., regionThreshold: 0., sigmaRange: 0., maxRegionLevel: -1 }\n",
                    FileStorage::READ | FileStorage::MEMORY);
    Ptr<TrilateralFilter> h = createTrilateralFilter();
    h->read(old["f"]);
    EXPECT_EQ(h->getSigmaSpace(), 2.0);
    EXPECT_FALSE(h->getFast());
    EXPECT_EQ(h->getTileSize(), 0);
}

TEST(Trilateral_Algorithm, noise_estimate)
{
    RNG rng(9);
    Mat noise(200, 300, CV_32F);
    rng.fill(noise, RNG::NORMAL, 0, 2.0);
    EXPECT_NEAR(stages::estimateNoise(noise), 2.0, 0.1);
    // A plane, even a steep one, adds nothing; texture separable along the axes neither.
    Mat plane(200, 300, CV_32F);
    for (int y = 0; y < plane.rows; y++)
        for (int x = 0; x < plane.cols; x++)
            plane.at<float>(y, x) = 0.5f * x - 0.25f * y + (float)std::sin(x * 0.3) + (float)std::cos(y * 0.7);
    EXPECT_LT(stages::estimateNoise(plane), 1e-3);
    EXPECT_NEAR(stages::estimateNoise(plane + noise), 2.0, 0.15);
    int sz[] = {20, 30, 40};
    Mat vol(3, sz, CV_64F);
    rng.fill(vol, RNG::NORMAL, 10, 0.5);
    EXPECT_NEAR(stages::estimateNoise(vol), 0.5, 0.05);
    Mat row(1, 5000, CV_32F);
    rng.fill(row, RNG::NORMAL, 0, 1.0);
    EXPECT_NEAR(stages::estimateNoise(row), 1.0, 0.06);
    // In 1-D every curvature reads as noise (documented): a clean sine of period 40 has second
    // differences of (2 pi / 40)^2 times its value, a median estimate of about 0.0106.
    Mat sine(1, 2000, CV_64F);
    for (int x = 0; x < sine.cols; x++)
        sine.at<double>(x) = std::sin(2 * CV_PI * x / 40);
    EXPECT_NEAR(stages::estimateNoise(sine), 0.0106, 0.001);
}

}} // namespace
