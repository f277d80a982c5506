// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The base layers of TonemapTrilateral: the trilateral filter at reduced resolution brought back
// through its tilted planes, and the Durand-Dorsey bilateral baseline.

#include "precomp.hpp"
#include "tonemap_base.hpp"
#include "stages_impl.hpp"
#include "window.hpp"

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

//! Centre of reduced sample `j` along an axis of `n` pixels, in pixels (the last cell may be short).
double cellCentre(int j, int factor, int n)
{
    const int x0 = j * factor, x1 = std::min(n, x0 + factor);
    return 0.5 * (x0 + x1 - 1);
}

/** Mean of the values of `group` within `range` of the group's median, and how many they are: a
minority of a cell is not one level (a narrow ramp puts pixels of many levels above the median),
and its sample must be the level of its largest part, not an average of several. */
void robustGroupMean(std::vector<float>& group, double range, float& mean, int& count)
{
    mean = 0.f;
    count = 0;
    if (group.empty())
        return;
    const float median = quantile(group, 0.5);
    double sum = 0;
    for (float v : group)
        if (std::abs(v - median) <= range)
        {
            sum += v;
            count++;
        }
    mean = (float)(sum / count);   // count >= 1: the median itself
}

//! Median over the samples of the gradient's norm (the typical gradient of the texture).
double medianGradient(const Layout& L, const Field<float>& grad)
{
    std::vector<float> g(L.total);
    for (size_t i = 0; i < L.total; i++)
    {
        float s = 0.f;
        for (int k = 0; k < grad.components; k++)
            s += grad.plane(k)[i] * grad.plane(k)[i];
        g[i] = std::sqrt(s);
    }
    return quantile(g, 0.5);
}

} // namespace

void reduceRobust(const Mat& src, int factor, double range, ReducedLuminance& dst)
{
    CV_Assert(src.type() == CV_32FC1 && factor >= 1);
    const int W = src.cols, H = src.rows;
    const Size low((W + factor - 1) / factor, (H + factor - 1) / factor);
    dst.mean.create(low, CV_32FC1);
    dst.minority.create(low, CV_32FC4);
    dst.slope.create(low, CV_32FC2);
    parallel_for_(Range(0, low.height), [&](const Range& rows) {
        std::vector<float> cell, above, below;
        for (int i = rows.start; i < rows.end; i++)
        {
            const int y0 = i * factor, y1 = std::min(H, y0 + factor);
            const double cy = 0.5 * (y0 + y1 - 1);
            float* out = dst.mean.ptr<float>(i);
            Vec4f* mino = dst.minority.ptr<Vec4f>(i);
            Vec2f* slope = dst.slope.ptr<Vec2f>(i);
            for (int j = 0; j < low.width; j++)
            {
                const int x0 = j * factor, x1 = std::min(W, x0 + factor);
                const double cx = 0.5 * (x0 + x1 - 1);
                cell.clear();
                for (int y = y0; y < y1; y++)
                {
                    const float* p = src.ptr<float>(y);
                    cell.insert(cell.end(), p + x0, p + x1);
                }
                const float median = quantile(cell, 0.5);

                // The cell's own pixels: the two minorities, and the least-squares slope of the
                // inliers (within range of the median).
                above.clear();
                below.clear();
                double n = 0, su = 0, sv = 0, suu = 0, svv = 0, sl = 0, slu = 0, slv = 0;
                for (int y = y0; y < y1; y++)
                {
                    const float* p = src.ptr<float>(y);
                    const double v = y - cy;
                    for (int x = x0; x < x1; x++)
                    {
                        const float l = p[x];
                        if (l - median > range)
                            above.push_back(l);
                        else if (median - l > range)
                            below.push_back(l);
                        else
                        {
                            const double u = x - cx;
                            n++;
                            su += u;
                            sv += v;
                            suu += u * u;
                            svv += v * v;
                            sl += l;
                            slu += l * u;
                            slv += l * v;
                        }
                    }
                }
                const double varU = suu - su * su / n, varV = svv - sv * sv / n;
                slope[j] = Vec2f(varU > 0 ? (float)((slu - sl * su / n) / varU) : 0.f,
                                 varV > 0 ? (float)((slv - sl * sv / n) / varV) : 0.f);
                float meanAbove, meanBelow;
                int nAbove, nBelow;
                robustGroupMean(above, range, meanAbove, nAbove);
                robustGroupMean(below, range, meanBelow, nBelow);
                const double count = (double)cell.size();
                mino[j] = Vec4f(meanAbove, (float)(nAbove / count), meanBelow, (float)(nBelow / count));

                // The sample: the inliers' mean under a tent of half-width `factor` around the
                // cell's centre (a linear B-spline, the partition of unity of the grid). A plain
                // cell mean aliases texture finer than the cells into a beat of the base. At the
                // borders the tent is narrowed to stay symmetric, so that a ramp's sample is its
                // value at the centre.
                const double tx = std::min((double)factor, std::min(cx + 1, W - cx));
                const double ty = std::min((double)factor, std::min(cy + 1, H - cy));
                const int xa = (int)std::floor(cx - tx) + 1, xb = (int)std::ceil(cx + tx) - 1;
                const int ya = (int)std::floor(cy - ty) + 1, yb = (int)std::ceil(cy + ty) - 1;
                double sw = 0, swl = 0;
                for (int y = ya; y <= yb; y++)
                {
                    const float* p = src.ptr<float>(y);
                    const double wy = ty - std::abs(y - cy);
                    for (int x = xa; x <= xb; x++)
                    {
                        const float l = p[x];
                        if (std::abs(l - median) <= range)
                        {
                            const double w = wy * (tx - std::abs(x - cx));
                            sw += w;
                            swl += w * l;
                        }
                    }
                }
                out[j] = (float)(swl / sw);   // sw > 0: the median pixel is within the tent
            }
        }
    });
}

