// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The mesh filter's defaults follow the noise of the mesh: the noise estimate, the parameters
// derived from it, light noise smoothed lightly (never worse than the input), clean meshes back
// nearly unchanged, parts at different scales filtered each at its own, and progress reports.

#include "test_precomp.hpp"
#include "test_mesh_common.hpp"

namespace opencv_test { namespace {

using namespace mesh_test;

/** The output's mean normal error against the input's: no worse, for every kind of noise. The
bound is the input, not an earlier output of the filter. */
void expectNoWorse(double output, double input)
{
    EXPECT_LE(output, input);
}

//! A fine torus: about 0.1 of its tube radius per edge, 4000 faces.
Mesh fineTorus() { return makeTorus(50, 40); }

//! Mean move of the vertices from @p a to @p b, in mean edge lengths of @p a.
double meanMoveInEdges(const Mesh& a, const Mat& b)
{
    double s = 0;
    for (int i = 0; i < a.V.rows; i++)
        s += cv::norm(rowOf(a.V, i) - rowOf(b, i));
    return s / (a.V.rows * meanEdge(a));
}

TEST(TrilateralMeshNoise, estimate_follows_the_noise_and_not_the_curvature)
{
    const Mesh torus = fineTorus();
    // A clean torus: its curvature is no noise.
    EXPECT_LT(stages::estimateMeshNoise(torus.V, torus.F), 0.01);
    for (double level : {0.05, 0.1, 0.3})
    {
        SCOPED_TRACE(level);
        const Mesh noisy = addNoise(torus, NOISE_ALONG_NORMALS, level, 3);
        const double est = stages::estimateMeshNoise(noisy.V, noisy.F);
        EXPECT_NEAR(est, level, 0.2 * level);
        // In units of the edge length: the same for a scaled, rotated and shifted copy.
        const Mesh moved = transformed(noisy, rotation(Vec3d(1, 2, 3), 0.4) * 250.0, Vec3d(1e3, 0, -7));
        EXPECT_NEAR(stages::estimateMeshNoise(moved.V, moved.F), est, 1e-9 * est);
    }
    // Noise in random directions: its component along the normals (1 / sqrt(3) of it).
    const Mesh random = addNoise(torus, NOISE_RANDOM_DIRECTIONS, 0.3, 4);
    EXPECT_NEAR(stages::estimateMeshNoise(random.V, random.F), 0.3 / std::sqrt(3.0), 0.04);
    // A noisy plane, for a mesh whose only feature is its border.
    const Mesh plane = addNoiseAlongZ(makeGrid(40), 0.2, 5);
    EXPECT_NEAR(stages::estimateMeshNoise(plane.V, plane.F), 0.2, 0.04);
    // Nothing to estimate from: no interior vertex.
    const Mesh tri = makeGrid(2);
    EXPECT_EQ(stages::estimateMeshNoise(tri.V, tri.F), 0.0);
}

// The derivation: light noise, light smoothing (narrow ranges, vertices held firmly); heavy
// noise, wide ranges and loose anchors; the user's values win.
TEST(TrilateralMeshNoise, parameters_follow_the_noise)
{
    const Mesh torus = fineTorus();
    const Mesh light = addNoise(torus, NOISE_ALONG_NORMALS, 0.05, 6), heavy = addNoise(torus, NOISE_ALONG_NORMALS, 0.4, 6);
    const TrilateralMeshParams pl = stages::deriveMeshParams(light.V, light.F);
    const TrilateralMeshParams ph = stages::deriveMeshParams(heavy.V, heavy.F);
    EXPECT_EQ(pl.solver, (int)TRILATERAL_MESH_SOLVER_LEAST_SQUARES);
    EXPECT_NEAR(pl.distanceNoise / pl.meanEdgeLength, stages::estimateMeshNoise(light.V, light.F), 1e-12);
    EXPECT_NEAR(ph.distanceNoise / ph.meanEdgeLength, stages::estimateMeshNoise(heavy.V, heavy.F), 1e-12);
    // Ranges in proportion to the estimate across scales (a clean tessellation reads 0 there, so
    // nothing is subtracted), anchors in inverse proportion to its variance.
    auto removed = [](const TrilateralMeshParams& p) { return p.distanceNoise / p.meanEdgeLength; };
    ASSERT_GT(removed(pl), 0.02);
    const double ratio = removed(ph) / removed(pl);
    ASSERT_GT(ratio, 5.0);
    EXPECT_NEAR(ph.sigmaNormal / pl.sigmaNormal, ratio, 1e-9 * ratio);
    EXPECT_NEAR(ph.regionThreshold / pl.regionThreshold, ratio, 1e-9 * ratio);
    EXPECT_NEAR(pl.fitNormalWeight / ph.fitNormalWeight, ratio * ratio, 1e-9 * ratio * ratio);
    // The user's sigma and overrides replace the derived values; the rest is still derived.
    TrilateralMeshParams o;
    o.fitNormalWeight = 0.5;
    const TrilateralMeshParams q = stages::deriveMeshParams(light.V, light.F, 0.2, 0.15, TRILATERAL_TUNING_NOISE_AWARE,
                                                            TRILATERAL_MESH_SOLVER_AUTO, o);
    EXPECT_EQ(q.sigmaSpace, 0.2);
    EXPECT_EQ(q.fitNormalWeight, 0.5);
    EXPECT_EQ(q.sigmaNormal, pl.sigmaNormal);
    // A noise-free mesh: the estimate is 0, the parameters finite, and no pass runs.
    const TrilateralMeshParams pc = stages::deriveMeshParams(torus.V, torus.F);
    EXPECT_LT(pc.distanceNoise, 0.01 * pc.meanEdgeLength);
    EXPECT_TRUE(std::isfinite(pc.fitNormalWeight) && pc.fitNormalWeight > pl.fitNormalWeight);
    EXPECT_GT(pc.sigmaNormal, 0.0);
    EXPECT_EQ(pc.iterations, 0);
    // The passes follow the graded gate: on a smooth surface (little shape at the coarse scale)
    // light noise already gets several, heavy noise the most there are (6).
    EXPECT_GE(pl.iterations, 2);
    EXPECT_LE(pl.iterations, ph.iterations);
    EXPECT_EQ(ph.iterations, 6);
    // Noise below what the fine estimate reads on a clean CAD tessellation (0.04 edge lengths)
    // still gets smoothed by the default; the closed form, which follows its fine estimate less
    // that much, leaves it alone.
    const Mesh faint = addNoise(torus, NOISE_ALONG_NORMALS, 0.025, 6);
    const TrilateralMeshParams pf = stages::deriveMeshParams(faint.V, faint.F);
    const double nuf = removed(pf);
    EXPECT_GT(nuf, 0.015);
    EXPECT_LT(nuf, 0.035);
    EXPECT_GE(pf.iterations, 1);
    EXPECT_NEAR(pf.sigmaNormal, 2 * 1.5 * nuf, 1e-12);
    const TrilateralMeshParams pfc = stages::deriveMeshParams(faint.V, faint.F, 0, 0.15, TRILATERAL_TUNING_NOISE_AWARE,
                                                              TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    EXPECT_EQ(pfc.iterations, 0);
}

/** The default pipeline on a clean mesh and on its noisy versions (each kind, levels 0.05 and 0.1,
seeds from `seed`): the clean mesh comes back within 1 degree and 0.05 mean edges of itself, and no
output is worse than its input. */
void expectNeverWorse(const Mesh& clean, int seed)
{
    Mesh out{Mat(), clean.F};
    trilateralMeshFilter(clean.V, clean.F, out.V);
    EXPECT_LT(meanNormalError(out, clean), 1.0);
    EXPECT_LT(meanMoveInEdges(clean, out.V), 0.05);
    for (NoiseKind kind : {NOISE_ALONG_NORMALS, NOISE_RANDOM_DIRECTIONS, NOISE_IMPULSIVE})
    for (double level : {0.05, 0.1})
    {
        SCOPED_TRACE(cv::format("noise kind %d, level %g", (int)kind, level));
        const Mesh noisy = addNoise(clean, kind, level, seed + kind);
        trilateralMeshFilter(noisy.V, noisy.F, out.V);
        expectNoWorse(meanNormalError(out, clean), meanNormalError(noisy, clean));
    }
}

// Light noise gets light smoothing with the default pipeline: the result is no worse than the
// input, and filtering the clean mesh changes it by a fraction of a degree. (The paper's closed
// form, with no anchor to the input, blunts the cube's edges even without noise; see
// trilateralMeshFilter.)
TEST(TrilateralMeshNoise, never_worse_than_the_input_on_procedural_meshes)
{
    const std::vector<std::pair<const char*, Mesh> > meshes{
        {"torus", fineTorus()}, {"cube", makeCube(12)}, {"ridge", makeRidge(12, 60)}};
    for (const auto& c : meshes)
    {
        SCOPED_TRACE(c.first);
        expectNeverWorse(c.second, 17);
    }
}

// The same on clean meshes of the evaluation, when they are there: those of the half its
// constants were chosen on (scripts/eval_mesh.py), the decimated knight included, whose 1000
// faces leave its shape as rough from edge to edge as noise (see doc/mesh_denoising.md).
TEST(TrilateralMeshNoise, never_worse_than_the_input_on_the_evaluation_meshes)
{
    const std::string dir = sharedDataDir();
    if (dir.empty())
        GTEST_SKIP() << "evaluation data not found (TRILATERAL_SHARED_DIR)";
    const char* files[] = {"clean/libigl_fandisk.off", "pairs/gd_Fandisk0.3/Original.obj", "pairs/gd_Block0.4/Original.obj",
                           "clean/libigl_decimated-knight.off"};
    int tested = 0;
    for (const char* file : files)
    {
        SCOPED_TRACE(file);
        const Mesh clean = readMeshFile(dir + "/data/mesh/" + file);
        if (clean.V.empty())
            continue;
        tested++;
        expectNeverWorse(clean, 29);
    }
    if (tested == 0)
        GTEST_SKIP() << "no clean mesh in " << dir << "/data/mesh";
}

// A coarse mesh whose features lie at the scale of its edges (the decimated knight of the
// evaluation, 1000 faces, of the half the constants were chosen on) reads as rough at the finest
// scale as noise of 0.16 edge lengths, but much rougher at the coarse scale, which independent
// noise does not: the estimate reads it as clean, so no pass runs, and still follows real noise.
TEST(TrilateralMeshNoise, a_coarse_mesh_is_not_taken_for_noise)
{
    const std::string dir = sharedDataDir();
    if (dir.empty())
        GTEST_SKIP() << "evaluation data not found (TRILATERAL_SHARED_DIR)";
    const Mesh clean = readMeshFile(dir + "/data/mesh/clean/libigl_decimated-knight.off");
    if (clean.V.empty())
        GTEST_SKIP() << "no decimated knight in " << dir << "/data/mesh/clean";
    EXPECT_LT(stages::estimateMeshNoise(clean.V, clean.F), 0.04);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter();
    Mesh out{Mat(), clean.F};
    f->filter(clean.V, clean.F, out.V);
    EXPECT_EQ(f->getStatistics().passes, 0);
    // Its sharp tips lie in the tangent planes of their neighbours: no impulse.
    EXPECT_EQ(f->getStatistics().impulseVertices, 0);
    EXPECT_LT(meanMoveInEdges(clean, out.V), 0.05);
    // Noise of 0.1 edge lengths is far below what its shape reads at the coarse scale: the passes
    // would take shape away with it, and none runs.
    const Mesh noisy = addNoise(clean, NOISE_ALONG_NORMALS, 0.1, 47);
    f->filter(noisy.V, noisy.F, out.V);
    EXPECT_EQ(f->getStatistics().passes, 0);
    // Heavier noise gets passes, but fewer than a mesh whose shape is smooth at the coarse scale:
    // each pass takes about as much shape as the one before while the noise left to it falls
    // (with four passes at 0.2 edge lengths the output was worse than its input).
    for (double level : {0.2, 0.3})
    {
        SCOPED_TRACE(level);
        const Mesh heavier = addNoise(clean, NOISE_ALONG_NORMALS, level, 53);
        f->filter(heavier.V, heavier.F, out.V);
        EXPECT_GE(f->getStatistics().passes, 1);
        EXPECT_LE(f->getStatistics().passes, 2);
        expectNoWorse(meanNormalError(out, clean), meanNormalError(heavier, clean));
    }
    // Light noise reads light (below the tessellation's own level: no pass either); heavier noise
    // is recovered within a quarter.
    const Mesh light = addNoise(clean, NOISE_ALONG_NORMALS, 0.05, 41);
    EXPECT_LT(stages::estimateMeshNoise(light.V, light.F), 0.05);
    for (double level : {0.2, 0.5})
    {
        SCOPED_TRACE(level);
        const Mesh heavy = addNoise(clean, NOISE_ALONG_NORMALS, level, 43);
        EXPECT_NEAR(stages::estimateMeshNoise(heavy.V, heavy.F), level, 0.25 * level);
    }
}

// Impulses (a few vertices displaced alone along their normal) are taken back onto the surface of
// their neighbours; the vertices of a clean mesh, creases and corners included, stay.
TEST(TrilateralMeshNoise, impulses_are_removed_and_creases_kept)
{
    const Mesh torus = fineTorus();
    const double edge = meanEdge(torus);
    const std::vector<Vec3d> vn = areaNormals(torus);
    Mesh spiked{torus.V.clone(), torus.F};
    RNG rng(5);
    std::vector<int> spikes;
    for (int i = 0; i < torus.V.rows; i += 37)
    {
        const double h = (rng.uniform(0, 2) ? 1 : -1) * rng.uniform(0.2, 1.0) * edge;
        for (int k = 0; k < 3; k++)
            spiked.V.at<double>(i, k) += h * vn[i][k];
        spikes.push_back(i);
    }
    Mat out;
    EXPECT_EQ(stages::removeMeshImpulses(spiked.V, spiked.F, out), (int)spikes.size());
    for (int i : spikes)
        EXPECT_LT(cv::norm(rowOf(out, i) - rowOf(torus.V, i)), 0.1 * edge) << "vertex " << i;
    double far = 0;
    for (int i = 0; i < torus.V.rows; i++)
        far = std::max(far, cv::norm(rowOf(out, i) - rowOf(torus.V, i)));
    EXPECT_LT(far, 0.1 * edge);
    // The filter starts from that: its output is closer to the torus than the spiked input.
    Mesh filtered{Mat(), torus.F};
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter();
    f->filter(spiked.V, spiked.F, filtered.V);
    EXPECT_EQ(f->getStatistics().impulseVertices, (int)spikes.size());
    EXPECT_LT(meanNormalError(filtered, torus), 0.25 * meanNormalError(spiked, torus));

    for (const Mesh& clean : {makeCube(12), makeRidge(12, 60), torus})
    {
        Mat same;
        EXPECT_EQ(stages::removeMeshImpulses(clean.V, clean.F, same), 0);
        EXPECT_EQ(cv::norm(same, clean.V, NORM_INF), 0.0);
    }
    EXPECT_EQ(stages::removeMeshImpulses(Mat(), Mat(), out), 0);
    EXPECT_TRUE(out.empty());
}

// Each part of a mesh is filtered at the scale of its own edges: two copies of a noisy torus, one
// a thousand times the other, give together what each gives alone, with regions of the same size.
TEST(TrilateralMeshNoise, parts_at_different_scales_are_filtered_each_at_its_own)
{
    const Mesh small = addNoise(makeTorus(30, 20), NOISE_ALONG_NORMALS, 0.3, 8);
    const Mesh large = transformed(small, Matx33d::eye() * 1000.0, Vec3d(1e4, 0, 0));
    Mesh both;
    vconcat(small.V, large.V, both.V);
    Mat shifted = small.F + Scalar::all(small.V.rows);
    vconcat(small.F, shifted, both.F);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter();
    Mat outSmall, outLarge, outBoth, rSmall, rBoth;
    f->filter(small.V, small.F, outSmall);
    f->getRegionSize(rSmall);
    f->filter(large.V, large.F, outLarge);
    f->filter(both.V, both.F, outBoth);
    f->getRegionSize(rBoth);
    const double edge = meanEdge(small);
    EXPECT_LT(cv::norm(outBoth.rowRange(0, small.V.rows), outSmall, NORM_INF), 1e-6 * edge);
    EXPECT_LT(cv::norm(outBoth.rowRange(small.V.rows, both.V.rows), outLarge, NORM_INF), 1e-6 * 1000 * edge);
    EXPECT_EQ(cv::norm(rBoth.rowRange(0, small.F.rows), rSmall, NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(rBoth.rowRange(small.F.rows, both.F.rows), rSmall, NORM_INF), 0.0);
    EXPECT_LT(meanNormalError(Mesh{outSmall, small.F}, makeTorus(30, 20)), 0.5 * meanNormalError(small, makeTorus(30, 20)));
}

//! Records what TrilateralMeshFilter reports.
struct Recorder : public TrilateralMeshProgress
{
    std::vector<double> done;
    std::vector<String> stages;
    int throwAt = -1;
    void report(double d, const String& stage) CV_OVERRIDE
    {
        if ((int)done.size() == throwAt)
            CV_Error(Error::StsError, "stopped by the test");
        done.push_back(d);
        stages.push_back(stage);
    }
};

TEST(TrilateralMeshNoise, progress_is_reported_in_order_and_reaches_one)
{
    const Mesh noisy = addNoise(fineTorus(), NOISE_ALONG_NORMALS, 0.3, 9);
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, s);
        Ptr<Recorder> rec = makePtr<Recorder>();
        f->setProgressCallback(rec);
        EXPECT_EQ(f->getProgressCallback().get(), rec.get());
        Mat out, plain;
        f->filter(noisy.V, noisy.F, out);
        const int passes = f->getStatistics().passes;
        ASSERT_GT(passes, 0);
        // The parameters, two or three steps per pass, and the safeguard.
        EXPECT_GE((int)rec->done.size(), 2 + 2 * passes);
        EXPECT_EQ(rec->done.front(), 0.0);
        EXPECT_EQ(rec->done.back(), 1.0);
        for (size_t i = 1; i < rec->done.size(); i++)
        {
            EXPECT_GE(rec->done[i], rec->done[i - 1]);
            EXPECT_LE(rec->done[i], 1.0);
            EXPECT_FALSE(rec->stages[i].empty());
        }
        // Reporting changes nothing; without a callback nothing is reported.
        f->setProgressCallback(Ptr<TrilateralMeshProgress>());
        f->filter(noisy.V, noisy.F, plain);
        EXPECT_EQ(cv::norm(out, plain, NORM_INF), 0.0);
        // An exception from the callback ends the call and reaches the caller.
        Ptr<Recorder> stopper = makePtr<Recorder>();
        stopper->throwAt = 2;
        f->setProgressCallback(stopper);
        EXPECT_THROW(f->filter(noisy.V, noisy.F, out), cv::Exception);
        EXPECT_EQ((int)stopper->done.size(), 2);
    }
}

// A missing entry keeps the current value, in every Algorithm of the module (as OpenCV's own
// do); a present one replaces it through the setter.
TEST(TrilateralMeshNoise, read_keeps_the_current_value_of_a_missing_entry)
{
    auto storage = [](const std::string& body) {
        return FileStorage("%YAML:1.0\n---\n" + body, FileStorage::READ | FileStorage::MEMORY);
    };
    {
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0.25, TRILATERAL_MESH_SOLVER_CLOSED_FORM, 3);
        f->setSigmaDistance(0.01);
        FileStorage fs = storage("name: \"trilateral.TrilateralMeshFilter\"\nbeta: 0.2\n");
        f->read(fs.root());
        EXPECT_EQ(f->getBeta(), 0.2);
        EXPECT_EQ(f->getSigmaSpace(), 0.25);
        EXPECT_EQ(f->getIterations(), 3);
        EXPECT_EQ(f->getSolver(), (int)TRILATERAL_MESH_SOLVER_CLOSED_FORM);
        EXPECT_EQ(f->getSigmaDistance(), 0.01);
        // The earlier name of the least-squares solver is still read.
        FileStorage old = storage("name: \"trilateral.TrilateralMeshFilter\"\nsolver: 1\n");
        f->read(old.root());
        EXPECT_EQ(f->getSolver(), (int)TRILATERAL_MESH_SOLVER_CERES);
        EXPECT_EQ(f->getSolver(), (int)TRILATERAL_MESH_SOLVER_LEAST_SQUARES);
        FileStorage other = storage("name: \"trilateral.TrilateralFilter\"\n");
        EXPECT_THROW(f->read(other.root()), cv::Exception);
    }
    {
        Ptr<TrilateralFilter> f = createTrilateralFilter(5.0, 0.18, TRILATERAL_TUNING_PAPER);
        f->setMaxRegionLevel(2);
        f->setSigmaRange(0.5);
        FileStorage fs = storage("name: \"trilateral.TrilateralFilter\"\nsigmaSpace: 3.0\n");
        f->read(fs.root());
        EXPECT_EQ(f->getSigmaSpace(), 3.0);
        EXPECT_EQ(f->getBeta(), 0.18);
        EXPECT_EQ(f->getTuning(), (int)TRILATERAL_TUNING_PAPER);
        EXPECT_EQ(f->getMaxRegionLevel(), 2);
        EXPECT_EQ(f->getSigmaRange(), 0.5);
    }
    {
        Ptr<TonemapTrilateral> t = createTonemapTrilateral(2.0f);
        t->setSigmaRange(0.3f);
        FileStorage fs = storage("name: \"trilateral.TonemapTrilateral\"\ncontrast: 3.0\n");
        t->read(fs.root());
        EXPECT_EQ(t->getContrast(), 3.0f);
        EXPECT_EQ(t->getGamma(), 2.0f);
        EXPECT_EQ(t->getSigmaRange(), 0.3f);
    }
}

}} // namespace opencv_test::<anonymous>
