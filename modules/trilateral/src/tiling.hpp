// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_TILING_HPP
#define OPENCV_TRILATERAL_TILING_HPP

// Boxes of a signal and the tiled mode: the signal is cut into tiles of a fixed edge along every
// spatial axis, each filtered with a halo wide enough that its core comes out exactly as in the
// untiled filter.

#include "signal.hpp"

namespace cv {
namespace trilateral {
namespace impl {

/** An axis-aligned box [lo[a], hi[a]) of a signal, per spatial axis of its Layout (outermost
first). */
struct Box
{
    int ndims = 0;
    int lo[kMaxDims] = {};
    int hi[kMaxDims] = {};

    static Box whole(const Layout& L);
    //! This box grown by `before` and `after` samples along every axis, clipped to the signal.
    Box grown(const Layout& L, int before, int after) const;
    //! The Layout of the box's samples (every axis kept, even of extent 1).
    Layout layout() const;
    size_t total() const;
    bool operator==(const Box& b) const;
};

/** Global coordinates of the lines of a box: line l of box.layout() is global line lineIndex(l)
of L. */
size_t globalLineOf(const Layout& L, const Box& box, size_t line);

/** Copies the samples of `box` from a continuous Mat of the signal into a planar field, as toPlanar
does for the whole signal (`valid` is created only when the box holds a non-finite sample). */
template<typename WT>
void boxToPlanar(const Mat& src, const Layout& L, const Box& box, Field<WT>& field, Field<WT>& valid);

/** Writes the samples of `core` (global coordinates, inside `box`) of a planar field over `box`
into dst, as fromPlanar does: rounded and saturated, and where `valid` is 0 the sample of
`original` is copied. */
template<typename WT>
void planarCoreToMat(const Field<WT>& field, const Field<WT>& valid, const Layout& L, const Box& box,
                     const Box& core, const Mat& original, Mat& dst);

/** Prefix sums carried from one box to the next along the innermost axis (see
gradientAverageRange): one value per line of the box. */
struct PrefixCarry
{
    std::vector<double> sum;
    std::vector<int> count;
};

/** Calls body(core) for every tile of edge `tile` along every axis of L, the innermost tile index
running fastest. */
template<typename Body>
void forEachTile(const Layout& L, int tile, const Body& body)
{
    int n[kMaxDims], t[kMaxDims];
    for (int a = 0; a < L.ndims; a++)
    {
        n[a] = (L.size[a] + tile - 1) / tile;
        t[a] = 0;
    }
    for (;;)
    {
        Box core;
        core.ndims = L.ndims;
        for (int a = 0; a < L.ndims; a++)
        {
            core.lo[a] = t[a] * tile;
            core.hi[a] = std::min(L.size[a], (t[a] + 1) * tile);
        }
        body(core);
        int a = L.ndims - 1;
        while (a >= 0 && ++t[a] == n[a])
            t[a--] = 0;
        if (a < 0)
            return;
    }
}

}}} // namespace cv::trilateral::impl

#endif
