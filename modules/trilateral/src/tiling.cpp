// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Boxes of a signal: their layout, and the copies between a cv::Mat of the whole signal and the
// planar fields of a box.

#include "precomp.hpp"
#include "tiling.hpp"

namespace cv {
namespace trilateral {
namespace impl {

Box Box::whole(const Layout& L)
{
    Box b;
    b.ndims = L.ndims;
    for (int a = 0; a < L.ndims; a++)
        b.hi[a] = L.size[a];
    return b;
}

Box Box::grown(const Layout& L, int before, int after) const
{
    Box b = *this;
    for (int a = 0; a < ndims; a++)
    {
        b.lo[a] = std::max(0, lo[a] - before);
        b.hi[a] = (int)std::min<long long>(L.size[a], (long long)hi[a] + after);
    }
    return b;
}

Layout Box::layout() const
{
    Layout L;
    L.ndims = ndims;
    ptrdiff_t s = 1;
    for (int a = ndims - 1; a >= 0; a--)
    {
        L.size[a] = hi[a] - lo[a];
        L.step[a] = s;
        s *= L.size[a];
    }
    L.total = (size_t)s;
    return L;
}

size_t Box::total() const
{
    size_t n = 1;
    for (int a = 0; a < ndims; a++)
        n *= (size_t)(hi[a] - lo[a]);
    return n;
}

bool Box::operator==(const Box& b) const
{
    if (ndims != b.ndims)
        return false;
    for (int a = 0; a < ndims; a++)
        if (lo[a] != b.lo[a] || hi[a] != b.hi[a])
            return false;
    return true;
}

size_t globalLineOf(const Layout& L, const Box& box, size_t line)
{
    // Outer coordinates of the box's line, innermost outer axis fastest, shifted to the signal.
    size_t g = 0, stride = 1;
    for (int a = box.ndims - 2; a >= 0; a--)
    {
        const size_t extent = (size_t)(box.hi[a] - box.lo[a]);
        const size_t c = line % extent + (size_t)box.lo[a];
        line /= extent;
        g += c * stride;
        stride *= (size_t)L.size[a];
    }
    return g;
}

namespace {

template<typename T> inline bool isFiniteValue(T) { return true; }
template<> inline bool isFiniteValue<float>(float v) { return cvIsNaN(v) == 0 && cvIsInf(v) == 0; }
template<> inline bool isFiniteValue<double>(double v) { return cvIsNaN(v) == 0 && cvIsInf(v) == 0; }

//! Element index in the whole signal of sample x = 0 of line `line` of the box.
size_t lineStartInSignal(const Layout& L, const Box& box, size_t line)
{
    const int D = box.ndims;
    return globalLineOf(L, box, line) * (size_t)L.width() + (size_t)box.lo[D - 1];
}

template<typename ST, typename WT>
void boxToPlanarT(const Mat& src, const Layout& L, const Box& box, Field<WT>& field, Field<WT>& valid)
{
    const int C = src.channels();
    const Layout B = box.layout();
    const size_t n = B.total, lines = B.lines();
    const int W = B.width();
    field.create(C, n);
    valid.release();
    const ST* s = src.ptr<ST>();
    std::vector<uchar> lineHasInvalid(lines, 0);
    parallel_for_(Range(0, (int)lines), [&](const Range& range) {
        for (int line = range.start; line < range.end; line++)
        {
            const ST* in = s + lineStartInSignal(L, box, line) * C;
            const size_t o = (size_t)line * W;
            for (int x = 0; x < W; x++)
                for (int c = 0; c < C; c++)
                {
                    const ST v = in[(size_t)x * C + c];
                    if (!isFiniteValue(v))
                        lineHasInvalid[line] = 1;
                    field.data[(size_t)c * n + o + x] = (WT)v;
                }
        }
    });
    if (std::find(lineHasInvalid.begin(), lineHasInvalid.end(), 1) == lineHasInvalid.end())
        return;
    // As toPlanar: non-finite samples (any channel) become 0 and are flagged 0.
    valid.create(1, n);
    std::fill(valid.data, valid.data + n, (WT)1);
    for (size_t line = 0; line < lines; line++)
    {
        if (!lineHasInvalid[line])
            continue;
        const ST* in = s + lineStartInSignal(L, box, line) * C;
        for (int x = 0; x < W; x++)
        {
            bool ok = true;
            for (int c = 0; c < C; c++)
                ok = ok && isFiniteValue(in[(size_t)x * C + c]);
            if (ok)
                continue;
            const size_t i = line * W + x;
            valid.data[i] = 0;
            for (int c = 0; c < C; c++)
                field.data[(size_t)c * n + i] = 0;
        }
    }
}

template<typename WT, typename DT>
void planarCoreToMatT(const Field<WT>& field, const Field<WT>& valid, const Layout& L, const Box& box,
                      const Box& core, const Mat& original, Mat& dst)
{
    const int C = dst.channels(), D = box.ndims;
    const Layout B = box.layout();
    const size_t n = B.total, lines = B.lines();
    const int W = B.width();
    const int x0 = core.lo[D - 1] - box.lo[D - 1], x1 = core.hi[D - 1] - box.lo[D - 1];
    DT* d = dst.ptr<DT>();
    const DT* o = original.ptr<DT>();
    parallel_for_(Range(0, (int)lines), [&](const Range& range) {
        int coords[kMaxDims];
        for (int line = range.start; line < range.end; line++)
        {
            B.lineCoords(line, coords);
            bool inCore = true;
            for (int a = 0; a < D - 1; a++)
                inCore = inCore && coords[a] + box.lo[a] >= core.lo[a] && coords[a] + box.lo[a] < core.hi[a];
            if (!inCore)
                continue;
            const size_t g = lineStartInSignal(L, box, line);
            for (int x = x0; x < x1; x++)
            {
                const size_t i = (size_t)line * W + x, gi = (g + x) * C;
                if (!valid.empty() && valid.data[i] == 0)
                {
                    for (int c = 0; c < C; c++)
                        d[gi + c] = o[gi + c];
                    continue;
                }
                for (int c = 0; c < C; c++)
                    d[gi + c] = saturate_cast<DT>(field.data[(size_t)c * n + i]);
            }
        }
    });
}

} // namespace

template<typename WT>
void boxToPlanar(const Mat& src, const Layout& L, const Box& box, Field<WT>& field, Field<WT>& valid)
{
    CV_Assert(src.isContinuous() && src.total() == L.total);
    switch (src.depth())
    {
    case CV_8U:  boxToPlanarT<uchar, WT>(src, L, box, field, valid); break;
    case CV_16U: boxToPlanarT<ushort, WT>(src, L, box, field, valid); break;
    case CV_32F: boxToPlanarT<float, WT>(src, L, box, field, valid); break;
    case CV_64F: boxToPlanarT<double, WT>(src, L, box, field, valid); break;
    default: CV_Error(Error::StsUnsupportedFormat, "src: unsupported depth");
    }
}

template<typename WT>
void planarCoreToMat(const Field<WT>& field, const Field<WT>& valid, const Layout& L, const Box& box,
                     const Box& core, const Mat& original, Mat& dst)
{
    CV_Assert(dst.isContinuous() && original.isContinuous() && dst.total() == L.total);
    CV_Assert(field.total == box.total() && dst.channels() == field.components);
    switch (dst.depth())
    {
    case CV_8U:  planarCoreToMatT<WT, uchar>(field, valid, L, box, core, original, dst); break;
    case CV_16U: planarCoreToMatT<WT, ushort>(field, valid, L, box, core, original, dst); break;
    case CV_32F: planarCoreToMatT<WT, float>(field, valid, L, box, core, original, dst); break;
    case CV_64F: planarCoreToMatT<WT, double>(field, valid, L, box, core, original, dst); break;
    default: CV_Error(Error::StsUnsupportedFormat, "dst: unsupported depth");
    }
}

#define TRILATERAL_INSTANTIATE_TILING(WT) \
    template void boxToPlanar<WT>(const Mat&, const Layout&, const Box&, Field<WT>&, Field<WT>&); \
    template void planarCoreToMat<WT>(const Field<WT>&, const Field<WT>&, const Layout&, const Box&, const Box&, \
                                      const Mat&, Mat&);
TRILATERAL_INSTANTIATE_TILING(float)
TRILATERAL_INSTANTIATE_TILING(double)
#undef TRILATERAL_INSTANTIATE_TILING

}}} // namespace cv::trilateral::impl
