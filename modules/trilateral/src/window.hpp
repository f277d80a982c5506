// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_WINDOW_HPP
#define OPENCV_TRILATERAL_WINDOW_HPP

#include "signal.hpp"
#include "kernels.hpp"
#include "opencv2/core/utility.hpp"

namespace cv {
namespace trilateral {
namespace impl {

//! Samples per work item along the innermost axis: fixed, so that results do not depend on the
//! number of threads.
enum { kChunk = 1024 };

struct FastCells;

/** The taps of the domain Gaussian: every offset zeta with |zeta| <= radius (Euclidean) that can
reach inside the signal, weight c = exp(-|zeta|^2 / (2 sigma^2)) kept as log2(c) (the kernels fold
it into the exponent of the range weight), sorted by Chebyshev norm. */
template<typename WT>
struct Window
{
    int D = 0;
    int radius = 0;
    std::vector<ptrdiff_t> delta;
    std::vector<int> dx;
    std::vector<WT> logWeight, cheb, zeta;
    std::vector<int> outer;     //!< offsets along axes 0..D-2, D-1 per tap

    Window(const Layout& L, double sigma, int radius);
    //! The cells of the fast mode instead of every sample (fast_filter.cpp).
    Window(const Layout& L, double sigma, int radius, const FastCells& cells);
    int count() const { return (int)delta.size(); }
    //! Whether tap t stays inside the signal along the outer axes from the line at `coords`.
    bool reaches(int t, const int* coords, const Layout& L) const
    {
        for (int a = 0; a < D - 1; a++)
        {
            const int c = coords[a] + outer[(size_t)t * (D - 1) + a];
            if (c < 0 || c >= L.size[a])
                return false;
        }
        return true;
    }
};

/** The taps of a Window that stay inside the signal along the outer axes for one line. */
template<typename WT>
struct LineTaps
{
    std::vector<ptrdiff_t> delta;
    std::vector<int> dx;
    std::vector<WT> logWeight, cheb, zeta;
    std::vector<int> endForRadius;  //!< number of taps with Chebyshev norm <= h, h = 0..radius

    void select(const Window<WT>& w, const Layout& L, size_t line);
    kernels::TapRow<WT> row(int count) const;
    kernels::TapRow<WT> all() const { return row((int)delta.size()); }
};

/** The half of the domain window of a 2-D signal over which the gradient smoothing visits each
pair of samples once: the offsets (dy, dx) of Window with dy > 0, or dy = 0 and dx > 0, sorted by
decreasing dy, then by dx modulo kPairLineStep and increasing dx (line order: consecutive taps of a
line are kPairLineStep apart where the line has them, so that with vectors of up to kPairLineStep
lanes their partner sums do not overlap and a load does not wait for the store before it), or by
increasing dx, then decreasing dy (column order: consecutive taps update the partner sums of
different lines, GradientPairArgs). */
enum { kPairLineStep = 8 };

template<typename WT>
struct PairWindow
{
    std::vector<ptrdiff_t> delta;
    std::vector<int> dx, dy;
    std::vector<WT> logWeight;
    int reachY = 0, reachX = 0;   //!< largest dy and |dx|

    PairWindow(const Layout& L, double sigma, int radius, bool columnOrder);
    int count() const { return (int)delta.size(); }
};

/** Calls body(line, x0, x1, taps) for every chunk [x0, x1) of every line, in parallel, with the
taps of `window` that stay inside the signal for the line. */
template<typename WT, typename Body>
void forEachChunk(const Layout& L, const Window<WT>& window, const Body& body)
{
    const int W = L.width();
    const int chunks = (W + kChunk - 1) / kChunk;
    parallel_for_(Range(0, (int)(L.lines() * chunks)), [&](const Range& range) {
        LineTaps<WT> taps;
        size_t current = (size_t)-1;
        for (int item = range.start; item < range.end; item++)
        {
            const size_t line = (size_t)item / chunks;
            if (line != current)
            {
                taps.select(window, L, line);
                current = line;
            }
            const int x0 = (item % chunks) * kChunk;
            body(line, x0, std::min(W, x0 + (int)kChunk), taps);
        }
    });
}

//! Window radius for a domain sigma: ceil(3 sigma), at least 1, at most the signal's reach.
int windowRadiusFor(const Layout& L, double sigma);

}}} // namespace cv::trilateral::impl

#endif
