// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Benchmarks of the trilateral filter, each a ratio measured in this one process (the machine's
// load cancels out): the fast mode's accuracy and speed-up on an image's log luminance, time per
// pixel against image size and threads, peak extra memory (and the page faults of later calls),
// time against sigma beside cv::bilateralFilter, and the OpenCL path against the CPU path.
//
//   trilateral_bench accuracy IMAGE [--sigma=8] [--repeat=3]
//   trilateral_bench scaling [--sigma=4] [--sizes=0.3,1,2,4,8,16] [--repeat=3]
//   trilateral_bench memory [--megapixels=16] [--channels=1] [--sigma=4] [--tile=0] [--fast]
//   trilateral_bench sweep [--sigmas=2,4,8,16] [--sizes=0.3,1,2,4] [--repeat=3]
//   trilateral_bench opencl [--sigma=4] [--width=1024] [--height=768] [--repeat=5]

#include <opencv2/core.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/trilateral.hpp>

#include "sample_utils.hpp"

#include <cstdio>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

namespace {

const char* keys =
    "{@mode      |        | accuracy, scaling, memory, sweep or opencl}"
    "{@image     |        | accuracy: an image (HDR or not); its log10 luminance is filtered}"
    "{sigma      | 8      | spatial sigma in pixels}"
    "{sigmas     | 2,4,8,16 | sweep: the sigmas}"
    "{sizes      | 0.3,1,2,4,8,16 | scaling, sweep: image sizes in megapixels (4:3)}"
    "{megapixels | 16     | memory: image size in megapixels (4:3)}"
    "{channels   | 1      | memory, opencl: channels of the CV_32F image (1 to 4)}"
    "{tile       | 0      | memory: tile size (0: untiled)}"
    "{fast       |        | memory: the fast mode}"
    "{width      | 1024   | opencl: image width}"
    "{height     | 768    | opencl: image height}"
    "{repeat     | 3      | timing runs (the median is printed)}"
    "{help h     |        | show this help}";

double parseNumber(const std::string& s, const std::string& what)
{
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || !(v > 0))
        throw sample::UsageError(what + ": '" + s + "' is not a positive number");
    return v;
}

std::vector<double> numberList(const std::string& s, const std::string& what)
{
    std::vector<double> v;
    for (const std::string& item : sample::split(s, ','))
        v.push_back(parseNumber(item, what));
    if (v.empty())
        throw sample::UsageError(what + " needs at least one value");
    return v;
}

//! A 4:3 image of about `megapixels`.
cv::Size sizeFor(double megapixels)
{
    const int w = std::max(4, (int)std::lround(std::sqrt(megapixels * 1e6 * 4.0 / 3.0)));
    return cv::Size(w, std::max(3, (int)std::lround(w * 0.75)));
}

/** Tilted planes separated by sharp edges and a staircase under Gaussian noise of 0.02 (values in
[0, 1]): the signal the filter is made for; regions grow to the full window on the planes. */
cv::Mat scene(cv::Size size, int channels)
{
    cv::Mat clean(size, CV_32FC(channels));
    const float aspect = (float)size.width / size.height;
    cv::parallel_for_(cv::Range(0, size.height), [&](const cv::Range& rows) {
        for (int y = rows.start; y < rows.end; y++)
        {
            float* row = clean.ptr<float>(y);
            const float v = (y + 0.5f) / size.height;
            for (int x = 0; x < size.width; x++)
            {
                const float u = (x + 0.5f) / size.width;
                const float du = (u - 0.3f) * aspect, dv = v - 0.45f;
                float value = 0.2f + 0.35f * u + 0.15f * v;
                if (du * du + dv * dv < 0.22f * 0.22f)
                    value = 0.85f - 0.4f * u + 0.1f * v;
                else if (u > 0.62f && u < 0.8f)
                    value = 0.25f + 0.5f * v;
                else if (u > 0.45f && v > 0.78f)
                    value = 0.2f + 0.5f * std::floor(u * 24.f) / 24.f;
                for (int c = 0; c < channels; c++)
                    row[x * channels + c] = value * (1.f - 0.2f * c) + 0.1f * c;
            }
        }
    });
    cv::Mat noise(size, clean.type());
    cv::RNG rng(0x7a1a7e4a1ULL);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 0.02);
    return clean + noise;
}