void reducedTrilateral(const Mat& lowLum, double sigma, double beta, double sigmaRange, Mat& base, Mat& gtheta)
{
    CV_Assert(lowLum.type() == CV_32FC1);
    const Mat src = lowLum.isContinuous() ? lowLum : lowLum.clone();
    const Layout L = Layout::of(src);
    if (L.ndims == 0)
    {
        // A single sample is its own base and has no tilt.
        src.copyTo(base);
        gtheta.release();
        return;
    }
    // The log luminance is finite everywhere, so no sample is missing.
    Field<float> I, valid;
    I.wrap(const_cast<float*>(src.ptr<float>()), 1, L.total);
    Field<float> G, radius, out;
    TrilateralParams P;
    {
        Field<float> grad;
        forwardGradientField(L, I, valid, grad);
        // sigma_s_theta and R: Eq. 11, but never below the gradient change that texture of
        // contrast kGradientRangeFactor * sigma_s makes across sigma_c, nor below the typical
        // gradient of the texture left in the samples (see TonemapTrilateral).
        const double spread = gradientSpreadField(L, grad, 1, valid, sigma);
        const double range = std::max(beta * spread, kGradientRangeFactor * sigmaRange / sigma);
        const double texture = medianGradient(L, grad);
        TrilateralParams overrides;
        overrides.sigmaGradient = std::max(range, kTextureGradientFactor * texture);
        overrides.regionThreshold = std::max(range, texture);
        overrides.sigmaRange = sigmaRange;
        P = deriveParamsFromStats(L.ndims, sigma, beta, TRILATERAL_TUNING_PAPER, spread, 0.0,
                                  windowRadiusFor(L, sigma), overrides);
        smoothGradientField(L, grad, 1, valid, P.sigmaSpace, P.sigmaGradient, P.windowRadius, G);
    }
    findRegionsField(L, G, valid, P.regionThreshold, P.windowRadius, P.maxRegionLevel, radius);
    filterDetailField(L, I, G, radius, valid, P.sigmaSpace, P.sigmaRange, P.windowRadius, out);
    Mat(src.size(), CV_32FC1, out.data).copyTo(base);
    planarToMat(G, src, gtheta);
}

