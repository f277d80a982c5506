// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The fast mode: the window of the two weighted averages as cells of offsets, one tap per cell
// carrying the cell's domain weight, and the two stages run on it with the exact filter's kernels.

#include "precomp.hpp"
#include "fast_filter.hpp"
#include "stages_impl.hpp"
#include "window.hpp"

namespace cv {
namespace trilateral {
namespace impl {

FastCells FastCells::defaults()
{
    FastCells c;
    // Chosen on half of the HDR evaluation images (doc/fast_mode.md): one cell per ring width and
    // dense rings up to half-width 1 are the fastest setting with a PSNR above 44 dB there;
    // dense rings up to 3 add 0.3-2 dB at 1.4 times the cost.
    c.cellsPerRing = 1;
    c.denseLevels = 1;
    return c;
}

namespace {

//! ceil(p / q) for q > 0 and any sign of p.
long long ceilDiv(long long p, long long q)
{
    return p >= 0 ? (p + q - 1) / q : -((-p) / q);
}

} // namespace

std::vector<FastCells::Piece> FastCells::pieces(int level, int windowRadius) const
{
    CV_Assert(level >= 1 && cellsPerRing >= 1);
    const int h = stages::stackLevelRadius(level, windowRadius);
    const int hp = stages::stackLevelRadius(level - 1, windowRadius);
    const int width = h - hp;
    std::vector<Piece> v;
    if (width <= 0)
        return v;
    const bool dense = level <= denseLevels;
    const int size = dense ? 1 : std::max(1, (width + cellsPerRing - 1) / cellsPerRing);
    // The inner part [-hp, hp] in an odd number m of pieces with boundaries (2 L i - L m) / (2 m),
    // L = 2 hp + 1: never an integer, so the pieces are symmetric about 0.
    const long long L = 2LL * hp + 1;
    long long m = dense ? L : std::max(1LL, (L + size / 2) / size);
    if (m % 2 == 0)
        m++;
    m = std::min(m, L);
    std::vector<Piece> inner;
    for (long long i = 0; i < m; i++)
    {
        const long long a = ceilDiv(2 * L * i - L * m, 2 * m), b = ceilDiv(2 * L * (i + 1) - L * m, 2 * m) - 1;
        if (a <= b)
            inner.push_back(Piece{(int)a, (int)b, false});
    }
    // The outer parts [hp + 1, h] and its mirror in pieces of about `size`.
    const int nOut = (width + size - 1) / size;
    std::vector<Piece> outer;
    for (int i = 0; i < nOut; i++)
        outer.push_back(Piece{hp + 1 + (int)((long long)width * i / nOut),
                              hp + (int)((long long)width * (i + 1) / nOut), true});
    for (int i = nOut - 1; i >= 0; i--)
        v.push_back(Piece{-outer[i].hi, -outer[i].lo, true});
    v.insert(v.end(), inner.begin(), inner.end());
    v.insert(v.end(), outer.begin(), outer.end());
    return v;
}

/* One tap per cell: the member offsets are those of the exact window inside the cell (the ball of
radius `radius`, not clipped to the signal, so that the taps do not depend on the extent of a
tile); the tap sits at the member nearest to the cells' Gaussian-weighted centroid and carries the
sum of the members' domain weights. Its Chebyshev norm is the ring's half-width, so the detail
filter counts the cell exactly when the region contains the ring. */
template<typename WT>
Window<WT>::Window(const Layout& L, double sigma, int radius_, const FastCells& cells) : D(L.ndims), radius(radius_)
{
    CV_Assert(D >= 1 && radius >= 0);
    const int top = stages::stackTopLevel(radius);
    const long long r2 = (long long)radius * radius;
    const double inv2s2 = 1.0 / (2.0 * sigma * sigma);
    struct Tap { std::vector<int> o; double w; int cheb; };
    std::vector<Tap> taps;
    taps.push_back(Tap{std::vector<int>(D, 0), 1.0, 0});
    for (int level = 1; level <= top; level++)
    {
        const std::vector<FastCells::Piece> p = cells.pieces(level, radius);
        const int h = stages::stackLevelRadius(level, radius);
        const int np = (int)p.size();
        std::vector<int> idx(D, 0);
        for (;;)
        {
            bool anyOuter = false;
            for (int a = 0; a < D; a++)
                anyOuter = anyOuter || p[idx[a]].outer;
            if (anyOuter)
            {
                // The members, their weights and centroid.
                std::vector<int> o(D), lo(D), hi(D);
                for (int a = 0; a < D; a++)
                {
                    lo[a] = p[idx[a]].lo;
                    hi[a] = p[idx[a]].hi;
                    o[a] = lo[a];
                }
                double sumW = 0;
                std::vector<double> centroid(D, 0.0);
                std::vector<std::vector<int> > members;
                for (;;)
                {
                    long long n2 = 0;
                    for (int a = 0; a < D; a++)
                        n2 += (long long)o[a] * o[a];
                    if (n2 <= r2)
                    {
                        const double w = std::exp(-(double)n2 * inv2s2);
                        sumW += w;
                        for (int a = 0; a < D; a++)
                            centroid[a] += w * o[a];
                        members.push_back(o);
                    }
                    int a = D - 1;
                    while (a >= 0 && o[a] == hi[a])
                    {
                        o[a] = lo[a];
                        a--;
                    }
                    if (a < 0)
                        break;
                    o[a]++;
                }
                if (!members.empty())
                {
                    size_t best = 0;
                    double bestD = DBL_MAX;
                    for (size_t m = 0; m < members.size(); m++)
                    {
                        double d2 = 0;
                        for (int a = 0; a < D; a++)
                        {
                            const double e = members[m][a] - centroid[a] / sumW;
                            d2 += e * e;
                        }
                        if (d2 < bestD - 1e-9)
                        {
                            bestD = d2;
                            best = m;
                        }
                    }
                    taps.push_back(Tap{members[best], sumW, h});
                }
            }
            int a = D - 1;
            while (a >= 0 && idx[a] == np - 1)
            {
                idx[a] = 0;
                a--;
            }
            if (a < 0)
                break;
            idx[a]++;
        }
    }

    for (const Tap& t : taps)
    {
        // Offsets that can never be inside the signal are left out, as from the exact window.
        bool reachable = true;
        for (int a = 0; a < D; a++)
            reachable = reachable && std::abs(t.o[a]) <= L.size[a] - 1;
        if (!reachable)
            continue;
        ptrdiff_t d = 0;
        for (int a = 0; a < D; a++)
        {
            d += t.o[a] * L.step[a];
            zeta.push_back((WT)0);
        }
        for (int a = 0; a < D; a++)
            zeta[zeta.size() - D + (D - 1 - a)] = (WT)t.o[a];   // component 0 is the innermost axis
        for (int a = 0; a < D - 1; a++)
            outer.push_back(t.o[a]);
        delta.push_back(d);
        dx.push_back(t.o[D - 1]);
        logWeight.push_back((WT)std::log2(t.w));
        cheb.push_back((WT)t.cheb);
    }
}

template Window<float>::Window(const Layout&, double, int, const FastCells&);
template Window<double>::Window(const Layout&, double, int, const FastCells&);


template<typename WT>
std::vector<FastRing> fastRings(const Window<WT>& w, const FastCells& cells)
{
    std::vector<FastRing> rings;
    const int top = stages::stackTopLevel(w.radius);
    int t = 0;
    for (int level = 0; level <= top && t < w.count(); level++)
    {
        const int h = stages::stackLevelRadius(level, w.radius);
        FastRing r{t, t, level == 0 ? 1 : cells.boxSize(level, w.radius)};
        while (t < w.count() && (int)w.cheb[t] == h)
            t++;
        r.end = t;
        if (r.end > r.begin)
            rings.push_back(r);
    }
    CV_Assert(t == w.count());
    return rings;
}

template std::vector<FastRing> fastRings<float>(const Window<float>&, const FastCells&);
template std::vector<FastRing> fastRings<double>(const Window<double>&, const FastCells&);

int FastCells::boxSize(int level, int windowRadius) const
{
    if (level <= denseLevels)
        return 1;
    const int width = stages::stackLevelRadius(level, windowRadius) - stages::stackLevelRadius(level - 1, windowRadius);
    // The cell's size (odd, so that the box is centred on its tap); half that size was tried and
    // lost 0.5-2 dB on the tuning images and on noisy synthetic planes.
    const int size = std::max(1, (width + cellsPerRing - 1) / cellsPerRing);
    return size % 2 ? size : size - 1;
}

namespace {

//! out = sums of `in` over [i - h, i + h] along axis a, clipped to the layout.
template<typename WT>
void boxAlongAxis(const Layout& L, int a, int h, const WT* in, WT* out)
{
    const int W = L.width(), D = L.ndims;
    const ptrdiff_t s = L.step[a];
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        int coords[kMaxDims];
        for (int line = range.start; line < range.end; line++)
        {
            const size_t st = (size_t)line * W;
            WT* o = out + st;
            const WT* p = in + st;
            for (int x = 0; x < W; x++)
                o[x] = 0;
            if (a == D - 1)
            {
                // Offset outer, samples inner (vectorised); each sum in the order of the offsets.
                for (int d = -h; d <= h; d++)
                {
                    const int lo = std::max(0, -d), hi = std::min(W, W - d);
                    const WT* q = p + d;
                    for (int x = lo; x < hi; x++)
                        o[x] += q[x];
                }
                continue;
            }
            L.lineCoords(line, coords);
            const int lo = std::max(-h, -coords[a]), hi = std::min(h, L.size[a] - 1 - coords[a]);
            for (int d = lo; d <= hi; d++)
            {
                const WT* q = p + d * s;
                for (int x = 0; x < W; x++)
                    o[x] += q[x];
            }
        }
    });
}

/** The gradient moments over the box of edge `box` around every sample: K mean components, the
mean squared norm, and the fraction of the box inside the signal (and valid). */
template<typename WT>
void boxMoments(const Layout& L, const Field<WT>& grad, const Field<WT>& valid, int box, Field<WT>& F)
{
    const int K = grad.components;
    const size_t n = L.total;
    F.create(K + 2, n);
    const WT* v = valid.empty() ? nullptr : valid.data;
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        const int W = L.width();
        for (size_t i = (size_t)range.start * W; i < (size_t)range.end * W; i++)
        {
            const WT m = v ? v[i] : (WT)1;
            WT m2 = 0;
            for (int k = 0; k < K; k++)
            {
                const WT g = grad.data[(size_t)k * n + i];
                F.data[(size_t)k * n + i] = m * g;
                m2 += g * g;
            }
            F.data[(size_t)K * n + i] = m * m2;
            F.data[(size_t)(K + 1) * n + i] = m;
        }
    });
    Field<WT> tmp;
    tmp.create(1, n);
    for (int k = 0; k < K + 2; k++)
    {
        WT* plane = F.plane(k);
        for (int a = 0; a < L.ndims; a++)
        {
            boxAlongAxis(L, a, box / 2, plane, tmp.data);
            std::copy(tmp.data, tmp.data + n, plane);
        }
    }
    double volume = 1;
    for (int a = 0; a < L.ndims; a++)
        volume *= box;
    const WT invVolume = (WT)(1.0 / volume);
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        const int W = L.width();
        for (size_t i = (size_t)range.start * W; i < (size_t)range.end * W; i++)
        {
            const WT cnt = F.data[(size_t)(K + 1) * n + i];
            const WT inv = cnt > 0 ? (WT)1 / cnt : (WT)0;
            for (int k = 0; k <= K; k++)
                F.data[(size_t)k * n + i] *= inv;
            F.data[(size_t)(K + 1) * n + i] = cnt * invVolume;
        }
    });
}

