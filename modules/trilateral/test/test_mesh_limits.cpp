// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Absurd but valid parameters of the mesh filter and of the tone mapper cost no more than the
// input can hold, or are refused (mesh_filter.hpp and tonemap.hpp, "Limits"). Each test would
// hang, or give non-finite output, without its limit; none times anything: they check the result
// the limit promises.

#include "test_precomp.hpp"
#include "test_mesh_common.hpp"

#include <climits>
#include <functional>

namespace opencv_test { namespace {

using namespace mesh_test;

bool identical(const Mat& a, const Mat& b)
{
    return a.type() == b.type() && a.size == b.size && cv::norm(a, b, NORM_INF) == 0;
}

bool allFinite(const Mat& m)
{
    return !m.empty() && cv::checkRange(m);
}

//! A noisy cube: sharp features, noise, a few hundred vertices.
Mesh noisyCube()
{
    return addNoiseAlongNormals(makeCube(6), 0.2, 5);
}

Mat meshFiltered(const Mesh& m, int solver, const std::function<void(TrilateralMeshFilter&)>& set)
{
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, solver);
    set(*f);
    Mat dst;
    f->filter(m.V, m.F, dst);
    return dst;
}

TEST(TrilateralMesh_Limits, huge_sigma_space_gives_flat_domain_weights)
{
    // sigmaSpace 1e9 on a mesh of size 2: every domain weight is 1 to within an ulp or two of the
    // exponential, as with 1e300 (exactly 1), so the outputs agree to rounding (the closed form's
    // bit for bit; the conjugate gradients of the fit carry such differences on a little).
    const Mesh m = noisyCube();
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        const Mat a = meshFiltered(m, s, [](TrilateralMeshFilter& f) { f.setSigmaSpace(1e9); });
        const Mat b = meshFiltered(m, s, [](TrilateralMeshFilter& f) { f.setSigmaSpace(1e300); });
        ASSERT_TRUE(allFinite(a));
        ASSERT_TRUE(allFinite(b));
        EXPECT_LE(cv::norm(a, b, NORM_INF), 1e-9);
        if (s == TRILATERAL_MESH_SOLVER_CLOSED_FORM)
        {
            EXPECT_TRUE(identical(a, b));
        }
        // The windows hold the whole mesh, so the output is not the input.
        EXPECT_GT(cv::norm(a, m.V, NORM_INF), 1e-3);
    }
}

TEST(TrilateralMesh_Limits, too_much_work_is_refused)
{
    // 72900 vertices, sigmaSpace 1e12: every window holds the whole grid, 5.3e9 vertex visits per
    // stage. Refused before any search, with the argument named.
    const Mesh big = makeGrid(270);
    Mat dst;
    try
    {
        trilateralMeshFilter(big.V, big.F, dst, 1e12);
        ADD_FAILURE() << "no exception";
    }
    catch (const cv::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("sigmaSpace"), std::string::npos) << e.what();
    }
    EXPECT_THROW(stages::deriveMeshParams(big.V, big.F, 1e300), cv::Exception);
    Mat N;
    stages::meshVertexNormals(big.V, big.F, N);
    EXPECT_THROW(stages::smoothMeshNormals(big.V, big.F, N, dst, 1.0, 0.3, 1e12), cv::Exception);
    TrilateralMeshParams p;
    p.sigmaSpace = 1.0;
    p.windowRadius = 1e12;
    EXPECT_THROW(stages::trilateralMeshFaceNormals(big.V, big.F, dst, p), cv::Exception);
    // A window of a few edges on the same mesh is not refused.
    EXPECT_NO_THROW(stages::smoothMeshNormals(big.V, big.F, N, dst, 1.0, 0.3, 2.0));
    // Nor the largest window on a mesh that can hold it.
    const Mesh small = makeGrid(12);
    trilateralMeshFilter(small.V, small.F, dst, 1e12);
    EXPECT_TRUE(allFinite(dst));
}

TEST(TrilateralMesh_Limits, tiny_sigma_space)
{
    // Every neighbour's domain weight is 0 (its exponent underflows), as with 1e-300: the closed
    // form moves no vertex; the least-squares fit only evens the vertices out (its membrane term).
    const Mesh m = noisyCube();
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        const Mat a = meshFiltered(m, s, [](TrilateralMeshFilter& f) { f.setSigmaSpace(1e-9); });
        const Mat b = meshFiltered(m, s, [](TrilateralMeshFilter& f) { f.setSigmaSpace(1e-300); });
        ASSERT_TRUE(allFinite(a));
        EXPECT_TRUE(identical(a, b));
        if (s == TRILATERAL_MESH_SOLVER_CLOSED_FORM)
        {
            EXPECT_EQ(cv::norm(a, m.V, NORM_INF), 0.0);
        }
    }
}

