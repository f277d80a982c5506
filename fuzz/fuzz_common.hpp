// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Helpers shared by the libFuzzer targets: parameter values drawn from the input, most of them
// plausible, some absurd (0, negative, NaN, +-Inf, 1e-300, 1e300, any double), and a check that
// aborts (a finding) when an invariant the API documents does not hold.

#ifndef TRILATERAL_FUZZ_COMMON_HPP
#define TRILATERAL_FUZZ_COMMON_HPP

#include <fuzzer/FuzzedDataProvider.h>
#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

namespace fuzz {

//! A value in [lo, hi] most of the time; otherwise one of the values that break careless code.
inline double pickDouble(FuzzedDataProvider& in, double lo, double hi)
{
    static const double special[] = {0.0, -1.0, 1e-300, 1e300, 1e-9, 1e9, std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::quiet_NaN(), 5e-324};
    switch (in.ConsumeIntegralInRange<int>(0, 7))
    {
    case 0: return special[in.ConsumeIntegralInRange<int>(0, 9)];
    case 1: return in.ConsumeFloatingPoint<double>();
    default: return in.ConsumeFloatingPointInRange<double>(lo, hi);
    }
}

inline int pickInt(FuzzedDataProvider& in, int lo, int hi)
{
    static const int special[] = {-2, -1, 0, 1000000000, std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
    if (in.ConsumeIntegralInRange<int>(0, 7) == 0)
        return special[in.ConsumeIntegralInRange<int>(0, 5)];
    return in.ConsumeIntegralInRange<int>(lo, hi);
}

//! Fills m (continuous) with the input's next bytes, zeros when they run out.
inline void fillBytes(FuzzedDataProvider& in, cv::Mat& m)
{
    const size_t n = m.total() * m.elemSize();
    if (n == 0)
        return;
    const std::vector<uint8_t> bytes = in.ConsumeBytes<uint8_t>(n);
    std::memset(m.data, 0, n);
    if (!bytes.empty())
        std::memcpy(m.data, bytes.data(), bytes.size());
}

//! True when every value of a floating-point Mat is finite and at most `bound` in magnitude.
inline bool finiteAndBounded(const cv::Mat& m, double bound)
{
    cv::Mat d;
    m.convertTo(d, CV_64F);
    const double* p = d.ptr<double>();
    for (size_t i = 0; i < d.total() * d.channels(); i++)
        if (!(std::fabs(p[i]) <= bound))
            return false;
    return true;
}

//! TRILATERAL_FUZZ_VERBOSE=1 prints what a target decoded from its input (to reproduce a finding).
inline bool verbose()
{
    static const bool v = std::getenv("TRILATERAL_FUZZ_VERBOSE") != nullptr;
    return v;
}

#define FUZZ_EXPECT(cond)                                                                    \
    do                                                                                       \
    {                                                                                        \
        if (!(cond))                                                                         \
        {                                                                                    \
            std::fprintf(stderr, "%s:%d: invariant does not hold: %s\n", __FILE__, __LINE__, #cond); \
            std::abort();                                                                    \
        }                                                                                    \
    } while (0)

} // namespace fuzz

#endif
