// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The kernels compiled for each instruction set give the same results: the test binary runs
// itself once per instruction set the CPU has, in a child process whose OPENCV_CPU_DISABLE turns
// off the better ones (so CV_CPU_DISPATCH picks that set), on the same inputs, and compares.

#include "test_precomp.hpp"

#include <cstdio>
#include <fstream>

namespace opencv_test { namespace {

const char* const kOutputVariable = "TRILATERAL_KERNEL_PATH_OUTPUT";

// ---- the inputs, the same in every process ---------------------------------------------------

Mat smoothInput(const std::vector<int>& sizes, int type, uint64 seed)
{
    // Waves along every axis plus a little noise, so that the regions span most of the window.
    Mat m((int)sizes.size(), sizes.data(), CV_MAKETYPE(CV_64F, CV_MAT_CN(type)));
    RNG rng(seed);
    const int D = (int)sizes.size(), C = m.channels();
    double* v = m.ptr<double>();
    for (size_t i = 0; i < m.total(); i++)
    {
        size_t rest = i;
        double wave[4] = {0, 0, 0, 0};
        for (int d = D - 1; d >= 0; d--)
        {
            const double x = (double)(rest % sizes[d]);
            rest /= sizes[d];
            for (int c = 0; c < C; c++)
                wave[c] += std::sin(0.17 * (d + 1) * x + c) + (x > sizes[d] / 2 ? 0.5 : 0.0);
        }
        for (int c = 0; c < C; c++)
            v[i * C + c] = wave[c] / D + rng.uniform(-0.05, 0.05);
    }
    Mat out;
    const int depth = CV_MAT_DEPTH(type);
    if (depth == CV_8U)
        m.convertTo(out, type, 60, 128);
    else if (depth == CV_16U)
        m.convertTo(out, type, 15000, 32768);
    else
        m.convertTo(out, type);
    return out;
}

//! Every 37th sample of a float signal becomes NaN.
Mat withHoles(Mat m)
{
    CV_Assert(m.depth() == CV_32F || m.depth() == CV_64F);
    const size_t n = m.total() * m.channels();
    for (size_t i = 5; i < n; i += 37)
    {
        if (m.depth() == CV_32F)
            m.ptr<float>()[i] = std::numeric_limits<float>::quiet_NaN();
        else
            m.ptr<double>()[i] = std::numeric_limits<double>::quiet_NaN();
    }
    return m;
}

struct PathCase
{
    std::string name;
    std::vector<int> sizes;
    int type;
    double sigma;
    bool holes;
};

std::vector<PathCase> pathCases()
{
    std::vector<PathCase> out;
    const int depths[] = {CV_8U, CV_16U, CV_32F, CV_64F};
    // 2-D with every depth and channel count; 1-D and 2-D lines longer than a chunk (1024
    // samples); 3-D; NaNs.
    for (int d : depths)
        for (int cn = 1; cn <= 4; cn++)
            out.push_back({"2d", {23, 45}, CV_MAKETYPE(d, cn), 2.0, false});
    out.push_back({"1d_long", {1, 2600}, CV_32FC1, 3.0, false});
    out.push_back({"1d_long", {1, 2600}, CV_64FC3, 3.0, false});
    out.push_back({"2d_long", {4, 2200}, CV_32FC2, 1.5, false});
    out.push_back({"3d", {5, 6, 40}, CV_32FC1, 1.5, false});
    out.push_back({"3d", {5, 6, 40}, CV_64FC2, 1.5, false});
    out.push_back({"2d_nan", {30, 50}, CV_32FC1, 2.0, true});
    out.push_back({"2d_nan", {30, 50}, CV_32FC3, 2.0, true});
    out.push_back({"2d_nan", {30, 50}, CV_64FC1, 2.0, true});
    return out;
}

std::string caseKey(const PathCase& c, int i)
{
    return cv::format("c%02d_%s_%s", i, c.name.c_str(), typeToString(c.type).c_str());
}

/** The inputs of the stages for a case: the signal at the working depth with missing samples set
to 0, the map of the finite ones (empty without NaNs) and the gradient, all computed by code that is
not dispatched, so they are the same in every process. */
struct StageInputs
{
    Mat src, valid, grad;
};

StageInputs stageInputs(const Mat& signal)
{
    StageInputs in;
    signal.convertTo(in.src, CV_MAKETYPE(signal.depth() == CV_64F ? CV_64F : CV_32F, signal.channels()));
    if (!checkRange(in.src, true))
    {
        std::vector<Mat> planes;
        split(in.src, planes);
        in.valid = Mat(in.src.dims, in.src.size.p, CV_8U, Scalar(255));
        for (const Mat& p : planes)
            in.valid &= (p == p);
        in.src.setTo(0, in.valid == 0);
    }
    stages::forwardGradient(in.src, in.grad);
    return in;
}

Mat caseSignal(const PathCase& c, int i)
{
    const Mat src = smoothInput(c.sizes, c.type, 77 + i);
    return c.holes ? withHoles(src) : src;
}

/** The results of this process's kernels on every case: the whole filter and its regions, the
fast mode's filter, and the two stages on their own: the gradient smoothing of the signal's gradient, and the detail filter
with that gradient as the tilted plane and the regions it gives. */
std::vector<std::pair<std::string, Mat> > pathResults()
{
    std::vector<std::pair<std::string, Mat> > out;
    const std::vector<PathCase> cases = pathCases();
    for (size_t i = 0; i < cases.size(); i++)
    {
        const PathCase& c = cases[i];
        const Mat src = caseSignal(c, (int)i);
        const std::string key = caseKey(c, (int)i);

        Ptr<TrilateralFilter> f = createTrilateralFilter(c.sigma);
        Mat dst, regions;
        f->filter(src, dst);
        f->getRegionRadius(regions);
        out.push_back({key + "_filter", dst});
        out.push_back({key + "_regions", regions});
        // The fast mode: its gradient smoothing over cells (accumulateCellsRow), and the detail
        // kernel on its window.
        f->setFast(true);
        Mat fastDst, fastRegions;
        f->filter(src, fastDst);
        f->getRegionRadius(fastRegions);
        f->setFast(false);
        out.push_back({key + "_fast", fastDst});
        out.push_back({key + "_fastRegions", fastRegions});

        const StageInputs in = stageInputs(src);
        const TrilateralParams P = f->getUsedParams();
        Mat gtheta, radius, detail;
        stages::smoothGradient(in.grad, gtheta, in.src.channels(), c.sigma, P.sigmaGradient, P.windowRadius, in.valid);
        out.push_back({key + "_smoothGradient", gtheta});
        stages::findRegions(in.grad, P.regionThreshold, P.windowRadius, P.maxRegionLevel, radius, in.valid);
        stages::filterDetail(in.src, in.grad, radius, detail, c.sigma, P.sigmaRange, P.windowRadius, in.valid);
        out.push_back({key + "_filterDetail", detail});
    }
    return out;
}

// Runs in the child processes only (DISABLED_: not part of a normal run).
TEST(Trilateral_KernelPaths, DISABLED_write)
{
    const char* path = std::getenv(kOutputVariable);
    if (!path)
        GTEST_SKIP() << kOutputVariable << " is not set";
    FileStorage fs(path, FileStorage::WRITE);
    ASSERT_TRUE(fs.isOpened());
    fs << "path" << stages::kernelPathInUse();
    for (const auto& r : pathResults())
        fs << r.first << r.second;
}

// ---- the comparison ---------------------------------------------------------------------------

//! OPENCV_CPU_DISABLE's name of an instruction set of CV_CPU_DISPATCH, and whether the CPU has it.
bool cpuFeature(const std::string& path, std::string& name)
{
    if (path == "SSE2") { name = "SSE2"; return checkHardwareSupport(CV_CPU_SSE2); }
    if (path == "AVX2") { name = "AVX2"; return checkHardwareSupport(CV_CPU_AVX2); }
    if (path == "AVX512_SKX") { name = "AVX512-SKX"; return checkHardwareSupport(CV_CPU_AVX512_SKX); }
    name = path;
    return false;
}

//! A continuous Mat of any shape as one row of single values.
Mat flat(const Mat& m)
{
    CV_Assert(m.isContinuous());
    return Mat(1, (int)(m.total() * m.channels()), m.depth(), m.data);
}

std::vector<std::string> splitList(const std::string& s)
{
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ','))
    {
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        if (!item.empty())
            out.push_back(item);
    }
    return out;
}

