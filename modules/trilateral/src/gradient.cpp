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
void gradientAverageRange(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid,
                          double radius, const Box& core, const PrefixCarry* carryIn, int carryAt,
                          PrefixCarry* carryOut, double& mnOut, double& mxOut)
{
    const int K = grad.components, D = L.ndims, W = L.width();
    const size_t n = L.total, lines = L.lines();
    CV_Assert(D >= 1 && K == channels * D && core.ndims == D);
    const WT* v = valid.empty() ? nullptr : valid.data;
    radius = std::min(radius, (double)L.maxReach());   // a larger ball holds no other sample

    // Prefix sums of the magnitude (and of the valid count) along every line, continued from the
    // box before along the innermost axis: the same recurrence over the same samples as for the
    // whole line, so a tile's sums are bit for bit those of the untiled signal.
    Mat prefixMat = scratchMat(lines * (W + 1), CV_64F), countMat = scratchMat(v ? lines * (W + 1) : 1, CV_32S);
    double* prefix = prefixMat.ptr<double>();
    int* count = countMat.ptr<int>();
    parallel_for_(Range(0, (int)lines), [&](const Range& range) {
        for (int line = range.start; line < range.end; line++)
        {
            double* P = &prefix[(size_t)line * (W + 1)];
            int* Q = v ? &count[(size_t)line * (W + 1)] : nullptr;
            P[0] = carryIn ? carryIn->sum[line] : 0.0;
            if (Q) Q[0] = carryIn ? carryIn->count[line] : 0;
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
    if (carryOut)
    {
        CV_Assert(carryAt >= 0 && carryAt <= W);
        carryOut->sum.resize(lines);
        carryOut->count.resize(lines);
        for (size_t line = 0; line < lines; line++)
        {
            carryOut->sum[line] = prefix[line * (W + 1) + carryAt];
            const int base = carryIn ? carryIn->count[line] : 0;
            carryOut->count[line] = v ? count[line * (W + 1) + carryAt] : base + carryAt;
        }
    }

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

    // Only the core's samples are evaluated; the count of valid samples is the same integer
    // whether or not the box carries a validity map.
    const int cx0 = core.lo[D - 1], cx1 = core.hi[D - 1];
    std::vector<double> lineMax(lines, -DBL_MAX), lineMin(lines, DBL_MAX);
    parallel_for_(Range(0, (int)lines), [&](const Range& range) {
        int coords[kMaxDims];
        std::vector<double> S(W), N(W);
        for (int line = range.start; line < range.end; line++)
        {
            L.lineCoords(line, coords);
            bool inCore = true;
            for (int a = 0; a < D - 1; a++)
                inCore = inCore && coords[a] >= core.lo[a] && coords[a] < core.hi[a];
            if (!inCore)
                continue;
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
                for (int x = cx0; x < std::min(a0, cx1); x++)
                {
                    const int hi = std::min(W - 1, x + h);
                    S[x] += P[hi + 1] - P[0];
                    N[x] += Q ? Q[hi + 1] - Q[0] : hi + 1;
                }
                for (int x = std::max(a0, cx0); x < std::min(a1, cx1); x++)
                {
                    S[x] += P[x + h + 1] - P[x - h];
                    N[x] += Q ? Q[x + h + 1] - Q[x - h] : 2 * h + 1;
                }
                for (int x = std::max(a1, cx0); x < cx1; x++)
                {
                    const int lo = std::max(0, x - h);
                    S[x] += P[W] - P[lo];
                    N[x] += Q ? Q[W] - Q[lo] : W - lo;
                }
            }
            double mx = -DBL_MAX, mn = DBL_MAX;
            const WT* vl = v ? v + (size_t)line * W : nullptr;
            for (int x = cx0; x < cx1; x++)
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
    for (size_t i = 0; i < lines; i++)
    {
        mxOut = std::max(mxOut, lineMax[i]);
        mnOut = std::min(mnOut, lineMin[i]);
    }
}

template<typename WT>
double gradientSpreadField(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid, double radius)
{
    double mn = DBL_MAX, mx = -DBL_MAX;
    gradientAverageRange(L, grad, channels, valid, radius, Box::whole(L), nullptr, 0, nullptr, mn, mx);
    return mx >= mn ? mx - mn : 0.0;
}

NoisePlan NoisePlan::of(const Layout& L, int C)
{
    NoisePlan p;
    const int D = L.ndims, W = L.width();
    const size_t n = L.total;
    for (int a = 0; a < D; a++)
        if (L.size[a] >= 3)
            p.axes.push_back(a);
    if (p.axes.empty())
        return p;

    // The product stencil of [1 -2 1] over the used axes, as coordinate offsets and weights.
    p.offsets.assign(1, std::vector<int>(D, 0));
    p.weights.assign(1, 1.0);
    for (int a : p.axes)
    {
        std::vector<std::vector<int> > o2;
        std::vector<double> w2;
        for (size_t t = 0; t < p.offsets.size(); t++)
            for (int d = -1; d <= 1; d++)
            {
                std::vector<int> o = p.offsets[t];
                o[a] += d;
                o2.push_back(o);
                w2.push_back(p.weights[t] * (d == 0 ? -2.0 : 1.0));
            }
        p.offsets.swap(o2);
        p.weights.swap(w2);
    }

    // A median needs no more than a few hundred thousand values: sample a regular sub-grid.
    const double budget = 262144.0 / C;
    const double q = (double)n / budget;
    p.sx = q <= 1 ? 1 : std::max(1, std::min(W / 4, (int)std::lround(std::sqrt(q))));
    p.sl = q <= 1 ? 1 : std::max<size_t>(1, (size_t)std::ceil(q / p.sx));
    p.innerUsed = p.axes.back() == D - 1;
    return p;
}

template<typename WT>
void noiseSamples(const NoisePlan& plan, const Layout& G, const Layout& L, const Box& box, const Box& core,
                  const Field<WT>& src, const Field<WT>& valid, std::vector<float>& values)
{
    if (plan.axes.empty())
        return;
    const int C = src.components, D = L.ndims, W = L.width(), GW = G.width();
    std::vector<ptrdiff_t> offs(plan.offsets.size());
    for (size_t t = 0; t < offs.size(); t++)
    {
        offs[t] = 0;
        for (int a = 0; a < D; a++)
            offs[t] += plan.offsets[t][a] * L.step[a];
    }
    // The sampled samples of the whole signal (lines multiple of sl, every sx-th sample from x0),
    // those of the core only.
    const int x0 = plan.innerUsed ? 1 : 0, xEnd = plan.innerUsed ? GW - 1 : GW;
    const int lo = std::max(x0, core.lo[D - 1]);
    const int first = lo + (plan.sx - (lo - x0) % plan.sx) % plan.sx;
    const int last = std::min(xEnd, core.hi[D - 1]);
    const WT* v = valid.empty() ? nullptr : valid.data;
    const size_t lines = L.lines();
    std::vector<std::vector<float> > perLine(lines);
    parallel_for_(Range(0, (int)lines), [&](const Range& range) {
        int coords[kMaxDims];
        for (int line = range.start; line < range.end; line++)
        {
            L.lineCoords(line, coords);
            bool take = true;
            for (int a = 0; a < D - 1 && take; a++)
            {
                const int c = coords[a] + box.lo[a];
                take = c >= core.lo[a] && c < core.hi[a];
            }
            if (!take || globalLineOf(G, box, line) % plan.sl != 0)
                continue;
            for (int a : plan.axes)
                if (a != D - 1)
                    take = take && coords[a] + box.lo[a] > 0 && coords[a] + box.lo[a] < G.size[a] - 1;
            if (!take)
                continue;
            std::vector<float>& out = perLine[line];
            for (int gx = first; gx < last; gx += plan.sx)
            {
                const size_t i = (size_t)line * W + (gx - box.lo[D - 1]);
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
                        acc += plan.weights[t] * I[i + offs[t]];
                    out.push_back((float)std::abs(acc));
                }
            }
        }
    });
    for (const std::vector<float>& p : perLine)
        values.insert(values.end(), p.begin(), p.end());
}

double noiseFromSamples(const NoisePlan& plan, std::vector<float>& values)
{
    if (values.empty())
        return 0.0;
    // The k-th smallest value does not depend on the order in which the values were collected.
    const double med = quantile(values, 0.5);
    return 1.4826 * med / std::sqrt(std::pow(6.0, (double)plan.axes.size()));
}

template<typename WT>
double estimateNoiseField(const Layout& L, const Field<WT>& src, const Field<WT>& valid)
{
    const NoisePlan plan = NoisePlan::of(L, src.components);
    std::vector<float> values;
    const Box all = Box::whole(L);
    noiseSamples(plan, L, L, all, all, src, valid, values);
    return noiseFromSamples(plan, values);
}

#define TRILATERAL_INSTANTIATE_GRADIENT(WT) \
    template void forwardGradientField<WT>(const Layout&, const Field<WT>&, const Field<WT>&, Field<WT>&); \
    template void gradientAverageRange<WT>(const Layout&, const Field<WT>&, int, const Field<WT>&, double, const Box&, \
                                           const PrefixCarry*, int, PrefixCarry*, double&, double&); \
    template void noiseSamples<WT>(const NoisePlan&, const Layout&, const Layout&, const Box&, const Box&, \
                                   const Field<WT>&, const Field<WT>&, std::vector<float>&); \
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
