// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#include "precomp.hpp"
#include "kernels.hpp"

namespace cv {
namespace trilateral {
namespace kernels {

namespace {

bool cpuHas(std::initializer_list<int> features)
{
    for (int f : features)
        if (!checkHardwareSupport(f))
            return false;
    return true;
}

template<typename WT>
KernelTable<WT> select(KernelTable<WT> (*b)(), KernelTable<WT> (*v2)(), KernelTable<WT> (*v512)())
{
    // checkHardwareSupport honours OPENCV_CPU_DISABLE, so users can force a lower path.
    KernelTable<WT> t = v512();
    if (t.compiled && cpuHas({CV_CPU_AVX2, CV_CPU_FMA3, CV_CPU_AVX_512F, CV_CPU_AVX_512BW,
                              CV_CPU_AVX_512DQ, CV_CPU_AVX_512VL}))
        return t;
    t = v2();
    if (t.compiled && cpuHas({CV_CPU_AVX2, CV_CPU_FMA3}))
        return t;
    return b();
}

} // namespace

template<> const KernelTable<float>& table<float>()
{
    static const KernelTable<float> t = select<float>(&baseline::table32f, &avx2::table32f, &avx512::table32f);
    return t;
}

template<> const KernelTable<double>& table<double>()
{
    static const KernelTable<double> t = select<double>(&baseline::table64f, &avx2::table64f, &avx512::table64f);
    return t;
}

}}} // namespace cv::trilateral::kernels
