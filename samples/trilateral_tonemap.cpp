// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Tone maps a high dynamic range image with cv::trilateral::TonemapTrilateral, and compares it with
// the tone mappers of OpenCV's photo module and a Durand-Dorsey bilateral baseline.
//
//   trilateral_tonemap INPUT OUTPUT [--gamma=G] [--contrast=C] [--saturation=S] [--sigma=S]
//   trilateral_tonemap --exposures=LIST OUTPUT ...
//   trilateral_tonemap INPUT OUTPUT --compare=FILE [--panels=...] [--crop=X,Y,W,H]
//   trilateral_tonemap INPUT --bench

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>
#include <opencv2/trilateral.hpp>

#include "sample_utils.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#define TRILATERAL_HAVE_GETRUSAGE 1
#endif

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const char* keys =
    "{@input     |        | HDR image (.hdr, .exr, or anything cv::imread reads as float); omit with --exposures}"
    "{@output    |        | tone-mapped image: 8-bit for .png/.jpg/..., float for .exr/.hdr/.tif}"
    "{exposures  |        | text file of bracketed photos, one 'IMAGE SECONDS' per line (SECONDS may be a fraction"
    " such as 1/64; '#' starts a comment; names are relative to the file, and a missing IMAGE is looked for with"
    " the extensions .png, .jpg, .tif); merged with CalibrateDebevec + MergeDebevec}"
    "{method     | trilateral | tone mapper for OUTPUT: trilateral, bilateral (Durand-Dorsey baseline), drago,"
    " reinhard, mantiuk or linear (OpenCV's createTonemap)}"
    "{gamma      | 2.2    | output gamma (all methods)}"
    "{contrast   | 4      | target contrast of the base, natural log of a ratio (trilateral, bilateral)}"
    "{saturation | 0.7    | saturation, exponent of the colour ratios (trilateral, bilateral)}"
    "{sigma      | 0      | spatial sigma of the base filter in pixels; 0: 2% of the larger image side}"
    "{beta       | 0.15   | beta of Eq. 11 of the trilateral filter, in (0, 1]}"
    "{range      | 0.4    | range sigma of the base filter in log10 units (trilateral, bilateral)}"
    "{compare    |        | also write a labelled side-by-side picture of the methods in --panels to this file}"
    "{panels     | trilateral,bilateral,drago,reinhard,mantiuk,linear | methods shown by --compare}"
    "{width      | 512    | width of one --compare panel in pixels (0: the image's width)}"
    "{crop       |        | X,Y,W,H: --compare shows this rectangle of the image only}"
    "{bench      |        | print the stage times of the trilateral tone mapper beside the methods in --baselines}"
    "{baselines  | bilateral,reinhard,drago,mantiuk | methods timed by --bench beside the trilateral one}"
    "{repeat     | 5      | timing runs for --bench (the median is printed)}"
    "{size       |        | WxH: --bench resizes the image to this size first (for example 4096x4096)}"
    "{help h     |        | show this help}";

struct Settings
{
    float gamma, contrast, saturation, sigma, beta, range;
};

using sample::split;

double parseSeconds(const std::string& s)
{
    const size_t slash = s.find('/');
    char* end = nullptr;
    double v;
    if (slash == std::string::npos)
        v = std::strtod(s.c_str(), &end);
    else
    {
        const double num = std::strtod(s.substr(0, slash).c_str(), nullptr);
        const double den = std::strtod(s.substr(slash + 1).c_str(), &end);
        v = num / den;
    }
    if (!(v > 0) || !std::isfinite(v))
        throw std::runtime_error("bad exposure time '" + s + "'");
    return v;
}

//! Reads a bracketed set and merges it into linear radiance.
cv::Mat mergeExposures(const std::string& listPath)
{
    std::ifstream in(listPath);
    if (!in)
        throw std::runtime_error("cannot read " + listPath);
    const std::string dir = listPath.find_last_of('/') == std::string::npos
        ? std::string(".") : listPath.substr(0, listPath.find_last_of('/'));
    std::vector<cv::Mat> images;
    std::vector<float> times;
    std::string line;
    while (std::getline(in, line))
    {
        line = line.substr(0, line.find('#'));
        std::stringstream ss(line);
        std::string name, seconds;
        if (!(ss >> name >> seconds))
            continue;
        std::string path = dir + "/" + name;
        if (!cv::utils::fs::exists(path))
        {
            const std::string stem = path.substr(0, path.find_last_of('.'));
            for (const char* ext : { ".png", ".jpg", ".tif" })
                if (cv::utils::fs::exists(stem + ext))
                {
                    path = stem + ext;
                    break;
                }
        }
        cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
        if (img.empty())
            throw std::runtime_error("cannot read " + path + " (listed in " + listPath + ")");
        images.push_back(img);
        times.push_back((float)parseSeconds(seconds));
    }
    if (images.size() < 2)
        throw std::runtime_error(listPath + " lists fewer than two exposures");
    cv::Mat response, hdr;
    cv::createCalibrateDebevec()->process(images, response, times);
    cv::createMergeDebevec()->process(images, hdr, times, response);
    return hdr;
}

