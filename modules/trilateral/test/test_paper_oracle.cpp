// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The filter against the independent transcription of the paper in test_paper_oracle.hpp, end to
// end and stage by stage, with the default (noise-aware) tuning and TRILATERAL_TUNING_PAPER, on
// smooth, piecewise-linear and noisy 1-D, 2-D and 3-D signals of every depth and channel count.
//
// Tolerance. The filter computes in single precision (double for CV_64F) and may evaluate exp()
// approximately; an error e in the weights of a normalised weighted average moves it by at most
// about e times the spread of the averaged values. So every comparison is relative to that
// spread at the sample (the oracle reports it): 1e-3 of the spread of the gradients in the window
// for G_theta, 1e-3 of the largest |I_delta| in the window for the output, plus rounding of the
// filter's own precision (and 0.5 for integer outputs). This admits an exp() with relative error
// up to a few 1e-4, and it rejects a weight sum k_delta that is 1% off: that moves the output by 1%
// of the correction, which on these signals is more than 10% of the detail spread at many samples
// (Trilateral_PaperOracle.tolerance_sees_a_wrong_weight_sum checks exactly that).
//
// Region decisions are discontinuous: a G_theta within tolerance may flip a level whose deviation
// equals R to rounding. So the stages are chained: the region stage of the oracle runs on the
// filter's own G_theta (after checking it against the oracle's) and must give the filter's
// regions exactly (up to ties at the filter's float precision); the detail stage of the oracle
// runs with the filter's G_theta and regions. The oracle's own end-to-end output (its own G_theta,
// its own regions) is compared too, at every sample where its regions agree with the filter's;
// those must be all but a few tie samples.

#include "test_precomp.hpp"
#include "test_paper_oracle.hpp"

