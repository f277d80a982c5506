// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Stage 1: bilateral smoothing of the gradient field, Eqs. 4-5, giving G_theta.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "window.hpp"

namespace cv {
namespace trilateral {
namespace impl {

namespace {

//! Lines per work item of the pair method: fixed, though the results do not depend on it.
enum { kBandLines = 64 };

/** The line stride, in samples, at which smoothGradientPairs reads planes of width W: W, or in
column order one cache line more where a line of W samples is a multiple of two cache lines long
(in line order consecutive taps read the same lines, and a copy would only cost memory). */
template<typename WT>
int pairLineStride(int W, bool columnOrder)
{
    const int line = 64 / (int)sizeof(WT);   // samples per cache line
    return columnOrder && W % (2 * line) == 0 ? W + line : W;
}

//! The planes of `src` (H lines of W samples) at a line stride of `stride` samples.
template<typename WT>
void copyAtStride(const Field<WT>& src, int H, int W, int stride, Field<WT>& dst)
{
    dst.create(src.components, (size_t)H * stride);
    parallel_for_(Range(0, H), [&](const Range& range) {
        for (int k = 0; k < src.components; k++)
            for (int y = range.start; y < range.end; y++)
                std::copy(src.plane(k) + (size_t)y * W, src.plane(k) + (size_t)(y + 1) * W,
                          dst.plane(k) + (size_t)y * stride);
    });
}

// A 2-D signal over the pairs of the half window, bands of lines in parallel. A band first runs
// the reachY lines above it for their contributions to its lines only (the taps that reach the
// band), so every sample receives the same contributions in the same order wherever the bands
// begin: the results depend neither on the bands nor on the threads.
// The tap order (PairWindow): taps dx and dx + 1 of a line update overlapping vectors of the same
// partner line, and a load that overlaps a store still in flight waits until that store is
// written (store-to-load forwarding fails). Line order therefore takes a line's taps kPairLineStep
// apart (dx modulo 8 first), which leaves such pairs a few taps apart; column order separates them
// by a whole column but jumps between lines at every tap, and with more than two gradient planes,
// which lie a multiple of 4 KiB apart for common image sizes and so share cache sets, those jumps
// evict the planes' lines. Column order for one channel, line order for more (the faster of the
// two for each, measured at 1024x768 and 1024x512).
//
// Where lines lie a multiple of 128 bytes apart (widths of 1024 or 2048 floats, say), the lines
// that a column of taps reads share a few L1 cache sets and evict each other; column order then
// reads copies of the planes at a stride one cache line longer, whose lines step through 64 sets.
// Only the addresses change, not the results.
template<typename WT>
void smoothGradientPairs(const Layout& L, const Field<WT>& grad, const Field<WT>& valid, double sigmaSpace,
                         int windowRadius, WT scale, Field<WT>& out)
{
    const int K = grad.components, H = L.size[0], W = L.width();
    const size_t n = L.total;
    const bool columnOrder = K <= 2;
    const PairWindow<WT> window(L, sigmaSpace, windowRadius, columnOrder);
    const int lineStride = pairLineStride<WT>(W, columnOrder);
    Field<WT> gradCopy, validCopy;
    const Field<WT>& g = lineStride == W ? grad : gradCopy;
    const Field<WT>& v = lineStride == W ? valid : validCopy;
    if (lineStride != W)
    {
        copyAtStride(grad, H, W, lineStride, gradCopy);
        if (!valid.empty())
            copyAtStride(valid, H, W, lineStride, validCopy);
    }
    const int reach = window.reachY, T = window.count();
    const int pad = window.reachX + 64;               // the widest vector of lanes past the ends
    const ptrdiff_t stride = W + 2 * pad;
    const size_t slot = (size_t)(K + 1) * stride;
    const int bands = (H + kBandLines - 1) / kBandLines;
    parallel_for_(Range(0, bands), [&](const Range& range) {
        std::vector<WT> ring((size_t)(reach + 1) * slot);
        std::vector<WT*> partner(reach + 1), tapPartner(T);
        std::vector<ptrdiff_t> delta(T);
        std::vector<int> dx(T);
        std::vector<WT> logWeight(T);
        for (int b = range.start; b < range.end; b++)
        {
            const int y0 = b * kBandLines, y1 = std::min(H, y0 + kBandLines);
            std::fill(ring.begin(), ring.end(), (WT)0);
            for (int y = std::max(0, y0 - reach); y < y1; y++)
            {
                // The slot of line y + reach last held line y - 1, which is done.
                WT* fresh = ring.data() + (size_t)((y + reach) % (reach + 1)) * slot;
                std::fill(fresh, fresh + slot, (WT)0);
                for (int d = 0; d <= reach; d++)
                    partner[d] = ring.data() + (size_t)((y + d) % (reach + 1)) * slot + pad;
                // The taps that stay inside the signal and, from a line above the band, reach it.
                const int dyMin = y < y0 ? y0 - y : 0, dyMax = H - 1 - y;
                kernels::TapRow<WT> taps = {};
                taps.delta = delta.data();
                taps.dx = dx.data();
                taps.logWeight = logWeight.data();
                for (int t = 0; t < T; t++)
                    if (window.dy[t] >= dyMin && window.dy[t] <= dyMax)
                    {
                        const int i = taps.count++;
                        delta[i] = (ptrdiff_t)window.dy[t] * lineStride + window.dx[t];
                        dx[i] = window.dx[t];
                        logWeight[i] = window.logWeight[t];
                        tapPartner[i] = partner[window.dy[t]] + window.dx[t];
                    }
                kernels::GradientPairArgs<WT> a;
                a.grad = g.data;
                a.valid = v.empty() ? nullptr : v.data;
                a.total = g.total;
                a.lineStart = (ptrdiff_t)y * lineStride;
                a.out = y >= y0 ? out.data + (size_t)y * W : nullptr;
                a.outTotal = n;
                a.K = K;
                a.width = W;
                a.x0 = 0;
                a.x1 = W;
                a.taps = taps;
                a.partner = partner.data();
                a.tapPartner = tapPartner.data();
                a.partnerStride = stride;
                a.rangeScale = scale;
                kernels::smoothGradientPairRow(a);
            }
        }
    });
}

} // namespace

template<typename WT>
void smoothGradientField(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid,
                         double sigmaSpace, double sigmaGradient, int windowRadius, Field<WT>& out)
{
    const int K = grad.components, W = L.width();
    const size_t n = L.total;
    out.create(K, n);
    const WT scale = (WT)(negInvTwoSigma2(sigmaGradient, channels) * kLog2e);
    if (L.ndims == 2 && K <= 8)
        smoothGradientPairs(L, grad, valid, sigmaSpace, windowRadius, scale, out);
    else
    {
        const Window<WT> window(L, sigmaSpace, windowRadius);
        forEachChunk(L, window, [&](size_t line, int x0, int x1, const LineTaps<WT>& taps) {
            kernels::GradientRowArgs<WT> a;
            a.grad = grad.data;
            a.out = out.data;
            a.valid = valid.empty() ? nullptr : valid.data;
            a.total = n;
            a.lineStart = (ptrdiff_t)(line * W);
            a.K = K;
            a.width = W;
            a.x0 = x0;
            a.x1 = x1;
            a.taps = taps.all();
            a.rangeScale = scale;
            kernels::smoothGradientRow(a);
        });
    }
    // Missing samples: their result is defined as 0 (their sums hold nothing meaningful).
    if (!valid.empty())
        parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
            for (size_t i = (size_t)range.start * W; i < (size_t)range.end * W; i++)
                if (valid.data[i] == 0)
                    for (int k = 0; k < K; k++)
                        out.data[(size_t)k * n + i] = 0;
        });
}

template void smoothGradientField<float>(const Layout&, const Field<float>&, int, const Field<float>&, double, double, int, Field<float>&);
template void smoothGradientField<double>(const Layout&, const Field<double>&, int, const Field<double>&, double, double, int, Field<double>&);

} // namespace impl