//! Linear BGR for OpenCV's tone mappers, which take CV_32FC3 and no negative or NaN values.
cv::Mat cleanBgr(const cv::Mat& src)
{
    cv::Mat bgr;
    if (src.channels() == 1)
        cv::cvtColor(src, bgr, cv::COLOR_GRAY2BGR);
    else if (src.channels() == 4)
        cv::cvtColor(src, bgr, cv::COLOR_BGRA2BGR);
    else
        bgr = src.clone();
    cv::patchNaNs(bgr, 0);
    cv::max(bgr, 0, bgr);
    return bgr;
}

cv::Ptr<cv::Tonemap> createMethod(const std::string& method, const Settings& s)
{
    using namespace cv::trilateral;
    if (method == "trilateral" || method == "bilateral")
    {
        cv::Ptr<TonemapTrilateral> t = createTonemapTrilateral(s.gamma, s.contrast, s.saturation, s.sigma, s.beta);
        t->setSigmaRange(s.range);
        t->setBaseFilter(method == "trilateral" ? TONEMAP_BASE_TRILATERAL : TONEMAP_BASE_BILATERAL);
        return t;
    }
    if (method == "drago")
        return cv::createTonemapDrago(s.gamma);
    if (method == "reinhard")
        return cv::createTonemapReinhard(s.gamma);
    if (method == "mantiuk")
        return cv::createTonemapMantiuk(s.gamma);
    if (method == "linear")
        return cv::createTonemap(s.gamma);
    throw std::runtime_error("unknown method '" + method + "'");
}

std::string label(const std::string& method)
{
    if (method == "trilateral")
        return "Trilateral (this module)";
    if (method == "bilateral")
        return "Bilateral (Durand-Dorsey)";
    if (method == "drago")
        return "OpenCV Drago";
    if (method == "reinhard")
        return "OpenCV Reinhard";
    if (method == "mantiuk")
        return "OpenCV Mantiuk";
    return "OpenCV linear Tonemap";
}

cv::Mat tonemap(const std::string& method, const Settings& s, const cv::Mat& hdr)
{
    cv::Mat out;
    const bool ours = method == "trilateral" || method == "bilateral";
    createMethod(method, s)->process(ours ? hdr : cleanBgr(hdr), out);
    return out;
}

cv::Mat to8U(const cv::Mat& ldr)
{
    cv::Mat out;
    ldr.convertTo(out, CV_8U, 255.0);
    return out;
}

void writeComparison(const std::string& path, const cv::Mat& hdr, const Settings& s,
                     const std::vector<std::string>& panels, int width, const cv::Rect& crop)
{
    std::vector<cv::Mat> tiles;
    for (const std::string& m : panels)
    {
        cv::Mat t = to8U(tonemap(m, s, hdr));
        if (crop.area() > 0)
            t = t(crop & cv::Rect(0, 0, t.cols, t.rows)).clone();
        const int w = width > 0 ? width : t.cols;
        // Crops are enlarged without smoothing so that halos stay visible.
        cv::resize(t, t, cv::Size(w, std::max(1, cvRound((double)t.rows * w / t.cols))), 0, 0,
                   w > t.cols ? cv::INTER_NEAREST : cv::INTER_AREA);
        const int bar = 28;
        cv::Mat tile(t.rows + bar, t.cols, CV_8UC3, cv::Scalar::all(255));
        t.copyTo(tile(cv::Rect(0, bar, t.cols, t.rows)));
        cv::putText(tile, label(m), cv::Point(6, bar - 8), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar::all(0), 1,
                    cv::LINE_AA);
        tiles.push_back(tile);
    }
    const int columns = std::min<int>(3, (int)tiles.size());
    std::vector<cv::Mat> rows;
    for (size_t i = 0; i < tiles.size(); i += columns)
    {
        std::vector<cv::Mat> row(tiles.begin() + i, tiles.begin() + std::min(tiles.size(), i + columns));
        while ((int)row.size() < columns)
            row.push_back(cv::Mat(tiles[0].size(), CV_8UC3, cv::Scalar::all(255)));
        cv::Mat r;
        cv::hconcat(row, r);
        rows.push_back(r);
    }
    cv::Mat picture;
    cv::vconcat(rows, picture);
    if (!cv::imwrite(path, picture))
        throw std::runtime_error("cannot write " + path);
}

