// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_HPP
#define OPENCV_TRILATERAL_HPP

/**
@defgroup trilateral The trilateral filter and its applications

The trilateral filter of Choudhury and Tumblin @cite Choudhury2003 : an edge-preserving smoother
that tilts its window along the smoothed gradient and limits it to a region of similar gradients,
so that it smooths towards a sharply bounded piecewise-linear signal. It needs one parameter, the
spatial sigma; the others are derived from the signal. Namespace: `cv::trilateral`.

@{
    @defgroup trilateral_filter Trilateral filter of 1-D, 2-D and N-D signals
    @defgroup trilateral_tonemap Tone mapping of high dynamic range images (base/detail contrast reduction)
    @defgroup trilateral_mesh Trilateral denoising of triangle meshes
@}
*/

#include "opencv2/trilateral/trilateral_filter.hpp"
#include "opencv2/trilateral/tonemap.hpp"
#include "opencv2/trilateral/mesh_filter.hpp"

#endif
