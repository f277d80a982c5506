// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// A straightforward transcription of the trilateral filter's equations (Choudhury & Tumblin 2003,
// Eqs. 4-11), in double precision, brute force, sharing no code with the module. It follows the
// interpretations documented in trilateral_filter.hpp and serves as the oracle of the accuracy
// tests.

#ifndef OPENCV_TRILATERAL_TEST_REFERENCE_HPP
#define OPENCV_TRILATERAL_TEST_REFERENCE_HPP

#include "opencv2/core.hpp"
#include <cmath>
#include <vector>

namespace opencv_test {
namespace ref {

//! A signal on its non-singleton axes (outermost first), C values per sample.
struct Signal
{
    std::vector<int> size;
    int C = 1;
    std::vector<double> v;      //!< v[i * C + c], i in row-major order

    size_t total() const
    {
        size_t n = 1;
        for (int s : size) n *= (size_t)s;
        return n;
    }
    int D() const { return (int)size.size(); }
    std::vector<int> coords(size_t i) const
    {
        std::vector<int> c(size.size());
        for (int a = D() - 1; a >= 0; a--) { c[a] = (int)(i % size[a]); i /= size[a]; }
        return c;
    }
    //! Index of coords + offset, or -1 outside the signal.
    long long at(const std::vector<int>& c, const std::vector<int>& o) const
    {
        long long i = 0;
        for (int a = 0; a < D(); a++)
        {
            const int p = c[a] + o[a];
            if (p < 0 || p >= size[a]) return -1;
            i = i * size[a] + p;
        }
        return i;
    }
};

inline Signal fromMat(const cv::Mat& m)
{
    Signal s;
    for (int i = 0; i < m.dims; i++)
        if (m.size[i] > 1) s.size.push_back(m.size[i]);
    s.C = m.channels();
    cv::Mat d;
    m.convertTo(d, CV_64F);
    d = d.isContinuous() ? d : d.clone();
    s.v.assign(d.ptr<double>(), d.ptr<double>() + d.total() * s.C);
    return s;
}

//! A Mat of the shape and type of `like` holding the signal (rounded for integer types).
inline cv::Mat toMat(const Signal& s, const cv::Mat& like)
{
    cv::Mat d(like.dims, like.size.p, CV_MAKETYPE(CV_64F, s.C));
    std::copy(s.v.begin(), s.v.end(), d.ptr<double>());
    cv::Mat out;
    d.convertTo(out, like.depth());
    return out;
}

//! Every offset of the ball of radius r in D dimensions.
inline std::vector<std::vector<int> > ball(int D, double r)
{
    std::vector<std::vector<int> > out;
    const int lim = (int)std::floor(r);
    std::vector<int> o(D, -lim);
    for (;;)
    {
        double n2 = 0;
        for (int x : o) n2 += (double)x * x;
        if (n2 <= r * r) out.push_back(o);
        int a = D - 1;
        while (a >= 0 && o[a] == lim) { o[a] = -lim; a--; }
        if (a < 0) break;
        o[a]++;
    }
    return out;
}

inline double norm2(const std::vector<int>& o)
{
    double n = 0;
    for (int x : o) n += (double)x * x;
    return n;
}

inline int cheb(const std::vector<int>& o)
{
    int m = 0;
    for (int x : o) m = std::max(m, std::abs(x));
    return m;
}

//! §3.1: forward differences, backward at the last sample. K = C*D values per sample, component
//! c*D + a is channel c along the a-th axis counted from the innermost.
inline std::vector<double> gradient(const Signal& s)
{
    const int D = s.D(), C = s.C, K = C * D;
    std::vector<double> g(s.total() * K);
    for (size_t i = 0; i < s.total(); i++)
    {
        const std::vector<int> c = s.coords(i);
        for (int a = 0; a < D; a++)
        {
            std::vector<int> e(D, 0);
            e[a] = 1;
            const long long f = s.at(c, e);
            e[a] = -1;
            const long long b = s.at(c, e);
            for (int ch = 0; ch < C; ch++)
            {
                double d = 0;
                if (f >= 0) d = s.v[f * C + ch] - s.v[i * C + ch];
                else if (b >= 0) d = s.v[i * C + ch] - s.v[b * C + ch];
                g[i * K + ch * D + (D - 1 - a)] = d;
            }
        }
    }
    return g;
}

//! Eq. 11: max - min of the gradient magnitude (RMS over channels) averaged over the ball of radius r.
inline double spread(const Signal& s, const std::vector<double>& g, double r)
{
    const int D = s.D(), K = s.C * D;
    const std::vector<std::vector<int> > B = ball(D, r);
    double mx = -1e300, mn = 1e300;
    for (size_t i = 0; i < s.total(); i++)
    {
        const std::vector<int> c = s.coords(i);
        double sum = 0; int n = 0;
        for (const auto& o : B)
        {
            const long long j = s.at(c, o);
            if (j < 0) continue;
            double m2 = 0;
            for (int k = 0; k < K; k++) m2 += g[j * K + k] * g[j * K + k];
            sum += std::sqrt(m2 / s.C);
            n++;
        }
        mx = std::max(mx, sum / n);
        mn = std::min(mn, sum / n);
    }
    return mx - mn;
}

//! Eqs. 4-5.
inline std::vector<double> smoothGradient(const Signal& s, const std::vector<double>& g, double sigma,
                                          double sigmaG, int r)
{
    const int D = s.D(), K = s.C * D;
    const std::vector<std::vector<int> > B = ball(D, r);
    std::vector<double> out(g.size());
    for (size_t i = 0; i < s.total(); i++)
    {
        const std::vector<int> c = s.coords(i);
        std::vector<double> acc(K, 0.0);
        double k = 0;
        for (const auto& o : B)
        {
            const long long j = s.at(c, o);
            if (j < 0) continue;
            double d2 = 0;
            for (int q = 0; q < K; q++) d2 += (g[j * K + q] - g[i * K + q]) * (g[j * K + q] - g[i * K + q]);
            d2 /= s.C;
            const double w = std::exp(-norm2(o) / (2 * sigma * sigma)) *
                             (sigmaG > 0 ? std::exp(-d2 / (2 * sigmaG * sigmaG)) : (d2 == 0 ? 1.0 : 0.0));
            for (int q = 0; q < K; q++) acc[q] += w * g[j * K + q];
            k += w;
        }
        for (int q = 0; q < K; q++) out[i * K + q] = acc[q] / k;
    }
    return out;
}

//! §3.2 by brute force: the largest h in {0, 1, 3, 7, ..} (capped at r, and at the half-width of
//! maxLevel) such that every sample of the square of half-width h keeps all K components within
//! +-R of the centre.
inline std::vector<int> regions(const Signal& s, const std::vector<double>& G, int K, double R, int r, int maxLevel)
{
    const int D = s.D();
    std::vector<int> levels(1, 0);
    for (int l = 1; l <= maxLevel && levels.back() < r; l++)
        levels.push_back(std::min((1 << l) - 1, r));
    std::vector<int> out(s.total());
    for (size_t i = 0; i < s.total(); i++)
    {
        const std::vector<int> c = s.coords(i);
        int best = 0;
        for (int h : levels)
        {
            bool ok = true;
            const std::vector<std::vector<int> > cube = [&] {
                std::vector<std::vector<int> > q;
                std::vector<int> o(D, -h);
                for (;;)
                {
                    q.push_back(o);
                    int a = D - 1;
                    while (a >= 0 && o[a] == h) { o[a] = -h; a--; }
                    if (a < 0) break;
                    o[a]++;
                }
                return q;
            }();
            for (const auto& o : cube)
            {
                const long long j = s.at(c, o);
                if (j < 0) continue;
                for (int k = 0; k < K && ok; k++)
                    ok = std::abs(G[j * K + k] - G[i * K + k]) <= R;
                if (!ok) break;
            }
            if (!ok) break;
            best = h;
        }
        out[i] = best;
    }
    return out;
}

//! Eqs. 6-9.
inline Signal detail(const Signal& s, const std::vector<double>& G, const std::vector<int>& radius,
                     double sigma, double sigmaR, int r)
{
    const int D = s.D(), C = s.C, K = C * D;
    const std::vector<std::vector<int> > B = ball(D, r);
    Signal out = s;
    for (size_t i = 0; i < s.total(); i++)
    {
        const std::vector<int> c = s.coords(i);
        std::vector<double> acc(C, 0.0);
        double k = 0;
        for (const auto& o : B)
        {
            if (cheb(o) > radius[i]) continue;
            const long long j = s.at(c, o);
            if (j < 0) continue;
            std::vector<double> det(C);
            double d2 = 0;
            for (int ch = 0; ch < C; ch++)
            {
                double p = s.v[i * C + ch];
                for (int a = 0; a < D; a++)
                    p += G[i * K + ch * D + (D - 1 - a)] * o[a];
                det[ch] = s.v[j * C + ch] - p;
                d2 += det[ch] * det[ch];
            }
            d2 /= C;
            const double w = std::exp(-norm2(o) / (2 * sigma * sigma)) *
                             (sigmaR > 0 ? std::exp(-d2 / (2 * sigmaR * sigmaR)) : (d2 == 0 ? 1.0 : 0.0));
            for (int ch = 0; ch < C; ch++) acc[ch] += w * det[ch];
            k += w;
        }
        for (int ch = 0; ch < C; ch++) out.v[i * C + ch] = s.v[i * C + ch] + acc[ch] / k;
    }
    return out;
}

struct Result
{
    Signal out;
    std::vector<double> G;
    std::vector<int> radius;
    double sigmaG = 0;
};

//! The whole filter with the rules of §3.3 as written (TRILATERAL_TUNING_PAPER).
inline Result trilateral(const Signal& s, double sigma, double beta)
{
    int reach = 1;
    for (int n : s.size) reach = std::max(reach, n - 1);
    const int r = (int)std::max(1.0, std::min((double)reach, std::ceil(3 * sigma - 1e-9)));
    int top = 0;
    while (std::min((1 << top) - 1, r) < r) top++;
    const std::vector<double> g = gradient(s);
    Result res;
    res.sigmaG = beta * spread(s, g, sigma);
    res.G = smoothGradient(s, g, sigma, res.sigmaG, r);
    res.radius = regions(s, res.G, s.C * s.D(), res.sigmaG, r, top);
    res.out = detail(s, res.G, res.radius, sigma, res.sigmaG, r);
    return res;
}

}} // namespace opencv_test::ref

#endif
