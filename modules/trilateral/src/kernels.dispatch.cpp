// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Runs the kernels of kernels.simd.hpp on the best instruction set that was compiled in and that
// the CPU has, as OpenCV's own dispatched code does (bilateral_filter.dispatch.cpp): this file
// compiles the baseline copy, the build system one copy per dispatched set
// (ocv_add_dispatched_file in OpenCV's build, trilateral_add_dispatched_file standalone).

#include "precomp.hpp"
#include "kernels.hpp"

#include "kernels.simd.hpp"
#include "kernels.simd_declarations.hpp"   // CV_CPU_DISPATCH_MODES_ALL, from the build system

namespace cv {
namespace trilateral {
namespace kernels {

#define TRILATERAL_STR_(...) #__VA_ARGS__
#define TRILATERAL_STR(...) TRILATERAL_STR_(__VA_ARGS__)

void smoothGradientRow(const GradientRowArgs<float>& a)
{
    CV_CPU_DISPATCH(smoothGradientRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

void smoothGradientRow(const GradientRowArgs<double>& a)
{
    CV_CPU_DISPATCH(smoothGradientRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

void accumulateCellsRow(const CellRowArgs<float>& a)
{
    CV_CPU_DISPATCH(accumulateCellsRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

void accumulateCellsRow(const CellRowArgs<double>& a)
{
    CV_CPU_DISPATCH(accumulateCellsRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

void smoothGradientPairRow(const GradientPairArgs<float>& a)
{
    CV_CPU_DISPATCH(smoothGradientPairRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

void smoothGradientPairRow(const GradientPairArgs<double>& a)
{
    CV_CPU_DISPATCH(smoothGradientPairRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

void filterDetailRow(const DetailRowArgs<float>& a)
{
    CV_CPU_DISPATCH(filterDetailRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

void filterDetailRow(const DetailRowArgs<double>& a)
{
    CV_CPU_DISPATCH(filterDetailRow, (a), CV_CPU_DISPATCH_MODES_ALL);
}

namespace {
const char* pathInUse()
{
    CV_CPU_DISPATCH(pathName, (), CV_CPU_DISPATCH_MODES_ALL);
}
} // namespace

} // namespace kernels

namespace stages {

std::string kernelPathsCompiled()
{
    return TRILATERAL_STR(CV_CPU_DISPATCH_MODES_ALL);
}

std::string kernelPathInUse()
{
    return kernels::pathInUse();
}

} // namespace stages
}} // namespace cv::trilateral
