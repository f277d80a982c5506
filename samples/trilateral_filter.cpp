// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Filters an image (anything cv::imread reads, .hdr and .exr included) with the trilateral filter.
//
//   trilateral_filter INPUT OUTPUT [--sigma=S] [--beta=B] [--tuning=paper|noise] [--fast] [--tile=N]
//                     [--regions=FILE] [--bench]

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/trilateral.hpp>

#include "sample_utils.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace {

//! Peak memory that f() takes beyond what the process holds when it starts, in bytes: the peak
//! resident size (reset before the call) minus the resident size before it. Linux only; -1
//! elsewhere. Freed memory is first handed back to the system, so that f() cannot reuse pages
//! that are already resident.
double peakExtraBytes(const std::function<void()>& f)
{
#ifdef __linux__
#ifdef __GLIBC__
    malloc_trim(0);
#endif
    auto kib = [](const char* key) {
        std::ifstream in("/proc/self/status");
        std::string line;
        while (std::getline(in, line))
            if (line.compare(0, std::strlen(key), key) == 0)
                return 1024.0 * std::atof(line.c_str() + std::strlen(key));
        return -1.0;
    };
    {
        std::ofstream clear("/proc/self/clear_refs");
        clear << "5";   // resets VmHWM to the current resident size
    }
    const double before = kib("VmRSS:");
    f();
    const double peak = kib("VmHWM:");
    return before < 0 || peak < 0 ? -1.0 : peak - before;
#else
    f();
    return -1.0;
#endif
}

const char* keys =
    "{@input     |        | input image (any format cv::imread reads, including .hdr and .exr)}"
    "{@output    |        | output image; float results need .exr, .hdr, .tif or .tiff (or .pfm)}"
    "{sigma      | 4      | spatial sigma of the filter, in pixels (the one user parameter)}"
    "{beta       | 0.15   | beta of Eq. 11 in (0, 1]}"
    "{tuning     | noise  | parameter derivation: 'paper' (Sec. 3.3 as written) or 'noise' (with a noise floor)}"
    "{fast       |        | the fast approximation (TrilateralFilter::setFast): log(sigma) cells instead of sigma^2 taps}"
    "{tile       | 0      | filter in tiles of this many pixels (bounded memory, the same result; 0: untiled)}"
    "{regions    |        | also write a false-colour picture of the adaptive region radius to this file}"
    "{bench      |        | time the filter beside cv::bilateralFilter with the same spatial sigma and window}"
    "{repeat     | 5      | timing runs for --bench (the median is printed)}"
    "{help h     |        | show this help}";

void writeRegions(const std::string& path, const cv::Mat& radius, int windowRadius)
{
    cv::Mat r8;
    radius.convertTo(r8, CV_8U, 255.0 / std::max(1, windowRadius));
    cv::Mat colour;
    cv::applyColorMap(r8, colour, cv::COLORMAP_VIRIDIS);
    colour.setTo(cv::Scalar::all(0), radius < 0);
    if (!cv::imwrite(path, colour))
        throw std::runtime_error("cannot write " + path);
}