TEST(Trilateral_KernelPaths, agree)
{
    const std::string self = selfExecutable();
    if (self.empty())
        GTEST_SKIP() << "runs the test binary again, which it finds through /proc/self/exe (Linux only)";
    const char* exe = self.c_str();
    const std::vector<std::string> compiled = splitList(stages::kernelPathsCompiled());
    ASSERT_FALSE(compiled.empty());
    ASSERT_EQ(compiled.back(), "BASELINE");
    // Which sets the user's own OPENCV_CPU_DISABLE leaves on.
    const char* userDisable = std::getenv("OPENCV_CPU_DISABLE");

    std::vector<std::string> ran;
    std::vector<FileStorage> results;
    std::string above;   // the OPENCV_CPU_DISABLE names of the sets better than the current one
    for (const std::string& path : compiled)
    {
        std::string feature;
        const bool has = path == "BASELINE" || cpuFeature(path, feature);
        if (!has)
        {
            std::cout << "[ SKIPPED  ] kernels for " << path << ": this CPU " << (userDisable ? "(with OPENCV_CPU_DISABLE) " : "")
                      << "does not have it" << std::endl;
            above += (above.empty() ? "" : ",") + feature;
            continue;
        }
        const std::string out = cv::tempfile(".yml");
        std::string disable = above;
        if (userDisable && *userDisable)
            disable += (disable.empty() ? "" : ",") + std::string(userDisable);
        const std::string cmd = cv::format("OPENCV_CPU_DISABLE='%s' %s='%s' '%s' --gtest_filter=Trilateral_KernelPaths.DISABLED_write "
                                           "--gtest_also_run_disabled_tests > /dev/null 2>&1",
                                           disable.c_str(), kOutputVariable, out.c_str(), exe);
        ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
        FileStorage fs(out, FileStorage::READ);
        ASSERT_TRUE(fs.isOpened()) << cmd;
        EXPECT_EQ((std::string)fs["path"], path) << "OPENCV_CPU_DISABLE=" << disable << " did not select " << path;
        ran.push_back(path);
        results.push_back(fs);
        std::remove(out.c_str());
        if (path != "BASELINE")
            above += (above.empty() ? "" : ",") + feature;
    }
    std::cout << "kernels compared for:";
    for (const std::string& p : ran)
        std::cout << " " << p;
    std::cout << std::endl;
    ASSERT_FALSE(results.empty());

    // Every path against the first one that ran. The paths differ in rounding only: AVX2 and
    // AVX-512 fuse multiply-adds, SSE2 rounds the product first, and the vector width changes the
    // order in which the 2-D gradient smoothing adds a sample's partner sums. A weight 2^y then
    // differs by about |y| ulp, |y| <= 125 (the clamp of the exponent), so a weighted mean moves by
    // a few 1e-6 of the spread of its inputs at most: the bound is 2^-13 of that spread in float,
    // 2^-42 in double; integer results may round one level apart. A region test whose two sides
    // are within rounding of each other may go either way: at most 0.1% of the region maps may
    // differ, and the results are compared where the regions agree.
    const std::vector<PathCase> cases = pathCases();
    const FileStorage& ref = results[0];
    for (size_t p = 1; p < results.size(); p++)
    {
        SCOPED_TRACE(ran[p] + " against " + ran[0]);
        double worst = 0;        // largest difference / bound
        int regionMismatches = 0;
        size_t regionSamples = 0;
        for (size_t i = 0; i < cases.size(); i++)
        {
            const PathCase& c = cases[i];
            const std::string key = caseKey(c, (int)i);
            SCOPED_TRACE(key);
            const Mat signal = caseSignal(c, (int)i);
            const StageInputs in = stageInputs(signal);
            const double eps = signal.depth() == CV_64F ? std::ldexp(1.0, -42) : std::ldexp(1.0, -13);
            auto read = [&](const FileStorage& fs, const std::string& name) {
                Mat m;
                fs[key + "_" + name] >> m;
                return m;
            };

            Mat sameRegion[2];
            const char* regionNames[2] = {"regions", "fastRegions"};
            for (int r = 0; r < 2; r++)
            {
                const Mat ra = read(ref, regionNames[r]), rb = read(results[p], regionNames[r]);
                ASSERT_EQ(ra.total(), rb.total());
                sameRegion[r] = ra == rb;
                regionMismatches += (int)(ra.total() - (size_t)countNonZero(flat(sameRegion[r])));
                regionSamples += ra.total();
            }

            // The whole filters are compared where their regions agree (region: 0 exact, 1 fast).
            struct Output { const char* name; Mat spreadOf; bool integer; int region; };
            const bool integer = CV_MAT_DEPTH(c.type) == CV_8U || CV_MAT_DEPTH(c.type) == CV_16U;
            const Output outputs[] = {
                {"filter", in.src, integer, 0},
                {"fast", in.src, integer, 1},
                {"smoothGradient", in.grad, false, -1},
                {"filterDetail", in.src, false, -1}};
            for (const Output& o : outputs)
            {
                const Mat a = read(ref, o.name), b = read(results[p], o.name);
                ASSERT_EQ(a.type(), b.type()) << o.name;
                ASSERT_EQ(a.total(), b.total()) << o.name;
                double lo, hi;
                cv::minMaxIdx(flat(o.spreadOf), &lo, &hi);
                const double bound = o.integer ? 1.0 : eps * (hi - lo);
                Mat a64, b64;
                a.convertTo(a64, CV_64F);
                b.convertTo(b64, CV_64F);
                const int cn = a.channels();
                const double* x = a64.ptr<double>();
                const double* y = b64.ptr<double>();
                const uchar* same = o.region >= 0 ? sameRegion[o.region].ptr<uchar>() : nullptr;
                int bad = 0;
                double maxDiff = 0;
                for (size_t j = 0; j < a.total(); j++)
                    for (int k = 0; k < cn; k++)
                    {
                        const double u = x[j * cn + k], v = y[j * cn + k];
                        if (cvIsNaN(u) || cvIsNaN(v))
                        {
                            bad += cvIsNaN(u) != cvIsNaN(v);
                            continue;
                        }
                        if (same && !same[j])
                            continue;
                        maxDiff = std::max(maxDiff, std::abs(u - v));
                    }
                EXPECT_EQ(bad, 0) << o.name << ": NaN in one result only";
                EXPECT_LE(maxDiff, bound) << o.name;
                worst = std::max(worst, bound > 0 ? maxDiff / bound : (maxDiff > 0 ? 1e30 : 0.0));
            }
        }
        EXPECT_LE(regionMismatches, (int)(regionSamples / 1000)) << "samples whose region differs";
        std::cout << ran[p] << " against " << ran[0] << ": largest difference " << worst
                  << " of the bound, regions differ at " << regionMismatches << " of " << regionSamples
                  << " samples" << std::endl;
    }
}

}} // namespace