//! Peak resident memory of the process in KiB (0 where the platform does not report it).
long peakRssKiB()
{
#ifdef TRILATERAL_HAVE_GETRUSAGE
    rusage r;
    getrusage(RUSAGE_SELF, &r);
#ifdef __APPLE__
    return r.ru_maxrss / 1024;   // bytes on macOS
#else
    return r.ru_maxrss;
#endif
#else
    return 0;
#endif
}

double medianMs(std::vector<double> t)
{
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

void bench(const cv::Mat& hdr, const Settings& s, int repeat, const std::vector<std::string>& baselines)
{
    const double mp = hdr.total() / 1e6;
    cv::Ptr<cv::trilateral::TonemapTrilateral> tri =
        createMethod("trilateral", s).dynamicCast<cv::trilateral::TonemapTrilateral>();
    cv::Mat out;
    std::vector<std::vector<double>> stages;
    std::vector<cv::String> names;
    std::vector<double> total;
    // The first call's growth of the peak resident memory is the extra memory process() needs
    // (the output is allocated before, as a caller that reuses it would).
    out.create(hdr.size(), CV_32FC3);
    const long rss0 = peakRssKiB();
    long extraKiB = -1;
    for (int i = 0; i < repeat; i++)
    {
        const int64 t0 = cv::getTickCount();
        tri->process(hdr, out);
        if (i == 0)
            extraKiB = peakRssKiB() - rss0;
        total.push_back((cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency());
        std::vector<double> ms;
        tri->getStageTimes(names, ms);
        stages.resize(ms.size());
        for (size_t k = 0; k < ms.size(); k++)
            stages[k].push_back(ms[k]);
    }
    const double tri_ms = medianMs(total);
    std::cout << "bench: " << hdr.cols << "x" << hdr.rows << " (" << mp << " MP), " << cv::getNumThreads()
              << " threads, median of " << repeat << " runs, sigmaSpace " << tri->getUsedSigmaSpace() << " px\n";
    for (size_t k = 0; k < names.size(); k++)
        std::cout << "  " << names[k] << ": " << medianMs(stages[k]) << " ms\n";
    std::cout << "  trilateral total: " << tri_ms << " ms (" << tri_ms / 1000.0 / mp << " s/MP)\n";
    if (rss0 > 0)
        std::cout << "  peak extra memory of the first process(): " << extraKiB / 1024.0 << " MiB ("
                  << extraKiB * 1024.0 / hdr.total() << " bytes/pixel)\n";
    const cv::Mat clean = cleanBgr(hdr);
    for (const std::string& m : baselines)
    {
        cv::Ptr<cv::Tonemap> t = createMethod(m, s);
        const bool ours = m == "bilateral" || m == "trilateral";
        const cv::Mat& in = ours ? hdr : clean;
        std::vector<double> ms;
        // The bilateral baseline takes seconds per megapixel: one run.
        for (int i = 0; i < (m == "bilateral" ? 1 : repeat); i++)
        {
            const int64 t0 = cv::getTickCount();
            t->process(in, out);
            ms.push_back((cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency());
        }
        const double med = medianMs(ms);
        std::cout << "  " << label(m) << ": " << med << " ms (" << med / 1000.0 / mp << " s/MP), trilateral / this = "
                  << tri_ms / med << "\n";
    }
}

const std::vector<std::string> kMethods = { "trilateral", "bilateral", "drago", "reinhard", "mantiuk", "linear" };

//! A comma-separated list of methods, each one of kMethods.
std::vector<std::string> methodList(const sample::ArgParser& parser, const std::string& name)
{
    const std::vector<std::string> list = split(parser.get<std::string>(name), ',');
    for (const std::string& m : list)
        if (std::find(kMethods.begin(), kMethods.end(), m) == kMethods.end())
            throw sample::UsageError("--" + name + ": unknown method '" + m +
                                     "' (trilateral, bilateral, drago, reinhard, mantiuk, linear)");
    return list;
}

int run(int argc, char** argv)
{
    sample::ArgParser parser(argc, argv, keys, "Tone mapping with the trilateral filter (Choudhury & Tumblin 2003, Sec. 4.1).",
                             "trilateral_tonemap INPUT.hdr|.exr OUTPUT [--gamma=2.2] [--contrast=4] [--saturation=0.7] "
                             "[--sigma=S] [--compare=FILE] [--bench]  |  trilateral_tonemap --exposures=LIST OUTPUT");
    if (parser.helpRequested())
        return 0;
    const std::string exposures = parser.get<std::string>("exposures");
    std::string input = parser.get<std::string>("@input");
    std::string output = parser.get<std::string>("@output");
    if (!exposures.empty() && output.empty())
        std::swap(input, output);   // with --exposures the one positional argument is OUTPUT
    const std::string method = parser.oneOf("method", kMethods);
    Settings s;
    s.gamma = parser.get<float>("gamma", sample::Range::greaterThan(0));
    s.contrast = parser.get<float>("contrast", sample::Range::greaterThan(0));
    s.saturation = parser.get<float>("saturation", sample::Range::atLeast(0));
    s.sigma = parser.get<float>("sigma", sample::Range::atLeast(0));
    s.beta = parser.get<float>("beta", sample::Range::between(0, 1, true, false));
    s.range = parser.get<float>("range", sample::Range::greaterThan(0));
    const std::string compare = parser.get<std::string>("compare");
    const std::vector<std::string> panels = methodList(parser, "panels");
    const int width = parser.get<int>("width", sample::Range::atLeast(0));
    const std::string cropArg = parser.get<std::string>("crop");
    const bool doBench = parser.has("bench");
    const int repeat = parser.get<int>("repeat", sample::Range::atLeast(1));
    const std::vector<std::string> baselines = methodList(parser, "baselines");
    const std::string sizeArg = parser.get<std::string>("size");
    if (!input.empty() && !exposures.empty())
        throw sample::UsageError("give either INPUT or --exposures=LIST, not both");
    if (input.empty() && exposures.empty())
        throw sample::UsageError("no INPUT image (or --exposures=LIST)");
    if (output.empty() && compare.empty() && !doBench)
        throw sample::UsageError("no OUTPUT image (only --compare and --bench run without one)");
    if (!compare.empty() && panels.empty())
        throw sample::UsageError("--panels lists no method");
    cv::Size benchSize;
    if (!sizeArg.empty())
    {
        char tail = 0;
        if (std::sscanf(sizeArg.c_str(), "%dx%d%c", &benchSize.width, &benchSize.height, &tail) != 2 ||
            benchSize.width <= 0 || benchSize.height <= 0)
            throw sample::UsageError("--size needs WxH with W, H > 0, got '" + sizeArg + "'");
    }
    cv::Rect crop;
    if (!cropArg.empty())
    {
        std::vector<int> v;
        for (const std::string& item : split(cropArg, ','))
        {
            char* end = nullptr;
            const long n = std::strtol(item.c_str(), &end, 10);
            if (*end != '\0' || n < 0 || n > INT_MAX)
                throw sample::UsageError("--crop needs X,Y,W,H as four integers >= 0, got '" + cropArg + "'");
            v.push_back((int)n);
        }
        if (v.size() != 4 || v[2] == 0 || v[3] == 0)
            throw sample::UsageError("--crop needs X,Y,W,H as four integers >= 0 with W, H > 0, got '" + cropArg + "'");
        crop = cv::Rect(v[0], v[1], v[2], v[3]);
    }
    for (const std::string& path : {output, compare})
        if (!path.empty())
        {
            if (!cv::haveImageWriter(path))
                throw sample::UsageError("no image format for '" + path + "' (use .png, .jpg, .tif, .exr, .hdr, ...)");
            sample::checkWritable(path);
        }

    cv::Mat hdr;
    if (!exposures.empty())
        hdr = mergeExposures(exposures);
    else
        hdr = cv::imread(input, cv::IMREAD_UNCHANGED);
    if (hdr.empty())
    {
        std::cerr << "cannot read " << (exposures.empty() ? input : exposures) << "\n";
        return 1;
    }
    if (hdr.depth() != CV_32F)
    {
        std::cerr << "error: " << input << " is not a high dynamic range image (it holds " << cv::typeToString(hdr.type())
                  << "; tone mapping needs floating-point radiance: .hdr, .exr, or a float .tif). To tone map "
                     "bracketed 8-bit photos, list them with their exposure times and use --exposures=LIST\n";
        return 2;
    }
    if (crop.area() > 0 && (crop & cv::Rect(0, 0, hdr.cols, hdr.rows)).area() == 0)
        throw sample::UsageError("--crop=" + cropArg + " lies outside the " + std::to_string(hdr.cols) + "x" +
                                 std::to_string(hdr.rows) + " image");

    if (!output.empty())
    {
        const cv::Mat ldr = tonemap(method, s, hdr);
        if (!cv::imwrite(output, sample::formatHoldsFloat(output) ? ldr : to8U(ldr)))
        {
            std::cerr << "cannot write " << output << "\n";
            return 1;
        }
    }
    if (!compare.empty())
        writeComparison(compare, hdr, s, panels, width, crop);
    if (doBench)
    {
        if (benchSize.area() > 0)
            cv::resize(hdr, hdr, benchSize, 0, 0, cv::INTER_LINEAR);
        bench(hdr, s, repeat, baselines);
    }
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return sample::runMain(argc, argv, run);
}