/** log10 of the Rec. 709 luminance of linear BGR (or of the only channel); luminance <= 0 is raised
to the smallest positive luminance of the image, so that black pixels do not stretch the range. */
cv::Mat logLuminance(const cv::Mat& img)
{
    cv::Mat f;
    img.convertTo(f, CV_32F);
    cv::Mat Y;
    if (f.channels() >= 3)
    {
        cv::Mat bgr;
        if (f.channels() == 4)
            cv::cvtColor(f, bgr, cv::COLOR_BGRA2BGR);
        else
            bgr = f;
        cv::transform(bgr, Y, cv::Matx13f(0.0722f, 0.7152f, 0.2126f));
    }
    else
        cv::extractChannel(f, Y, 0);
    cv::patchNaNs(Y, 0.0);
    double smallest = HUGE_VAL;
    for (int y = 0; y < Y.rows; y++)
        for (int x = 0; x < Y.cols; x++)
        {
            const float v = Y.at<float>(y, x);
            if (v > 0 && v < smallest && std::isfinite(v))
                smallest = v;
        }
    if (!(smallest < HUGE_VAL))
        throw std::runtime_error("the image has no pixel of positive luminance");
    cv::max(Y, smallest, Y);
    cv::min(Y, FLT_MAX, Y);
    cv::Mat L;
    cv::log(Y, L);
    return L * (1.0 / std::log(10.0));
}

double psnr(const cv::Mat& a, const cv::Mat& ref)
{
    double mn, mx;
    cv::minMaxLoc(ref, &mn, &mx);
    const double rmse = cv::norm(a, ref, cv::NORM_L2) / std::sqrt((double)ref.total());
    return rmse > 0 ? 20.0 * std::log10((mx - mn) / rmse) : HUGE_VAL;
}

int bilateralDiameter(double sigma)
{
    return 2 * (int)std::ceil(3 * sigma) + 1;   // the trilateral filter's window, ceil(3 sigma)
}

// --- accuracy -------------------------------------------------------------------------------

int accuracy(const sample::ArgParser& parser)
{
    const std::string path = parser.get<std::string>("@image");
    if (path.empty())
        throw sample::UsageError("accuracy needs an IMAGE");
    const double sigma = parser.get<double>("sigma", sample::Range::greaterThan(0));
    const int repeat = parser.get<int>("repeat", sample::Range::atLeast(1));
    const cv::Mat img = cv::imread(path, cv::IMREAD_UNCHANGED);
    if (img.empty())
        throw std::runtime_error("cannot read " + path);
    const cv::Mat L = logLuminance(img);
    cv::Mat exact, fast, bil;
    const double tExact = sample::medianTimeMs([&] { cv::trilateral::trilateralFilter(L, exact, sigma); }, repeat);
    const double tFast = sample::medianTimeMs([&] { cv::trilateral::trilateralFilter(L, fast, sigma, 0.15,
        cv::trilateral::TRILATERAL_TUNING_NOISE_AWARE, true); }, repeat);
    double mn, mx;
    cv::minMaxLoc(L, &mn, &mx);
    const double tBil = sample::medianTimeMs([&] {
        cv::bilateralFilter(L, bil, bilateralDiameter(sigma), 0.1 * (mx - mn), sigma); }, repeat);
    // How much of the filter's own change the fast mode misses: |fast - exact| / |input - exact|.
    const double missed = cv::norm(fast, exact, cv::NORM_L2) / std::max(1e-30, cv::norm(L, exact, cv::NORM_L2));
    std::string name = path.substr(path.find_last_of('/') + 1);
    std::cout << std::fixed << std::setprecision(2)
              << "image=" << name << " size=" << L.cols << "x" << L.rows << " sigma=" << sigma
              << " psnr_fast=" << psnr(fast, exact) << " psnr_input=" << psnr(L, exact)
              << " missed=" << std::setprecision(4) << missed << std::setprecision(2)
              << " exact_ms=" << tExact << " fast_ms=" << tFast << " bilateral_ms=" << tBil
              << " speedup_vs_exact=" << tExact / tFast << " speedup_vs_bilateral=" << tBil / tFast
              << " threads=" << cv::getNumThreads() << "\n";
    return 0;
}

