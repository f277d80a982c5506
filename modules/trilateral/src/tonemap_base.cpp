// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The base layers of TonemapTrilateral: the trilateral filter at reduced resolution brought back
// through its tilted planes, and the Durand-Dorsey bilateral baseline.

#include "precomp.hpp"
#include "tonemap_base.hpp"

#include "opencv2/core/hal/hal.hpp"
#include "opencv2/imgproc.hpp"

namespace cv {
namespace trilateral {
namespace impl {

double msSince(int64 t0)
{
    return (double)(getTickCount() - t0) * 1000.0 / getTickFrequency();
}

namespace {

//! Uniform cubic B-spline weights of the samples at -1-t, -t, 1-t, 2-t (t in [0, 1)); they sum to 1
//! and vanish at distance 2, so the set of 4 samples can change without a seam.
void cubicBSpline(double t, float w[4])
{
    const double t2 = t * t, t3 = t2 * t, s = 1.0 - t;
    w[0] = (float)(s * s * s / 6.0);
    w[1] = (float)((3.0 * t3 - 6.0 * t2 + 4.0) / 6.0);
    w[2] = (float)((-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0);
    w[3] = (float)(t3 / 6.0);
}

float minmod(float a, float b, float c)
{
    if (a > 0 && b > 0 && c > 0)
        return std::min(a, std::min(b, c));
    if (a < 0 && b < 0 && c < 0)
        return std::max(a, std::max(b, c));
    return 0.f;
}

/** Reduces log luminance by square cells of `factor` pixels (smaller at the right and bottom
borders): each sample is the mean of the values of its cell that lie within `range` of the cell's
median. A plain average would put a sample of intermediate value on every edge, and the
forward-difference gradient on both sides of it would then be half the step: close enough to the
gradient range to tilt the neighbours' planes towards the other side.

The values more than `range` above and below the median go to `minority` (CV_32FC4: mean above,
share of the cell above, mean below, share below; a share of 0 has a mean of 0). */
void reduceRobust(const Mat& src, Mat& dst, Mat& minority, int factor, double range)
{
    const int W = src.cols, H = src.rows;
    dst.create((H + factor - 1) / factor, (W + factor - 1) / factor, CV_32FC1);
    minority.create(dst.size(), CV_32FC4);
    parallel_for_(Range(0, dst.rows), [&](const Range& rows) {
        std::vector<float> cell;
        for (int i = rows.start; i < rows.end; i++)
        {
            const int y0 = i * factor, y1 = std::min(H, y0 + factor);
            float* out = dst.ptr<float>(i);
            Vec4f* mino = minority.ptr<Vec4f>(i);
            for (int j = 0; j < dst.cols; j++)
            {
                const int x0 = j * factor, x1 = std::min(W, x0 + factor);
                cell.clear();
                for (int y = y0; y < y1; y++)
                {
                    const float* p = src.ptr<float>(y);
                    cell.insert(cell.end(), p + x0, p + x1);
                }
                const size_t mid = cell.size() / 2;
                std::nth_element(cell.begin(), cell.begin() + (ptrdiff_t)mid, cell.end());
                const float median = cell[mid];
                double sum = 0, sumAbove = 0, sumBelow = 0;
                int n = 0, nAbove = 0, nBelow = 0;
                for (float v : cell)
                {
                    if (v - median > range)
                    {
                        sumAbove += v;
                        nAbove++;
                    }
                    else if (median - v > range)
                    {
                        sumBelow += v;
                        nBelow++;
                    }
                    else
                    {
                        sum += v;
                        n++;
                    }
                }
                out[j] = (float)(sum / n);   // n >= 1: the median itself
                const double count = (double)cell.size();
                mino[j] = Vec4f(nAbove ? (float)(sumAbove / nAbove) : 0.f, (float)(nAbove / count),
                                nBelow ? (float)(sumBelow / nBelow) : 0.f, (float)(nBelow / count));
            }
        }
    });
}

//! Centre of reduced sample `j` along an axis of `n` pixels, in pixels (the last cell may be short).
double cellCentre(int j, int factor, int n)
{
    const int x0 = j * factor, x1 = std::min(n, x0 + factor);
    return 0.5 * (x0 + x1 - 1);
}

/** The tilt of every reduced-resolution plane: the filter's smoothed gradient, limited per axis by
the smoothed gradients of the two neighbours along that axis (minmod). Next to a step the forward
difference, and so G_theta, holds the step; such a plane, evaluated a sample away, would reach
the far side of the edge, and a noisy estimate would bias every pixel near the edge. */
Mat planeSlopes(const Mat& gtheta, Size size)
{
    const int w = size.width, h = size.height;
    Mat slopes(size, CV_32FC2, Scalar::all(0));
    if (gtheta.empty())   // a single sample
        return slopes;
    // The filter drops axes of size 1: a one-row or one-column signal has a single component.
    const int D = gtheta.channels();
    const int ax = w > 1 ? 0 : -1, ay = h > 1 ? (w > 1 ? 1 : 0) : -1;
    CV_Assert(D == (ax >= 0) + (ay >= 0));
    const Mat g = gtheta.reshape(D, h);
    for (int i = 0; i < h; i++)
    {
        const float* G = g.ptr<float>(i);
        const float* up = g.ptr<float>(std::max(i - 1, 0));
        const float* down = g.ptr<float>(std::min(i + 1, h - 1));
        Vec2f* S = slopes.ptr<Vec2f>(i);
        for (int j = 0; j < w; j++)
        {
            if (ax >= 0)
                S[j][0] = minmod(G[std::max(j - 1, 0) * D + ax], G[j * D + ax], G[std::min(j + 1, w - 1) * D + ax]);
            if (ay >= 0)
                S[j][1] = minmod(up[j * D + ay], G[j * D + ay], down[j * D + ay]);
        }
    }
    return slopes;
}

} // namespace

void upsampleTiltedPlanes(const Mat& lowBase, const Mat& lowSlopes, const Mat& lowMinority, const Mat& guide,
                          int factor, Mat& base, double sigmaRange, double selfWeight)
{
    CV_Assert(lowBase.type() == CV_32FC1 && lowSlopes.type() == CV_32FC2 && lowMinority.type() == CV_32FC4 &&
              guide.type() == CV_32FC1);
    CV_Assert(lowBase.size() == lowSlopes.size() && lowBase.size() == lowMinority.size());
    const int W = guide.cols, H = guide.rows, w = lowBase.cols, h = lowBase.rows;
    CV_Assert(w == (W + factor - 1) / factor && h == (H + factor - 1) / factor);

    // Per column: the 4 reduced-resolution columns around it (clamped, with weight 0 outside the
    // image), their B-spline weights on the regular grid, and the pixel's offset from each cell's
    // actual centre in reduced samples, so that a plane is evaluated exactly where the pixel is.
    std::vector<int> colIndex(4 * (size_t)W);
    std::vector<float> colWeight(4 * (size_t)W), colOffset(4 * (size_t)W);
    for (int x = 0; x < W; x++)
    {
        const double u = (x - 0.5 * (factor - 1)) / factor;
        const int j0 = cvFloor(u);
        float wt[4];
        cubicBSpline(u - j0, wt);
        for (int k = 0; k < 4; k++)
        {
            const int j = j0 - 1 + k;
            const bool inside = j >= 0 && j < w;
            colIndex[(size_t)k * W + x] = std::min(std::max(j, 0), w - 1);
            colWeight[(size_t)k * W + x] = inside ? wt[k] : 0.f;
            colOffset[(size_t)k * W + x] = inside ? (float)((x - cellCentre(j, factor, W)) / factor) : 0.f;
        }
    }
    // Per tap column: the runs of pixels that read the same reduced column, so that the minority
    // samples are evaluated only where a cell has some (roughly 10% to 60% of the cells of a
    // photograph).
    struct Run
    {
        int x0, x1, j;
    };
    std::vector<Run> runs[4];
    for (int k = 0; k < 4; k++)
    {
        const int* idx = &colIndex[(size_t)k * W];
        for (int x0 = 0, x1; x0 < W; x0 = x1)
        {
            for (x1 = x0 + 1; x1 < W && idx[x1] == idx[x0]; x1++) {}
            runs[k].push_back({ x0, x1, idx[x0] });
        }
    }

    base.create(H, W, CV_32FC1);
    const float negInv = (float)(-1.0 / (2.0 * sigmaRange * sigmaRange));
    const float self = (float)selfWeight;
    // Rows are independent: the result does not depend on the number of threads.
    parallel_for_(Range(0, H), [&](const Range& rows) {
        std::vector<float> plane(W), weight(W), minority(2 * (size_t)W), accW(W), accP(W);
        for (int y = rows.start; y < rows.end; y++)
        {
            const double v = (y - 0.5 * (factor - 1)) / factor;
            const int i0 = cvFloor(v);
            float wv[4];
            cubicBSpline(v - i0, wv);
            const float* L = guide.ptr<float>(y);
            for (int x = 0; x < W; x++)
            {
                accW[x] = self;
                accP[x] = self * L[x];
            }
            for (int a = 0; a < 4; a++)
            {
                const int i = i0 - 1 + a;
                if (i < 0 || i >= h)
                    continue;
                const float dv = (float)((y - cellCentre(i, factor, H)) / factor);
                const float* B = lowBase.ptr<float>(i);
                const Vec2f* S = lowSlopes.ptr<Vec2f>(i);
                const Vec4f* M = lowMinority.ptr<Vec4f>(i);
                for (int b = 0; b < 4; b++)
                {
                    const int* idx = &colIndex[(size_t)b * W];
                    const float* du = &colOffset[(size_t)b * W];
                    const float* cw = &colWeight[(size_t)b * W];
                    for (int x = 0; x < W; x++)
                    {
                        const int j = idx[x];
                        const float p = B[j] + S[j][0] * du[x] + S[j][1] * dv;
                        const float d = L[x] - p;
                        plane[x] = p;
                        weight[x] = d * d * negInv;
                    }
                    hal::exp32f(weight.data(), weight.data(), W);
                    // The plane speaks for the cell's majority, each minority sample for its share.
                    for (int x = 0; x < W; x++)
                    {
                        const Vec4f& m = M[idx[x]];
                        const float wp = wv[a] * cw[x] * (1.f - m[1] - m[3]) * weight[x];
                        accW[x] += wp;
                        accP[x] += wp * plane[x];
                    }
                    int n = 0;
                    for (const Run& r : runs[b])
                    {
                        const Vec4f& m = M[r.j];
                        if (m[1] == 0.f && m[3] == 0.f)
                            continue;
                        for (int x = r.x0; x < r.x1; x++)
                        {
                            const float da = L[x] - m[0], db = L[x] - m[2];
                            minority[n++] = da * da * negInv;
                            minority[n++] = db * db * negInv;
                        }
                    }
                    hal::exp32f(minority.data(), minority.data(), n);
                    n = 0;
                    for (const Run& r : runs[b])
                    {
                        const Vec4f& m = M[r.j];
                        if (m[1] == 0.f && m[3] == 0.f)
                            continue;
                        for (int x = r.x0; x < r.x1; x++, n += 2)
                        {
                            const float sw = wv[a] * cw[x];
                            const float wa = sw * m[1] * minority[n], wb = sw * m[3] * minority[n + 1];
                            accW[x] += wa + wb;
                            accP[x] += wa * m[0] + wb * m[2];
                        }
                    }
                }
            }
            float* out = base.ptr<float>(y);
            for (int x = 0; x < W; x++)
                out[x] = accP[x] / accW[x];
        }
    });
}

int trilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double beta, double sigmaRange,
                    double& reducedMs, double& upsampleMs)
{
    CV_Assert(logLum.type() == CV_32FC1);
    const int64 t0 = getTickCount();
    // An integer factor keeps the cells square and aligned with the pixels.
    const int factor = std::max(1, cvRound(sigmaSpace / kReducedSigma));
    Mat lowLum, lowMinority;
    if (factor > 1)
        reduceRobust(logLum, lowLum, lowMinority, factor, sigmaRange);
    else
        lowLum = logLum;
    const double sigma = sigmaSpace / factor;

    // sigma_s_theta and R: Eq. 11, but never below the gradient change that texture of contrast
    // sigma_s makes between neighbouring reduced samples (see TonemapTrilateral).
    const double spread = stages::deriveParams(lowLum, sigma, beta, TRILATERAL_TUNING_PAPER).gradientSpread;
    const double gradientRange = std::max(beta * spread, kGradientRangeFactor * sigmaRange / sigma);
    Ptr<TrilateralFilter> filter = createTrilateralFilter(sigma, beta, TRILATERAL_TUNING_PAPER);
    filter->setSigmaGradient(gradientRange);
    filter->setRegionThreshold(gradientRange);
    filter->setSigmaRange(sigmaRange);
    Mat lowBase, gtheta;
    filter->filter(lowLum, factor > 1 ? lowBase : base);
    if (factor == 1)
    {
        reducedMs = msSince(t0);
        upsampleMs = 0;
        return factor;
    }
    filter->getSmoothedGradient(gtheta);
    const Mat slopes = planeSlopes(gtheta, lowBase.size());
    reducedMs = msSince(t0);

    const int64 t1 = getTickCount();
    // The centre tap's share of the full-resolution filter's domain weights.
    const double selfWeight = 1.0 / (2.0 * CV_PI * sigmaSpace * sigmaSpace);
    upsampleTiltedPlanes(lowBase, slopes, lowMinority, logLum, factor, base, sigmaRange, selfWeight);
    upsampleMs = msSince(t1);
    return factor;
}

void bilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double sigmaRange)
{
    CV_Assert(logLum.type() == CV_32FC1);
    // d = -1: OpenCV's own window, radius round(1.5 sigmaSpace).
    bilateralFilter(logLum, base, -1, sigmaRange, sigmaSpace, BORDER_REFLECT);
}

}}} // namespace cv::trilateral::impl
