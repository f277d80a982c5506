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

/** The tent-weighted mean (the tent of the cell's sample: x in xa .. xb, y in ya .. yb around
(cx, cy), half-widths tx, ty) of the pixels within `radius` of `centre`; `centre` where there are none. */
float tentLevel(const Mat& src, int xa, int xb, int ya, int yb, double cx, double cy, double tx, double ty,
                float centre, double radius)
{
    double sw = 0, swl = 0;
    for (int y = ya; y <= yb; y++)
    {
        const float* p = src.ptr<float>(y);
        const double wy = ty - std::abs(y - cy);
        for (int x = xa; x <= xb; x++)
            if (std::abs(p[x] - centre) <= radius)
            {
                const double w = wy * (tx - std::abs(x - cx));
                sw += w;
                swl += w * p[x];
            }
    }
    return sw > 0 ? (float)(swl / sw) : centre;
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

/** Weighted least-squares line through the profile points k0 .. k1 (position u0 + k, weight and
weighted value per point): its value at u = 0 and its weighted mean squared residual. */
void fitLine(const std::vector<Vec2d>& prof, double u0, int k0, int k1, double& value, double& residual)
{
    double w = 0, wu = 0, wuu = 0, wl = 0, wlu = 0, wll = 0;
    int points = 0;
    for (int k = k0; k <= k1; k++)
    {
        const double pw = prof[k][0];
        if (pw <= 0)
            continue;
        points++;
        const double u = u0 + k, l = prof[k][1] / pw;
        w += pw;
        wu += pw * u;
        wuu += pw * u * u;
        wl += pw * l;
        wlu += pw * l * u;
        wll += pw * l * l;
    }
    if (w <= 0)
    {
        value = 0;
        residual = DBL_MAX;
        return;
    }
    const double mu = wu / w, ml = wl / w, suu = wuu - wu * mu, slu = wlu - wu * ml;
    const double sll = std::max(0.0, wll - wl * ml);
    const double b = suu > 1e-12 * w ? slu / suu : 0.0;
    value = ml - b * mu;
    // Per degree of freedom: a line through three points fits any texture closely.
    residual = points > 2 ? std::max(0.0, sll - b * slu) / w * points / (points - 2) : DBL_MAX;
}

/** The value at the centre of a tent's profile along one axis (position u0 + k of point k, the
centre at 0) from one half of it (with the centre), where the tent straddles a bend: the line of
that half fits it more than kBendSampleRatio times better than the line of the whole (residuals per
degree of freedom, plus `floor`), so the tent mean mixes the two sides. Returns the side (-1 before
the centre, +1 after it) and sets `value`, or returns 0. */
int oneSidedValue(const std::vector<Vec2d>& prof, double u0, double floor, float& value)
{
    value = 0.f;
    const int n = (int)prof.size();
    if (n < 3)
        return 0;
    const int c0 = (int)std::floor(-u0), c1 = (int)std::ceil(-u0);   // the centre's points
    double vAll, eAll, vL, eL, vR, eR;
    fitLine(prof, u0, 0, n - 1, vAll, eAll);
    fitLine(prof, u0, 0, c1, vL, eL);
    fitLine(prof, u0, c0, n - 1, vR, eR);
    if (!(eAll > kBendSampleRatio * std::min(eL, eR) + floor))
        return 0;
    value = (float)(eL < eR ? vL : vR);
    return eL < eR ? -1 : 1;
}

/** The samples of the cells at a bend: a cell's one-sided value (oneSidedValue, per axis: value,
side, value, side) replaces its tent mean where it is closer than the tent mean to the line through
the two tent means beyond it on that side. Beside a bend that line continues the side's plateau or
ramp; texture that a half-profile happens to follow is smoothed out of the tent means around it. */
Mat correctBendSamples(const Mat& tent, const Mat& oneSided)
{
    const int w = tent.cols, h = tent.rows;
    Mat out = tent.clone();
    for (int i = 0; i < h; i++)
        for (int j = 0; j < w; j++)
        {
            const Vec4f c = oneSided.at<Vec4f>(i, j);
            const float t = tent.at<float>(i, j);
            float best = t, gain = 0.f;
            for (int a = 0; a < 2; a++)
            {
                const int s = (int)c[2 * a + 1];
                if (s == 0)
                    continue;
                const int di = a == 0 ? 0 : s, dj = a == 0 ? s : 0;
                const int i1 = i + di, j1 = j + dj, i2 = i + 2 * di, j2 = j + 2 * dj;
                if (i1 < 0 || i1 >= h || j1 < 0 || j1 >= w)
                    continue;
                const float t1 = tent.at<float>(i1, j1);
                const float e = (i2 >= 0 && i2 < h && j2 >= 0 && j2 < w) ? 2.f * t1 - tent.at<float>(i2, j2) : t1;
                const float g = std::abs(t - e) - std::abs(c[2 * a] - e);
                if (g > gain)
                {
                    gain = g;
                    best = c[2 * a];
                }
            }
            out.at<float>(i, j) = best;
        }
    return out;
}

/** For every cell and axis, the line of the samples on the straight side of a bend, at the cell, in
the terms of the cell's base (see correctBendBase): value, side, value, side (side 0: none). */
Mat bendTargets(const Mat& samples, const Mat& base, int reach, double floor, double edge)
{
    const int w = samples.cols, h = samples.rows;
    Mat out(samples.size(), CV_32FC4, Scalar::all(0));
    parallel_for_(Range(0, h), [&](const Range& rows) {
        std::vector<Vec2d> prof;
        std::vector<double> lowBase;
        for (int i = rows.start; i < rows.end; i++)
            for (int j = 0; j < w; j++)
                for (int a = 0; a < 2; a++)
                {
                    const int n = a == 0 ? w : h, pos = a == 0 ? j : i;
                    const int m = a == 0 ? h : w, cross = a == 0 ? i : j;
                    const int k0 = std::max(0, pos - reach), k1 = std::min(n - 1, pos + reach);
                    prof.clear();
                    lowBase.clear();
                    bool cut = false;
                    for (int k = k0; k <= k1; k++)
                    {
                        // The line and its neighbours across, weighted 1, 2, 1: texture of the other
                        // axis that the reduction aliased into the samples is damped alike in both.
                        double pw = 0, ps = 0, pb = 0;
                        for (int d = -1; d <= 1; d++)
                        {
                            const int q = cross + d;
                            if (q < 0 || q >= m)
                                continue;
                            const double t = 2 - std::abs(d);
                            pw += t;
                            ps += t * (a == 0 ? samples.at<float>(q, k) : samples.at<float>(k, q));
                            pb += t * (a == 0 ? base.at<float>(q, k) : base.at<float>(k, q));
                        }
                        if (!prof.empty() && std::abs(ps / pw - prof.back()[1]) > edge)
                            cut = true;
                        prof.push_back(Vec2d(1.0, ps / pw));
                        lowBase.push_back(pb / pw);
                    }
                    float v;
                    const int side = cut ? 0 : oneSidedValue(prof, k0 - pos, floor, v);
                    if (side == 0)
                        continue;
                    // The samples hold texture that the filter removed from the base: shift their line
                    // by their difference from the base at the far end of the straight side, and carry
                    // it from the profile's base to the cell's own.
                    const int far = (side < 0 ? k0 : k1) - k0;
                    Vec4f& o = out.at<Vec4f>(i, j);
                    o[2 * a] = (float)(v - (prof[far][1] - lowBase[far]) - lowBase[pos - k0] + base.at<float>(i, j));
                    o[2 * a + 1] = (float)side;
                }
    });
    return out;
}

/** The value at the cell `k` (position 0) of the least-squares line through the values at positions
`side` * (j0 .. j1) of `value`, the positions inside 0 .. n - 1 only; false where fewer than two are. */
template <typename F>
bool lineAt(F value, int k, int side, int j0, int j1, int n, float& out)
{
    double c = 0, su = 0, suu = 0, sv = 0, suv = 0;
    for (int j = j0; j <= j1; j++)
    {
        const int kk = k + side * j;
        if (kk < 0 || kk >= n)
            break;
        const double u = side * j, v = value(kk);
        c += 1;
        su += u;
        suu += u * u;
        sv += v;
        suv += u * v;
    }
    if (c < 2)
        return false;
    const double mu = su / c, mv = sv / c, var = suu / c - mu * mu;
    out = (float)(mv - (var > 1e-12 ? (suv / c - mu * mv) / var : 0.0) * mu);
    return true;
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
    Mat oneSided(low, CV_32FC4);
    const double floor = kBendSampleFloor * range * kBendSampleFloor * range;
    parallel_for_(Range(0, low.height), [&](const Range& rows) {
        std::vector<float> cell, above, below;
        std::vector<Vec2d> px, py;
        for (int i = rows.start; i < rows.end; i++)
        {
            const int y0 = i * factor, y1 = std::min(H, y0 + factor);
            const double cy = 0.5 * (y0 + y1 - 1);
            float* out = dst.mean.ptr<float>(i);
            Vec4f* mino = dst.minority.ptr<Vec4f>(i);
            Vec2f* slope = dst.slope.ptr<Vec2f>(i);
            Vec4f* side = oneSided.ptr<Vec4f>(i);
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

                // The sample: the inliers' mean under a tent of half-width `factor` around the
                // cell's centre (a linear B-spline, the partition of unity of the grid). A plain
                // cell mean aliases texture finer than the cells into a beat of the base. At the
                // borders the tent is narrowed to stay symmetric, so that a ramp's sample is its
                // value at the centre.
                const double tx = std::min((double)factor, std::min(cx + 1, W - cx));
                const double ty = std::min((double)factor, std::min(cy + 1, H - cy));
                const int xa = (int)std::floor(cx - tx) + 1, xb = (int)std::ceil(cx + tx) - 1;
                const int ya = (int)std::floor(cy - ty) + 1, yb = (int)std::ceil(cy + ty) - 1;
                // The inliers under the tent, collapsed to a profile along each axis (the texture
                // of the other axis averages out), so that a bend across the tent can be found.
                px.assign((size_t)(xb - xa + 1), Vec2d());
                py.assign((size_t)(yb - ya + 1), Vec2d());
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
                            px[x - xa] += Vec2d(w, w * l);
                            py[y - ya] += Vec2d(w, w * l);
                        }
                    }
                }
                out[j] = (float)(swl / sw);   // sw > 0: the median pixel is within the tent
                // A minority's level: its cell's robust mean is cut from the cell's pixels by value,
                // so beside a ramp narrower than a cell it holds one phase of the texture, or a
                // ramp pixel beside the plateau's. The pixels under the tent within
                // kMinorityLevelRadius sigma_s of that mean, tent-weighted like the sample, give
                // the level of the side it stands for, with its texture averaged out.
                if (nAbove > 0)
                    meanAbove = tentLevel(src, xa, xb, ya, yb, cx, cy, tx, ty, meanAbove, kMinorityLevelRadius * range);
                if (nBelow > 0)
                    meanBelow = tentLevel(src, xa, xb, ya, yb, cx, cy, tx, ty, meanBelow, kMinorityLevelRadius * range);
                mino[j] = Vec4f(meanAbove, (float)(nAbove / count), meanBelow, (float)(nBelow / count));
                float vx, vy;
                const int sx = oneSidedValue(px, xa - cx, floor, vx), sy = oneSidedValue(py, ya - cy, floor, vy);
                side[j] = Vec4f(vx, (float)sx, vy, (float)sy);
            }
        }
    });
    dst.mean = correctBendSamples(dst.mean, oneSided);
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
    // The filter's cost ceiling, before any stage (the ball of Eq. 11 costs as much as a window).
    checkWork(L, windowRadiusFor(L, sigma), sigma);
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