// --- scaling --------------------------------------------------------------------------------

int scaling(const sample::ArgParser& parser)
{
    const double sigma = parser.get<double>("sigma", sample::Range::greaterThan(0));
    const int repeat = parser.get<int>("repeat", sample::Range::atLeast(1));
    const std::vector<double> sizes = numberList(parser.get<std::string>("sizes"), "--sizes");
    const int threads = cv::getNumThreads();
    std::cout << "# CV_32FC1 synthetic scene, sigma " << sigma << ", median of " << repeat
              << " runs; wall-clock ns per pixel with 1 and " << threads << " threads, and the process's CPU"
              << " time per pixel with 1 and " << threads << " threads (summed over the threads: more with "
              << threads << " than with 1 where the threads slow each other down, e.g. sharing a core or a"
              << " power budget)\n"
              << "megapixels  width  height  ns_per_px_1  ns_per_px_" << threads << "  speedup  cpu_ns_per_px_1"
              << "  cpu_ns_per_px_" << threads << "\n";
    for (double mp : sizes)
    {
        const cv::Size size = sizeFor(mp);
        const cv::Mat src = scene(size, 1);
        cv::Mat dst(size, CV_32FC1);
        const double px = (double)size.area();
        // Runs with one and with all threads interleaved, so that a change of load hits both. An
        // untimed call follows every change of the thread count: the first parallel loop after
        // cv::setNumThreads starts the pool anew (the first call of a process also touches fresh
        // heap pages), a cost a process with a fixed thread count does not pay per call.
        std::vector<double> t1, tn, c1, cn;
        for (int i = 0; i < repeat; i++)
        {
            cv::setNumThreads(1);
            cv::trilateral::trilateralFilter(src, dst, sigma);
            const std::clock_t c0 = std::clock();
            t1.push_back(sample::medianTimeMs([&] { cv::trilateral::trilateralFilter(src, dst, sigma); }, 1));
            c1.push_back((std::clock() - c0) * 1000.0 / CLOCKS_PER_SEC);
            cv::setNumThreads(threads);
            cv::trilateral::trilateralFilter(src, dst, sigma);
            const std::clock_t c2 = std::clock();
            tn.push_back(sample::medianTimeMs([&] { cv::trilateral::trilateralFilter(src, dst, sigma); }, 1));
            cn.push_back((std::clock() - c2) * 1000.0 / CLOCKS_PER_SEC);
        }
        std::sort(t1.begin(), t1.end());
        std::sort(tn.begin(), tn.end());
        std::sort(c1.begin(), c1.end());
        std::sort(cn.begin(), cn.end());
        const double a = t1[t1.size() / 2], b = tn[tn.size() / 2];
        std::cout << std::fixed << std::setprecision(2) << std::setw(10) << px / 1e6 << std::setw(7) << size.width
                  << std::setw(8) << size.height << std::setw(13) << a * 1e6 / px << std::setw(13) << b * 1e6 / px
                  << std::setw(9) << a / b << std::setw(17) << c1[c1.size() / 2] * 1e6 / px << std::setw(17)
                  << cn[cn.size() / 2] * 1e6 / px << std::endl;
    }
    return 0;
}

// --- memory ---------------------------------------------------------------------------------

//! A field of /proc/self/status in kB, or -1 (not Linux).
long statusKb(const std::string& field)
{
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.compare(0, field.size() + 1, field + ":") == 0)
            return std::atol(line.c_str() + field.size() + 1);
    return -1;
}