namespace stages {

namespace {
template<typename WT>
void smoothGradientT(const Mat& gradMat, OutputArray dst, int channels, double sigmaSpace, double sigmaGradient,
                     int windowRadius, InputArray validArr)
{
    using namespace impl;
    const Layout L = Layout::of(gradMat);
    Field<WT> grad, valid, out;
    matToPlanar(gradMat, grad);
    validityToPlanar(validArr, gradMat, valid);
    zeroInvalid(grad, valid);
    smoothGradientField(L, grad, channels, valid, sigmaSpace, sigmaGradient, windowRadius, out);
    planarToMat(out, gradMat, dst);
}
} // namespace

void smoothGradient(InputArray gradArr, OutputArray gtheta, int channels, double sigmaSpace,
                    double sigmaGradient, int windowRadius, InputArray valid)
{
    Mat grad = gradArr.getMat();
    CV_Assert(!grad.empty());
    CV_CheckDepth(grad.depth(), grad.depth() == CV_32F || grad.depth() == CV_64F, "grad must be CV_32F or CV_64F");
    const impl::Layout L = impl::Layout::of(grad);
    CV_CheckGE(L.ndims, 1, "grad must have at least one axis of size > 1");
    CV_CheckGE(channels, 1, "channels must be >= 1");
    CV_CheckEQ(grad.channels(), channels * L.ndims, "grad must have channels * (number of spatial axes) channels");
    impl::checkSigmaSpace(sigmaSpace);
    CV_Check(sigmaGradient, impl::isFinite(sigmaGradient) && sigmaGradient >= 0,
             "sigmaGradient must be finite and >= 0");
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    if (grad.depth() == CV_64F)
        smoothGradientT<double>(grad, gtheta, channels, sigmaSpace, sigmaGradient, windowRadius, valid);
    else
        smoothGradientT<float>(grad, gtheta, channels, sigmaSpace, sigmaGradient, windowRadius, valid);
}

} // namespace stages
}} // namespace cv::trilateral
