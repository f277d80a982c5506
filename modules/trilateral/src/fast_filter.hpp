// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_FAST_FILTER_HPP
#define OPENCV_TRILATERAL_FAST_FILTER_HPP

// The fast mode (trilateralFilter's `fast`): the two weighted averages over cells of offsets
// instead of every offset of the window; see TrilateralFilter::setFast for the method and its
// error.

#include "signal.hpp"
#include "window.hpp"

namespace cv {
namespace trilateral {
namespace impl {

/** How the fast mode groups the offsets of the window into cells. Ring k of the min-max stack
(the offsets of Chebyshev norm h(k-1)+1 .. h(k), h(k) = stages::stackLevelRadius(k)) is cut, along
every axis, into pieces of about (h(k) - h(k-1)) / cellsPerRing samples; the inner part of the
ring's square into an odd number of pieces of about that size, symmetric about 0. A cell is a
product of pieces with at least one outer piece: so every square the stack checks is a union of
cells, and a cell takes part in the detail filter exactly when its ring lies inside the region.
Rings up to level denseLevels keep one cell per offset (they are the exact filter's taps). Cells
of one offset are point samples; larger cells of the gradient smoothing stand for the moments of
the gradient over a box of about their size (boxSize), those of the detail filter for their tap. */
struct FastCells
{
    int cellsPerRing = 1;
    int denseLevels = 1;

    //! The constants of the fast mode (chosen as described in the header).
    static FastCells defaults();

    struct Piece
    {
        int lo, hi;   //!< inclusive offsets
        bool outer;   //!< in the ring's outer part
    };
    //! The pieces of one axis for ring `level` (>= 1) of a window of radius windowRadius.
    std::vector<Piece> pieces(int level, int windowRadius) const;
    /** The odd edge of the box whose gradient moments stand for a cell of ring `level` in the
    gradient smoothing: about the size of the ring's pieces; 1 for dense rings. */
    int boxSize(int level, int windowRadius) const;
};

/** The taps [begin, end) of a fast Window that form one ring, and the box edge of its cells in the
gradient smoothing (1: single offsets). */
struct FastRing
{
    int begin, end, box;
};

template<typename WT>
std::vector<FastRing> fastRings(const Window<WT>& w, const FastCells& cells);

/** How far the fast gradient smoothing reads from a sample: the window radius, or a cell's box
reaching beyond it. The tiled mode's halo depends on it. */
int fastGradientReach(int windowRadius);

template<typename WT>
void smoothGradientFieldFast(const Layout& L, const Field<WT>& grad, int channels, const Field<WT>& valid,
                             double sigmaSpace, double sigmaGradient, int windowRadius, Field<WT>& out);

template<typename WT>
void filterDetailFieldFast(const Layout& L, const Field<WT>& src, const Field<WT>& gtheta, const Field<WT>& radius,
                           const Field<WT>& valid, double sigmaSpace, double sigmaRange, int windowRadius,
                           Field<WT>& out);

}}} // namespace cv::trilateral::impl

#endif
