// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#include "precomp.hpp"
#include "window.hpp"

namespace cv {
namespace trilateral {
namespace impl {

int windowRadiusFor(const Layout& L, double sigma)
{
    // Clipping to the reach is exact: a larger ball holds no other sample, and the domain Gaussian
    // keeps its sigma.
    const int reach = std::max(1, L.maxReach());
    const double r = std::ceil(3.0 * sigma - 1e-9);
    return (int)std::max(1.0, std::min((double)reach, r));
}

template<typename WT>
Window<WT>::Window(const Layout& L, double sigma, int radius_)
    : D(L.ndims), radius(std::min(radius_, std::max(1, L.maxReach())))
{
    CV_Assert(D >= 1 && radius >= 0);
    struct Tap { int cheb; std::vector<int> o; };
    std::vector<Tap> taps;
    std::vector<int> o(D, 0), lim(D);
    for (int a = 0; a < D; a++)
        lim[a] = std::min(radius, L.size[a] - 1);
    for (int a = 0; a < D; a++)
        o[a] = -lim[a];
    const long long r2 = (long long)radius * radius;
    for (;;)
    {
        long long n2 = 0;
        int ch = 0;
        for (int a = 0; a < D; a++)
        {
            n2 += (long long)o[a] * o[a];
            ch = std::max(ch, std::abs(o[a]));
        }
        if (n2 <= r2)
            taps.push_back(Tap{ch, o});
        int a = D - 1;
        while (a >= 0 && o[a] == lim[a])
        {
            o[a] = -lim[a];
            a--;
        }
        if (a < 0)
            break;
        o[a]++;
    }
    std::stable_sort(taps.begin(), taps.end(), [](const Tap& x, const Tap& y) { return x.cheb < y.cheb; });

    const double inv2s2 = 1.0 / (2.0 * sigma * sigma);
    const size_t n = taps.size();
    delta.resize(n); dx.resize(n); logWeight.resize(n); cheb.resize(n);
    zeta.resize(n * D); outer.resize(n * (D - 1));
    for (size_t t = 0; t < n; t++)
    {
        const std::vector<int>& off = taps[t].o;
        ptrdiff_t d = 0;
        double n2 = 0;
        for (int a = 0; a < D; a++)
        {
            d += off[a] * L.step[a];
            n2 += (double)off[a] * off[a];
            zeta[t * D + (D - 1 - a)] = (WT)off[a];   // component 0 is the innermost axis
        }
        for (int a = 0; a < D - 1; a++)
            outer[t * (D - 1) + a] = off[a];
        delta[t] = d;
        dx[t] = off[D - 1];
        // 0 at the centre: inv2s2 may be +inf (and 0 * inf is NaN); exp2 clamps -inf.
        logWeight[t] = n2 == 0 ? (WT)0 : (WT)(-n2 * inv2s2 * kLog2e);
        cheb[t] = (WT)taps[t].cheb;
    }
}

template<typename WT>
PairWindow<WT>::PairWindow(const Layout& L, double sigma, int radius, bool columnOrder)
{
    CV_Assert(L.ndims == 2 && radius >= 0);
    const Window<WT> w(L, sigma, radius);
    std::vector<int> order;
    for (int t = 0; t < w.count(); t++)
    {
        const int y = w.outer[t], x = w.dx[t];
        if (y > 0 || (y == 0 && x > 0))
            order.push_back(t);
    }
    const auto lineKey = [&](int t) { return ((w.dx[t] % kPairLineStep) + kPairLineStep) % kPairLineStep; };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        if (columnOrder && w.dx[a] != w.dx[b])
            return w.dx[a] < w.dx[b];
        if (w.outer[a] != w.outer[b])
            return w.outer[a] > w.outer[b];
        if (!columnOrder && lineKey(a) != lineKey(b))
            return lineKey(a) < lineKey(b);
        return w.dx[a] < w.dx[b];
    });
    for (int t : order)
    {
        delta.push_back(w.delta[t]);
        dx.push_back(w.dx[t]);
        dy.push_back(w.outer[t]);
        logWeight.push_back(w.logWeight[t]);
        reachY = std::max(reachY, w.outer[t]);
        reachX = std::max(reachX, std::abs(w.dx[t]));
    }
}

template<typename WT>
void LineTaps<WT>::select(const Window<WT>& w, const Layout& L, size_t line)
{
    const int D = w.D;
    int coords[kMaxDims];
    L.lineCoords(line, coords);
    delta.clear(); dx.clear(); logWeight.clear(); cheb.clear(); zeta.clear();
    endForRadius.assign(w.radius + 1, 0);
    for (int t = 0; t < w.count(); t++)
    {
        if (!w.reaches(t, coords, L))
            continue;
        delta.push_back(w.delta[t]);
        dx.push_back(w.dx[t]);
        logWeight.push_back(w.logWeight[t]);
        cheb.push_back(w.cheb[t]);
        zeta.insert(zeta.end(), w.zeta.begin() + (size_t)t * D, w.zeta.begin() + (size_t)(t + 1) * D);
        endForRadius[(int)w.cheb[t]] = (int)delta.size();
    }
    for (int h = 1; h <= w.radius; h++)
        endForRadius[h] = std::max(endForRadius[h], endForRadius[h - 1]);
}

template<typename WT>
kernels::TapRow<WT> LineTaps<WT>::row(int count) const
{
    kernels::TapRow<WT> r;
    r.delta = delta.data();
    r.dx = dx.data();
    r.logWeight = logWeight.data();
    r.cheb = cheb.data();
    r.zeta = zeta.data();
    r.endForRadius = endForRadius.data();
    r.count = count;
    r.maxRadius = (int)endForRadius.size() - 1;
    return r;
}

template struct Window<float>;
template struct Window<double>;
template struct PairWindow<float>;
template struct PairWindow<double>;
template struct LineTaps<float>;
template struct LineTaps<double>;

}}} // namespace cv::trilateral::impl
