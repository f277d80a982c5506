// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// A second transcription of the trilateral filter, written from the paper's text (Choudhury and
// Tumblin 2003, Eqs. 4-11 and §3.3) and the decisions that trilateral_filter.hpp and stages.hpp
// document, without reading the implementation: double precision, a direct loop over every
// window, min and max taken over each square directly (no stack). It is slow on purpose; the
// tests give it small signals.
//
// Reading of the paper (the equations are garbled in the text extraction; reconstructed here):
//   Eq. 4-5   G_theta(x) = 1/k_theta sum_zeta gradI(x+zeta) c(zeta) s(|gradI(x+zeta) - gradI(x)|),
//             k_theta    = sum_zeta c(zeta) s(|gradI(x+zeta) - gradI(x)|),
//             c, s Gaussians exp(-d^2 / (2 sigma^2)) of widths sigma_c_theta and sigma_s_theta.
//   §3.1      gradI(m,n) = (I(m+1,n) - I(m,n), I(m,n+1) - I(m,n)): forward differences.
//   Eq. 6     P(x, zeta) = I(x) + G_theta(x) . zeta
//   Eq. 7     I_delta(x, zeta) = I(x + zeta) - P(x, zeta)
//   Eq. 8-9   I_out(x) = I(x) + 1/k_delta sum_zeta I_delta c(zeta) s(I_delta) f_theta(x, zeta),
//             k_delta  = sum_zeta c(zeta) s(I_delta) f_theta(x, zeta)
//   Eq. 10    f_theta(x, zeta) = 1 if |G_theta(x + zeta) - G_theta(x)| < R, else 0, approximated
//             (§3.2) by the largest inscribed square found in a min-max stack.
//   Eq. 11    sigma_s_theta = beta (max G_avg - min G_avg), G_avg the mean gradient over a disc of
//             radius sigma_c_theta; §3.3: R = sigma_s_theta, sigma_c = sigma_c_theta,
//             sigma_s = sigma_s_theta, beta = 0.15.
// Decisions taken from the public header (trilateral_filter.hpp, stages.hpp):
//   - sigmas are standard deviations; windows (domain Gaussians) are the ball |zeta| <= W,
//     W = ceil(3 sigma_c), clipped to the signal (no samples outside; weights renormalised);
//     W and the radius of the ball of Eq. 11 are at most the signal's diagonal, rounded up (a
//     larger ball holds no other sample);
//   - the last sample of an axis takes the backward difference;
//   - norms over channels are root mean squares over the channels (of the Euclidean norm over
//     axes for gradients), so C equal channels give the one-channel result;
//   - G_avg averages gradient magnitudes over the ball of radius sigma_c_theta inside the signal;
//   - stack level k covers the square of half-width min(2^k - 1, W) (the paper's recursion:
//     offsets 0, +-2^(k-1) over level k-1); the search goes up to the lowest level whose
//     half-width reaches W; Eq. 10 is tested per component with "<=", and the region is the
//     square of the highest level that passes (a square of level k contains those below it);
//     the detail filter uses that square intersected with the ball of radius W;
//   - TRILATERAL_TUNING_NOISE_AWARE: sigma_n = median |h| * 1.4826 / sqrt(6^A), h the separable
//     [1 -2 1] x ... x [1 -2 1] filter over the A axes of size >= 3, at every sample where it is
//     defined, channels pooled; nu = 2 sqrt(D) sigma_n; sigma_s_theta >= 3 nu, R >= nu,
//     sigma_s >= 4 sigma_n, each a floor on its own §3.3 value;
//   - overrides > 0 (maxRegionLevel >= 0) replace the derived value; an overridden sigma_s_theta
//     also replaces the §3.3 value that R and sigma_s are tied to (floors still apply to those);
//     a maxRegionLevel above the top level is the top level.
// The median of an even number of values is the upper of the two middle ones (stages.hpp).

#ifndef OPENCV_TRILATERAL_TEST_PAPER_ORACLE_HPP
#define OPENCV_TRILATERAL_TEST_PAPER_ORACLE_HPP

