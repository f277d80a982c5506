// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The tiled mode gives exactly the untiled result: tiles smaller than their halos, tiles that end
// at the border, tiles across the work chunks of a line, N-D signals, missing samples, both modes.

#include "test_precomp.hpp"
#include "test_signal_common.hpp"

namespace opencv_test { namespace {

/** Tilted planes with steps between them, plus noise: the regions take every size, so every
stage's reach is exercised. Values in [0, 1], times 255 for integer depths. */
Mat structuredSignal(const std::vector<int>& sizes, int type, uint64 seed)
{
    const int cn = CV_MAT_CN(type), depth = CV_MAT_DEPTH(type);
    Mat m((int)sizes.size(), sizes.data(), CV_64FC(cn));
    RNG rng(seed);
    const size_t n = m.total();
    std::vector<int> idx(sizes.size());
    for (size_t i = 0; i < n; i++)
    {
        size_t r = i;
        for (int a = (int)sizes.size() - 1; a >= 0; a--)
        {
            idx[a] = (int)(r % sizes[a]);
            r /= sizes[a];
        }
        double u = 0, s = 0;
        for (size_t a = 0; a < sizes.size(); a++)
        {
            const double t = (idx[a] + 0.5) / sizes[a];
            u += (a + 1) * t;
            s += (a % 2 ? -0.3 : 0.4) * t;
        }
        const int piece = (int)std::floor(u * 2.5);
        for (int c = 0; c < cn; c++)
        {
            double v = 0.3 + 0.2 * (piece % 3) + (piece % 2 ? s : -s) * 0.5 + 0.05 * c;
            v += rng.gaussian(0.02);
            m.ptr<double>()[i * cn + c] = std::min(1.0, std::max(0.0, v));
        }
    }
    Mat out;
    m.convertTo(out, depth, depth == CV_8U ? 255.0 : depth == CV_16U ? 65535.0 : 1.0);
    return out;
}

void expectTiledEqualsUntiled(const Mat& src, double sigma, int tile, bool fast)
{
    SCOPED_TRACE(cv::format("%s dims %d sigma %g tile %d fast %d", typeToString(src.type()).c_str(), src.dims,
                            sigma, tile, (int)fast));
    Ptr<TrilateralFilter> whole = createTrilateralFilter(sigma), tiled = createTrilateralFilter(sigma);
    whole->setFast(fast);
    tiled->setFast(fast);
    tiled->setTileSize(tile);
    Mat a, b;
    whole->filter(src, a);
    tiled->filter(src, b);
    // The parameters come from the same statistics, bit for bit.
    const TrilateralParams pa = whole->getUsedParams(), pb = tiled->getUsedParams();
    EXPECT_EQ(pa.gradientSpread, pb.gradientSpread);
    EXPECT_EQ(pa.noiseSigma, pb.noiseSigma);
    EXPECT_EQ(pa.sigmaGradient, pb.sigmaGradient);
    EXPECT_EQ(pa.windowRadius, pb.windowRadius);
    ASSERT_EQ(a.dims, b.dims);
    EXPECT_EQ(maxAbsDiff(a, b), 0.0);
    // The free function takes the same path.
    Mat c;
    trilateralFilter(src, c, sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE, fast, tile);
    EXPECT_EQ(maxAbsDiff(a, c), 0.0);
}

TEST(Trilateral_Tiled, image_equals_untiled)
{
    // Sizes that are not multiples of the tiles, so that the last tiles are short; tiles smaller
    // than their halo (2 * windowRadius + 1 = 19 at sigma 3) and tiles of one sample.
    for (int type : {CV_32FC1, CV_8UC3, CV_64FC2, CV_16UC1})
    {
        const Mat src = structuredSignal({83, 121}, type, 1 + type);
        for (int tile : {16, 37, 100})
            expectTiledEqualsUntiled(src, 3.0, tile, false);
    }
    expectTiledEqualsUntiled(structuredSignal({23, 31}, CV_32FC1, 5), 1.5, 1, false);
}

TEST(Trilateral_Tiled, fast_mode_equals_untiled)
{
    for (int type : {CV_32FC1, CV_32FC3})
    {
        const Mat src = structuredSignal({90, 110}, type, 7 + type);
        for (int tile : {20, 64})
            expectTiledEqualsUntiled(src, 4.0, tile, true);
    }
}

TEST(Trilateral_Tiled, long_lines_across_work_chunks)
{
    // Lines longer than a work chunk (1024 samples), cut by tiles at other places: the kernels'
    // blocked and per-tap loops must give every sample the same result.
    expectTiledEqualsUntiled(structuredSignal({6, 2600}, CV_32FC1, 3), 2.0, 700, false);
    expectTiledEqualsUntiled(structuredSignal({1, 5000}, CV_32FC1, 4), 3.0, 333, false);
    expectTiledEqualsUntiled(structuredSignal({1, 5000}, CV_64FC1, 4), 3.0, 1500, true);
}

TEST(Trilateral_Tiled, volumes_and_signals_equal_untiled)
{
    expectTiledEqualsUntiled(structuredSignal({17, 22, 26}, CV_32FC1, 9), 2.0, 8, false);
    expectTiledEqualsUntiled(structuredSignal({17, 22, 26}, CV_8UC2, 10), 1.5, 11, true);
    expectTiledEqualsUntiled(structuredSignal({9, 10, 11, 12}, CV_32FC1, 11), 1.0, 5, false);
    expectTiledEqualsUntiled(structuredSignal({1, 3000}, CV_16UC1, 12), 5.0, 256, false);
    Mat column = structuredSignal({1, 900}, CV_32FC1, 13).t();   // Nx1
    expectTiledEqualsUntiled(column.clone(), 2.5, 50, false);
}

TEST(Trilateral_Tiled, missing_samples_equal_untiled)
{
    Mat src = structuredSignal({70, 90}, CV_32FC3, 14);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    src.at<Vec3f>(5, 5)[1] = nan;       // in the first tile only
    src.at<Vec3f>(33, 64)[0] = inf;     // near a tile corner
    src.at<Vec3f>(69, 89)[2] = -inf;    // the last sample
    for (int y = 40; y < 44; y++)
        src.at<Vec3f>(y, 20) = Vec3f(nan, nan, nan);
    for (int tile : {16, 32})
    {
        expectTiledEqualsUntiled(src, 2.0, tile, false);
        expectTiledEqualsUntiled(src, 2.0, tile, true);
    }
    // A width of 96 floats, a multiple of two cache lines: the gradient pair smoothing then reads
    // copies of the gradient and validity planes at a longer line stride, while most tiles' boxes
    // (widths 45 to 93) are read in place.
    Mat gray = structuredSignal({50, 96}, CV_32FC1, 16);
    gray.at<float>(7, 40) = nan;
    gray.at<float>(30, 95) = inf;
    for (int tile : {16, 40})
        expectTiledEqualsUntiled(gray, 2.0, tile, false);
}

TEST(Trilateral_Tiled, both_tunings_and_overrides)
{
    const Mat src = structuredSignal({60, 75}, CV_32FC1, 15);
    Ptr<TrilateralFilter> whole = createTrilateralFilter(2.5, 0.2, TRILATERAL_TUNING_PAPER);
    whole->setMaxRegionLevel(2);
    whole->setSigmaRange(0.03);
    Ptr<TrilateralFilter> tiled = createTrilateralFilter(2.5, 0.2, TRILATERAL_TUNING_PAPER);
    tiled->setMaxRegionLevel(2);
    tiled->setSigmaRange(0.03);
    tiled->setTileSize(25);
    Mat a, b;
    whole->filter(src, a);
    tiled->filter(src, b);
    EXPECT_EQ(maxAbsDiff(a, b), 0.0);
}

TEST(Trilateral_Tiled, in_place_and_roi)
{
    const Mat src = structuredSignal({50, 64}, CV_32FC1, 16);
    Mat expected;
    trilateralFilter(src, expected, 2.0);
    Mat inplace = src.clone();
    trilateralFilter(inplace, inplace, 2.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE, false, 16);
    EXPECT_EQ(maxAbsDiff(inplace, expected), 0.0);
    Mat big(70, 90, CV_32FC1, Scalar(0));
    src.copyTo(big(Rect(13, 9, 64, 50)));
    Mat roiOut;
    trilateralFilter(big(Rect(13, 9, 64, 50)), roiOut, 2.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE, false, 16);
    EXPECT_EQ(maxAbsDiff(roiOut, expected), 0.0);
    // An output ROI of a larger image.
    Mat target(80, 80, CV_32FC1, Scalar(-1));
    Mat view = target(Rect(3, 4, 64, 50));
    trilateralFilter(src, view, 2.0, 0.15, TRILATERAL_TUNING_NOISE_AWARE, false, 16);
    EXPECT_EQ(maxAbsDiff(view, expected), 0.0);
    EXPECT_EQ(target.at<float>(0, 0), -1.f);
}

TEST(Trilateral_Tiled, maps_only_without_tiles)
{
    const Mat src = structuredSignal({40, 50}, CV_32FC1, 17);
    Ptr<TrilateralFilter> f = createTrilateralFilter(2.0);
    Mat out, g, r;
    f->setTileSize(64);   // one tile holds the whole signal: the untiled filter, with its maps
    f->filter(src, out);
    f->getSmoothedGradient(g);
    f->getRegionRadius(r);
    EXPECT_FALSE(g.empty());
    EXPECT_FALSE(r.empty());
    f->setTileSize(16);
    f->filter(src, out);
    f->getSmoothedGradient(g);
    f->getRegionRadius(r);
    EXPECT_TRUE(g.empty());
    EXPECT_TRUE(r.empty());
    EXPECT_EQ(f->getTileSize(), 16);
}

}} // namespace
