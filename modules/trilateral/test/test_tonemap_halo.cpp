// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// TonemapTrilateral on synthetic illumination: halos beside ramps, ridges, valleys and steps
// against the same pipeline's bilateral base, how well the base recovers the illumination, and
// the agreement of the reduced-resolution base with the full-resolution filter.

#include "test_precomp.hpp"

#include <cstdio>

namespace opencv_test { namespace {

/** A synthetic scene: log10 illumination that depends on x only (a piecewise-linear profile
through `knots`, in pixels), times a striped reflectance of +-0.1 decades along y (period 8 pixels
at a width of 1024, scaled with the width), as in the issue that asked for these tests. */
struct Scene
{
    std::string name;
    std::vector<Point2d> knots;   //!< (x in pixels, log10 illumination)
    Mat illumination, reflectance;
    bool step;                    //!< every change of the profile is a step
};

double profile(const std::vector<Point2d>& k, double x)
{
    if (x <= k.front().x)
        return k.front().y;
    for (size_t i = 1; i < k.size(); i++)
        if (x <= k[i].x)
            return k[i - 1].y + (x - k[i - 1].x) / (k[i].x - k[i - 1].x) * (k[i].y - k[i - 1].y);
    return k.back().y;
}

Scene makeScene(const std::string& name, Size size, const std::vector<Point2d>& knots, bool step = false)
{
    Scene s;
    s.name = name;
    s.knots = knots;
    s.step = step;
    s.illumination.create(size, CV_32FC1);
    for (int x = 0; x < size.width; x++)
        s.illumination.col(x).setTo(profile(knots, x));
    s.reflectance.create(size, CV_32FC1);
    const int half = std::max(2, cvRound(4.0 * size.width / 1024));
    for (int y = 0; y < size.height; y++)
        s.reflectance.row(y).setTo((y / half) % 2 ? -0.1 : 0.1);
    return s;
}

/** The scenes at one size: widths are given in pixels of a 1024-pixel image and scaled with it,
like the default sigmaSpace (2% of the larger side). */
std::vector<Scene> makeScenes(Size size)
{
    const double u = size.width / 1024.0, c = size.width / 2;
    std::vector<Scene> s;
    auto ramp = [&](const char* name, double width, double lo, double hi) {
        const double w = std::max(1.0, std::round(width * u));
        s.push_back(makeScene(name, size, { { c - w / 2, lo }, { c + w / 2, hi } }));
    };
    ramp("ramp 1 px, 3 dec", 1, -1.5, 1.5);
    ramp("ramp 6 px, 3 dec", 6, -1.5, 1.5);
    ramp("ramp 24 px, 3 dec", 24, -1.5, 1.5);
    ramp("ramp 96 px, 3 dec", 96, -1.5, 1.5);
    ramp("ramp 384 px, 3 dec", 384, -1.5, 1.5);
    ramp("ramp 24 px, 5 dec", 24, -2.5, 2.5);
    ramp("ramp 96 px, 2 dec", 96, -1.0, 1.0);
    // A lamp-shade profile (rise, flat top, fall), its valley, and a ramp beside a step.
    const double t = 150 * u;
    for (double w : { 6.0, 24.0, 96.0 })
    {
        const double ww = std::round(w * u);
        s.push_back(makeScene(format("ridge %d px", (int)w), size,
                              { { c - t - ww, -1.5 }, { c - t, 1.5 }, { c + t, 1.5 }, { c + t + ww, -1.5 } }));
    }
    const double w24 = std::round(24 * u);
    s.push_back(makeScene("valley 24 px", size,
                          { { c - t - w24, 1.5 }, { c - t, -1.5 }, { c + t, -1.5 }, { c + t + w24, 1.5 } }));
    s.push_back(makeScene("ramp 24 px + step", size,
                          { { c - 120 * u, -1.5 }, { c - 120 * u + w24, 0.0 }, { c + 60 * u, 0.0 }, { c + 60 * u + 1, 1.5 } }));
    s.push_back(makeScene("step 3 dec", size, { { c, -1.5 }, { c + 1, 1.5 } }, true));
    s.push_back(makeScene("step 5 dec", size, { { c, -2.5 }, { c + 1, 2.5 } }, true));
    return s;
}

Mat linearBgr(const Scene& s)
{
    Mat lin, bgr;
    exp((s.illumination + s.reflectance) * std::log(10.0), lin);
    merge(std::vector<Mat>{ lin, lin, lin }, bgr);
    return bgr;
}

//! The base layer of `hdr` (log10 units of the input) with the given settings.
Mat baseLayer(const Mat& hdr, int baseFilter, int reduction = 0)
{
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    t->setBaseFilter(baseFilter);
    t->setReductionFactor(reduction);
    Mat ldr, base;
    t->process(hdr, ldr);
    t->getBaseLayer(base);
    return base;
}

/** Column means over the middle half of the rows: the scenes stand for images of any height, and
the rows near the top and bottom borders, where the cells are cut short, are left to other tests. */
std::vector<double> columnMeans(const Mat& m)
{
    Mat r;
    reduce(m.rowRange(m.rows / 4, m.rows - m.rows / 4), r, 0, REDUCE_AVG, CV_64F);
    return std::vector<double>(r.ptr<double>(), r.ptr<double>() + r.cols);
}

/** Halo: the largest deviation of the column means of the displayed log luminance from the level
of its flat part (the median of the part's column means), within 200 pixels (scaled with the
width) of the part's ends, divided by the contrast between the lowest and highest flat parts.
The displayed log luminance is the documented compression of TonemapTrilateral,
k (B - B_hi) + (l - B), less the reflectance (whose column means are the same everywhere), for the
target contrast `contrast`; exposure and gamma shift and scale it alike for both bases. */
double halo(const Scene& s, const Mat& base, double contrast)
{
    std::vector<float> b(base.begin<float>(), base.end<float>());
    const size_t lo = (size_t)std::llround(0.01 * (b.size() - 1)), hi = (size_t)std::llround(0.99 * (b.size() - 1));
    std::nth_element(b.begin(), b.begin() + (ptrdiff_t)lo, b.end());
    const double bLo = b[lo];
    std::nth_element(b.begin(), b.begin() + (ptrdiff_t)hi, b.end());
    const double bHi = b[hi];
    const double k = std::min(1.0, contrast / (std::log(10.0) * (bHi - bLo)));
    // l - B - reflectance = illumination - B (up to the constant the median takes off).
    const Mat shown = k * (base - bHi) + (s.illumination - base);
    const std::vector<double> cm = columnMeans(shown);
    const int W = base.cols, reach = cvRound(200.0 * W / 1024);

    // The flat parts of the profile: before the first knot, after the last, and between knots of equal level.
    std::vector<Point2d> k2 = s.knots;
    k2.insert(k2.begin(), Point2d(-1e9, s.knots.front().y));
    k2.push_back(Point2d(1e9, s.knots.back().y));
    struct Part
    {
        int x0, x1;
        double level;
    };
    std::vector<Part> parts;
    for (size_t i = 1; i < k2.size(); i++)
        if (k2[i].y == k2[i - 1].y)
        {
            const int x0 = std::max(0, (int)std::ceil(k2[i - 1].x)), x1 = std::min(W - 1, (int)std::floor(k2[i].x)) + 1;
            if (x1 <= x0)
                continue;
            std::vector<double> v(cm.begin() + x0, cm.begin() + x1);
            std::nth_element(v.begin(), v.begin() + (ptrdiff_t)(v.size() / 2), v.end());
            parts.push_back({ x0, x1, v[v.size() / 2] });
        }
    double mn = 1e9, mx = -1e9, worst = 0;
    for (const Part& p : parts)
    {
        mn = std::min(mn, p.level);
        mx = std::max(mx, p.level);
        for (int x = p.x0; x < p.x1; x++)
            if ((p.x0 > 0 && x - p.x0 < reach) || (p.x1 < W && p.x1 - 1 - x < reach))
                worst = std::max(worst, std::abs(cm[x] - p.level));
    }
    return worst / (mx - mn);
}

//! RMS error of the base against the illumination over the same rows, in decades, up to a constant.
double rmsError(const Scene& s, const Mat& base)
{
    const cv::Range rows(base.rows / 4, base.rows - base.rows / 4);
    Mat err = base.rowRange(rows) - s.illumination.rowRange(rows);
    err -= Scalar::all(mean(err)[0]);
    return cv::norm(err, NORM_L2) / std::sqrt((double)err.total());
}

// Tolerances of the agreement of the reduced and the full-resolution base (column means, decades).
// The largest difference, 0.061, is at the last pixel of the 5-decade ramp 12 px wide (at 512).
const double kAgreementRms = 0.01, kAgreementColumn = 0.09;
const double kContrasts[] = { 1.6094379, 4.0, 4.6051702 };   // ln 5, the default, ln 100
// The corner's halo bound against the bilateral base's: the bar of 0.25, met by every corner (0.06
// to 0.14; the 24-px corner at 512 px was at 0.52 before the quadrant boxes of the upsampling).
const double kCornerBound = 0.25;

// The bar asked for: halo <= max(0.25 x bilateral, 0.005) on every ramp, ridge and valley. Where the
// halo is above the 0.005 floor the largest ratio is 0.20 (the 384-px ramp at 1024 px; 0.64 to 0.79
// before the base was continued across bends); the README has the table this test prints.
const double kHaloBound = 0.25;

TEST(Trilateral_Tonemap_Halo, ramps_ridges_and_steps_against_the_bilateral_base)
{
    std::printf("halo = largest column-mean deviation beside the edge / plateau-to-plateau contrast; "
                "RMS = base vs log10 illumination (decades)\n");
    std::printf("%-11s %-19s | %-22s | %-22s | %-22s | %-15s\n", "size", "scene", "halo ln5: tri bil ratio",
                "halo 4: tri bil ratio", "halo ln100: tri bil r.", "RMS: tri bil");
    for (Size size : { Size(1024, 64), Size(512, 32) })
        for (const Scene& s : makeScenes(size))
        {
            const Mat hdr = linearBgr(s);
            const Mat tri = baseLayer(hdr, TONEMAP_BASE_TRILATERAL), bil = baseLayer(hdr, TONEMAP_BASE_BILATERAL);
            std::string row = format("%4dx%-6d %-19s |", size.width, size.height, s.name.c_str());
            for (double contrast : kContrasts)
            {
                const double ht = halo(s, tri, contrast), hb = halo(s, bil, contrast);
                row += format(" %.4f %.4f %6.2f |", ht, hb, ht / std::max(hb, 1e-12));
                if (s.step)
                    EXPECT_LE(ht, std::max(hb, 0.005)) << s.name << " " << size << " contrast " << contrast;
                else
                    EXPECT_LE(ht, std::max(kHaloBound * hb, 0.005)) << s.name << " " << size << " contrast " << contrast;
            }
            const double rt = rmsError(s, tri), rb = rmsError(s, bil);
            row += format(" %.4f %.4f", rt, rb);
            std::printf("%s\n", row.c_str());
            // Steps are the bilateral base's best case: within 20% of it.
            EXPECT_LT(rt, (s.step ? 1.2 : 1.0) * rb) << s.name << " " << size;
        }
}

/** A corner in 2-D: log10 illumination -1.5 outside and +1.5 inside the quadrant right of and below
the centre, rising over a ramp of `width` pixels along both of its edges (the smaller of the two
ramps, so that the corner itself is a bend along the diagonal), times a checkerboard of +-0.1 decades
in squares of 4 pixels (scaled with the width), whose mean over 2 x 2 squares is 0. */
void makeCorner(Size size, double width, Mat& illumination, Mat& reflectance)
{
    const double u = size.width / 1024.0, cx = size.width / 2, cy = size.height / 2, w = std::max(1.0, std::round(width * u));
    const int sq = std::max(2, cvRound(4 * u));
    illumination.create(size, CV_32FC1);
    reflectance.create(size, CV_32FC1);
    auto ramp = [&](double t) { return std::min(1.0, std::max(0.0, t / w + 0.5)); };
    for (int y = 0; y < size.height; y++)
        for (int x = 0; x < size.width; x++)
        {
            illumination.at<float>(y, x) = (float)(-1.5 + 3.0 * std::min(ramp(x - cx), ramp(y - cy)));
            reflectance.at<float>(y, x) = ((x / sq + y / sq) % 2) ? -0.1f : 0.1f;
        }
}

/** Halo of a 2-D scene: the displayed log luminance (as in halo()) less the reflectance, averaged
over boxes of 2 x 2 checker squares; its largest deviation from the level of the flat region
(illumination at its lowest or highest) that the box lies in, within 200 px (scaled) of the ramps,
over the contrast between the two levels. Boxes that reach into the ramps are left out. */
double halo2D(const Mat& illumination, const Mat& base, double contrast, int box)
{
    std::vector<float> b(base.begin<float>(), base.end<float>());
    const size_t lo = (size_t)std::llround(0.01 * (b.size() - 1)), hi = (size_t)std::llround(0.99 * (b.size() - 1));
    std::nth_element(b.begin(), b.begin() + (ptrdiff_t)lo, b.end());
    const double bLo = b[lo];
    std::nth_element(b.begin(), b.begin() + (ptrdiff_t)hi, b.end());
    const double bHi = b[hi];
    const double k = std::min(1.0, contrast / (std::log(10.0) * (bHi - bLo)));
    Mat shown = k * (base - bHi) + (illumination - base), mean;
    blur(shown, mean, Size(box, box), Point(-1, -1), BORDER_REFLECT);
    double iLo, iHi;
    minMaxLoc(illumination, &iLo, &iHi);
    Mat flatLo = illumination == iLo, flatHi = illumination == iHi, ramps = ~(flatLo | flatHi), nearRamp, reach;
    dilate(ramps, nearRamp, getStructuringElement(MORPH_RECT, Size(box + 1, box + 1)));
    const int r = cvRound(200.0 * base.cols / 1024);
    dilate(ramps, reach, getStructuringElement(MORPH_RECT, Size(2 * r + 1, 2 * r + 1)));
    double level[2], worst = 0;
    for (int side = 0; side < 2; side++)
    {
        const Mat region = (side == 0 ? flatLo : flatHi) & ~nearRamp;
        std::vector<float> v;
        for (int y = 0; y < mean.rows; y++)
            for (int x = 0; x < mean.cols; x++)
                if (region.at<uchar>(y, x))
                    v.push_back(mean.at<float>(y, x));
        std::nth_element(v.begin(), v.begin() + (ptrdiff_t)(v.size() / 2), v.end());
        level[side] = v[v.size() / 2];
        for (int y = 0; y < mean.rows; y++)
            for (int x = 0; x < mean.cols; x++)
                if (region.at<uchar>(y, x) && reach.at<uchar>(y, x))
                    worst = std::max(worst, (double)std::abs(mean.at<float>(y, x) - level[side]));
    }
    return worst / std::abs(level[1] - level[0]);
}

TEST(Trilateral_Tonemap_Halo, corner_against_the_bilateral_base)
{
    std::printf("corner (2-D): halo at ln 5, 4, ln 100 (tri bil ratio); RMS tri bil\n");
    for (int side : { 512, 256 })
        for (double width : { 24.0, 96.0 })
        {
            const Size size(side, side);
            Mat illumination, reflectance, lin, hdr;
            makeCorner(size, width, illumination, reflectance);
            exp((illumination + reflectance) * std::log(10.0), lin);
            merge(std::vector<Mat>{ lin, lin, lin }, hdr);
            const Mat tri = baseLayer(hdr, TONEMAP_BASE_TRILATERAL), bil = baseLayer(hdr, TONEMAP_BASE_BILATERAL);
            const int box = 2 * std::max(2, cvRound(4.0 * side / 1024));
            std::string row = format("%4dx%-4d corner %2d px |", side, side, (int)width);
            for (double contrast : kContrasts)
            {
                const double ht = halo2D(illumination, tri, contrast, box), hb = halo2D(illumination, bil, contrast, box);
                row += format(" %.4f %.4f %5.2f |", ht, hb, ht / std::max(hb, 1e-12));
                EXPECT_LE(ht, std::max(kCornerBound * hb, 0.005)) << side << " " << width << " contrast " << contrast;
            }
            Mat et = tri - illumination, eb = bil - illumination;
            et -= Scalar::all(cv::mean(et)[0]);
            eb -= Scalar::all(cv::mean(eb)[0]);
            const double rt = cv::norm(et) / side, rb = cv::norm(eb) / side;
            row += format(" %.4f %.4f", rt, rb);
            std::printf("%s\n", row.c_str());
            EXPECT_LT(rt, rb) << side << " " << width;
        }
}

// The speed-up must not change what the filter does: on the same scenes the base from the reduced
// image and its tilted planes agrees with the trilateral filter run at full resolution (the same
// sigma and rules, reduction factor 1) in the illumination it recovers. The comparison is of the
// column means (the profile of the illumination): at full resolution the stripes, whose edges are
// steeper than the region threshold, stay in the base, which the reduction's tent filters out.
TEST(Trilateral_Tonemap_Halo, reduced_base_agrees_with_the_full_resolution_filter)
{
    const Size size(512, 32);   // sigma 10.24 px: the full-resolution window is 63 px wide
    std::printf("reduced (factor 3) vs full-resolution base, column means, decades: RMS and largest difference\n");
    for (const Scene& s : makeScenes(size))
    {
        const Mat hdr = linearBgr(s);
        const Mat reduced = baseLayer(hdr, TONEMAP_BASE_TRILATERAL), full = baseLayer(hdr, TONEMAP_BASE_TRILATERAL, 1);
        const std::vector<double> a = columnMeans(reduced), b = columnMeans(full);
        double meanDiff = 0;
        for (size_t x = 0; x < a.size(); x++)
            meanDiff += (a[x] - b[x]) / a.size();
        double sq = 0, worst = 0;
        for (size_t x = 0; x < a.size(); x++)
        {
            const double d = a[x] - b[x] - meanDiff;
            sq += d * d / a.size();
            worst = std::max(worst, std::abs(d));
        }
        std::printf("  %-19s %.4f %.4f\n", s.name.c_str(), std::sqrt(sq), worst);
        EXPECT_LT(std::sqrt(sq), kAgreementRms) << s.name;
        EXPECT_LT(worst, kAgreementColumn) << s.name;
    }
}

}} // namespace opencv_test::namespace