Mat correctBendBase(const Mat& base, const Mat& samples, int reach, double floor, double gain, double edge)
{
    CV_Assert(base.type() == CV_32FC1 && samples.type() == CV_32FC1 && base.size() == samples.size() && reach >= 1);
    const int w = base.cols, h = base.rows;
    Mat out = base.clone();
    const Mat target = bendTargets(samples, base, reach, floor, edge);
    for (int a = 0; a < 2; a++)
    {
        // Lines along the axis: rows for x, columns for y. They are independent.
        const int n = a == 0 ? w : h, lines = a == 0 ? h : w;
        parallel_for_(Range(0, lines), [&](const Range& range) {
            for (int l = range.start; l < range.end; l++)
            {
                auto B = [&](int k) -> float& { return a == 0 ? out.at<float>(l, k) : out.at<float>(k, l); };
                // Cells straight on their lower side first, in increasing order, then those straight
                // on their upper side, in decreasing order: each continues from cells already done.
                for (int s = -1; s <= 1; s += 2)
                    for (int t = 0; t < n; t++)
                    {
                        const int k = s < 0 ? t : n - 1 - t;
                        const Vec4f& o = a == 0 ? target.at<Vec4f>(l, k) : target.at<Vec4f>(k, l);
                        float cont;
                        if ((int)o[2 * a + 1] != s || !lineAt(B, k, s, (reach + 1) / 2, reach, n, cont))
                            continue;
                        if (std::abs(B(k) - o[2 * a]) - std::abs(cont - o[2 * a]) > gain)
                            B(k) = cont;
                    }
            }
        });
    }
    return out;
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
actual centre in reduced samples, so that a plane is evaluated exactly where the pixel is. */
struct ColumnTaps
{
    std::vector<int> index;
    std::vector<float> weight, offset;
    int width;   // of the image: the taps of column x are at k * width + x

    ColumnTaps(int W, int w, int factor)
        : index(4 * (size_t)W), weight(4 * (size_t)W), offset(4 * (size_t)W), width(W)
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
    }
};

