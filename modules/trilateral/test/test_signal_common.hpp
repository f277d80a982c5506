// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Comparisons and test signals that the image filter's tests share.

#ifndef OPENCV_TRILATERAL_TEST_SIGNAL_COMMON_HPP
#define OPENCV_TRILATERAL_TEST_SIGNAL_COMMON_HPP

#include "test_precomp.hpp"

namespace opencv_test {

//! Largest absolute difference over all channels; NaN against NaN (and equal infinities) count as
//! equal, NaN against a number as an infinite difference.
inline double maxAbsDiff(const Mat& a, const Mat& b)
{
    CV_Assert(a.type() == b.type() && a.total() == b.total());
    Mat da, db;
    a.convertTo(da, CV_64F);
    b.convertTo(db, CV_64F);
    const double* p = da.ptr<double>();
    const double* q = db.ptr<double>();
    double m = 0;
    for (size_t i = 0; i < da.total() * da.channels(); i++)
    {
        if ((cvIsNaN(p[i]) && cvIsNaN(q[i])) || p[i] == q[i])
            continue;
        m = std::max(m, cvIsNaN(p[i] - q[i]) ? HUGE_VAL : std::abs(p[i] - q[i]));
    }
    return m;
}

inline double rmse(const Mat& a, const Mat& b)
{
    return cv::norm(a, b, NORM_L2) / std::sqrt((double)(a.total() * a.channels()));
}

//! A linear function of the coordinates: v = offset + sum_a slope[a] * coord[a] (axis 0 outermost).
inline Mat linearSignal(const std::vector<int>& sizes, int depth, const std::vector<double>& slope, double offset)
{
    Mat m((int)sizes.size(), sizes.data(), CV_64F);
    std::vector<int> idx(sizes.size(), 0);
    for (size_t i = 0; i < m.total(); i++)
    {
        size_t r = i;
        double v = offset;
        for (int a = (int)sizes.size() - 1; a >= 0; a--)
        {
            idx[a] = (int)(r % sizes[a]);
            r /= sizes[a];
            v += slope[a] * idx[a];
        }
        m.ptr<double>()[i] = v;
    }
    Mat out;
    m.convertTo(out, depth);
    return out;
}

} // namespace opencv_test

#endif