Mat planeSlopes(const Mat& lowBase, const Mat& gtheta, const Mat& cellSlope, int factor)
{
    const int w = lowBase.cols, h = lowBase.rows;
    Mat slopes(lowBase.size(), CV_32FC2, Scalar::all(0));
    // The filter drops axes of size 1: a one-row or one-column signal has a single component.
    const int D = gtheta.empty() ? 0 : gtheta.channels();
    const int ax = w > 1 ? 0 : -1, ay = h > 1 ? (w > 1 ? 1 : 0) : -1;
    CV_Assert(D == (ax >= 0) + (ay >= 0));
    const Mat g = D > 0 ? gtheta.reshape(D, h) : Mat();
    for (int i = 0; i < h; i++)
    {
        const float* B = lowBase.ptr<float>(i);
        const float* up = lowBase.ptr<float>(std::max(i - 1, 0));
        const float* down = lowBase.ptr<float>(std::min(i + 1, h - 1));
        const Vec2f* C = cellSlope.ptr<Vec2f>(i);
        Vec2f* S = slopes.ptr<Vec2f>(i);
        for (int j = 0; j < w; j++)
            for (int a = 0; a < 2; a++)
            {
                const int comp = a == 0 ? ax : ay;
                if (comp < 0)
                    continue;
                const int pos = a == 0 ? j : i, n = a == 0 ? w : h;
                const float prev = a == 0 ? (j > 0 ? B[j - 1] : 0.f) : up[j];
                const float next = a == 0 ? (j + 1 < w ? B[j + 1] : 0.f) : down[j];
                // Candidates: the one-sided differences of the base, G_theta, and no tilt. A
                // central difference is left out: next to a kink it is the average of the two
                // sides and fits neither.
                float candidates[4];
                int k = 0;
                if (pos > 0)
                    candidates[k++] = B[j] - prev;
                if (pos + 1 < n)
                    candidates[k++] = next - B[j];
                candidates[k++] = g.ptr<float>(i)[j * D + comp];
                candidates[k++] = 0.f;
                const float target = C[j][a] * (float)factor;
                float best = candidates[0];
                for (int c = 1; c < k; c++)
                    if (std::abs(candidates[c] - target) < std::abs(best - target))
                        best = candidates[c];
                S[j][a] = best;
            }
    }
    return slopes;
}

namespace {

/** Per pixel column: the 4 reduced-resolution columns around it (clamped, with weight 0 outside
the image), their B-spline weights on the regular grid, and the pixel's offset from each cell's
actual centre in reduced samples, so that a plane is evaluated exactly where the pixel is; and per
tap column the runs of pixels that read the same reduced column, so that the minority samples are
evaluated only where a cell has some (roughly 10% to 60% of the cells of a photograph). */
struct ColumnTaps
{
    struct Run
    {
        int x0, x1, j;
    };
    std::vector<int> index;
    std::vector<float> weight, offset;
    std::vector<Run> runs[4];

    ColumnTaps(int W, int w, int factor)
        : index(4 * (size_t)W), weight(4 * (size_t)W), offset(4 * (size_t)W)
    {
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
                index[(size_t)k * W + x] = std::min(std::max(j, 0), w - 1);
                weight[(size_t)k * W + x] = inside ? wt[k] : 0.f;
                offset[(size_t)k * W + x] = inside ? (float)((x - cellCentre(j, factor, W)) / factor) : 0.f;
            }
        }
        for (int k = 0; k < 4; k++)
        {
            const int* idx = &index[(size_t)k * W];
            for (int x0 = 0, x1; x0 < W; x0 = x1)
            {
                for (x1 = x0 + 1; x1 < W && idx[x1] == idx[x0]; x1++) {}
                runs[k].push_back({ x0, x1, idx[x0] });
            }
        }
    }
};

//! Scratch rows of one thread of the upsampling.
struct UpsampleRow
{
    std::vector<float> plane, weight, minority, accW, accP;
    explicit UpsampleRow(int W) : plane(W), weight(W), minority(2 * (size_t)W), accW(W), accP(W) {}
};

/** Adds the planes of one tap (row `i` of the reduced image, tap column `b`) to the row's sums:
each weighted by its B-spline weight `wv` x that of the column, by the share of its cell's
majority, and by the range Gaussian of the pixel's value against the plane. */
void addPlanes(const float* L, const float* B, const Vec2f* S, const Vec4f* M, const ColumnTaps& taps, int b,
               float wv, float dv, float negInv, int W, UpsampleRow& r)
{
    const int* idx = &taps.index[(size_t)b * W];
    const float* du = &taps.offset[(size_t)b * W];
    const float* cw = &taps.weight[(size_t)b * W];
    for (int x = 0; x < W; x++)
    {
        const int j = idx[x];
        const float p = B[j] + S[j][0] * du[x] + S[j][1] * dv;
        const float d = L[x] - p;
        r.plane[x] = p;
        r.weight[x] = d * d * negInv;
    }
    hal::exp32f(r.weight.data(), r.weight.data(), W);
    for (int x = 0; x < W; x++)
    {
        const Vec4f& m = M[idx[x]];
        const float wp = wv * cw[x] * (1.f - m[1] - m[3]) * r.weight[x];
        r.accW[x] += wp;
        r.accP[x] += wp * r.plane[x];
    }
}

