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
#include "opencv2/core/hal/intrin.hpp"

namespace cv {
namespace trilateral {
namespace impl {

namespace {

// The passes below are plain elementwise min/max and comparisons, on the baseline universal
// intrinsics (SSE2 on x86, NEON, ...) with a scalar tail; min and max of numbers are exact, so
// every path gives the same values.

//! mo = min(a0, a1, a2), xo = max(b0, b1, b2), elementwise over n values.
template<typename WT>
inline void minMax3Scalar(const WT* a0, const WT* a1, const WT* a2, const WT* b0, const WT* b1, const WT* b2,
                          WT* mo, WT* xo, int x, int n)
{
    for (; x < n; x++)
    {
        mo[x] = std::min(std::min(a0[x], a1[x]), a2[x]);
        xo[x] = std::max(std::max(b0[x], b1[x]), b2[x]);
    }
}

inline void minMax3(const float* a0, const float* a1, const float* a2, const float* b0, const float* b1,
                    const float* b2, float* mo, float* xo, int n)
{
    int x = 0;
#if CV_SIMD
    for (; x + v_float32::nlanes <= n; x += v_float32::nlanes)
    {
        v_store(mo + x, v_min(v_min(vx_load(a0 + x), vx_load(a1 + x)), vx_load(a2 + x)));
        v_store(xo + x, v_max(v_max(vx_load(b0 + x), vx_load(b1 + x)), vx_load(b2 + x)));
    }
#endif
    minMax3Scalar(a0, a1, a2, b0, b1, b2, mo, xo, x, n);
}

inline void minMax3(const double* a0, const double* a1, const double* a2, const double* b0, const double* b1,
                    const double* b2, double* mo, double* xo, int n)
{
    int x = 0;
#if CV_SIMD_64F
    for (; x + v_float64::nlanes <= n; x += v_float64::nlanes)
    {
        v_store(mo + x, v_min(v_min(vx_load(a0 + x), vx_load(a1 + x)), vx_load(a2 + x)));
        v_store(xo + x, v_max(v_max(vx_load(b0 + x), vx_load(b1 + x)), vx_load(b2 + x)));
    }
#endif
    minMax3Scalar(a0, a1, a2, b0, b1, b2, mo, xo, x, n);
}

// out = min/max of in at offsets {-d, 0, +d} along the outer axis a (a < D - 2), offsets outside
// the signal ignored (a missing offset stands in for the sample itself).
template<typename WT>
void outerAxisPass(const Layout& L, int a, int d, const WT* mnIn, const WT* mxIn, WT* mnOut, WT* mxOut)
{
    const int W = L.width();
    const ptrdiff_t o = (ptrdiff_t)d * L.step[a];
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        int coords[kMaxDims];
        for (int line = range.start; line < range.end; line++)
        {
            L.lineCoords(line, coords);
            const size_t st = (size_t)line * W;
            const ptrdiff_t up = coords[a] - d >= 0 ? -o : 0, down = coords[a] + d < L.size[a] ? o : 0;
            const WT* mi = mnIn + st; const WT* ma = mxIn + st;
            WT* mo = mnOut + st; WT* xo = mxOut + st;
            minMax3(mi + up, mi, mi + down, ma + up, ma, ma + down, mo, xo, W);
        }
    });
}

// The same along the last two axes at once (the innermost only for 1-D signals), one line at a
// time: the three lines it reads stay in cache, so each level costs one pass over the arrays.
// visitLine(line, mn, mx) then sees the line's new values; the result: whether any visit said so.
template<typename WT, typename VisitLine>
bool lastAxesPass(const Layout& L, int d, const WT* mnIn, const WT* mxIn, WT* mnOut, WT* mxOut,
                  const VisitLine& visitLine)
{
    const int W = L.width(), D = L.ndims;
    std::vector<uchar> alive(L.lines(), 0);
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        int coords[kMaxDims];
        std::vector<WT> colMin(W), colMax(W);
        for (int line = range.start; line < range.end; line++)
        {
            const size_t st = (size_t)line * W;
            ptrdiff_t up = 0, down = 0;
            if (D >= 2)
            {
                L.lineCoords(line, coords);
                const ptrdiff_t o = (ptrdiff_t)d * W;   // step of axis D - 2
                up = coords[D - 2] - d >= 0 ? -o : 0;
                down = coords[D - 2] + d < L.size[D - 2] ? o : 0;
            }
            const WT* mi = mnIn + st; const WT* ma = mxIn + st;
            WT* cm = colMin.data(); WT* cx = colMax.data();
            minMax3(mi + up, mi, mi + down, ma + up, ma, ma + down, cm, cx, W);
            WT* mo = mnOut + st; WT* xo = mxOut + st;
            const int e0 = std::min(d, W), e1 = std::max(e0, W - d);
            for (int x = 0; x < e0; x++)
            {
                const int r = x + d < W ? x + d : x;
                mo[x] = std::min(cm[x], cm[r]);
                xo[x] = std::max(cx[x], cx[r]);
            }
            minMax3(cm + e0 - d, cm + e0, cm + e0 + d, cx + e0 - d, cx + e0, cx + e0 + d, mo + e0, xo + e0, e1 - e0);
            for (int x = e1; x < W; x++)
            {
                const int l = x - d >= 0 ? x - d : x;
                mo[x] = std::min(cm[l], cm[x]);
                xo[x] = std::max(cx[l], cx[x]);
            }
            alive[line] = visitLine((size_t)line, mo, xo) ? 1 : 0;
        }
    });
    return std::find(alive.begin(), alive.end(), 1) != alive.end();
}