TEST(TrilateralMesh_Limits, iterations_have_a_ceiling)
{
    for (int n : {101, 1000000000, INT_MAX})
    {
        EXPECT_THROW(createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_AUTO, n), cv::Exception) << n;
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter();
        try
        {
            f->setIterations(n);
            ADD_FAILURE() << "no exception for " << n;
        }
        catch (const cv::Exception& e)
        {
            EXPECT_NE(std::string(e.what()).find("iterations"), std::string::npos) << e.what();
        }
        EXPECT_EQ(f->getIterations(), -1);
    }
    // The ceiling itself is accepted and runs (the least-squares passes stop when converged).
    const Mesh m = addNoiseAlongNormals(makeCube(3), 0.2, 9);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_LEAST_SQUARES, 100);
    Mat dst;
    f->filter(m.V, m.F, dst);
    EXPECT_TRUE(allFinite(dst));
    EXPECT_LE(f->getStatistics().passes, 100);
}

TEST(TrilateralMesh_Limits, huge_and_tiny_ranges_and_beta)
{
    // Ranges whose squares overflow act as infinite ones, squares that underflow as 0: 1e9 and
    // 1e300 give the same output, 1e-9 and 1e-300 too, and every output is finite.
    const Mesh m = noisyCube();
    typedef void (TrilateralMeshFilter::*Setter)(double);
    const Setter setters[] = {&TrilateralMeshFilter::setSigmaNormal, &TrilateralMeshFilter::setRegionThreshold,
                              &TrilateralMeshFilter::setSigmaNormalRange, &TrilateralMeshFilter::setSigmaDistance};
    for (int s : solvers())
        for (size_t k = 0; k < sizeof(setters) / sizeof(setters[0]); k++)
        {
            SCOPED_TRACE(solverName(s) + " setter " + std::to_string(k));
            Mat out[4];
            const double values[] = {1e9, 1e300, 1e-9, 1e-300};
            for (int i = 0; i < 4; i++)
            {
                out[i] = meshFiltered(m, s, [&](TrilateralMeshFilter& f) { (f.*setters[k])(values[i]); });
                ASSERT_TRUE(allFinite(out[i])) << values[i];
            }
            EXPECT_TRUE(identical(out[0], out[1]));
            EXPECT_TRUE(identical(out[2], out[3]));
        }
    // beta of the paper's rules: tiny values act as tiny ranges.
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Mat out[2];
        const double betas[] = {1e-9, 1e-300};
        for (int i = 0; i < 2; i++)
        {
            out[i] = meshFiltered(m, s, [&](TrilateralMeshFilter& f) {
                f.setTuning(TRILATERAL_TUNING_PAPER);
                f.setBeta(betas[i]);
            });
            ASSERT_TRUE(allFinite(out[i]));
        }
        EXPECT_TRUE(identical(out[0], out[1]));
    }
}

TEST(TrilateralMesh_Limits, huge_and_tiny_fit_weights)
{
    // The least-squares fit: a huge anchor weight holds every vertex at its input, a tiny one lets
    // the edge terms alone decide; both finite.
    const Mesh m = noisyCube();
    typedef void (TrilateralMeshFilter::*Setter)(double);
    const Setter setters[] = {&TrilateralMeshFilter::setFitNormalWeight, &TrilateralMeshFilter::setFitTangentWeight,
                              &TrilateralMeshFilter::setFitMembraneWeight};
    const Mat free = meshFiltered(m, TRILATERAL_MESH_SOLVER_LEAST_SQUARES, [](TrilateralMeshFilter&) {});
    for (size_t k = 0; k < sizeof(setters) / sizeof(setters[0]); k++)
        for (double w : {1e9, 1e300, 1e-9, 1e-300})
        {
            SCOPED_TRACE("setter " + std::to_string(k) + " weight " + std::to_string(w));
            const Mat out = meshFiltered(m, TRILATERAL_MESH_SOLVER_LEAST_SQUARES,
                                         [&](TrilateralMeshFilter& f) { (f.*setters[k])(w); });
            ASSERT_TRUE(allFinite(out));
        }
    // Both anchor weights huge: the vertices stay where they are.
    for (double w : {1e9, 1e300})
    {
        const Mat out = meshFiltered(m, TRILATERAL_MESH_SOLVER_LEAST_SQUARES, [&](TrilateralMeshFilter& f) {
            f.setFitNormalWeight(w);
            f.setFitTangentWeight(w);
        });
        ASSERT_TRUE(allFinite(out)) << w;
        EXPECT_LE(cv::norm(out, m.V, NORM_INF), 1e-3 * cv::norm(free, m.V, NORM_INF)) << w;
    }
}

