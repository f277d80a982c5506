// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Stage 0: the forward-difference gradient (§3.1) and the two signal statistics that §3.3 and
// the noise floor derive the parameters from.

#include "precomp.hpp"
#include "stages_impl.hpp"

namespace cv {
namespace trilateral {
namespace impl {

template<typename WT>
void forwardGradientField(const Layout& L, const Field<WT>& src, const Field<WT>& valid, Field<WT>& grad)
{
    const int C = src.components, D = L.ndims, W = L.width();
    const size_t n = L.total;
    grad.create(C * D, n);
    const WT* v = valid.empty() ? nullptr : valid.data;
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        int coords[kMaxDims];
        for (int line = range.start; line < range.end; line++)
        {
            L.lineCoords(line, coords);
            const size_t start = (size_t)line * W;
            for (int a = 0; a < D; a++)
            {
                const ptrdiff_t s = L.step[a];
                const int size = L.size[a];
                const bool inner = a == D - 1;
                for (int c = 0; c < C; c++)
                {
                    const WT* I = src.plane(c) + start;
                    WT* g = grad.plane(c * D + L.axisOfComponent(a)) + start;
                    if (!v)
                    {
                        // Forward differences, backward at the last sample of the axis.
                        if (inner)
                        {
                            for (int x = 0; x + 1 < W; x++)
                                g[x] = I[x + 1] - I[x];
                            g[W - 1] = W > 1 ? I[W - 1] - I[W - 2] : (WT)0;
                        }
                        else
                        {
                            const ptrdiff_t o = coords[a] + 1 < size ? s : -s;   // size > 1 on a spatial axis
                            const WT sign = coords[a] + 1 < size ? (WT)1 : (WT)-1;
                            for (int x = 0; x < W; x++)
                                g[x] = sign * (I[x + o] - I[x]);
                        }
                        continue;
                    }
                    const WT* vl = v + start;
                    for (int x = 0; x < W; x++)
                    {
                        const int pos = inner ? x : coords[a];
                        const bool hasFwd = pos + 1 < size && vl[x + s] != 0;
                        const bool hasBwd = pos > 0 && vl[x - s] != 0;
                        WT d = 0;
                        if (vl[x] == 0)
                            d = 0;
                        else if (hasFwd)
                            d = I[x + s] - I[x];
                        else if (hasBwd)
                            d = I[x] - I[x - s];
                        g[x] = d;
                    }
                }
            }
        }
    });
}

template<typename WT>
double gradientSpreadField(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid, double radius)
{
    const int K = grad.components, D = L.ndims, W = L.width();
    const size_t n = L.total, lines = L.lines();
    CV_Assert(D >= 1 && K == channels * D);
    const WT* v = valid.empty() ? nullptr : valid.data;
    radius = std::min(radius, (double)L.maxReach());   // a larger ball holds no other sample

    // Prefix sums of the magnitude (and of the valid count) along every line.
    AutoBuffer<double> prefix(lines * (W + 1));
    AutoBuffer<int> count(v ? lines * (W + 1) : 1);
    parallel_for_(Range(0, (int)lines), [&](const Range& range) {
        for (int line = range.start; line < range.end; line++)
        {
            double* P = &prefix[(size_t)line * (W + 1)];
            int* Q = v ? &count[(size_t)line * (W + 1)] : nullptr;
            P[0] = 0;
            if (Q) Q[0] = 0;
            for (int x = 0; x < W; x++)
            {
                const size_t i = (size_t)line * W + x;
                double m2 = 0;
                for (int k = 0; k < K; k++)
                {
                    const double g = grad.data[(size_t)k * n + i];
                    m2 += g * g;
                }
                const bool ok = !v || v[i] != 0;
                P[x + 1] = P[x] + (ok ? std::sqrt(m2 / channels) : 0.0);
                if (Q) Q[x + 1] = Q[x] + (ok ? 1 : 0);
            }
        }
    });

    // The ball as runs along the innermost axis: one run per offset of the outer axes.
    struct Run { std::vector<int> o; int half; };
    std::vector<Run> runs;
    {
        // Offsets along an outer axis beyond its extent reach no sample.
        std::vector<int> o(std::max(D - 1, 0)), lim(std::max(D - 1, 0));
        for (int a = 0; a < D - 1; a++)
            o[a] = -(lim[a] = std::min((int)std::floor(radius), L.size[a] - 1));
        for (;;)
        {
            double n2 = 0;
            for (int a = 0; a < D - 1; a++)
                n2 += (double)o[a] * o[a];
            if (n2 <= radius * radius)
                runs.push_back(Run{o, (int)std::floor(std::sqrt(radius * radius - n2) + 1e-9)});
            int a = D - 2;
            while (a >= 0 && o[a] == lim[a]) { o[a] = -lim[a]; a--; }
            if (a < 0) break;
            o[a]++;
        }
    }

    std::vector<double> lineMax(lines, -DBL_MAX), lineMin(lines, DBL_MAX);
    parallel_for_(Range(0, (int)lines), [&](const Range& range) {
        int coords[kMaxDims];
        std::vector<double> S(W), N(W);
        for (int line = range.start; line < range.end; line++)
        {
            L.lineCoords(line, coords);
            std::fill(S.begin(), S.end(), 0.0);
            std::fill(N.begin(), N.end(), 0.0);
            for (const Run& r : runs)
            {
                ptrdiff_t d = 0;
                bool inside = true;
                for (int a = 0; a < D - 1 && inside; a++)
                {
                    const int c = coords[a] + r.o[a];
                    inside = c >= 0 && c < L.size[a];
                    d += (ptrdiff_t)r.o[a] * L.step[a];
                }
                if (!inside)
                    continue;
                const size_t base = ((size_t)((ptrdiff_t)line * W + d) / W) * (W + 1);
                const double* P = &prefix[base];
                const int* Q = v ? &count[base] : nullptr;
                const int h = r.half;
                // Sum over [x - h, x + h] clipped to the line, in three branch-free pieces.
                const int a0 = std::min(h, W), a1 = std::max(a0, W - h);
                for (int x = 0; x < a0; x++)
                {
                    const int hi = std::min(W - 1, x + h);
                    S[x] += P[hi + 1] - P[0];
                    N[x] += Q ? Q[hi + 1] - Q[0] : hi + 1;
                }
                for (int x = a0; x < a1; x++)
                {
                    S[x] += P[x + h + 1] - P[x - h];
                    N[x] += Q ? Q[x + h + 1] - Q[x - h] : 2 * h + 1;
                }
                for (int x = a1; x < W; x++)
                {
                    const int lo = std::max(0, x - h);
                    S[x] += P[W] - P[lo];
                    N[x] += Q ? Q[W] - Q[lo] : W - lo;
                }
            }
            double mx = -DBL_MAX, mn = DBL_MAX;
            const WT* vl = v ? v + (size_t)line * W : nullptr;
            for (int x = 0; x < W; x++)
            {
                if ((vl && vl[x] == 0) || N[x] <= 0)
                    continue;
                const double g = S[x] / N[x];
                mx = std::max(mx, g);
                mn = std::min(mn, g);
            }
            lineMax[line] = mx;
            lineMin[line] = mn;
        }
    });
    double mx = -DBL_MAX, mn = DBL_MAX;
    for (size_t i = 0; i < lines; i++)
    {
        mx = std::max(mx, lineMax[i]);
        mn = std::min(mn, lineMin[i]);
    }
    return mx >= mn ? mx - mn : 0.0;
}

template<typename WT>
double estimateNoiseField(const Layout& L, const Field<WT>& src, const Field<WT>& valid)
{
    const int C = src.components, D = L.ndims, W = L.width();
    const size_t n = L.total, lines = L.lines();
    std::vector<int> axes;
    for (int a = 0; a < D; a++)
        if (L.size[a] >= 3)
            axes.push_back(a);
    if (axes.empty())
        return 0.0;

    // The product stencil of [1 -2 1] over the used axes, as offsets and weights.
    std::vector<ptrdiff_t> offs(1, 0);
    std::vector<double> wts(1, 1.0);
    for (int a : axes)
    {
        std::vector<ptrdiff_t> o2;
        std::vector<double> w2;
        for (size_t t = 0; t < offs.size(); t++)
            for (int d = -1; d <= 1; d++)
            {
                o2.push_back(offs[t] + d * L.step[a]);
                w2.push_back(wts[t] * (d == 0 ? -2.0 : 1.0));
            }
        offs.swap(o2);
        wts.swap(w2);
    }

    // A median needs no more than a few hundred thousand values: sample a regular sub-grid.
    const double budget = 262144.0 / C;
    const double q = (double)n / budget;
    const int sx = q <= 1 ? 1 : std::max(1, std::min(W / 4, (int)std::lround(std::sqrt(q))));
    const size_t sl = q <= 1 ? 1 : std::max<size_t>(1, (size_t)std::ceil(q / sx));
    const size_t sampledLines = (lines + sl - 1) / sl;
    const WT* v = valid.empty() ? nullptr : valid.data;
    std::vector<std::vector<float> > perLine(sampledLines);
    parallel_for_(Range(0, (int)sampledLines), [&](const Range& range) {
        int coords[kMaxDims];
        for (int li = range.start; li < range.end; li++)
        {
            const size_t line = (size_t)li * sl;
            L.lineCoords(line, coords);
            bool interior = true;
            for (int a : axes)
                if (a != D - 1)
                    interior = interior && coords[a] > 0 && coords[a] < L.size[a] - 1;
            if (!interior)
                continue;
            const bool innerUsed = axes.back() == D - 1;
            std::vector<float>& out = perLine[li];
            for (int x = innerUsed ? 1 : 0; x < (innerUsed ? W - 1 : W); x += sx)
            {
                const size_t i = line * W + x;
                bool ok = true;
                for (size_t t = 0; v && ok && t < offs.size(); t++)
                    ok = v[i + offs[t]] != 0;
                if (!ok)
                    continue;
                for (int c = 0; c < C; c++)
                {
                    const WT* I = src.plane(c);
                    double acc = 0;
                    for (size_t t = 0; t < offs.size(); t++)
                        acc += wts[t] * I[i + offs[t]];
                    out.push_back((float)std::abs(acc));
                }
            }
        }
    });
    std::vector<float> absVals;
    for (const std::vector<float>& p : perLine)
        absVals.insert(absVals.end(), p.begin(), p.end());
    if (absVals.empty())
        return 0.0;
    const double med = quantile(absVals, 0.5);
    return 1.4826 * med / std::sqrt(std::pow(6.0, (double)axes.size()));
}

#define TRILATERAL_INSTANTIATE_GRADIENT(WT) \
    template void forwardGradientField<WT>(const Layout&, const Field<WT>&, const Field<WT>&, Field<WT>&); \
    template double gradientSpreadField<WT>(const Layout&, const Field<WT>&, int, const Field<WT>&, double); \
    template double estimateNoiseField<WT>(const Layout&, const Field<WT>&, const Field<WT>&);
TRILATERAL_INSTANTIATE_GRADIENT(float)
TRILATERAL_INSTANTIATE_GRADIENT(double)
#undef TRILATERAL_INSTANTIATE_GRADIENT

} // namespace impl