int run(int argc, char** argv)
{
    sample::ArgParser parser(argc, argv, keys, "Trilateral filter (Choudhury & Tumblin 2003) of an image.",
                             "trilateral_filter INPUT OUTPUT [--sigma=4] [--beta=0.15] [--tuning=noise|paper] "
                             "[--fast] [--tile=N] [--regions=FILE] [--bench]");
    if (parser.helpRequested())
        return 0;
    const std::string input = parser.get<std::string>("@input");
    const std::string output = parser.get<std::string>("@output");
    const double sigma = parser.get<double>("sigma", sample::Range::greaterThan(0));
    const double beta = parser.get<double>("beta", sample::Range::between(0, 1, true, false));
    const std::string tuningName = parser.oneOf("tuning", {"noise", "paper"});
    const std::string regions = parser.get<std::string>("regions");
    const bool bench = parser.has("bench");
    const bool fast = parser.get<bool>("fast");
    const int tile = parser.get<int>("tile", sample::Range::atLeast(0));
    const int repeat = parser.get<int>("repeat", sample::Range::atLeast(1));
    if (input.empty() || (output.empty() && !bench))
        throw sample::UsageError(input.empty() ? "no INPUT image" : "no OUTPUT image (only --bench runs without one)");
    const int tuning = tuningName == "paper" ? cv::trilateral::TRILATERAL_TUNING_PAPER
                                             : cv::trilateral::TRILATERAL_TUNING_NOISE_AWARE;
    for (const std::string& path : {output, regions})
        if (!path.empty())
        {
            if (!cv::haveImageWriter(path))
                throw sample::UsageError("no image format for '" + path + "' (use .png, .jpg, .tif, .exr, .hdr, ...)");
            sample::checkWritable(path);
        }

    cv::Mat src = cv::imread(input, cv::IMREAD_UNCHANGED);
    if (src.empty())
    {
        std::cerr << "cannot read " << input << "\n";
        return 1;
    }
    const bool isFloat = src.depth() == CV_32F || src.depth() == CV_64F;
    if (!output.empty() && isFloat && !sample::formatHoldsFloat(output))
        throw sample::UsageError(input + " holds floating-point data: write it to .exr, .hdr, .tif or .pfm, not ." +
                                 sample::lowerExtension(output));

    if (!regions.empty() && tile > 0)
        throw sample::UsageError("--regions needs the untiled filter (the tiled mode keeps no region map)");
    // --bench compares with cv::bilateralFilter, which takes 8U or 32F with 1 or 3 channels: on such
    // a copy. Its peak memory is measured first, on the process's first call: later calls reuse
    // the buffers that the module keeps between calls (OPENCV_TRILATERAL_BUFFERPOOL_LIMIT).
    cv::Mat b = src, out;
    double extra = -1;
    if (bench)
    {
        if (b.channels() == 4)
            cv::cvtColor(b, b, cv::COLOR_BGRA2BGR);
        else if (b.channels() == 2)
            cv::extractChannel(b, b, 0);
        if (b.depth() != CV_8U && b.depth() != CV_32F)
            b.convertTo(b, CV_32F);
        out.create(b.size(), b.type());   // an output that already exists (see peakExtraBytes)
        out.setTo(cv::Scalar::all(0));
        extra = peakExtraBytes([&] { cv::trilateral::trilateralFilter(b, out, sigma, beta, tuning, fast, tile); });
    }
    cv::Ptr<cv::trilateral::TrilateralFilter> filter = cv::trilateral::createTrilateralFilter(sigma, beta, tuning);
    filter->setFast(fast);
    filter->setTileSize(tile);
    cv::Mat dst;
    const double ms = sample::medianTimeMs([&] { filter->filter(src, dst); }, 1);
    const cv::trilateral::TrilateralParams p = filter->getUsedParams();
    cv::Mat radius;
    filter->getRegionRadius(radius);
    std::cout << input << ": " << src.cols << "x" << src.rows << ", " << src.channels() << " channel(s), "
              << cv::typeToString(src.type()) << (fast ? ", fast mode" : "")
              << (tile > 0 ? ", tiles of " + std::to_string(tile) : std::string()) << "\n"
              << "  sigmaSpace " << p.sigmaSpace << ", sigmaGradient " << p.sigmaGradient
              << ", regionThreshold " << p.regionThreshold << ", sigmaRange " << p.sigmaRange
              << ", window radius " << p.windowRadius << ", max level " << p.maxRegionLevel
              << ", noise " << p.noiseSigma << "\n  ";
    if (!radius.empty())
        std::cout << "mean region radius " << cv::mean(radius, radius >= 0)[0] << " px, ";
    std::cout << "filtered in " << ms << " ms\n";

    if (!output.empty() && !cv::imwrite(output, dst))
    {
        std::cerr << "cannot write " << output << "\n";
        return 1;
    }
    if (!regions.empty())
    {
        if (radius.dims != 2)
            throw sample::UsageError("--regions needs a 2-D image");
        writeRegions(regions, radius, p.windowRadius);
    }

    if (bench)
    {
        const int d = 2 * (int)std::ceil(3 * sigma) + 1;
        double minV, maxV;
        cv::minMaxLoc(b.reshape(1), &minV, &maxV);
        const double sigmaColor = b.depth() == CV_8U ? 30.0 : 0.1 * (maxV - minV);
        const long faults0 = sample::minorPageFaults();
        const double tTri = sample::medianTimeMs([&] {
            cv::trilateral::trilateralFilter(b, out, sigma, beta, tuning, fast, tile); }, repeat);
        const long faults1 = sample::minorPageFaults();
        const double tBil = sample::medianTimeMs([&] { cv::bilateralFilter(b, out, d, sigmaColor, sigma); }, repeat);
        std::cout << "bench (" << cv::typeToString(b.type()) << ", " << cv::getNumThreads() << " threads, median of "
                  << repeat << "):\n"
                  << "  trilateralFilter(sigma=" << sigma << (fast ? ", fast" : "") << ")            " << tTri << " ms\n"
                  << "  bilateralFilter(d=" << d << ", sigmaSpace=" << sigma << ")  " << tBil << " ms\n"
                  << "  ratio trilateral / bilateral  " << tTri / tBil << "\n";
        if (faults0 >= 0 && faults1 >= 0)
            std::cout << "  page faults per timed trilateralFilter call  " << (double)(faults1 - faults0) / repeat << "\n";
        if (extra >= 0)
            std::cout << "  peak memory of the first trilateralFilter call beyond input and output  "
                      << extra / (double)b.total() << " bytes per pixel\n";
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return sample::runMain(argc, argv, run);
}