/** The four half-boxes of the pixels of a row (left, right, up, down of the pixel, r + 1 pixels
deep with the pixel's own row or column, 2r + 1 across), and on request the four quadrants (r + 1
pixels square, the pixel at a corner), on the guide mirrored at the borders so that every box is
full. Per box and pixel: the sums of l, l^2, u l and v l, with l the guide less the pixel's own
value and (u, v) the offset from the pixel. With the box's fixed moments of u and v they give the
mean squared residual of any plane over the box in a few operations. Of the quadrants only the
one whose pixels vary least is kept per pixel. */
struct HalfBoxes
{
    struct Moments
    {
        float n, ku, kv, kuu, kvv, kuv;   // sums of 1, u, v, u^2, v^2, u v over the box
    };
    Moments box[8];   // left, right, up, down; then the quadrants up-left, up-right, down-left, down-right
    int r, W;
    std::vector<double> colSum[3], colUp[3], colDown[3], prefix[4], upSum[4], downSum[4];
    std::vector<float> s0[8], s2[8], su[8], sv[8];
    std::vector<float> quad0, quad2, quadU, quadV, quadSx, quadSy;   // the sums of each pixel's quadrant, and its side (+-1) along u and v
    std::vector<float> rows;     // the 2r + 1 guide rows around the pixel's, mirrored by r at both ends
    std::vector<int> mirror;     // guide column of each of them

    HalfBoxes(int radius, int width) : r(radius), W(width)
    {
        const float n = (float)((r + 1) * (2 * r + 1));
        const float k1 = (float)((2 * r + 1) * r * (r + 1) / 2);                  // sum of |u| over the depth, x width
        const float k2 = (float)((2 * r + 1) * r * (r + 1) * (2 * r + 1) / 6);    // sum of u^2 over the depth, x width
        const float kw = (float)((r + 1) * r * (r + 1) * (2 * r + 1) / 3);        // sum of v^2 across, x depth
        box[0] = { n, -k1, 0.f, k2, kw, 0.f };   // left
        box[1] = { n, k1, 0.f, k2, kw, 0.f };    // right
        box[2] = { n, 0.f, -k1, kw, k2, 0.f };   // up
        box[3] = { n, 0.f, k1, kw, k2, 0.f };    // down
        const float nq = (float)((r + 1) * (r + 1));
        const float q1 = (float)((r + 1) * r * (r + 1) / 2), q2 = (float)((r + 1) * r * (r + 1) * (2 * r + 1) / 6);
        const float qq = (float)(r * (r + 1) / 2) * (float)(r * (r + 1) / 2);
        box[4] = { nq, -q1, -q1, q2, q2, qq };   // up-left
        box[5] = { nq, q1, -q1, q2, q2, -qq };   // up-right
        box[6] = { nq, -q1, q1, q2, q2, -qq };   // down-left
        box[7] = { nq, q1, q1, q2, q2, qq };     // down-right
        const size_t P = (size_t)W + 2 * r;
        rows.resize((2 * r + 1) * P);
        mirror.resize(P);
        for (int X = 0; X < (int)P; X++)
            mirror[X] = borderInterpolate(X - r, W, BORDER_REFLECT_101);
        for (int k = 0; k < 3; k++)
        {
            colSum[k].resize(P);
            colUp[k].resize(P);
            colDown[k].resize(P);
        }
        for (std::vector<float>* q : { &quad0, &quad2, &quadU, &quadV, &quadSx, &quadSy })
            q->resize(W);
        for (int k = 0; k < 8; k++)
        {
            s0[k].resize(W);
            s2[k].resize(W);
            su[k].resize(W);
            sv[k].resize(W);
        }
        for (int k = 0; k < 4; k++)
        {
            prefix[k].resize(P + 1);
            upSum[k].resize(W);
            downSum[k].resize(W);
        }
    }

    /** The sums of a column run: from the column sums `col` (of 1 x guide, v x guide, guide^2 over
    some rows), the left and right runs of r + 1 columns around each pixel, stored as boxes b and b + 1. */
    void leftRight(const std::vector<double>* col, int b, const float* L)
    {
        const int P = W + 2 * r;
        for (int k = 0; k < 4; k++)
            prefix[k][0] = 0.0;
        for (int X = 0; X < P; X++)
        {
            prefix[0][X + 1] = prefix[0][X] + col[0][X];
            prefix[1][X + 1] = prefix[1][X] + (double)X * col[0][X];
            prefix[2][X + 1] = prefix[2][X] + col[1][X];
            prefix[3][X + 1] = prefix[3][X] + col[2][X];
        }
        for (int side = 0; side < 2; side++)
            for (int x = 0; x < W; x++)
            {
                const int X = x + r, lo = side == 0 ? X - r : X, hi = side == 0 ? X + 1 : X + r + 1;
                const double S0 = prefix[0][hi] - prefix[0][lo];
                store(b + side, x, L[x], S0, prefix[1][hi] - prefix[1][lo] - X * S0, prefix[2][hi] - prefix[2][lo],
                      prefix[3][hi] - prefix[3][lo]);
            }
    }