int memory(const sample::ArgParser& parser)
{
    const double mp = parser.get<double>("megapixels", sample::Range::greaterThan(0));
    const int channels = parser.get<int>("channels", sample::Range::between(1, 4));
    const double sigma = parser.get<double>("sigma", sample::Range::greaterThan(0));
    const int tile = parser.get<int>("tile", sample::Range::atLeast(0));
    const bool fast = parser.get<bool>("fast");
    const cv::Size size = sizeFor(mp);
    const cv::Mat src = scene(size, channels);
    cv::Mat dst(size, src.type(), cv::Scalar::all(0));   // allocated and touched: not counted
    // The peak resident size is reset to the current one (Linux >= 4.0); what the filter adds
    // on top is its extra memory, an upper bound (freed heap memory may stay resident).
    {
        std::ofstream reset("/proc/self/clear_refs");
        reset << "5";
    }
    const long before = statusKb("VmRSS");
    if (before < 0 || statusKb("VmHWM") < 0)
        throw std::runtime_error("memory needs Linux's /proc/self/status");
    const int64 t0 = cv::getTickCount();
    cv::trilateral::trilateralFilter(src, dst, sigma, 0.15, cv::trilateral::TRILATERAL_TUNING_NOISE_AWARE, fast, tile);
    const double ms = (cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency();
    const long peak = statusKb("VmHWM");
    const double extra = (double)(peak - before) * 1024.0;
    // Three more calls on the same image: their page faults show whether they got their buffers
    // back (the module's buffer pool, OPENCV_TRILATERAL_BUFFERPOOL_LIMIT) or fresh from the system.
    std::string later;
    for (int k = 0; k < 3; k++)
    {
        const long f0 = sample::minorPageFaults();
        cv::trilateral::trilateralFilter(src, dst, sigma, 0.15, cv::trilateral::TRILATERAL_TUNING_NOISE_AWARE, fast, tile);
        later += (k ? "," : "") + std::to_string(f0 < 0 ? -1 : sample::minorPageFaults() - f0);
    }
    std::cout << std::fixed << std::setprecision(1) << "size=" << size.width << "x" << size.height
              << " megapixels=" << size.area() / 1e6 << " type=" << cv::typeToString(src.type())
              << " sigma=" << sigma << " tile=" << tile << " fast=" << fast
              << " input_MiB=" << src.total() * src.elemSize() / 1048576.0
              << " extra_peak_MiB=" << extra / 1048576.0
              << " bytes_per_pixel=" << extra / size.area() << " ms=" << ms
              << " page_faults_of_calls_2_3_4=" << later << "\n";
    return 0;
}

// --- sweep ----------------------------------------------------------------------------------

int sweep(const sample::ArgParser& parser)
{
    const int repeat = parser.get<int>("repeat", sample::Range::atLeast(1));
    const std::vector<double> sigmas = numberList(parser.get<std::string>("sigmas"), "--sigmas");
    const std::vector<double> sizes = numberList(parser.get<std::string>("sizes"), "--sizes");
    std::cout << "# CV_32FC1 synthetic scene, " << cv::getNumThreads() << " threads, median of " << repeat
              << " runs; bilateral = cv::bilateralFilter with the same sigma and window, sigmaColor 0.1\n"
              << "megapixels,sigma,exact_ms,fast_ms,bilateral_ms\n";
    for (double mp : sizes)
    {
        const cv::Size size = sizeFor(mp);
        const cv::Mat src = scene(size, 1);
        cv::Mat dst(size, CV_32FC1);
        for (double sigma : sigmas)
        {
            const double te = sample::medianTimeMs([&] { cv::trilateral::trilateralFilter(src, dst, sigma); }, repeat);
            const double tf = sample::medianTimeMs([&] { cv::trilateral::trilateralFilter(src, dst, sigma, 0.15,
                cv::trilateral::TRILATERAL_TUNING_NOISE_AWARE, true); }, repeat);
            const double tb = sample::medianTimeMs([&] {
                cv::bilateralFilter(src, dst, bilateralDiameter(sigma), 0.1, sigma); }, repeat);
            std::cout << std::fixed << std::setprecision(3) << size.area() / 1e6 << "," << sigma << ","
                      << te << "," << tf << "," << tb << std::endl;
        }
    }
    return 0;
}

// --- opencl ---------------------------------------------------------------------------------

int opencl(const sample::ArgParser& parser)
{
    const double sigma = parser.get<double>("sigma", sample::Range::greaterThan(0));
    const int repeat = parser.get<int>("repeat", sample::Range::atLeast(1));
    const int channels = parser.get<int>("channels", sample::Range::between(1, 4));
    const cv::Size size(parser.get<int>("width", sample::Range::atLeast(2)),
                        parser.get<int>("height", sample::Range::atLeast(2)));
    if (!cv::ocl::haveOpenCL() || !cv::ocl::useOpenCL())
    {
        std::cout << "no OpenCL device: nothing to compare\n";
        return 0;
    }
    const cv::ocl::Device& dev = cv::ocl::Device::getDefault();
    std::cout << "OpenCL device: " << dev.name() << " (" << dev.vendorName() << ", " << dev.version() << ")\n";
    const cv::Mat src = scene(size, channels);
    cv::UMat usrc = src.getUMat(cv::ACCESS_READ), udst;
    for (bool fast : {false, true})
    {
        cv::Mat cpu;
        auto runCpu = [&] { cv::trilateral::trilateralFilter(src, cpu, sigma, 0.15,
                                                             cv::trilateral::TRILATERAL_TUNING_NOISE_AWARE, fast); };
        auto runOcl = [&] {
            cv::trilateral::trilateralFilter(usrc, udst, sigma, 0.15, cv::trilateral::TRILATERAL_TUNING_NOISE_AWARE, fast);
            cv::ocl::finish();
        };
        runOcl();   // builds the kernels
        std::vector<double> tc, to;
        for (int i = 0; i < repeat; i++)
        {
            tc.push_back(sample::medianTimeMs(runCpu, 1));
            to.push_back(sample::medianTimeMs(runOcl, 1));
        }
        std::sort(tc.begin(), tc.end());
        std::sort(to.begin(), to.end());
        const cv::Mat gpu = udst.getMat(cv::ACCESS_READ);
        cv::Mat diff;
        cv::absdiff(gpu.reshape(1), cpu.reshape(1), diff);
        double maxDiff;
        cv::minMaxLoc(diff, nullptr, &maxDiff);
        std::cout << std::fixed << std::setprecision(2) << (fast ? "fast " : "exact") << " "
                  << cv::typeToString(src.type()) << " " << size.width << "x" << size.height << " sigma " << sigma
                  << ": CPU " << tc[tc.size() / 2] << " ms, OpenCL " << to[to.size() / 2] << " ms, OpenCL / CPU "
                  << to[to.size() / 2] / tc[tc.size() / 2] << std::scientific << std::setprecision(2)
                  << ", max |OpenCL - CPU| " << maxDiff << ", mean " << cv::mean(diff)[0] << "\n";
    }
    return 0;
}

int run(int argc, char** argv)
{
    sample::ArgParser parser(argc, argv, keys, "Benchmarks of the trilateral filter (ratios within one process).",
                             "trilateral_bench accuracy IMAGE [--sigma=8] | scaling | memory [--megapixels=16] "
                             "[--tile=N] [--fast] | sweep | opencl");
    if (parser.helpRequested())
        return 0;
    const std::string mode = parser.oneOf("@mode", {"accuracy", "scaling", "memory", "sweep", "opencl"});
    if (mode != "accuracy" && parser.has("@image"))
        throw sample::UsageError("only accuracy takes an IMAGE");
    if (mode == "accuracy")
        return accuracy(parser);
    if (mode == "scaling")
        return scaling(parser);
    if (mode == "memory")
        return memory(parser);
    if (mode == "sweep")
        return sweep(parser);
    return opencl(parser);
}

} // namespace

int main(int argc, char** argv)
{
    return sample::runMain(argc, argv, run);
}
