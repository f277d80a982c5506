// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Stage 2: the min-max stack of G_theta and the adaptive region of every sample (§3.2).
//
// Level k holds, per sample, the min and max of level k-1 at offsets {-d, 0, +d} along every
// axis, d = h(k) - h(k-1), so level k covers the square of half-width h(k) = min(2^k - 1, radius).
// The levels are built one at a time and only two are ever kept: memory does not depend on the
// number of levels. Passing a level is monotone (a larger square contains the smaller one), so
// the highest passing level of a sample is the lowest, over the components, of the highest
// level that the component alone passes; components are therefore processed one after another.

#include "precomp.hpp"
#include "stages_impl.hpp"

namespace cv {
namespace trilateral {
namespace impl {

namespace {

// out = min/max of in at offsets {-d, 0, +d} along axis a, offsets outside the signal ignored.
template<typename WT>
void minMaxAlongAxis(const Layout& L, int a, int d, const WT* mnIn, const WT* mxIn, WT* mnOut, WT* mxOut)
{
    const int W = L.width(), D = L.ndims;
    const ptrdiff_t s = L.step[a];
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        int coords[kMaxDims];
        for (int line = range.start; line < range.end; line++)
        {
            const size_t st = (size_t)line * W;
            const WT* mi = mnIn + st; const WT* ma = mxIn + st;
            WT* mo = mnOut + st; WT* xo = mxOut + st;
            for (int x = 0; x < W; x++) { mo[x] = mi[x]; xo[x] = ma[x]; }
            if (a == D - 1)
            {
                for (int x = d; x < W; x++) { mo[x] = std::min(mo[x], mi[x - d]); xo[x] = std::max(xo[x], ma[x - d]); }
                for (int x = 0; x + d < W; x++) { mo[x] = std::min(mo[x], mi[x + d]); xo[x] = std::max(xo[x], ma[x + d]); }
            }
            else
            {
                L.lineCoords(line, coords);
                const ptrdiff_t o = (ptrdiff_t)d * s;
                if (coords[a] - d >= 0)
                    for (int x = 0; x < W; x++) { mo[x] = std::min(mo[x], mi[x - o]); xo[x] = std::max(xo[x], ma[x - o]); }
                if (coords[a] + d < L.size[a])
                    for (int x = 0; x < W; x++) { mo[x] = std::min(mo[x], mi[x + o]); xo[x] = std::max(xo[x], ma[x + o]); }
            }
        }
    });
}

// Builds the stack of one component level by level; `visit(level, mn, mx)` sees every level.
template<typename WT, typename Visit>
void buildStack(const Layout& L, const WT* field, const WT* valid, int top, int windowRadius, Visit visit)
{
    const size_t n = L.total;
    AutoBuffer<WT> buffers(4 * n);
    WT* mnA = buffers.data();
    WT* mxA = mnA + n;
    WT* mnB = mxA + n;
    WT* mxB = mnB + n;
    const WT inf = std::numeric_limits<WT>::infinity();
    for (size_t i = 0; i < n; i++)
    {
        const bool ok = !valid || valid[i] != 0;
        mnA[i] = ok ? field[i] : inf;     // missing samples are neutral for min and max
        mxA[i] = ok ? field[i] : -inf;
    }
    if (!visit(0, mnA, mxA))
        return;
    for (int level = 1; level <= top; level++)
    {
        const int d = stages::stackLevelRadius(level, windowRadius) - stages::stackLevelRadius(level - 1, windowRadius);
        for (int a = 0; a < L.ndims; a++)
        {
            minMaxAlongAxis(L, a, d, mnA, mxA, mnB, mxB);
            std::swap(mnA, mnB);
            std::swap(mxA, mxB);
        }
        if (!visit(level, mnA, mxA))
            return;
    }
}

} // namespace

template<typename WT>
void minMaxLevelField(const Layout& L, const Field<WT>& field, const Field<WT>& valid, int level,
                      int windowRadius, Field<WT>& mn, Field<WT>& mx)
{
    const size_t n = L.total;
    mn.create(field.components, n);
    mx.create(field.components, n);
    // Squares beyond the signal's reach all cover the whole signal: exact, and bounded work.
    windowRadius = std::min(windowRadius, L.maxReach());
    level = std::min(level, stages::stackTopLevel(windowRadius));
    for (int k = 0; k < field.components; k++)
        buildStack<WT>(L, field.plane(k), valid.empty() ? nullptr : valid.data, level, windowRadius,
                       [&](int l, const WT* a, const WT* b) {
                           if (l == level)
                           {
                               std::copy(a, a + n, mn.plane(k));
                               std::copy(b, b + n, mx.plane(k));
                           }
                           return true;
                       });
}

template<typename WT>
void findRegionsField(const Layout& L, const Field<WT>& gtheta, const Field<WT>& valid, double threshold,
                      int windowRadius, int maxLevel, Field<WT>& radius)
{
    const size_t n = L.total;
    windowRadius = std::min(windowRadius, L.maxReach());   // exact, as in minMaxLevelField
    const int top = std::min(maxLevel, stages::stackTopLevel(windowRadius));
    const WT* v = valid.empty() ? nullptr : valid.data;
    const WT R = (WT)threshold;
    std::vector<uchar> best(n, (uchar)std::max(top, 0));
    for (int k = 0; k < gtheta.components && top > 0; k++)
    {
        const WT* G = gtheta.plane(k);
        buildStack<WT>(L, G, v, top, windowRadius, [&](int level, const WT* mn, const WT* mx) {
            if (level == 0)
                return true;
            const int stripes = (int)std::min<size_t>(64, (n + 4095) / 4096);
            std::vector<uchar> alive(stripes, 0);
            parallel_for_(Range(0, stripes), [&](const Range& range) {
                for (int s = range.start; s < range.end; s++)
                {
                    const size_t i0 = n * s / stripes, i1 = n * (s + 1) / stripes;
                    uchar any = 0;
                    for (size_t i = i0; i < i1; i++)
                    {
                        if (best[i] < level)
                            continue;
                        if (mx[i] > G[i] + R || mn[i] < G[i] - R)   // Eq. 10 with "<=", per component
                            best[i] = (uchar)(level - 1);
                        else
                            any = 1;
                    }
                    alive[s] = any;
                }
            });
            // When no sample passed this level, none can pass a higher one.
            return std::find(alive.begin(), alive.end(), 1) != alive.end();
        });
    }
    radius.create(1, n);
    for (size_t i = 0; i < n; i++)
        radius.data[i] = (v && v[i] == 0) ? (WT)-1 : (WT)stages::stackLevelRadius(best[i], windowRadius);
}

#define TRILATERAL_INSTANTIATE_STACK(WT) \
    template void minMaxLevelField<WT>(const Layout&, const Field<WT>&, const Field<WT>&, int, int, Field<WT>&, Field<WT>&); \
    template void findRegionsField<WT>(const Layout&, const Field<WT>&, const Field<WT>&, double, int, int, Field<WT>&);
TRILATERAL_INSTANTIATE_STACK(float)
TRILATERAL_INSTANTIATE_STACK(double)
#undef TRILATERAL_INSTANTIATE_STACK

} // namespace impl