TEST(TrilateralMesh_Limits, tiny_fit_weights_on_a_flat_patch_stay_bounded)
{
    // On a flat patch every face normal is alike, so the edge terms do not hold a vertex along the
    // surface: only the anchor weights do. Below their floor (0 included, which the stage takes)
    // the fit would be singular; with it the vertices stay near the patch.
    const Mesh m = addNoiseAlongZ(makeGrid(8), 0.2, 3);
    const double extent = cv::norm(m.V, NORM_INF);
    for (double w : {1e-9, 1e-300})
    {
        const Mat out = meshFiltered(m, TRILATERAL_MESH_SOLVER_LEAST_SQUARES, [&](TrilateralMeshFilter& f) {
            f.setFitNormalWeight(w);
            f.setFitTangentWeight(w);
            f.setIterations(100);
        });
        ASSERT_TRUE(allFinite(out)) << w;
        EXPECT_LE(cv::norm(out, NORM_INF), 2 * extent) << w;
    }
    Mat flat(m.F.rows, 3, CV_64F, Scalar(0.0));
    flat.col(2).setTo(1.0);
    for (double w : {0.0, 1e-300})
    {
        TrilateralMeshParams p;
        p.fitNormalWeight = p.fitTangentWeight = w;
        p.meanEdgeLength = 1.0;
        Mat out;
        stages::fitMeshToFaceNormals(m.V, m.F, flat, m.V, out, p);
        ASSERT_TRUE(allFinite(out)) << w;
        EXPECT_LE(cv::norm(out, NORM_INF), 2 * extent) << w;
    }
}

// ---- The tone mapper ----------------------------------------------------------------------------

//! A small HDR scene: a bright window in a dim room, with a gradient, 3 decades.
Mat hdrScene(Size size)
{
    Mat img(size, CV_32FC3);
    for (int y = 0; y < size.height; y++)
        for (int x = 0; x < size.width; x++)
        {
            const bool window = x > size.width / 2 && y < size.height / 2;
            const float v = (window ? 500.f : 0.5f) * (1.f + (float)x / size.width);
            img.at<Vec3f>(y, x) = Vec3f(v, 0.8f * v, 0.6f * v);
        }
    return img;
}

TEST(Trilateral_Tonemap_Limits, huge_sigma_space_and_reduction_factor)
{
    const Mat hdr = hdrScene(Size(48, 40));
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    Mat ldr;
    // Automatic reduction: the factor grows with sigmaSpace up to the image's size.
    for (float sigma : {1e9f, 3e38f})
    {
        t->setSigmaSpace(sigma);
        t->process(hdr, ldr);
        EXPECT_EQ(t->getUsedReductionFactor(), 48) << sigma;
        EXPECT_TRUE(allFinite(ldr));
    }
    // A factor beyond the image's size acts as its size.
    t->setSigmaSpace(0);
    for (int factor : {48, 1000000000, INT_MAX})
    {
        t->setReductionFactor(factor);
        t->process(hdr, ldr);
        EXPECT_EQ(t->getUsedReductionFactor(), 48) << factor;
    }
    // Full resolution: the trilateral filter clips its window to the image.
    t->setReductionFactor(1);
    t->setSigmaSpace(1e9f);
    t->process(hdr, ldr);
    EXPECT_EQ(t->getUsedReductionFactor(), 1);
    EXPECT_TRUE(allFinite(ldr));
}

TEST(Trilateral_Tonemap_Limits, bilateral_base_window_is_clipped_to_the_image)
{
    const Mat hdr = hdrScene(Size(48, 40));
    Ptr<TonemapTrilateral> t = createTonemapTrilateral();
    t->setBaseFilter(TONEMAP_BASE_BILATERAL);
    Mat flat, huge;
    // Radius 1.5 * 1e6 clipped to the diagonal (62): the same window and, at this scale,
    // domain weights of 1 in single precision for both.
    t->setSigmaSpace(1e6f);
    t->process(hdr, flat);
    for (float sigma : {1e9f, 3e38f})
    {
        t->setSigmaSpace(sigma);
        t->process(hdr, huge);
        EXPECT_TRUE(allFinite(huge));
        EXPECT_TRUE(identical(huge, flat)) << sigma;
    }
}

TEST(Trilateral_Tonemap_Limits, too_much_work_is_refused)
{
    // 600 x 600 at full resolution, sigmaSpace 1e9: a window of the whole image at each pixel,
    // about 5e11 tap evaluations per stage of the trilateral base, 1e12 for the bilateral one.
    const Mat hdr = hdrScene(Size(600, 600));
    Mat ldr;
    for (int base : {TONEMAP_BASE_TRILATERAL, TONEMAP_BASE_BILATERAL})
    {
        Ptr<TonemapTrilateral> t = createTonemapTrilateral();
        t->setBaseFilter(base);
        t->setReductionFactor(1);
        t->setSigmaSpace(1e9f);
        try
        {
            t->process(hdr, ldr);
            ADD_FAILURE() << "no exception, base " << base;
        }
        catch (const cv::Exception& e)
        {
            EXPECT_NE(std::string(e.what()).find("sigmaSpace"), std::string::npos) << e.what();
        }
    }
}

}} // namespace