    /** The sums for row `y` of `guide`, mirrored at its borders; `L` is the row. With `quadrants`,
    also those of the four quadrants (r + 1 pixels square, the pixel at a corner). */
    void compute(const Mat& guide, int y, const float* L, bool quadrants)
    {
        const int P = W + 2 * r;
        for (int v = -r; v <= r; v++)
        {
            const float* g = guide.ptr<float>(borderInterpolate(y + v, guide.rows, BORDER_REFLECT_101));
            float* p = &rows[(size_t)(v + r) * P];
            for (int X = 0; X < P; X++)
                p[X] = g[mirror[X]];
        }
        // Left and right: columns of 2r + 1 rows, then runs of r + 1 columns (prefix sums); the
        // quadrants likewise from columns of the r + 1 rows above and below.
        for (int k = 0; k < 3; k++)
        {
            std::fill(colSum[k].begin(), colSum[k].end(), 0.0);
            if (quadrants)
                std::fill(colUp[k].begin(), colUp[k].end(), 0.0);
        }
        for (int v = -r; v <= r; v++)
        {
            const float* p = &rows[(size_t)(v + r) * P];
            for (int X = 0; X < P; X++)
            {
                colSum[0][X] += p[X];
                colSum[1][X] += (double)v * p[X];
                colSum[2][X] += (double)p[X] * p[X];
            }
            if (quadrants && v <= 0)
                for (int X = 0; X < P; X++)
                {
                    colUp[0][X] += p[X];
                    colUp[1][X] += (double)v * p[X];
                    colUp[2][X] += (double)p[X] * p[X];
                }
        }
        if (quadrants)
        {
            // The rows below: all rows less those above, the pixel's own row (v = 0) in both.
            const float* p = &rows[(size_t)r * P];
            for (int X = 0; X < P; X++)
            {
                colDown[0][X] = colSum[0][X] - colUp[0][X] + p[X];
                colDown[1][X] = colSum[1][X] - colUp[1][X];
                colDown[2][X] = colSum[2][X] - colUp[2][X] + (double)p[X] * p[X];
            }
        }
        leftRight(colSum, 0, L);
        if (quadrants)
        {
            leftRight(colUp, 4, L);
            leftRight(colDown, 6, L);
            // The pixel's quadrant: the one whose pixels vary least. Beside a corner it is the one
            // on the pixel's side of both edges; the others hold part of an edge.
            const float nq = box[4].n;
            for (int x = 0; x < W; x++)
            {
                int best = 4;
                float bestVar = FLT_MAX;
                for (int k = 4; k < 8; k++)
                {
                    const float mean = s0[k][x] / nq, var = s2[k][x] / nq - mean * mean;
                    if (var < bestVar)
                    {
                        bestVar = var;
                        best = k;
                    }
                }
                quad0[x] = s0[best][x];
                quad2[x] = s2[best][x];
                quadU[x] = su[best][x];
                quadV[x] = sv[best][x];
                quadSx[x] = box[best].ku > 0.f ? 1.f : -1.f;
                quadSy[x] = box[best].kv > 0.f ? 1.f : -1.f;
            }
        }
        // Up and down: rows of 2r + 1 columns (prefix sums), then runs of r + 1 rows.
        for (int k = 0; k < 4; k++)
        {
            std::fill(upSum[k].begin(), upSum[k].end(), 0.0);
            std::fill(downSum[k].begin(), downSum[k].end(), 0.0);
        }
        for (int v = -r; v <= r; v++)
        {
            const float* p = &rows[(size_t)(v + r) * P];
            for (int X = 0; X < P; X++)
            {
                prefix[0][X + 1] = prefix[0][X] + p[X];
                prefix[1][X + 1] = prefix[1][X] + (double)X * p[X];
                prefix[2][X + 1] = prefix[2][X] + (double)p[X] * p[X];
            }
            for (int x = 0; x < W; x++)
            {
                const int X = x + r, lo = X - r, hi = X + r + 1;
                const double h0 = prefix[0][hi] - prefix[0][lo];
                const double h[4] = { h0, prefix[1][hi] - prefix[1][lo] - X * h0, v * h0, prefix[2][hi] - prefix[2][lo] };
                for (int k = 0; k < 4; k++)
                {
                    if (v <= 0)
                        upSum[k][x] += h[k];
                    if (v >= 0)
                        downSum[k][x] += h[k];
                }
            }
        }
        for (int x = 0; x < W; x++)
        {
            store(2, x, L[x], upSum[0][x], upSum[1][x], upSum[2][x], upSum[3][x]);
            store(3, x, L[x], downSum[0][x], downSum[1][x], downSum[2][x], downSum[3][x]);
        }
    }

    //! Stores the sums of box b at pixel x, made relative to the pixel's value l0.
    void store(int b, int x, double l0, double S0, double Su, double Sv, double S2)
    {
        const Moments& m = box[b];
        s0[b][x] = (float)(S0 - m.n * l0);
        su[b][x] = (float)(Su - m.ku * l0);
        sv[b][x] = (float)(Sv - m.kv * l0);
        s2[b][x] = (float)(S2 - 2.0 * l0 * S0 + m.n * l0 * l0);
    }

    /** For the pixels x0 .. x0 + n - 1 of the row: the smallest over the four boxes of the mean
    squared residual of the plane with value -d[x] at the pixel (relative to the pixel's value) and
    slopes (a[x], b[x]) per pixel; flat planes when a is null. d, a, b and out start at pixel x0. */
    void residuals(const float* d, const float* a, const float* b, float* out, int x0, int n) const
    {
        const float inv = 1.f / box[0].n;
        for (int x = 0; x < n; x++)
            out[x] = FLT_MAX;
        for (int k = 0; k < 4; k++)
        {
            const Moments m = box[k];
            const float *S0 = s0[k].data() + x0, *S2 = s2[k].data() + x0, *SU = su[k].data() + x0,
                        *SV = sv[k].data() + x0;
            if (a)
                for (int x = 0; x < n; x++)
                {
                    const float p = -d[x], ax = a[x], bx = b[x];
                    const float e = S2[x] - 2.f * (p * S0[x] + ax * SU[x] + bx * SV[x]) + m.n * p * p +
                                    ax * ax * m.kuu + bx * bx * m.kvv + 2.f * p * (ax * m.ku + bx * m.kv);
                    out[x] = std::min(out[x], e);
                }
            else
                for (int x = 0; x < n; x++)
                {
                    const float p = -d[x];
                    out[x] = std::min(out[x], S2[x] - 2.f * p * S0[x] + m.n * p * p);
                }
        }
        for (int x = 0; x < n; x++)
            out[x] = std::max(0.f, out[x]) * inv;
    }