// Builds the stack of one component level by level in `buffers` (4 L.total values). At every
// level, visitLine(level, line, mn, mx) sees each line's values; when it says false for every
// line, no higher level is built.
template<typename WT, typename VisitLine>
void buildStack(const Layout& L, const WT* field, const WT* valid, int top, int windowRadius, WT* buffers,
                const VisitLine& visitLine)
{
    const size_t n = L.total;
    const int W = L.width();
    WT* mnA = buffers;
    WT* mxA = mnA + n;
    WT* mnB = mxA + n;
    WT* mxB = mnB + n;
    const WT inf = std::numeric_limits<WT>::infinity();
    std::vector<uchar> alive(L.lines(), 0);
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        for (int line = range.start; line < range.end; line++)
        {
            const size_t st = (size_t)line * W;
            for (size_t i = st; i < st + W; i++)
            {
                const bool ok = !valid || valid[i] != 0;
                mnA[i] = ok ? field[i] : inf;     // missing samples are neutral for min and max
                mxA[i] = ok ? field[i] : -inf;
            }
            alive[line] = visitLine(0, (size_t)line, mnA + st, mxA + st) ? 1 : 0;
        }
    });
    if (std::find(alive.begin(), alive.end(), 1) == alive.end())
        return;
    for (int level = 1; level <= top; level++)
    {
        const int d = stages::stackLevelRadius(level, windowRadius) - stages::stackLevelRadius(level - 1, windowRadius);
        for (int a = 0; a + 2 < L.ndims; a++)
        {
            outerAxisPass(L, a, d, mnA, mxA, mnB, mxB);
            std::swap(mnA, mnB);
            std::swap(mxA, mxB);
        }
        const bool any = lastAxesPass(L, d, mnA, mxA, mnB, mxB, [&](size_t line, const WT* mn, const WT* mx) {
            return visitLine(level, line, mn, mx);
        });
        std::swap(mnA, mnB);
        std::swap(mxA, mxB);
        if (!any)
            return;
    }
}

} // namespace

template<typename WT>
void minMaxLevelField(const Layout& L, const Field<WT>& field, const Field<WT>& valid, int level,
                      int windowRadius, Field<WT>& mn, Field<WT>& mx)
{
    const size_t n = L.total;
    const int W = L.width();
    mn.create(field.components, n);
    mx.create(field.components, n);
    // Squares beyond the signal's reach all cover the whole signal: exact, and bounded work.
    windowRadius = std::min(windowRadius, L.maxReach());
    level = std::min(level, stages::stackTopLevel(windowRadius));
    Field<WT> buffers;
    buffers.create(4, n);
    for (int k = 0; k < field.components; k++)
        buildStack<WT>(L, field.plane(k), valid.empty() ? nullptr : valid.data, level, windowRadius, buffers.data,
                       [&](int l, size_t line, const WT* a, const WT* b) {
                           if (l == level)
                           {
                               std::copy(a, a + W, mn.plane(k) + line * W);
                               std::copy(b, b + W, mx.plane(k) + line * W);
                           }
                           return l < level;
                       });
}