/** Adds the terms of the taps [ring.begin, ring.end) of the window to the sums of every sample:
the sum of weights in acc plane 0, the weighted gradient in planes 1..K. With moments (F not
empty) the taps read the box moments F (see smoothGradientFieldFast), else the gradient itself. */
template<typename WT>
void accumulateRing(const Layout& L, const Field<WT>& grad, const Field<WT>& F, const Field<WT>& valid,
                    const Window<WT>& w, const FastRing& ring, WT S2, Field<WT>& acc)
{
    const int K = grad.components, W = L.width();
    const size_t n = L.total;
    const int chunks = (W + kChunk - 1) / kChunk;
    const bool moments = !F.empty();
    parallel_for_(Range(0, (int)(L.lines() * chunks)), [&](const Range& range) {
        int coords[kMaxDims];
        std::vector<ptrdiff_t> delta;
        std::vector<int> dx;
        std::vector<WT> logWeight;
        size_t current = (size_t)-1;
        for (int item = range.start; item < range.end; item++)
        {
            const size_t line = (size_t)item / chunks;
            if (line != current)
            {
                L.lineCoords(line, coords);
                delta.clear(); dx.clear(); logWeight.clear();
                for (int t = ring.begin; t < ring.end; t++)
                {
                    if (!w.reaches(t, coords, L))
                        continue;
                    delta.push_back(w.delta[t]);
                    dx.push_back(w.dx[t]);
                    logWeight.push_back(w.logWeight[t]);
                }
                current = line;
            }
            kernels::CellRowArgs<WT> a;
            a.grad = grad.data;
            a.field = moments ? F.data : grad.data;
            a.m2 = moments ? F.plane(K) : nullptr;
            a.valid = moments ? F.plane(K + 1) : (valid.empty() ? nullptr : valid.data);
            a.sums = acc.data;
            a.total = n;
            a.lineStart = (ptrdiff_t)(line * W);
            a.K = K;
            a.width = W;
            a.x0 = (item % chunks) * kChunk;
            a.x1 = std::min(W, a.x0 + (int)kChunk);
            a.taps = kernels::TapRow<WT>();
            a.taps.delta = delta.data();
            a.taps.dx = dx.data();
            a.taps.logWeight = logWeight.data();
            a.taps.count = (int)delta.size();
            a.S2 = S2;
            kernels::accumulateCellsRow(a);
        }
    });
}

} // namespace