    //! As residuals, over the pixel's quadrant (compute with `quadrants`).
    void quadrantResiduals(const float* d, const float* a, const float* b, float* out, int x0, int n) const
    {
        const Moments& m = box[4];   // up-left: the moments of the others differ in the signs of ku, kv and kuv
        const float inv = 1.f / m.n, q1 = std::abs(m.ku);
        const float *S0 = quad0.data() + x0, *S2 = quad2.data() + x0, *SU = quadU.data() + x0, *SV = quadV.data() + x0,
                    *SX = quadSx.data() + x0, *SY = quadSy.data() + x0;
        if (a)
            for (int x = 0; x < n; x++)
            {
                const float p = -d[x], ax = a[x], bx = b[x], ku = SX[x] * q1, kv = SY[x] * q1, kuv = SX[x] * SY[x] * m.kuv;
                const float e = S2[x] - 2.f * (p * S0[x] + ax * SU[x] + bx * SV[x]) + m.n * p * p +
                                (ax * ax + bx * bx) * m.kuu + 2.f * p * (ax * ku + bx * kv) + 2.f * ax * bx * kuv;
                out[x] = std::max(0.f, e) * inv;
            }
        else
            for (int x = 0; x < n; x++)
            {
                const float p = -d[x];
                out[x] = std::max(0.f, S2[x] - 2.f * p * S0[x] + m.n * p * p) * inv;
            }
    }
};

/** Scratch of one thread of the upsampling for a run of up to kChunk pixels of a row (x0 .. x0 + W - 1):
per candidate (up to 16 tilted planes, then up to 2 x 16 minority levels) its value, prior weight,
exponent, half-box residual and (in runs with a corner) quadrant residual per pixel, for the planes
their squared distance from the smooth reference, and the bend bits of the pixel's taps. A run, not a whole
row: the 4 x 48 scratch rows of a wide image outgrow the L2 cache, and a run without a pixel near a
bend skips the half-box test. */
struct UpsampleRow
{
    static constexpr int kCandidates = 48;
    static constexpr int kChunk = 128;
    static constexpr int kPlanes = 16;
    std::vector<float> value, prior, expo, fit, fitQ, offRef, accW, accP, d, a, b;
    bool active[kCandidates];          // whether any pixel of the run has the candidate (prior > 0)
    uchar useQ[kChunk];                // whether the pixel's candidates are weighed by the quadrants
    bool runCorner = false;            // whether a pixel of the run has edges along both axes among its taps
    const uchar* nearBend = nullptr;   // of the run's pixels: the bendCells bits of their taps, or-ed
    int x0 = 0, W = 0;                 // the run: its first pixel and its length
    UpsampleRow()
        : value(kCandidates * (size_t)kChunk), prior(kCandidates * (size_t)kChunk), expo(kCandidates * (size_t)kChunk),
          fit(kCandidates * (size_t)kChunk), fitQ(kCandidates * (size_t)kChunk), offRef(kPlanes * (size_t)kChunk), accW(kChunk), accP(kChunk), d(kChunk),
          a(kChunk), b(kChunk)
    {}
    float* at(std::vector<float>& v, int c) { return &v[(size_t)c * kChunk]; }
};

