// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The min-max stack (§3.2, Fig. 6) against brute force.

#include "test_precomp.hpp"

namespace opencv_test { namespace {

//! Brute-force min and max of every channel over the square of half-width h clipped to the field.
void bruteMinMax(const Mat& f, int h, Mat& mn, Mat& mx)
{
    std::vector<int> size;
    for (int i = 0; i < f.dims; i++)
        if (f.size[i] > 1) size.push_back(f.size[i]);
    const int D = (int)size.size(), K = f.channels();
    mn.create(f.dims, f.size.p, f.type());
    mx.create(f.dims, f.size.p, f.type());
    const float* src = f.ptr<float>();
    const size_t n = f.total();
    for (size_t i = 0; i < n; i++)
    {
        std::vector<int> c(D);
        size_t r = i;
        for (int a = D - 1; a >= 0; a--) { c[a] = (int)(r % size[a]); r /= size[a]; }
        for (int k = 0; k < K; k++)
        {
            float lo = FLT_MAX, hi = -FLT_MAX;
            std::vector<int> o(D, -h);
            for (;;)
            {
                size_t j = 0;
                bool inside = true;
                for (int a = 0; a < D; a++)
                {
                    const int p = c[a] + o[a];
                    inside = inside && p >= 0 && p < size[a];
                    j = j * size[a] + (size_t)std::max(p, 0);
                }
                if (inside)
                {
                    lo = std::min(lo, src[j * K + k]);
                    hi = std::max(hi, src[j * K + k]);
                }
                int a = D - 1;
                while (a >= 0 && o[a] == h) { o[a] = -h; a--; }
                if (a < 0) break;
                o[a]++;
            }
            mn.ptr<float>()[i * K + k] = lo;
            mx.ptr<float>()[i * K + k] = hi;
        }
    }
}

TEST(Trilateral_MinMaxStack, level_radii_follow_the_recursion)
{
    // Level k holds the min/max of level k-1 at offsets 0 and +-2^(k-1): half-width 2^k - 1.
    EXPECT_EQ(stages::stackLevelRadius(0, 12), 0);
    EXPECT_EQ(stages::stackLevelRadius(1, 12), 1);
    EXPECT_EQ(stages::stackLevelRadius(2, 12), 3);
    EXPECT_EQ(stages::stackLevelRadius(3, 12), 7);
    EXPECT_EQ(stages::stackLevelRadius(4, 12), 12);   // clipped to the window
    EXPECT_EQ(stages::stackLevelRadius(9, 12), 12);
    EXPECT_EQ(stages::stackTopLevel(12), 4);
    EXPECT_EQ(stages::stackTopLevel(15), 4);
    EXPECT_EQ(stages::stackTopLevel(16), 5);
    EXPECT_EQ(stages::stackTopLevel(1), 1);
    EXPECT_EQ(stages::stackTopLevel(0), 0);
}

TEST(Trilateral_MinMaxStack, answers_min_max_queries_like_brute_force)
{
    RNG rng(42);
    const std::vector<std::vector<int> > shapes = {{1, 70}, {23, 31}, {7, 9, 11}, {3, 4, 5, 6}};
    for (const auto& shape : shapes)
        for (int K : {1, 3})
        {
            Mat f((int)shape.size(), shape.data(), CV_32FC(K));
            rng.fill(f, RNG::UNIFORM, -5, 5);
            for (int windowRadius : shape.size() > 3 ? std::vector<int>{3} : std::vector<int>{5, 9})
                for (int level = 0; level <= stages::stackTopLevel(windowRadius); level++)
                {
                    SCOPED_TRACE(cv::format("dims %d K %d radius %d level %d", (int)shape.size(), K, windowRadius, level));
                    Mat mn, mx, bmn, bmx;
                    stages::minMaxStackLevel(f, level, windowRadius, mn, mx);
                    bruteMinMax(f, stages::stackLevelRadius(level, windowRadius), bmn, bmx);
                    const int n = (int)(f.total() * K);
                    EXPECT_EQ(cv::norm(Mat(1, n, CV_32F, mn.data), Mat(1, n, CV_32F, bmn.data), NORM_INF), 0.0);
                    EXPECT_EQ(cv::norm(Mat(1, n, CV_32F, mx.data), Mat(1, n, CV_32F, bmx.data), NORM_INF), 0.0);
                }
        }
}

TEST(Trilateral_MinMaxStack, regions_like_brute_force_with_missing_samples)
{
    RNG rng(7);
    Mat g(29, 33, CV_32FC2);
    rng.fill(g, RNG::UNIFORM, 0, 1);
    GaussianBlur(g, g, Size(0, 0), 3.0);   // smooth, so that regions of several sizes occur
    Mat valid(g.size(), CV_8U, Scalar(1));
    valid.at<uchar>(14, 16) = 0;
    valid.at<uchar>(0, 0) = 0;
    const double R = 0.02;
    const int windowRadius = 9;
    Mat radius;
    stages::findRegions(g, R, windowRadius, stages::stackTopLevel(windowRadius), radius, valid);
    int sizesSeen[16] = {};
    for (int y = 0; y < g.rows; y++)
        for (int x = 0; x < g.cols; x++)
        {
            if (!valid.at<uchar>(y, x))
            {
                EXPECT_EQ(radius.at<int>(y, x), -1);
                continue;
            }
            const Vec2f c = g.at<Vec2f>(y, x);
            int best = 0;
            for (int level = 1; level <= stages::stackTopLevel(windowRadius); level++)
            {
                const int h = stages::stackLevelRadius(level, windowRadius);
                bool ok = true;
                for (int yy = std::max(0, y - h); yy <= std::min(g.rows - 1, y + h) && ok; yy++)
                    for (int xx = std::max(0, x - h); xx <= std::min(g.cols - 1, x + h) && ok; xx++)
                    {
                        if (!valid.at<uchar>(yy, xx)) continue;   // missing samples are neutral
                        const Vec2f v = g.at<Vec2f>(yy, xx);
                        ok = std::abs(v[0] - c[0]) <= R && std::abs(v[1] - c[1]) <= R;
                    }
                if (!ok) break;
                best = h;
            }
            ASSERT_EQ(radius.at<int>(y, x), best) << "at " << x << "," << y;
            sizesSeen[std::min(best, 15)]++;
        }
    int distinct = 0;
    for (int s : sizesSeen) distinct += s > 0;
    EXPECT_GE(distinct, 3);   // the field exercises several levels
}

TEST(Trilateral_MinMaxStack, max_level_caps_the_region)
{
    Mat g(20, 20, CV_32FC2, Scalar(0.5, 0.5));   // every region may grow to the window
    Mat radius;
    stages::findRegions(g, 0.0, 8, 2, radius);
    double mn, mx;
    minMaxLoc(radius, &mn, &mx);
    EXPECT_EQ(mn, 3);
    EXPECT_EQ(mx, 3);
    stages::findRegions(g, 0.0, 8, stages::stackTopLevel(8), radius);
    minMaxLoc(radius, &mn, &mx);
    EXPECT_EQ(mn, 8);
}

}} // namespace