int fastGradientReach(int windowRadius)
{
    const FastCells cells = FastCells::defaults();
    int reach = windowRadius;
    const int top = stages::stackTopLevel(windowRadius);
    for (int level = 1; level <= top; level++)
        reach = std::max(reach, stages::stackLevelRadius(level, windowRadius) + cells.boxSize(level, windowRadius) / 2);
    return reach;
}

/* The gradient smoothing over the cells of FastCells. A cell of a dense ring is one offset, as
in the exact filter. A larger cell stands for the gradients in the box of edge boxSize around its
tap: modelling them as an isotropic Gaussian N(mu, tau^2) (mean and per-component variance of the
box), the expected range weight of the cell is (S^2 / (S^2 + tau^2))^(K/2)
exp(-|mu - g|^2 / (2 (S^2 + tau^2))), S^2 = sigmaGradient^2 C, and its expected weighted gradient
that weight times (S^2 mu + tau^2 g) / (S^2 + tau^2). A box of one gradient gives the exact term;
a box across an edge has a large variance and little weight, as the edge's samples would have. */
template<typename WT>
void smoothGradientFieldFast(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid,
                             double sigmaSpace, double sigmaGradient, int windowRadius, Field<WT>& out)
{
    const int K = grad.components;
    const size_t n = L.total;
    const FastCells cells = FastCells::defaults();
    const Window<WT> window(L, sigmaSpace, windowRadius, cells);
    const WT S2 = (WT)(-0.5 / negInvTwoSigma2(sigmaGradient, channels));
    Field<WT> acc;
    acc.create(K + 1, n);
    std::fill(acc.data, acc.data + (size_t)(K + 1) * n, (WT)0);
    for (const FastRing& ring : fastRings(window, cells))
    {
        Field<WT> F;   // empty: the cells are single offsets
        if (ring.box > 1)
            boxMoments(L, grad, valid, ring.box, F);
        accumulateRing(L, grad, F, valid, window, ring, S2, acc);
    }
    out.create(K, n);
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        const int W = L.width();
        for (size_t i = (size_t)range.start * W; i < (size_t)range.end * W; i++)
        {
            const bool missing = !valid.empty() && valid.data[i] == 0;
            for (int k = 0; k < K; k++)
                out.data[(size_t)k * n + i] = missing ? (WT)0 : acc.data[(size_t)(k + 1) * n + i] / acc.data[i];
        }
    });
}

template<typename WT>
void filterDetailFieldFast(const Layout& L, const Field<WT>& src, const Field<WT>& gtheta, const Field<WT>& radius,
                           const Field<WT>& valid, double sigmaSpace, double sigmaRange, int windowRadius,
                           Field<WT>& out)
{
    filterDetailOverWindow(L, src, gtheta, radius, valid, Window<WT>(L, sigmaSpace, windowRadius, FastCells::defaults()),
                           sigmaRange, out);
}

#define TRILATERAL_INSTANTIATE_FAST(WT) \
    template void smoothGradientFieldFast<WT>(const Layout&, const Field<WT>&, int, const Field<WT>&, double, double, \
                                              int, Field<WT>&); \
    template void filterDetailFieldFast<WT>(const Layout&, const Field<WT>&, const Field<WT>&, const Field<WT>&, \
                                            const Field<WT>&, double, double, int, Field<WT>&);
TRILATERAL_INSTANTIATE_FAST(float)
TRILATERAL_INSTANTIATE_FAST(double)
#undef TRILATERAL_INSTANTIATE_FAST

}}} // namespace cv::trilateral::impl