namespace opencv_test { namespace {

namespace po = paper_oracle;

enum Shape { SMOOTH, PIECEWISE_LINEAR };

//! One test signal: a shape in "units" (values of a few units, slopes of a few 1e-2 per sample),
//! plus white noise of the given deviation, then scaled to the depth's range and converted.
struct SignalCase
{
    const char* name;
    std::vector<int> size; // cv::Mat dims
    int depth;
    int channels;
    Shape shape;
    double noise;
    double sigma;
    double gain = 1; //!< > 1: integer depths saturate
};

//! The shape at coordinates c (cv::Mat order) for channel ch.
double shapeValue(Shape shape, const std::vector<int>& c, const std::vector<int>& size, int ch)
{
    const int D = (int)c.size();
    double v = 0;
    if (shape == SMOOTH)
    {
        // Curved everywhere, so G_theta changes gradually and regions take every size.
        for (int a = 0; a < D; a++)
        {
            if (size[a] == 1)
                continue;
            const double wavelength = 40.0 + 17.0 * a + 9.0 * ch;
            v += 1.5 * std::sin(2 * CV_PI * c[a] / wavelength + 0.7 * a + 0.3 * ch) + 0.01 * c[a];
        }
    }
    else
    {
        // Ramps, ridges and valleys (a triangle wave along each axis, of different periods and
        // slopes), and steps on a tilted plane: regions end at the kinks and at the steps.
        double plane = 0;
        for (int a = 0; a < D; a++)
        {
            if (size[a] == 1)
                continue;
            const int period = std::min(30 + 12 * a + 6 * ch, 10 + size[a] / 2 + 2 * a + ch);
            const int p = c[a] % period;
            const double slope = 0.15 - 0.05 * a; // integers at the 8-bit scale
            v += slope * (p < period / 2 ? p : period - p);
            plane += c[a] * (a % 2 ? 1.0 : 0.6);
        }
        v += 1.5 * ((int)std::floor(plane / 55.0) % 2) - 0.4 * ch;
    }
    return v;
}

Mat makeSignal(const SignalCase& sc, uint64 seed)
{
    const int D = (int)sc.size.size();
    Mat units(D, sc.size.data(), CV_MAKETYPE(CV_64F, sc.channels));
    const po::Grid grid(sc.size);
    RNG rng(seed);
    double* p = units.ptr<double>();
    for (long i = 0; i < (long)units.total(); i++)
    {
        const std::vector<int> c = grid.coords(i);
        for (int ch = 0; ch < sc.channels; ch++)
            p[i * sc.channels + ch] = shapeValue(sc.shape, c, sc.size, ch) + rng.gaussian(sc.noise);
    }
    // Integer depths: a fixed number of levels per unit, centred in the depth's range.
    double scale = 1, offset = 0;
    if (sc.depth == CV_8U || sc.depth == CV_16U)
    {
        double lo, hi;
        cv::minMaxIdx(Mat(1, (int)(units.total() * sc.channels), CV_64F, units.data), &lo, &hi);
        const double full = sc.depth == CV_8U ? 255 : 65535;
        scale = sc.depth == CV_8U ? 20 : 2500;
        offset = std::floor(0.5 * full - scale * 0.5 * (lo + hi)); // integer: no rounding ties
        CV_Assert(scale * (hi - lo) < 0.95 * full);
        scale *= sc.gain;
    }
    Mat out;
    units.convertTo(out, sc.depth, scale, offset);
    return out;
}

std::vector<double> toVector(const Mat& m)
{
    return po::fromMat(m).value;
}

struct Counts
{
    long checked = 0, failed = 0;
    double worst = 0; // largest error / tolerance
    void add(double err, double tol)
    {
        checked++;
        if (!(err <= tol))
            failed++;
        worst = std::max(worst, err / tol);
    }
};

//! Output comparison of one sample: the filter's value against the oracle's, with the tolerance
//! of the header comment.
double outputTolerance(int depth, double detailRange, double value)
{
    double tol = 1e-3 * detailRange;
    if (depth == CV_64F)
        tol += 1e-10 * (std::fabs(value) + detailRange + 1);
    else
        tol += 2e-6 * (std::fabs(value) + detailRange) + 1e-7;
    if (depth == CV_8U || depth == CV_16U)
        tol += 0.5;
    return tol;
}

//! Compares dst with an oracle output, sample by sample; samples where use[i] is 0 are skipped.
Counts compareOutput(const Mat& dst, const std::vector<double>& oracle, const std::vector<double>& range,
                     const std::vector<double>& extra, const std::vector<char>& use)
{
    const std::vector<double> f = toVector(dst);
    const int C = dst.channels();
    Counts k;
    for (size_t i = 0; i < range.size(); i++)
    {
        if (!use.empty() && !use[i])
            continue;
        for (int ch = 0; ch < C; ch++)
        {
            double o = oracle[i * C + ch];
            if (dst.depth() == CV_8U || dst.depth() == CV_16U)   // integer results saturate
                o = std::min(std::max(o, 0.0), dst.depth() == CV_8U ? 255.0 : 65535.0);
            k.add(std::fabs(f[i * C + ch] - o),
                  outputTolerance(dst.depth(), range[i], oracle[i * C + ch]) + (extra.empty() ? 0 : extra[i]));
        }
    }
    return k;
}

//! The filter's regions must be neither all collapsed nor all full: returns the fractions of
//! samples of radius 0, of the largest radius, and in between.
void regionSpread(const std::vector<int>& r, int fullRadius, double& collapsed, double& full, double& between)
{
    long n0 = 0, nFull = 0;
    for (int v : r)
    {
        n0 += v == 0;
        nFull += v == fullRadius;
    }
    collapsed = (double)n0 / r.size();
    full = (double)nFull / r.size();
    between = 1 - collapsed - full;
}

struct Comparison
{
    po::Params params;
    Counts gtheta, regionsOnFilterGtheta, detail, endToEnd;
    long regionMismatch = 0;
    long samples = 0;
    double collapsed = 0, full = 0, between = 0;
};

//! weightSumScale and gradientWeightSumScale scale k_delta and k_theta of the oracle (1: as the
//! paper has them; the tests of the tolerance use 1.01 and 0.99).
Comparison compareWithOracle(const Mat& src, double sigma, double beta, int tuning,
                             const po::Overrides& o = po::Overrides(), double weightSumScale = 1,
                             double gradientWeightSumScale = 1)
{
    Ptr<TrilateralFilter> f = createTrilateralFilter(sigma, beta, tuning);
    f->setSigmaGradient(o.sigmaGradient);
    f->setRegionThreshold(o.regionThreshold);
    f->setSigmaRange(o.sigmaRange);
    f->setMaxRegionLevel(o.maxRegionLevel);
    Mat dst, gtMat, radMat;
    f->filter(src, dst);
    f->getSmoothedGradient(gtMat);
    f->getRegionRadius(radMat);
    const TrilateralParams used = f->getUsedParams();

    Comparison out;
    const po::Signal s = po::fromMat(src);
    const int D = s.dims(), C = s.channels, K = C * D;
    const long n = (long)s.samples();
    out.samples = n;
    const po::Params p = po::deriveParams(s, sigma, beta, tuning == TRILATERAL_TUNING_NOISE_AWARE, o);
    out.params = p;

    // Parameters (§3.3 and the noise floors).
    // Single precision is 1e-7; sums over windows and the noise estimate's float buffer (for every
    // depth) lose a little more.
    const double relTol = src.depth() == CV_64F ? 1e-9 : 1e-4;
    const double relTolNoise = src.depth() == CV_64F ? 1e-6 : 1e-4;
    EXPECT_EQ(used.windowRadius, p.windowRadius);
    EXPECT_EQ(used.maxRegionLevel, p.maxRegionLevel);
    EXPECT_NEAR(used.sigmaSpace, p.sigmaSpace, 1e-12 * p.sigmaSpace);
    EXPECT_NEAR(used.gradientSpread, p.gradientSpread, relTol * p.gradientSpread + 1e-12);
    EXPECT_NEAR(used.noiseSigma, p.noiseSigma, relTolNoise * p.noiseSigma + 1e-12);
    EXPECT_NEAR(used.sigmaGradient, p.sigmaGradient, relTolNoise * p.sigmaGradient + 1e-12);
    EXPECT_NEAR(used.regionThreshold, p.regionThreshold, relTolNoise * p.regionThreshold + 1e-12);
    EXPECT_NEAR(used.sigmaRange, p.sigmaRange, relTolNoise * p.sigmaRange + 1e-12);

    // Eqs. 4-5: G_theta.
    const std::vector<double> grad = po::forwardGradient(s);
    std::vector<double> gradRange;
    const std::vector<double> gtO = po::smoothGradient(s, grad, p, &gradRange, gradientWeightSumScale);
    const std::vector<double> gtF = toVector(gtMat);
    EXPECT_EQ(gtF.size(), gtO.size());
    if (gtF.size() != gtO.size())
        return out;
    double gMax = 0;
    for (double g : grad)
        gMax = std::max(gMax, std::fabs(g));
    const double gPrec = src.depth() == CV_64F ? 1e-10 * (gMax + 1) : 2e-5 * gMax + 1e-7;
    std::vector<double> gtDiff(n, 0.0); // largest |G_theta error| per sample
    for (long i = 0; i < n; i++)
        for (int q = 0; q < K; q++)
        {
            const double e = std::fabs(gtF[i * K + q] - gtO[i * K + q]);
            out.gtheta.add(e, 1e-3 * gradRange[i] + gPrec);
            gtDiff[i] = std::max(gtDiff[i], e);
        }

    // §3.2, Eq. 10: the oracle's region search on the filter's G_theta and R gives the filter's
    // regions, up to ties at the filter's precision.
    std::vector<int> rF;
    if (radMat.type() == CV_32SC1 && radMat.isContinuous() && (long)radMat.total() == n)
        rF.assign(radMat.ptr<int>(), radMat.ptr<int>() + n);
    EXPECT_EQ(rF.size(), (size_t)n);
    if (rF.size() != (size_t)n)
        return out;
    po::Params pF = p;
    pF.regionThreshold = used.regionThreshold;
    {
        double gtMax = 0;
        for (double g : gtF)
            gtMax = std::max(gtMax, std::fabs(g));
        const double tie = (src.depth() == CV_64F ? 1e-12 : 1e-6) * (used.regionThreshold + gtMax);
        const std::vector<std::vector<double>> dev = po::levelDeviations(s, gtF, pF);
        const std::vector<int> lo = po::regions(dev, used.regionThreshold - tie, p.windowRadius);
        const std::vector<int> hi = po::regions(dev, used.regionThreshold + tie, p.windowRadius);
        for (long i = 0; i < n; i++)
            out.regionsOnFilterGtheta.add(rF[i] >= lo[i] && rF[i] <= hi[i] ? 0 : 1, 0.5);
    }
    const std::vector<int> rO = po::regions(po::levelDeviations(s, gtO, p), p.regionThreshold, p.windowRadius);
    std::vector<char> same(n);
    for (long i = 0; i < n; i++)
    {
        same[i] = rO[i] == rF[i];
        out.regionMismatch += !same[i];
    }
    regionSpread(rF, po::levelRadius(p.maxRegionLevel, p.windowRadius), out.collapsed, out.full, out.between);

    // Eqs. 6-9 on the filter's G_theta and regions.
    std::vector<double> range;
    const std::vector<double> detail = po::filterDetail(s, gtF, rF, p, &range, weightSumScale);
    out.detail = compareOutput(dst, detail, range, std::vector<double>(), std::vector<char>());

    // End to end: the oracle alone, where its regions are the filter's. A G_theta error dG moves
    // the plane by at most |dG| |zeta| <= sqrt(C*D) |dG|_max W, and the weights with it.
    std::vector<double> rangeO;
    const std::vector<double> own = po::filterDetail(s, gtO, rO, p, &rangeO, weightSumScale);
    std::vector<double> extra(n);
    for (long i = 0; i < n; i++)
        extra[i] = 3 * std::sqrt((double)K) * gtDiff[i] * p.windowRadius;
    out.endToEnd = compareOutput(dst, own, rangeO, extra, same);
    return out;
}

void expectAgreement(const Comparison& c, bool requireSpread)
{
    EXPECT_EQ(c.gtheta.failed, 0) << "G_theta: worst error/tolerance " << c.gtheta.worst;
    EXPECT_EQ(c.regionsOnFilterGtheta.failed, 0);
    EXPECT_EQ(c.detail.failed, 0) << "detail stage: worst error/tolerance " << c.detail.worst;
    EXPECT_EQ(c.endToEnd.failed, 0) << "end to end: worst error/tolerance " << c.endToEnd.worst;
    // Own regions differ from the filter's only at ties.
    EXPECT_LE(c.regionMismatch, std::max<long>(2, c.samples / 200));
    if (requireSpread)
    {
        EXPECT_LT(c.collapsed, 0.9);
        EXPECT_LT(c.full, 0.95);
        EXPECT_GT(c.between, 0.05);
    }
}

std::string describe(const Comparison& c)
{
    return cv::format("sigma_s_theta %.4g R %.4g sigma_s %.4g noise %.4g; regions: %.0f%% collapsed, %.0f%% full, "
                      "%.0f%% between; worst error/tolerance: G_theta %.3g, detail %.3g, end to end %.3g; "
                      "own regions differ at %ld of %ld samples",
                      c.params.sigmaGradient, c.params.regionThreshold, c.params.sigmaRange, c.params.noiseSigma,
                      100 * c.collapsed, 100 * c.full, 100 * c.between, c.gtheta.worst, c.detail.worst,
                      c.endToEnd.worst, c.regionMismatch, c.samples);
}

// Every depth, 1 to 4 channels, 1-D (row and column), 2-D and 3-D, lines longer than 2048 samples
// (longer than the filter's chunks of lines), smooth, piecewise-linear and noisy. Noise 0.01
// units is where §3.3 still works (the regions stay); 0.03 is where the paper's regions collapse
// and only the default tuning keeps them (and its floors are active).
const std::vector<SignalCase>& signalCases()
{
    static const std::vector<SignalCase> cases = {
        {"1-D row, piecewise-linear noisy", {1, 2600}, CV_32F, 1, PIECEWISE_LINEAR, 0.03, 4.0},
        {"1-D row, smooth", {1, 2500}, CV_64F, 3, SMOOTH, 0.0, 4.0},
        {"1-D column, piecewise-linear", {2200, 1}, CV_8U, 2, PIECEWISE_LINEAR, 0.0, 3.0},
        {"1-D row, piecewise-linear slightly noisy", {1, 2100}, CV_16U, 4, PIECEWISE_LINEAR, 0.01, 4.0},
        {"2-D, smooth slightly noisy", {48, 52}, CV_32F, 3, SMOOTH, 0.01, 3.0},
        {"2-D, piecewise-linear noisy", {48, 64}, CV_8U, 1, PIECEWISE_LINEAR, 0.03, 2.5},   // lines of 2 cache lines
        {"2-D, piecewise-linear", {40, 44}, CV_16U, 2, PIECEWISE_LINEAR, 0.0, 3.0},
        {"2-D, smooth noisy", {56, 48}, CV_64F, 4, SMOOTH, 0.03, 2.0},
        {"2-D, long lines, piecewise-linear slightly noisy", {3, 2100}, CV_32F, 1, PIECEWISE_LINEAR, 0.01, 2.0},
        {"3-D, piecewise-linear noisy", {12, 14, 16}, CV_32F, 1, PIECEWISE_LINEAR, 0.03, 1.5},
        {"3-D, smooth", {10, 12, 14}, CV_64F, 2, SMOOTH, 0.0, 1.5},
        {"3-D, piecewise-linear", {8, 10, 12}, CV_8U, 3, PIECEWISE_LINEAR, 0.0, 1.2},
        {"3-D, smooth noisy", {9, 10, 11}, CV_16U, 1, SMOOTH, 0.03, 1.5},
        {"2-D, piecewise-linear noisy, saturated", {30, 36}, CV_8U, 2, PIECEWISE_LINEAR, 0.02, 2.0, 1.8},
        {"1-D row, piecewise-linear, saturated", {1, 900}, CV_16U, 3, PIECEWISE_LINEAR, 0.0, 3.0, 1.8},
        {"2-D, small sigma", {30, 40}, CV_32F, 2, PIECEWISE_LINEAR, 0.01, 0.8},
        {"2-D, window larger than the signal", {9, 10}, CV_64F, 1, SMOOTH, 0.01, 5.0},
    };
    return cases;
}

TEST(Trilateral_PaperOracle, default_tuning_matches_the_transcription)
{
    uint64 seed = 1;
    for (const SignalCase& sc : signalCases())
    {
        SCOPED_TRACE(cv::format("%s, depth %d, %d channels, sigma %g, noise %g", sc.name, sc.depth, sc.channels,
                                sc.sigma, sc.noise));
        const Mat src = makeSignal(sc, seed++);
        const Comparison c = compareWithOracle(src, sc.sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE);
        std::cout << sc.name << ": " << describe(c) << std::endl;
        SCOPED_TRACE(describe(c));
        expectAgreement(c, sc.size[0] * sc.size[1] > 100);
        if (sc.noise >= 0.02)
        {
            EXPECT_GT(c.params.sigmaGradient, 1.01 * 0.15 * c.params.gradientSpread);   // the floors act
        }
    }
}

TEST(Trilateral_PaperOracle, paper_tuning_matches_the_transcription)
{
    uint64 seed = 1;
    for (const SignalCase& sc : signalCases())
    {
        SCOPED_TRACE(cv::format("%s, depth %d, %d channels, sigma %g, noise %g", sc.name, sc.depth, sc.channels,
                                sc.sigma, sc.noise));
        const Mat src = makeSignal(sc, seed++);
        const Comparison c = compareWithOracle(src, sc.sigma, 0.15, TRILATERAL_TUNING_PAPER);
        std::cout << sc.name << ": " << describe(c) << std::endl;
        SCOPED_TRACE(describe(c));
        // At noise 0.02 and more the paper's regions collapse (the pitfall the default tuning
        // exists for).
        expectAgreement(c, sc.noise < 0.02 && sc.size[0] * sc.size[1] > 100);
    }
}

TEST(Trilateral_PaperOracle, overrides_match_the_transcription)
{
    const SignalCase sc = {"2-D, piecewise-linear noisy", {40, 48}, CV_64F, 2, PIECEWISE_LINEAR, 0.02, 2.5};
    const Mat src = makeSignal(sc, 77);
    po::Overrides o;
    o.sigmaGradient = 0.05; // R and sigma_s follow it, with the floors
    for (int tuning : {TRILATERAL_TUNING_NOISE_AWARE, TRILATERAL_TUNING_PAPER})
    {
        SCOPED_TRACE(tuning);
        expectAgreement(compareWithOracle(src, sc.sigma, 0.15, tuning, o), false);
    }
    po::Overrides all;
    all.sigmaGradient = 0.04;
    all.regionThreshold = 0.02;
    all.sigmaRange = 0.1;
    all.maxRegionLevel = 2;
    expectAgreement(compareWithOracle(src, sc.sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE, all), false);
}

// The stages of cv::trilateral::stages one by one against the same transcription, for every depth
// and channel count (shapes and signals rotate): each stage runs on the previous stage's output
// of the module, as the filter runs them.
TEST(Trilateral_PaperOracle, stages_match_the_transcription)
{
    const std::vector<std::vector<int>> shapes = {{1, 300}, {20, 33}, {6, 7, 9}};
    int i = 0;
    for (int depth : {CV_8U, CV_16U, CV_32F, CV_64F})
        for (int cn = 1; cn <= 4; cn++, i++)
        {
            const SignalCase sc = {"stages", shapes[i % 3], depth, cn, i % 2 ? SMOOTH : PIECEWISE_LINEAR,
                                   i % 4 < 2 ? 0.03 : 0.0, i % 3 == 2 ? 1.5 : 2.5};
            SCOPED_TRACE(cv::format("depth %d, %d channels, %d-D", depth, cn, (int)sc.size.size()));
            const Mat src = makeSignal(sc, 100 + i);
            const po::Signal s = po::fromMat(src);
            const int D = s.dims(), K = cn * D;
            const bool isDouble = depth == CV_64F;
            double range = 0;
            for (double v : s.value)
                range = std::max(range, std::fabs(v));

            Mat grad;
            stages::forwardGradient(src, grad);
            const std::vector<double> g = po::forwardGradient(s), gF = toVector(grad);
            ASSERT_EQ(gF.size(), g.size());
            double e = 0;
            for (size_t j = 0; j < g.size(); j++)
                e = std::max(e, std::fabs(gF[j] - g[j]));
            EXPECT_LE(e, (isDouble ? 1e-12 : 1e-6) * range);

            const double spread = po::gradientSpread(s, g, sc.sigma);
            EXPECT_NEAR(stages::gradientSpread(grad, cn, sc.sigma), spread, 1e-5 * spread + 1e-12);
            const double noise = po::estimateNoise(s);
            EXPECT_NEAR(stages::estimateNoise(src), noise, 1e-5 * noise + 1e-12);
            for (int tuning : {TRILATERAL_TUNING_PAPER, TRILATERAL_TUNING_NOISE_AWARE})
            {
                const TrilateralParams P = stages::deriveParams(src, sc.sigma, 0.15, tuning);
                const po::Params p = po::deriveParams(s, sc.sigma, 0.15, tuning == TRILATERAL_TUNING_NOISE_AWARE);
                EXPECT_EQ(P.windowRadius, p.windowRadius);
                EXPECT_EQ(P.maxRegionLevel, p.maxRegionLevel);
                EXPECT_NEAR(P.sigmaGradient, p.sigmaGradient, 1e-5 * p.sigmaGradient + 1e-12);
                EXPECT_NEAR(P.regionThreshold, p.regionThreshold, 1e-5 * p.regionThreshold + 1e-12);
                EXPECT_NEAR(P.sigmaRange, p.sigmaRange, 1e-5 * p.sigmaRange + 1e-12);
            }
            const po::Params p = po::deriveParams(s, sc.sigma, 0.15, true);

            Mat G;
            stages::smoothGradient(grad, G, cn, p.sigmaSpace, p.sigmaGradient, p.windowRadius);
            std::vector<double> gRange;
            const std::vector<double> gt = po::smoothGradient(s, gF, p, &gRange), gtF = toVector(G);
            ASSERT_EQ(gtF.size(), gt.size());
            double gMax = 0;
            for (double v : gF)
                gMax = std::max(gMax, std::fabs(v));
            Counts kG;
            for (size_t j = 0; j < gt.size(); j++)
                kG.add(std::fabs(gtF[j] - gt[j]), 1e-3 * gRange[j / K] + (isDouble ? 1e-10 : 2e-5) * gMax + 1e-12);
            EXPECT_EQ(kG.failed, 0) << "worst error/tolerance " << kG.worst;

            Mat radius;
            stages::findRegions(G, p.regionThreshold, p.windowRadius, p.maxRegionLevel, radius);
            ASSERT_EQ((long)radius.total(), (long)s.samples());
            const std::vector<int> rF(radius.ptr<int>(), radius.ptr<int>() + radius.total());
            const std::vector<std::vector<double>> dev = po::levelDeviations(s, gtF, p);
            const double tie = (isDouble ? 1e-12 : 1e-6) * (p.regionThreshold + gMax);
            const std::vector<int> lo = po::regions(dev, p.regionThreshold - tie, p.windowRadius);
            const std::vector<int> hi = po::regions(dev, p.regionThreshold + tie, p.windowRadius);
            int outside = 0;
            for (size_t j = 0; j < rF.size(); j++)
                outside += rF[j] < lo[j] || rF[j] > hi[j];
            EXPECT_EQ(outside, 0);

            Mat srcW, out;
            src.convertTo(srcW, G.depth());
            stages::filterDetail(srcW, G, radius, out, p.sigmaSpace, p.sigmaRange, p.windowRadius);
            std::vector<double> dRange;
            const std::vector<double> d = po::filterDetail(s, gtF, rF, p, &dRange);
            const Counts kD = compareOutput(out, d, dRange, std::vector<double>(), std::vector<char>());
            EXPECT_EQ(kD.failed, 0) << "worst error/tolerance " << kD.worst;
        }
}

// Absurd but valid values (trilateral_filter.hpp, "Limits"): a sigmaSpace far beyond the signal
// (window and Eq. 11 ball clipped to the signal's diagonal: the same result), and overrides so
// large that their squares overflow or so small that they underflow.
TEST(Trilateral_PaperOracle, absurd_values_match_the_transcription)
{
    const SignalCase sc = {"2-D, piecewise-linear noisy", {24, 28}, CV_64F, 2, PIECEWISE_LINEAR, 0.02, 2.0};
    const Mat src = makeSignal(sc, 31), small = src(Rect(0, 0, 18, 16)).clone();
    for (double sigma : {1e9, 1e300})
        for (int tuning : {TRILATERAL_TUNING_NOISE_AWARE, TRILATERAL_TUNING_PAPER})
        {
            SCOPED_TRACE(cv::format("sigmaSpace %g, tuning %d", sigma, tuning));
            const Comparison c = compareWithOracle(small, sigma, 0.15, tuning);
            EXPECT_EQ(c.params.windowRadius, 23);   // ceil(sqrt(15^2 + 17^2))
            expectAgreement(c, false);
        }
    for (double v : {1e9, 1e300, 1e-9, 1e-300})
        for (int which = 0; which < 3; which++)
        {
            SCOPED_TRACE(cv::format("override %d = %g", which, v));
            po::Overrides o;
            (which == 0 ? o.sigmaGradient : which == 1 ? o.regionThreshold : o.sigmaRange) = v;
            expectAgreement(compareWithOracle(src, sc.sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE, o), false);
        }
    po::Overrides top;
    top.maxRegionLevel = INT_MAX;
    const Comparison c = compareWithOracle(src, sc.sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE, top);
    EXPECT_EQ(c.params.maxRegionLevel, 3);   // half-width 7 reaches the window radius 6
    expectAgreement(c, true);
}

// The tolerance is not so loose that it would pass a filter whose normalisation k_delta (Eq. 9)
// or k_theta (Eq. 5) is 1% off: the oracle with either scaled by 1.01 or 0.99 must be rejected
// at many samples.
TEST(Trilateral_PaperOracle, tolerance_sees_a_wrong_weight_sum)
{
    for (int depth : {CV_32F, CV_64F})
    {
        const SignalCase sc = {"2-D, smooth noisy", {40, 40}, depth, 1, SMOOTH, 0.03, 2.5};
        const Mat src = makeSignal(sc, 5);
        for (double scale : {1.01, 0.99})
        {
            SCOPED_TRACE(cv::format("depth %d, k_delta x %g", depth, scale));
            const Comparison c = compareWithOracle(src, sc.sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE,
                                                   po::Overrides(), scale);
            EXPECT_EQ(c.gtheta.failed, 0);
            EXPECT_GT(c.detail.failed, c.detail.checked / 10);
            EXPECT_GT(c.endToEnd.failed, c.endToEnd.checked / 10);
            SCOPED_TRACE("k_theta instead");
            const Comparison g = compareWithOracle(src, sc.sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE,
                                                   po::Overrides(), 1, scale);
            EXPECT_GT(g.gtheta.failed, g.gtheta.checked / 10);
        }
    }
}

}} // namespace