/** The candidates of one tap (row `i` of the reduced image, tap column `b`): the cell's tilted
plane in slot `c` and its two minority levels in slots `m` and `m + 1`, each with its prior weight
(the B-spline weight times the share of the cell it stands for), its value at the pixel, the exponent
of the range Gaussian of the pixel's value against it, the plane's squared distance from the smooth
reference `ref` of the run's pixels, and, near a bend, its half-box residual. */
void tapCandidates(const float* L, const float* ref, const float* B, const Vec2f* S, const Vec4f* M,
                   const ColumnTaps& taps, int b, float wv, float dv, float negInv, float invFactor,
                   const HalfBoxes* boxes, int c, int m, UpsampleRow& r)
{
    const int W = r.W;
    const size_t row = (size_t)b * taps.width + r.x0;
    const int* idx = &taps.index[row];
    const float* du = &taps.offset[row];
    const float* cw = &taps.weight[row];
    float *pv = r.at(r.value, c), *pp = r.at(r.prior, c), *pe = r.at(r.expo, c), *pf = r.at(r.fit, c);
    float* pq = r.at(r.fitQ, c);
    float* pr = r.at(r.offRef, c);
    float *av = r.at(r.value, m), *ap = r.at(r.prior, m), *ae = r.at(r.expo, m), *af = r.at(r.fit, m);
    float *bv = r.at(r.value, m + 1), *bp = r.at(r.prior, m + 1), *be = r.at(r.expo, m + 1), *bf = r.at(r.fit, m + 1);
    // Most cells have no minorities: a minority slot that no pixel of the run has is marked
    // inactive and left unfilled.
    bool anyPlane = false, anyA = false, anyB = false;
    for (int x = 0; x < W; x++)
    {
        const Vec4f& q = M[idx[x]];
        const float sw = wv * cw[x];
        anyPlane |= sw * (1.f - q[1] - q[3]) > 0.f;
        anyA |= sw * q[1] > 0.f;
        anyB |= sw * q[3] > 0.f;
    }
    r.active[c] = anyPlane;
    r.active[m] = anyA;
    r.active[m + 1] = anyB;
    for (int x = 0; x < W; x++)
    {
        const int j = idx[x];
        const Vec4f& q = M[j];
        const float sw = wv * cw[x];
        const float p = B[j] + S[j][0] * du[x] + S[j][1] * dv;
        const float d = L[x] - p;
        pv[x] = p;
        pp[x] = sw * (1.f - q[1] - q[3]);
        pe[x] = d * d * negInv;
        const float dr = p - ref[x];
        pr[x] = dr * dr;
    }
    for (int k = 0; k < 2; k++)
    {
        if (!(k == 0 ? anyA : anyB))
            continue;
        float *mv = k == 0 ? av : bv, *mp = k == 0 ? ap : bp, *me = k == 0 ? ae : be;
        for (int x = 0; x < W; x++)
        {
            const Vec4f& q = M[idx[x]];
            const float sw = wv * cw[x], dm = L[x] - q[2 * k];
            mv[x] = q[2 * k];
            mp[x] = sw * q[2 * k + 1];
            me[x] = dm * dm * negInv;
        }
    }
    if (!boxes)
    {
        std::fill_n(pf, W, FLT_MAX);
        if (anyA)
            std::fill_n(af, W, FLT_MAX);
        if (anyB)
            std::fill_n(bf, W, FLT_MAX);
        return;
    }
    // The half-box residuals, where the pixel is near a bend and the candidate takes part.
    for (int x = 0; x < W; x++)
    {
        const int j = idx[x];
        r.d[x] = L[x] - pv[x];
        r.a[x] = S[j][0] * invFactor;
        r.b[x] = S[j][1] * invFactor;
    }
    boxes->residuals(r.d.data(), r.a.data(), r.b.data(), pf, r.x0, W);
    for (int x = 0; x < W; x++)
        pf[x] = r.nearBend[x] && pp[x] > 0.f ? pf[x] : FLT_MAX;
    if (r.runCorner)
    {
        boxes->quadrantResiduals(r.d.data(), r.a.data(), r.b.data(), pq, r.x0, W);
        for (int x = 0; x < W; x++)
            pq[x] = r.nearBend[x] && pp[x] > 0.f ? pq[x] : FLT_MAX;
    }
    // Most cells have no minorities: their residuals are computed only where a pixel needs them.
    for (int k = 0; k < 2; k++)
    {
        if (!(k == 0 ? anyA : anyB))
            continue;
        const float* mv = k == 0 ? av : bv;
        const float* mp = k == 0 ? ap : bp;
        float* mf = k == 0 ? af : bf;
        float* mq = r.at(r.fitQ, m + k);
        bool any = false;
        for (int x = 0; x < W; x++)
            any |= r.nearBend[x] && mp[x] > 0.f;
        if (!any)
        {
            std::fill_n(mf, W, FLT_MAX);
            if (r.runCorner)
                std::fill_n(mq, W, FLT_MAX);
            continue;
        }
        for (int x = 0; x < W; x++)
            r.d[x] = L[x] - mv[x];
        boxes->residuals(r.d.data(), nullptr, nullptr, mf, r.x0, W);
        for (int x = 0; x < W; x++)
            mf[x] = r.nearBend[x] && mp[x] > 0.f ? mf[x] : FLT_MAX;
        if (r.runCorner)
        {
            boxes->quadrantResiduals(r.d.data(), nullptr, nullptr, mq, r.x0, W);
            for (int x = 0; x < W; x++)
                mq[x] = r.nearBend[x] && mp[x] > 0.f ? mq[x] : FLT_MAX;
        }
    }
}

/** Weighs the `used` candidates of the row (the first `planes` of them tilted planes) and adds them
up with the pixel's own value. Near a bend each candidate's weight is further multiplied by the
likelihood ratio of its half-box residual e against the smallest one e0 of the pixel,
exp(-n (e - e0) / (2 (e0 + noise^2))) with n the pixels of a box: the residual of the best plane
stands for the texture, and a plane that fits the pixels on neither side of the pixel (the plane of
a cell across the bend) is let go even where it passes close to the pixel's own value. For the
minority levels the factor is at least exp(-minorityCap): a structure narrower than a half-box
fits none of them, and its pixels must keep their own level.

Away from bends each plane is also weighed by exp(-min(referenceCap, (r - r0) refInv)), r its squared
distance from the smooth reference at the pixel and r0 the smallest of the pixel's planes: beside a
gentle bend (one below the bend test's threshold) the plane of a cell on the other side, continued
past the bend, lies within the texture of the pixel's value, but off the reference, which follows the
samples on either side of the bend; on a ramp or a plateau the reference is exact and every plane
that fits it keeps its weight. The cap keeps a plane the pixel's own value clearly chooses (beside a
step the reference is half-way between the two sides). */
void weighCandidates(const float* L, float self, float boxN, float quadN, float noise2, float minorityCap, float refInv,
                     float referenceCap, int planes, int used, UpsampleRow& r)
{
    const int W = r.W;
    float* nearest = r.accW.data();   // scratch before the sums start
    for (int x = 0; x < W; x++)
        nearest[x] = FLT_MAX;
    for (int c = 0; c < planes; c++)
    {
        if (!r.active[c])
            continue;
        const float *q = r.at(r.offRef, c), *p = r.at(r.prior, c);
        for (int x = 0; x < W; x++)
            if (p[x] > 0.f)
                nearest[x] = std::min(nearest[x], q[x]);
    }
    for (int c = 0; c < planes; c++)
    {
        if (!r.active[c])
            continue;
        const float* q = r.at(r.offRef, c);
        float* e = r.at(r.expo, c);
        for (int x = 0; x < W; x++)
            if (!r.nearBend[x])
                e[x] -= std::min(referenceCap, (q[x] - nearest[x]) * refInv);
    }
    float* best = r.accW.data();   // scratch before the sums start
    float* scale = r.accP.data();
    float* bestQ = r.d.data();
    for (int x = 0; x < W; x++)
        best[x] = bestQ[x] = FLT_MAX;
    for (int c = 0; c < used; c++)
    {
        if (!r.active[c])
            continue;
        const float* f = r.at(r.fit, c);
        for (int x = 0; x < W; x++)
            best[x] = std::min(best[x], f[x]);
        if (r.runCorner)
        {
            const float* g = r.at(r.fitQ, c);
            for (int x = 0; x < W; x++)
                bestQ[x] = std::min(bestQ[x], g[x]);
        }
    }
    // At a corner (edges along both axes among the pixel's taps) every half-box of a pixel near
    // its tip reaches into one of the two edges: where a quadrant fits a candidate better than
    // every half-box fits any, the candidates are weighed by the quadrants.
    uchar* useQ = r.useQ;
    for (int x = 0; x < W; x++)
    {
        useQ[x] = (r.nearBend[x] & kCorner) == kCorner && bestQ[x] < best[x];
        if (useQ[x])
            best[x] = bestQ[x];
        scale[x] = best[x] < FLT_MAX ? -(useQ[x] ? quadN : boxN) / (2.f * (best[x] + noise2)) : 0.f;
    }
    // Candidates that no pixel of the run takes part in (most minority slots) are skipped.
    const bool* active = r.active;
    for (int c = 0; c < used; c++)
    {
        if (!active[c])
            continue;
        float* e = r.at(r.expo, c);
        const float *fh = r.at(r.fit, c), *fq = r.at(r.fitQ, c);
        const float floor = c < planes ? -100.f : -minorityCap;
        for (int x = 0; x < W; x++)
        {
            const float f = useQ[x] ? fq[x] : fh[x];
            if (f < FLT_MAX)
                e[x] += std::max(floor, (f - best[x]) * scale[x]);
        }
        hal::exp32f(e, e, W);
    }
    for (int x = 0; x < W; x++)
    {
        r.accW[x] = self;
        r.accP[x] = self * L[x];
    }
    for (int c = 0; c < used; c++)
    {
        if (!active[c])
            continue;
        const float *e = r.at(r.expo, c), *v = r.at(r.value, c), *p = r.at(r.prior, c);
        for (int x = 0; x < W; x++)
        {
            const float w = p[x] * e[x];
            r.accW[x] += w;
            r.accP[x] += w * v[x];
        }
    }
}

} // namespace