namespace stages {

namespace {

template<typename WT>
void forwardGradientT(const Mat& src, OutputArray gradOut)
{
    using namespace impl;
    const Layout L = Layout::of(src);
    CV_CheckGE(L.ndims, 1, "src must have at least one axis of size > 1");
    Field<WT> I, valid, grad;
    toPlanar(src, I, valid);
    forwardGradientField(L, I, valid, grad);
    planarToMat(grad, src, gradOut);
}

template<typename WT>
double gradientSpreadT(const Mat& grad, int channels, double radius)
{
    using namespace impl;
    const Layout L = Layout::of(grad);
    Field<WT> g, valid;
    matToPlanar(grad, g);
    return gradientSpreadField(L, g, channels, valid, radius);
}

} // namespace

void forwardGradient(InputArray srcArr, OutputArray grad)
{
    Mat src = srcArr.getMat();
    impl::checkSignal(src, "src");
    if (!src.isContinuous())
        src = src.clone();
    if (src.depth() == CV_64F)
        forwardGradientT<double>(src, grad);
    else
        forwardGradientT<float>(src, grad);
}

double gradientSpread(InputArray gradArr, int channels, double radius)
{
    Mat grad = gradArr.getMat();
    CV_Assert(!grad.empty());
    CV_CheckGE(channels, 1, "channels must be >= 1");
    CV_Check(radius, impl::isFinite(radius) && radius >= 0, "radius must be finite and >= 0");
    const int D = impl::Layout::of(grad).ndims;
    CV_CheckEQ(grad.channels(), channels * D, "grad must have channels * (number of spatial axes) channels");
    CV_CheckDepth(grad.depth(), grad.depth() == CV_32F || grad.depth() == CV_64F, "grad must be CV_32F or CV_64F");
    return grad.depth() == CV_64F ? gradientSpreadT<double>(grad, channels, radius)
                                  : gradientSpreadT<float>(grad, channels, radius);
}

double estimateNoise(InputArray srcArr)
{
    Mat src = srcArr.getMat();
    impl::checkSignal(src, "src");
    if (!src.isContinuous())
        src = src.clone();
    const impl::Layout L = impl::Layout::of(src);
    if (src.depth() == CV_64F)
    {
        impl::Field<double> I, valid;
        impl::toPlanar(src, I, valid);
        return impl::estimateNoiseField(L, I, valid);
    }
    impl::Field<float> I, valid;
    impl::toPlanar(src, I, valid);
    return impl::estimateNoiseField(L, I, valid);
}

} // namespace stages
}} // namespace cv::trilateral