namespace stages {

int stackLevelRadius(int level, int windowRadius)
{
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    if (level <= 0)
        return 0;
    const long long h = level >= 31 ? (long long)INT_MAX : (1LL << level) - 1;
    return (int)std::min<long long>(h, windowRadius);
}

int stackTopLevel(int windowRadius)
{
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    int k = 0;
    while (stackLevelRadius(k, windowRadius) < windowRadius)
        k++;
    return k;
}

namespace {

void checkField(const Mat& f, const char* name)
{
    if (f.empty())
        CV_Error_(Error::StsBadArg, ("%s is empty", name));
    if (f.depth() != CV_32F && f.depth() != CV_64F)
        CV_Error_(Error::StsUnsupportedFormat, ("%s must be CV_32F or CV_64F", name));
}

template<typename WT>
void minMaxStackLevelT(const Mat& fieldMat, int level, int windowRadius, OutputArray mnOut, OutputArray mxOut)
{
    using namespace impl;
    const Layout L = Layout::of(fieldMat);
    Field<WT> f, valid, mn, mx;
    matToPlanar(fieldMat, f);
    if (L.ndims == 0)
    {
        mn = f; mx = f;
    }
    else
        minMaxLevelField(L, f, valid, level, windowRadius, mn, mx);
    planarToMat(mn, fieldMat, mnOut);
    planarToMat(mx, fieldMat, mxOut);
}

template<typename WT>
void findRegionsT(const Mat& g, double threshold, int windowRadius, int maxLevel, OutputArray radiusOut, InputArray validArr)
{
    using namespace impl;
    const Layout L = Layout::of(g);
    Field<WT> G, valid, radius;
    matToPlanar(g, G);
    validityToPlanar(validArr, g, valid);
    if (L.ndims == 0)
    {
        radius.create(1, 1);
        radius.data[0] = valid.empty() || valid.data[0] != 0 ? 0 : -1;
    }
    else
        findRegionsField(L, G, valid, threshold, windowRadius, maxLevel, radius);
    radiusOut.create(g.dims, g.size.p, CV_32SC1);
    Mat r = radiusOut.getMat();
    int* p = r.ptr<int>();
    for (size_t i = 0; i < radius.total; i++)
        p[i] = (int)radius.data[i];
}

} // namespace

void minMaxStackLevel(InputArray fieldArr, int level, int windowRadius, OutputArray minField, OutputArray maxField)
{
    Mat f = fieldArr.getMat();
    checkField(f, "field");
    CV_CheckGE(level, 0, "level must be >= 0");
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    if (f.depth() == CV_64F)
        minMaxStackLevelT<double>(f, level, windowRadius, minField, maxField);
    else
        minMaxStackLevelT<float>(f, level, windowRadius, minField, maxField);
}

void findRegions(InputArray gthetaArr, double threshold, int windowRadius, int maxLevel, OutputArray radius, InputArray valid)
{
    Mat g = gthetaArr.getMat();
    checkField(g, "gtheta");
    CV_Check(threshold, threshold >= 0 && cvIsInf(threshold) == 0 && cvIsNaN(threshold) == 0, "threshold must be finite and >= 0");
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    CV_CheckGE(maxLevel, 0, "maxLevel must be >= 0");
    if (g.depth() == CV_64F)
        findRegionsT<double>(g, threshold, windowRadius, maxLevel, radius, valid);
    else
        findRegionsT<float>(g, threshold, windowRadius, maxLevel, radius, valid);
}

} // namespace stages
}} // namespace cv::trilateral