namespace {

/** Eq. 10 at one level along one line, per component, with "<=": a sample that passed level - 1
(b >= level) and whose square at this level holds a value beyond g +- R drops to level - 1. Says
whether any sample passed. */
template<typename WT>
inline bool testLevelLineScalar(const WT* g, const WT* mn, const WT* mx, WT R, uchar level, uchar* b, int x, int W)
{
    bool any = false;
    for (; x < W; x++)
    {
        const bool tested = b[x] >= level;
        const bool fail = mx[x] > g[x] + R || mn[x] < g[x] - R;
        b[x] = tested && fail ? (uchar)(level - 1) : b[x];
        any |= tested && !fail;
    }
    return any;
}

inline bool testLevelLine(const double* g, const double* mn, const double* mx, double R, uchar level, uchar* b, int W)
{
    return testLevelLineScalar(g, mn, mx, R, level, b, 0, W);
}

inline bool testLevelLine(const float* g, const float* mn, const float* mx, float R, uchar level, uchar* b, int W)
{
    int x = 0;
    bool any = false;
#if CV_SIMD
    // One vector of flags against four of values; the comparisons are those of the scalar loop.
    enum { N8 = v_uint8::nlanes, N = v_float32::nlanes };
    const v_float32 vR = vx_setall_f32(R);
    const v_uint8 vLevel = vx_setall_u8(level), vDrop = vx_setall_u8((uchar)(level - 1));
    v_uint8 passed = vx_setzero_u8();
    for (; x + N8 <= W; x += N8)
    {
        v_int32 f[4];
        for (int j = 0; j < 4; j++)
        {
            const v_float32 gj = vx_load(g + x + j * N);
            f[j] = v_reinterpret_as_s32((vx_load(mx + x + j * N) > gj + vR) | (vx_load(mn + x + j * N) < gj - vR));
        }
        const v_uint8 fail = v_reinterpret_as_u8(v_pack(v_pack(f[0], f[1]), v_pack(f[2], f[3])));
        const v_uint8 vb = vx_load(b + x);
        const v_uint8 tested = vb >= vLevel;
        v_store(b + x, v_select(tested & fail, vDrop, vb));
        passed = passed | (tested & ~fail);
    }
    any = v_check_any(passed);
#endif
    return testLevelLineScalar(g, mn, mx, R, level, b, x, W) || any;
}

/** Eq. 10 level by level: best[i] ends as the highest level whose min-max test sample i passes in
every component (at most top). The stack's four buffers live only here, so that they are gone
before the caller makes its radius field. */
template<typename WT>
void testLevels(const Layout& L, const Field<WT>& gtheta, const WT* v, WT R, int top, int windowRadius,
                std::vector<uchar>& best)
{
    const int W = L.width();
    Field<WT> buffers;
    buffers.create(4, L.total);
    for (int k = 0; k < gtheta.components; k++)
    {
        const WT* G = gtheta.plane(k);
        buildStack<WT>(L, G, v, top, windowRadius, buffers.data, [&](int level, size_t line, const WT* mn, const WT* mx) {
            if (level == 0)
                return true;
            // When no sample passed this level, none can pass a higher one.
            return testLevelLine(G + line * W, mn, mx, R, (uchar)level, best.data() + line * W, W);
        });
    }
}

} // namespace

template<typename WT>
void findRegionsField(const Layout& L, const Field<WT>& gtheta, const Field<WT>& valid, double threshold,
                      int windowRadius, int maxLevel, Field<WT>& radius)
{
    const size_t n = L.total;
    windowRadius = std::min(windowRadius, L.maxReach());   // exact, as in minMaxLevelField
    const int W = L.width();
    const int top = std::min(maxLevel, stages::stackTopLevel(windowRadius));
    const WT* v = valid.empty() ? nullptr : valid.data;
    std::vector<uchar> best(n, (uchar)std::max(top, 0));
    if (top > 0)
        testLevels<WT>(L, gtheta, v, (WT)threshold, top, windowRadius, best);
    WT levelRadius[256];
    for (int l = 0; l <= std::max(top, 0); l++)
        levelRadius[l] = (WT)stages::stackLevelRadius(l, windowRadius);
    radius.create(1, n);
    parallel_for_(Range(0, (int)L.lines()), [&](const Range& range) {
        for (size_t i = (size_t)range.start * W; i < (size_t)range.end * W; i++)
            radius.data[i] = (v && v[i] == 0) ? (WT)-1 : levelRadius[best[i]];
    });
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
    CV_Check(threshold, impl::isFinite(threshold) && threshold >= 0, "threshold must be finite and >= 0");
    CV_CheckGE(windowRadius, 0, "windowRadius must be >= 0");
    CV_CheckGE(maxLevel, 0, "maxLevel must be >= 0");
    if (g.depth() == CV_64F)
        findRegionsT<double>(g, threshold, windowRadius, maxLevel, radius, valid);
    else
        findRegionsT<float>(g, threshold, windowRadius, maxLevel, radius, valid);
}

} // namespace stages
}} // namespace cv::trilateral
