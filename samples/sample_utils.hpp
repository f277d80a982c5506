// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Small helpers shared by the sample apps.

#ifndef TRILATERAL_SAMPLE_UTILS_HPP
#define TRILATERAL_SAMPLE_UTILS_HPP

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace sample {

//! The extension of a file name, lower case, without the dot.
inline std::string lowerExtension(const std::string& path)
{
    const size_t dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
    for (char& c : ext)
        c = (char)std::tolower((unsigned char)c);
    return ext;
}

//! Whether cv::imwrite keeps floating-point data in this file format.
inline bool formatHoldsFloat(const std::string& path)
{
    const std::string e = lowerExtension(path);
    return e == "exr" || e == "hdr" || e == "pic" || e == "tif" || e == "tiff" || e == "pfm";
}

//! Median wall-clock time of `repeat` runs of f, in milliseconds.
template<typename F>
double medianTimeMs(F f, int repeat)
{
    std::vector<double> t;
    for (int i = 0; i < std::max(1, repeat); i++)
    {
        const int64 t0 = cv::getTickCount();
        f();
        t.push_back((cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

//! Runs a sample's main body: OpenEXR reading enabled (Debian's OpenCV reads it only when asked
//! to), and any exception reported as an error message with exit code 1.
inline int runMain(int argc, char** argv, int (*run)(int, char**))
{
    setenv("OPENCV_IO_ENABLE_OPENEXR", "1", 0);
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}

} // namespace sample

#endif