Mat bendCells(const Mat& lowBase, const Mat& lowSlopes, double threshold)
{
    CV_Assert(lowBase.type() == CV_32FC1 && lowSlopes.type() == CV_32FC2 && lowBase.size() == lowSlopes.size());
    const int w = lowBase.cols, h = lowBase.rows;
    Mat bends(lowBase.size(), CV_8UC1, Scalar::all(0));
    for (int i = 0; i < h; i++)
        for (int j = 0; j < w; j++)
        {
            const float b = lowBase.at<float>(i, j);
            const Vec2f g = lowSlopes.at<Vec2f>(i, j);
            float missX = 0.f, missY = 0.f;
            if (j > 0)
                missX = std::max(missX, std::abs(b - g[0] - lowBase.at<float>(i, j - 1)));
            if (j + 1 < w)
                missX = std::max(missX, std::abs(b + g[0] - lowBase.at<float>(i, j + 1)));
            if (i > 0)
                missY = std::max(missY, std::abs(b - g[1] - lowBase.at<float>(i - 1, j)));
            if (i + 1 < h)
                missY = std::max(missY, std::abs(b + g[1] - lowBase.at<float>(i + 1, j)));
            const double strong = kEdgeBendFactor * threshold;
            bends.at<uchar>(i, j) = (uchar)((missX > threshold ? kBendAlongX : 0) | (missY > threshold ? kBendAlongY : 0) |
                                            (missX > strong ? kEdgeAlongX : 0) | (missY > strong ? kEdgeAlongY : 0));
        }
    return bends;
}

void upsampleTiltedPlanes(const Mat& lowBase, const Mat& lowSlopes, const Mat& lowMinority, const Mat& bends,
                          const Mat& guide, int factor, Mat& base, double range, double selfWeight, double boxNoise,
                          double referenceRange)
{
    CV_Assert(lowBase.type() == CV_32FC1 && lowSlopes.type() == CV_32FC2 && lowMinority.type() == CV_32FC4 &&
              bends.type() == CV_8UC1 && guide.type() == CV_32FC1);
    CV_Assert(lowBase.size() == lowSlopes.size() && lowBase.size() == lowMinority.size() &&
              lowBase.size() == bends.size());
    const int W = guide.cols, H = guide.rows, w = lowBase.cols, h = lowBase.rows;
    CV_Assert(w == (W + factor - 1) / factor && h == (H + factor - 1) / factor);
    const ColumnTaps taps(W, w, factor);
    // The half-boxes are one cell deep; the guide is mirrored at its borders so that every box is full.
    const int radius = factor;
    base.create(H, W, CV_32FC1);
    const float negInv = (float)(-1.0 / (2.0 * range * range));
    const float self = (float)selfWeight;
    const float noise2 = (float)(boxNoise * boxNoise);
    CV_Assert(referenceRange > 0);
    const float refInv = (float)(1.0 / (2.0 * referenceRange * referenceRange));
    // Rows are independent: the result does not depend on the number of threads. Stripes of several
    // rows, so that the scratch of a stripe is allocated (and zeroed) once for all of them.
    const int kUpsampleRowsPerStripe = 8;
    parallel_for_(Range(0, H), [&](const Range& rows) {
        UpsampleRow r;
        HalfBoxes boxes(radius, W);
        std::vector<uchar> nearBend(W);
        std::vector<float> refRow(W), refW(W);
        for (int y = rows.start; y < rows.end; y++)
        {
            const double v = (y - 0.5 * (factor - 1)) / factor;
            const int i0 = cvFloor(v);
            float wv[4];
            cubicBSpline(v - i0, wv);
            const float* L = guide.ptr<float>(y);
            // One walk over the pixels' 4 x 4 taps gives two things. Pixels with a bend among their
            // taps get the half-box test; the others keep the plain weights, so that texture away
            // from bends is left alone. The reference is the cubic B-spline approximation of the
            // reduced base at the pixel (the samples' values, without their tilts), smooth and
            // exact on ramps and plateaus.
            std::fill(nearBend.begin(), nearBend.end(), (uchar)0);
            std::fill(refRow.begin(), refRow.end(), 0.f);
            std::fill(refW.begin(), refW.end(), 0.f);
            int taps4 = 0;
            for (int a = 0; a < 4; a++)
            {
                const int i = i0 - 1 + a;
                if (i < 0 || i >= h)
                    continue;
                taps4 += 4;
                const float* B = lowBase.ptr<float>(i);
                const uchar* bendRow = bends.ptr<uchar>(i);
                for (int b = 0; b < 4; b++)
                {
                    const int* idx = &taps.index[(size_t)b * W];
                    const float* cw = &taps.weight[(size_t)b * W];
                    for (int x = 0; x < W; x++)
                    {
                        const float sw = wv[a] * cw[x];
                        refRow[x] += sw * B[idx[x]];
                        refW[x] += sw;
                    }
                    if (wv[a] != 0.f)
                        for (int x = 0; x < W; x++)
                            if (cw[x] > 0.f)
                                nearBend[x] |= bendRow[idx[x]];
                }
            }
            bool anyBend = false, anyCorner = false;
            for (int x = 0; x < W; x++)
            {
                anyBend |= nearBend[x] != 0;
                anyCorner |= (nearBend[x] & kCorner) == kCorner;
            }
            if (anyBend)
                boxes.compute(guide, y, L, anyCorner);
            for (int x = 0; x < W; x++)
                refRow[x] = refW[x] > 0.f ? refRow[x] / refW[x] : L[x];
            float* out = base.ptr<float>(y);
            for (int x0 = 0; x0 < W; x0 += UpsampleRow::kChunk)
            {
                r.x0 = x0;
                r.W = std::min(UpsampleRow::kChunk, W - x0);
                r.nearBend = &nearBend[x0];
                bool runBend = false;
                r.runCorner = false;
                for (int x = 0; x < r.W && anyBend; x++)
                {
                    runBend |= r.nearBend[x] != 0;
                    r.runCorner |= (r.nearBend[x] & kCorner) == kCorner;
                }
                int c = 0;
                for (int a = 0; a < 4; a++)
                {
                    const int i = i0 - 1 + a;
                    if (i < 0 || i >= h)
                        continue;
                    const float dv = (float)((y - cellCentre(i, factor, H)) / factor);
                    for (int b = 0; b < 4; b++, c++)
                        tapCandidates(L + x0, &refRow[x0], lowBase.ptr<float>(i), lowSlopes.ptr<Vec2f>(i),
                                      lowMinority.ptr<Vec4f>(i), taps, b, wv[a], dv, negInv, 1.f / factor,
                                      runBend ? &boxes : nullptr, c, taps4 + 2 * c, r);
                }
                weighCandidates(L + x0, self, boxes.box[0].n, boxes.box[4].n, noise2, (float)kMinorityBoxCap, refInv,
                                (float)kUpsampleReferenceCap, c, 3 * c, r);
                for (int x = 0; x < r.W; x++)
                    out[x0 + x] = r.accP[x] / r.accW[x];
            }
        }
    }, (H + kUpsampleRowsPerStripe - 1) / kUpsampleRowsPerStripe);
}