#include <algorithm>
#include <cmath>
#include <vector>

#include "opencv2/core.hpp"

namespace opencv_test {
namespace paper_oracle {

//! A signal on a grid: the spatial axes (size > 1) in cv::Mat order (outermost first), channels
//! interleaved, one double per channel and sample.
struct Signal
{
    std::vector<int> size;
    int channels = 0;
    std::vector<double> value;

    int dims() const { return (int)size.size(); }
    size_t samples() const
    {
        size_t n = 1;
        for (int s : size)
            n *= (size_t)s;
        return n;
    }
};

inline Signal fromMat(const cv::Mat& m)
{
    CV_Assert(m.isContinuous());
    Signal s;
    for (int a = 0; a < m.dims; a++)
        if (m.size[a] > 1)
            s.size.push_back(m.size[a]);
    s.channels = m.channels();
    cv::Mat d;
    m.convertTo(d, CV_64F);
    const double* p = d.ptr<double>();
    s.value.assign(p, p + m.total() * m.channels());
    return s;
}

//! Coordinates of the samples of a signal.
struct Grid
{
    std::vector<int> size;
    std::vector<long> stride;

    explicit Grid(const std::vector<int>& sz) : size(sz), stride(sz.size())
    {
        long s = 1;
        for (int a = (int)sz.size() - 1; a >= 0; a--)
        {
            stride[a] = s;
            s *= sz[a];
        }
    }
    int dims() const { return (int)size.size(); }
    std::vector<int> coords(long i) const
    {
        std::vector<int> c(size.size());
        for (int a = 0; a < dims(); a++)
        {
            c[a] = (int)(i / stride[a]);
            i %= stride[a];
        }
        return c;
    }
    //! Index of the sample at c + off, or -1 outside the signal.
    long at(const std::vector<int>& c, const std::vector<int>& off) const
    {
        long i = 0;
        for (int a = 0; a < dims(); a++)
        {
            const int v = c[a] + off[a];
            if (v < 0 || v >= size[a])
                return -1;
            i += v * stride[a];
        }
        return i;
    }
};

//! All offsets of the box [-r, r]^D.
inline std::vector<std::vector<int>> box(int D, int r)
{
    std::vector<std::vector<int>> out;
    std::vector<int> off(D, -r);
    if (D == 0)
        return out;
    for (;;)
    {
        out.push_back(off);
        int a = D - 1;
        while (a >= 0 && off[a] == r)
            off[a--] = -r;
        if (a < 0)
            return out;
        off[a]++;
    }
}

//! The signal's diagonal, rounded up: the longest offset between two of its samples.
inline int diagonal(const std::vector<int>& size)
{
    double d2 = 0;
    for (int s : size)
        d2 += (double)(s - 1) * (s - 1);
    return (int)std::ceil(std::sqrt(d2));
}

inline double squaredLength(const std::vector<int>& off)
{
    double s = 0;
    for (int v : off)
        s += (double)v * v;
    return s;
}

inline int chebyshevLength(const std::vector<int>& off)
{
    int m = 0;
    for (int v : off)
        m = std::max(m, std::abs(v));
    return m;
}

//! Everything the filter derives, named as in cv::trilateral::TrilateralParams.
struct Params
{
    double sigmaSpace = 0, sigmaGradient = 0, regionThreshold = 0, sigmaRange = 0;
    int windowRadius = 0, maxRegionLevel = 0;
    double gradientSpread = 0, noiseSigma = 0;
};

//! Overrides as TrilateralFilter takes them: > 0 (maxRegionLevel: >= 0) replaces the derived value.
struct Overrides
{
    double sigmaGradient = 0, regionThreshold = 0, sigmaRange = 0;
    int maxRegionLevel = -1;
};

//! §3.1: forward differences, backward at the last sample; component c*D + a is channel c along
//! the a-th axis counted from the innermost.
inline std::vector<double> forwardGradient(const Signal& s)
{
    const Grid g(s.size);
    const int D = s.dims(), C = s.channels;
    const long n = (long)s.samples();
    std::vector<double> grad((size_t)n * C * D);
    for (long i = 0; i < n; i++)
    {
        const std::vector<int> c = g.coords(i);
        for (int k = 0; k < D; k++) // k: Mat order
        {
            const int a = D - 1 - k;
            std::vector<int> off(D, 0);
            long from = i, to;
            if (c[k] + 1 < s.size[k])
            {
                off[k] = 1;
                to = g.at(c, off);
            }
            else
            {
                off[k] = -1;
                to = i;
                from = g.at(c, off);
            }
            for (int ch = 0; ch < C; ch++)
                grad[((size_t)i * C + ch) * D + a] = s.value[(size_t)to * C + ch] - s.value[(size_t)from * C + ch];
        }
    }
    return grad;
}

//! Root mean square over the channels of the Euclidean norm over the axes of C*D components.
inline double gradientNorm(const double* v, int C, int D)
{
    double s = 0;
    for (int j = 0; j < C * D; j++)
        s += v[j] * v[j];
    return std::sqrt(s / C);
}

//! Eq. 11: max - min of the gradient magnitude averaged over the ball of radius rho.
inline double gradientSpread(const Signal& s, const std::vector<double>& grad, double rho)
{
    const Grid g(s.size);
    const int D = s.dims(), C = s.channels;
    const long n = (long)s.samples();
    std::vector<double> mag(n);
    for (long i = 0; i < n; i++)
        mag[i] = gradientNorm(&grad[(size_t)i * C * D], C, D);
    rho = std::min(rho, (double)diagonal(s.size));
    const std::vector<std::vector<int>> offsets = box(D, (int)std::floor(rho));
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (long i = 0; i < n; i++)
    {
        const std::vector<int> c = g.coords(i);
        double sum = 0;
        int count = 0;
        for (const std::vector<int>& off : offsets)
        {
            if (squaredLength(off) > rho * rho)
                continue;
            const long j = g.at(c, off);
            if (j < 0)
                continue;
            sum += mag[j];
            count++;
        }
        lo = std::min(lo, sum / count);
        hi = std::max(hi, sum / count);
    }
    return hi - lo;
}

//! Noise estimate of stages::estimateNoise, as its documentation describes it.
inline double estimateNoise(const Signal& s)
{
    const Grid g(s.size);
    const int D = s.dims(), C = s.channels;
    std::vector<int> axes;
    for (int k = 0; k < D; k++)
        if (s.size[k] >= 3)
            axes.push_back(k);
    if (axes.empty())
        return 0;
    const std::vector<std::vector<int>> taps = box((int)axes.size(), 1);
    std::vector<double> h;
    for (long i = 0; i < (long)s.samples(); i++)
    {
        const std::vector<int> c = g.coords(i);
        bool inside = true;
        for (int k : axes)
            inside = inside && c[k] >= 1 && c[k] + 1 < s.size[k];
        if (!inside)
            continue;
        for (int ch = 0; ch < C; ch++)
        {
            double v = 0;
            for (const std::vector<int>& t : taps)
            {
                std::vector<int> off(D, 0);
                double w = 1;
                for (size_t q = 0; q < axes.size(); q++)
                {
                    off[axes[q]] = t[q];
                    w *= t[q] == 0 ? -2.0 : 1.0;
                }
                v += w * s.value[(size_t)g.at(c, off) * C + ch];
            }
            h.push_back(std::fabs(v));
        }
    }
    if (h.empty())
        return 0;
    std::sort(h.begin(), h.end());
    const double median = h[h.size() / 2];
    return median * 1.4826 / std::sqrt(std::pow(6.0, (double)axes.size()));
}

//! §3.3 (and the noise floors of TRILATERAL_TUNING_NOISE_AWARE when noiseAware).
inline Params deriveParams(const Signal& s, double sigmaSpace, double beta, bool noiseAware,
                           const Overrides& o = Overrides())
{
    Params p;
    p.sigmaSpace = sigmaSpace;
    p.windowRadius = (int)std::min(std::ceil(3 * sigmaSpace), (double)diagonal(s.size));
    p.maxRegionLevel = 0;
    while ((1 << p.maxRegionLevel) - 1 < p.windowRadius)
        p.maxRegionLevel++;
    if (o.maxRegionLevel >= 0)
        p.maxRegionLevel = std::min(o.maxRegionLevel, p.maxRegionLevel);
    p.gradientSpread = gradientSpread(s, forwardGradient(s), sigmaSpace);
    const double paper = o.sigmaGradient > 0 ? o.sigmaGradient : beta * p.gradientSpread;
    p.noiseSigma = noiseAware ? estimateNoise(s) : 0;
    const double nu = 2 * std::sqrt((double)s.dims()) * p.noiseSigma;
    p.sigmaGradient = o.sigmaGradient > 0 ? o.sigmaGradient : std::max(paper, 3 * nu);
    p.regionThreshold = o.regionThreshold > 0 ? o.regionThreshold : std::max(paper, nu);
    p.sigmaRange = o.sigmaRange > 0 ? o.sigmaRange : std::max(paper, 4 * p.noiseSigma);
    return p;
}

//! exp(-d^2 / (2 sigma^2)); sigma 0 (or one whose square underflows) keeps only d = 0.
inline double gauss(double d2, double sigma)
{
    return d2 == 0 ? 1.0 : std::exp(-d2 / (2 * sigma * sigma));
}

//! Eqs. 4-5: bilateral filter of the gradient vectors. Also returns, per sample, the largest
//! difference (max norm) between a window gradient and the centre one, the scale of any error
//! of a weighted average over that window. weightSumScale multiplies k_theta (see filterDetail).
inline std::vector<double> smoothGradient(const Signal& s, const std::vector<double>& grad, const Params& p,
                                          std::vector<double>* windowRange = 0, double weightSumScale = 1)
{
    const Grid g(s.size);
    const int D = s.dims(), C = s.channels, K = C * D, W = p.windowRadius;
    const long n = (long)s.samples();
    const std::vector<std::vector<int>> offsets = box(D, W);
    std::vector<double> out((size_t)n * K);
    if (windowRange)
        windowRange->assign(n, 0.0);
    std::vector<double> sum(K);
    for (long i = 0; i < n; i++)
    {
        const std::vector<int> c = g.coords(i);
        const double* gi = &grad[(size_t)i * K];
        std::fill(sum.begin(), sum.end(), 0.0);
        double k = 0;
        for (const std::vector<int>& off : offsets)
        {
            const double d2 = squaredLength(off);
            if (d2 > (double)W * W)
                continue;
            const long j = g.at(c, off);
            if (j < 0)
                continue;
            const double* gj = &grad[(size_t)j * K];
            double diff2 = 0, diffMax = 0;
            for (int q = 0; q < K; q++)
            {
                diff2 += (gj[q] - gi[q]) * (gj[q] - gi[q]);
                diffMax = std::max(diffMax, std::fabs(gj[q] - gi[q]));
            }
            const double w = gauss(d2, p.sigmaSpace) * gauss(diff2 / C, p.sigmaGradient);
            for (int q = 0; q < K; q++)
                sum[q] += w * gj[q];
            k += w;
            if (windowRange)
                (*windowRange)[i] = std::max((*windowRange)[i], diffMax);
        }
        for (int q = 0; q < K; q++)
            out[(size_t)i * K + q] = sum[q] / (k * weightSumScale);
    }
    return out;
}

//! Half-width of the square of stack level k.
inline int levelRadius(int k, int windowRadius)
{
    return k >= 30 ? windowRadius : std::min((1 << k) - 1, windowRadius);
}

//! For every sample and level 0..maxRegionLevel: the largest |G_theta(y) - G_theta(x)| over the
//! components and the samples y of the level's square (inside the signal). Eq. 10 passes a
//! level where this is <= R.
inline std::vector<std::vector<double>> levelDeviations(const Signal& s, const std::vector<double>& gtheta,
                                                        const Params& p)
{
    const Grid g(s.size);
    const int D = s.dims(), K = s.channels * D;
    const long n = (long)s.samples();
    const int levels = std::min(p.maxRegionLevel, 30) + 1;
    std::vector<std::vector<std::vector<int>>> squares(levels);
    for (int k = 0; k < levels; k++)
        squares[k] = box(D, levelRadius(k, p.windowRadius));
    std::vector<std::vector<double>> dev(n, std::vector<double>(levels, 0.0));
    for (long i = 0; i < n; i++)
    {
        const std::vector<int> c = g.coords(i);
        for (int k = 0; k < levels; k++)
        {
            double m = 0;
            for (const std::vector<int>& off : squares[k])
            {
                const long j = g.at(c, off);
                if (j < 0)
                    continue;
                for (int q = 0; q < K; q++)
                    m = std::max(m, std::fabs(gtheta[(size_t)j * K + q] - gtheta[(size_t)i * K + q]));
            }
            dev[i][k] = m;
        }
    }
    return dev;
}

//! §3.2: the half-width of the highest level whose square passes Eq. 10 with threshold R.
inline std::vector<int> regions(const std::vector<std::vector<double>>& dev, double R, int windowRadius)
{
    std::vector<int> r(dev.size());
    for (size_t i = 0; i < dev.size(); i++)
    {
        int k = 0;
        while (k + 1 < (int)dev[i].size() && dev[i][k + 1] <= R)
            k++;
        r[i] = levelRadius(k, windowRadius);
    }
    return r;
}

//! Eqs. 6-9 with the given regions. detailRange receives, per sample, the largest |I_delta|
//! (max over channels) over the filtered window: the scale of any error of its weighted average.
//! weightSumScale multiplies k_delta (1 for the filter; the tests use other values to check that
//! their tolerance sees a wrong weight sum).
inline std::vector<double> filterDetail(const Signal& s, const std::vector<double>& gtheta,
                                        const std::vector<int>& region, const Params& p,
                                        std::vector<double>* detailRange = 0, double weightSumScale = 1)
{
    const Grid g(s.size);
    const int D = s.dims(), C = s.channels, K = C * D, W = p.windowRadius;
    const long n = (long)s.samples();
    const std::vector<std::vector<int>> offsets = box(D, W);
    std::vector<double> out((size_t)n * C);
    if (detailRange)
        detailRange->assign(n, 0.0);
    std::vector<double> delta(C), sum(C);
    for (long i = 0; i < n; i++)
    {
        const std::vector<int> c = g.coords(i);
        const double* gt = &gtheta[(size_t)i * K];
        std::fill(sum.begin(), sum.end(), 0.0);
        double k = 0;
        for (const std::vector<int>& off : offsets)
        {
            const double d2 = squaredLength(off);
            if (d2 > (double)W * W || chebyshevLength(off) > region[i])
                continue;
            const long j = g.at(c, off);
            if (j < 0)
                continue;
            double delta2 = 0;
            for (int ch = 0; ch < C; ch++)
            {
                double plane = s.value[(size_t)i * C + ch];          // Eq. 6
                for (int kk = 0; kk < D; kk++)
                    plane += gt[ch * D + (D - 1 - kk)] * off[kk];
                delta[ch] = s.value[(size_t)j * C + ch] - plane;     // Eq. 7
                delta2 += delta[ch] * delta[ch];
                if (detailRange)
                    (*detailRange)[i] = std::max((*detailRange)[i], std::fabs(delta[ch]));
            }
            const double w = gauss(d2, p.sigmaSpace) * gauss(delta2 / C, p.sigmaRange);
            for (int ch = 0; ch < C; ch++)
                sum[ch] += w * delta[ch];
            k += w;
        }
        k *= weightSumScale;
        for (int ch = 0; ch < C; ch++)                               // Eqs. 8-9
            out[(size_t)i * C + ch] = s.value[(size_t)i * C + ch] + sum[ch] / k;
    }
    return out;
}

}} // namespace opencv_test::paper_oracle

#endif