/** Adds the minority samples of one tap: the flat levels above and below the cell's majority,
each weighted by its share of the cell, the same B-spline weight and the same range Gaussian. */
void addMinority(const float* L, const Vec4f* M, const ColumnTaps& taps, int b, float wv, float negInv, int W,
                 UpsampleRow& r)
{
    const float* cw = &taps.weight[(size_t)b * W];
    int n = 0;
    for (const ColumnTaps::Run& run : taps.runs[b])
    {
        const Vec4f& m = M[run.j];
        if (m[1] == 0.f && m[3] == 0.f)
            continue;
        for (int x = run.x0; x < run.x1; x++)
        {
            const float da = L[x] - m[0], db = L[x] - m[2];
            r.minority[n++] = da * da * negInv;
            r.minority[n++] = db * db * negInv;
        }
    }
    hal::exp32f(r.minority.data(), r.minority.data(), n);
    n = 0;
    for (const ColumnTaps::Run& run : taps.runs[b])
    {
        const Vec4f& m = M[run.j];
        if (m[1] == 0.f && m[3] == 0.f)
            continue;
        for (int x = run.x0; x < run.x1; x++, n += 2)
        {
            const float sw = wv * cw[x];
            const float wa = sw * m[1] * r.minority[n], wb = sw * m[3] * r.minority[n + 1];
            r.accW[x] += wa + wb;
            r.accP[x] += wa * m[0] + wb * m[2];
        }
    }
}

} // namespace

void upsampleTiltedPlanes(const Mat& lowBase, const Mat& lowSlopes, const Mat& lowMinority, const Mat& guide,
                          int factor, Mat& base, double range, double selfWeight)
{
    CV_Assert(lowBase.type() == CV_32FC1 && lowSlopes.type() == CV_32FC2 && lowMinority.type() == CV_32FC4 &&
              guide.type() == CV_32FC1);
    CV_Assert(lowBase.size() == lowSlopes.size() && lowBase.size() == lowMinority.size());
    const int W = guide.cols, H = guide.rows, w = lowBase.cols, h = lowBase.rows;
    CV_Assert(w == (W + factor - 1) / factor && h == (H + factor - 1) / factor);
    const ColumnTaps taps(W, w, factor);
    base.create(H, W, CV_32FC1);
    const float negInv = (float)(-1.0 / (2.0 * range * range));
    const float self = (float)selfWeight;
    // Rows are independent: the result does not depend on the number of threads.
    parallel_for_(Range(0, H), [&](const Range& rows) {
        UpsampleRow r(W);
        for (int y = rows.start; y < rows.end; y++)
        {
            const double v = (y - 0.5 * (factor - 1)) / factor;
            const int i0 = cvFloor(v);
            float wv[4];
            cubicBSpline(v - i0, wv);
            const float* L = guide.ptr<float>(y);
            for (int x = 0; x < W; x++)
            {
                r.accW[x] = self;
                r.accP[x] = self * L[x];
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
                    addPlanes(L, B, S, M, taps, b, wv[a], dv, negInv, W, r);
                    addMinority(L, M, taps, b, wv[a], negInv, W, r);
                }
            }
            float* out = base.ptr<float>(y);
            for (int x = 0; x < W; x++)
                out[x] = r.accP[x] / r.accW[x];
        }
    });
}

int reductionFactorFor(double sigmaSpace)
{
    // An integer factor keeps the cells square and aligned with the pixels.
    return std::max(1, cvRound(sigmaSpace / kReducedSigma));
}

int trilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double beta, double sigmaRange, int reduction,
                    double& reducedMs, double& upsampleMs)
{
    CV_Assert(logLum.type() == CV_32FC1 && reduction >= 0);
    const int64 t0 = getTickCount();
    // A factor beyond the image's size reduces it to one sample, as the image's size does.
    const int factor = std::min(reduction > 0 ? reduction : reductionFactorFor(sigmaSpace),
                                std::max(logLum.cols, logLum.rows));
    const double sigma = sigmaSpace / factor;
    if (factor == 1)
    {
        Mat gtheta;
        reducedTrilateral(logLum, sigma, beta, sigmaRange, base, gtheta);
        reducedMs = msSince(t0);
        upsampleMs = 0;
        return factor;
    }
    ReducedLuminance low;
    reduceRobust(logLum, factor, sigmaRange, low);
    Mat lowBase, gtheta;
    reducedTrilateral(low.mean, sigma, beta, sigmaRange, lowBase, gtheta);
    const Mat slopes = planeSlopes(lowBase, gtheta, low.slope, factor);
    reducedMs = msSince(t0);

    const int64 t1 = getTickCount();
    // The centre tap's share of the full-resolution filter's domain weights.
    const double selfWeight = 1.0 / (2.0 * CV_PI * sigmaSpace * sigmaSpace);
    upsampleTiltedPlanes(lowBase, slopes, low.minority, logLum, factor, base, kUpsampleRangeFactor * sigmaRange,
                         selfWeight);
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