int reductionFactorFor(double sigmaSpace)
{
    // An integer factor keeps the cells square and aligned with the pixels.
    // At most INT_MAX before rounding: a sigma near FLT_MAX must not wrap around to 1.
    return std::max(1, cvRound(std::min(sigmaSpace / kReducedSigma, (double)INT_MAX)));
}

Mat correctBendBase(const Mat& base, const Mat& samples, double sigma, double sigmaRange)
{
    return correctBendBase(base, samples, std::max(1, cvRound(kBendBaseReach * sigma)),
                           kBendSampleFloor * sigmaRange * kBendSampleFloor * sigmaRange, kBendBaseGain * sigmaRange,
                           kBendBaseEdge * sigmaRange);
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
    lowBase = correctBendBase(lowBase, low.mean, sigma, sigmaRange);
    const Mat slopes = planeSlopes(lowBase, gtheta, low.slope, factor);
    reducedMs = msSince(t0);

    const int64 t1 = getTickCount();
    // The centre tap's share of the full-resolution filter's domain weights.
    const double selfWeight = 1.0 / (2.0 * CV_PI * sigmaSpace * sigmaSpace);
    const Mat bends = bendCells(lowBase, slopes, kBendThreshold * sigmaRange);
    upsampleTiltedPlanes(lowBase, slopes, low.minority, bends, logLum, factor, base, kUpsampleRangeFactor * sigmaRange,
                         selfWeight, kUpsampleBoxNoise * sigmaRange,
                         kUpsampleReferenceFactor * kUpsampleRangeFactor * sigmaRange);
    upsampleMs = msSince(t1);
    return factor;
}

void bilateralBase(const Mat& logLum, Mat& base, double sigmaSpace, double sigmaRange)
{
    CV_Assert(logLum.type() == CV_32FC1);
    // OpenCV's own window (d = -1: radius round(1.5 sigmaSpace)), clipped to the image's diagonal,
    // beyond which it holds no other pixel; the Gaussian keeps its sigma.
    const double diagonal = std::ceil(std::hypot(logLum.cols - 1.0, logLum.rows - 1.0));
    const int radius = std::max(1, cvRound(std::min(1.5 * sigmaSpace, std::max(diagonal, 1.0))));
    const double taps = (double)logLum.total() * (2.0 * radius + 1) * (2.0 * radius + 1);
    if (taps > kMaxBilateralTaps)
        CV_Error_(Error::StsOutOfRange,
                  ("sigmaSpace = %g is too large for this image with TONEMAP_BASE_BILATERAL: a window of radius %d "
                   "at each of %zu pixels exceeds the limit of 2^38 tap evaluations", sigmaSpace, radius,
                   logLum.total()));
    bilateralFilter(logLum, base, 2 * radius + 1, sigmaRange, sigmaSpace, BORDER_REFLECT);
}

}}} // namespace cv::trilateral::impl

namespace cv {
namespace trilateral {
namespace stages {

void correctBendBase(InputArray base, InputArray samples, OutputArray dst, double sigma, double sigmaRange)
{
    CV_CheckTypeEQ(base.type(), CV_32FC1, "base must be CV_32FC1");
    CV_CheckTypeEQ(samples.type(), CV_32FC1, "samples must be CV_32FC1");
    CV_CheckEQ(base.size(), samples.size(), "base and samples must have one size");
    CV_CheckGT(sigma, 0.0, "sigma must be positive");
    CV_CheckGT(sigmaRange, 0.0, "sigmaRange must be positive");
    impl::correctBendBase(base.getMat(), samples.getMat(), sigma, sigmaRange).copyTo(dst);
}

}}} // namespace cv::trilateral::stages
