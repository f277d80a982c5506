// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The trilateral mesh filter on synthetic meshes with known answers: a noisy plane becomes flat,
// a noisy cube keeps its edges while its sides become flat, results do not depend on the number
// of threads or on a rotation of the mesh, and the stages agree with direct transcriptions of
// the equations.

#include "test_precomp.hpp"
#include "test_mesh_common.hpp"

namespace opencv_test { namespace {

using namespace mesh_test;

// A noisy plane (noise 0.3 edge lengths along its normal, the level of the evaluation pairs)
// becomes flat, and its open border does not shrink.
TEST(TrilateralMesh, noisy_plane_becomes_flat)
{
    const Mesh clean = makeGrid(30);
    const Mesh noisy = addNoiseAlongZ(clean, 0.3, 7);
    const double noisyErr = meanNormalAngleTo(noisy, Vec3d(0, 0, 1));
    ASSERT_GT(noisyErr, 15.0);
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Mesh out{Mat(), noisy.F};
        trilateralMeshFilter(noisy.V, noisy.F, out.V, 0, s);
        // Flat: face normals within a tenth of the input's angle of the plane's (28 degrees
        // before); the largest height deviation, which long-wavelength noise dominates, less than
        // half the input's.
        EXPECT_LT(meanNormalAngleTo(out, Vec3d(0, 0, 1)), 0.1 * noisyErr);
        EXPECT_LT(maxAbsDeviationFromMeanZ(out), 0.5 * maxAbsDeviationFromMeanZ(noisy));
        // No shrinkage: the extent in the plane stays within 1 % of the input's.
        EXPECT_GT(extent(out, 0), 0.99 * extent(noisy, 0));
        EXPECT_GT(extent(out, 1), 0.99 * extent(noisy, 1));
    }
}

// A noisy cube: its sides become flat while the 90-degree edges between them stay sharp with the
// least-squares pipeline. The closed form's single plane per vertex cuts the creases (documented).
TEST(TrilateralMesh, noisy_cube_keeps_edges_and_flattens_sides)
{
    const Mesh clean = makeCube(12);
    const Mesh noisy = addNoiseAlongNormals(clean, 0.2, 11);
    const EdgeAngles before = cubeEdgeAngles(noisy, clean);
    ASSERT_GT(before.flatMean, 15.0);
    const double noisyError = meanNormalError(noisy, clean);
    ASSERT_GT(noisyError, 15.0);
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Mesh out{Mat(), noisy.F};
        trilateralMeshFilter(noisy.V, noisy.F, out.V, 0, s);
        const EdgeAngles after = cubeEdgeAngles(out, clean);
        if (s == TRILATERAL_MESH_SOLVER_LEAST_SQUARES)
        {
            // Dihedral angles: near 0 within the sides, near 90 degrees across the cube's edges.
            EXPECT_LT(after.flatMean, 1.5);
            EXPECT_LT(std::abs(after.sharpMean - 90.0), 3.0);
            EXPECT_LT(meanNormalError(out, clean), 0.15 * noisyError);
        }
        else
        {
            EXPECT_LT(after.flatMean, 4.5);
            EXPECT_GT(after.sharpMean, 45.0);   // about 55: blunted, not flattened
            EXPECT_LT(meanNormalError(out, clean), 0.5 * noisyError);
        }
    }
}

// §3.3's rules alone keep most of the noise of a noisy plane, whose averaged normals hardly
// spread: the ranges from the noise estimate are what makes the default smooth.
TEST(TrilateralMesh, paper_tuning_keeps_noise_that_noise_aware_removes)
{
    const Mesh noisy = addNoiseAlongZ(makeGrid(30), 0.3, 7);
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, s);
        Mesh paper{Mat(), noisy.F}, aware{Mat(), noisy.F};
        f->setTuning(TRILATERAL_TUNING_PAPER);
        f->filter(noisy.V, noisy.F, paper.V);
        const TrilateralMeshParams pp = f->getUsedParams();
        f->setTuning(TRILATERAL_TUNING_NOISE_AWARE);
        f->filter(noisy.V, noisy.F, aware.V);
        const TrilateralMeshParams pa = f->getUsedParams();
        // §3.3: R = sigma_s = sigma_s_theta = beta * spread, sigma_V = sigma_s_theta * edge;
        // constant fit weights.
        EXPECT_NEAR(pp.sigmaNormal, 0.15 * pp.normalSpread, 1e-12);
        EXPECT_EQ(pp.regionThreshold, pp.sigmaNormal);
        EXPECT_EQ(pp.sigmaNormalRange, pp.sigmaNormal);
        EXPECT_NEAR(pp.sigmaDistance, pp.sigmaNormal * pp.meanEdgeLength, 1e-12);
        EXPECT_EQ(pp.normalNoise, 0.0);
        EXPECT_EQ(pp.fitNormalWeight, 0.3);
        EXPECT_LT(pp.normalSpread, 1.5);   // a closed surface: about 2
        // Noise-aware: the ranges are twice (the closed form: once) the normal noise that the
        // estimated position noise causes (1.5 times it, in edge lengths), and the distance range
        // as many times that noise.
        // The least-squares pipeline follows its estimate across scales as it is; the closed form
        // follows the noise beyond what its fine estimate reads on a clean tessellation,
        // sqrt(nu^2 - 0.04^2).
        const bool leastSquares = s == TRILATERAL_MESH_SOLVER_LEAST_SQUARES;
        const double nu = pa.distanceNoise / pa.meanEdgeLength, k = leastSquares ? 2 : 1;
        const double floor = leastSquares ? 0.0 : 0.04, removed = std::sqrt(nu * nu - floor * floor);
        EXPECT_NEAR(nu, 0.3 / meanEdge(noisy), 0.05);
        EXPECT_NEAR(pa.normalNoise, 1.5 * nu, 1e-12);
        EXPECT_NEAR(pa.sigmaNormal, k * 1.5 * removed, 1e-12);
        EXPECT_NEAR(pa.sigmaDistance, k * removed * pa.meanEdgeLength, 1e-12);
        EXPECT_NEAR(pa.fitNormalWeight, 0.3 * (0.3 / removed) * (0.3 / removed), 1e-9);
        EXPECT_LT(meanNormalAngleTo(aware, Vec3d(0, 0, 1)), 0.5 * meanNormalAngleTo(paper, Vec3d(0, 0, 1)));
    }
}

// On a closed surface the averaged normals point every way: the spread is about 2. A clean cube
// has no noise: most of its vertices are more than two edges from its edges, where the second
// differences vanish, the ranges and weights are those of the least noise assumed (0.01 edge
// lengths), and no pass runs.
TEST(TrilateralMesh, derived_parameters_of_a_clean_cube)
{
    const Mesh cube = makeCube(30);
    const TrilateralMeshParams p = stages::deriveMeshParams(cube.V, cube.F);
    EXPECT_NEAR(p.meanEdgeLength, meanEdge(cube), 1e-12);
    EXPECT_NEAR(p.sigmaSpace, p.meanEdgeLength, 1e-12);
    EXPECT_NEAR(p.windowRadius, 2 * p.sigmaSpace, 1e-12);
    EXPECT_NEAR(p.normalSpread, 2.0, 0.05);
    EXPECT_LT(p.distanceNoise, 1e-9 * p.meanEdgeLength);
    EXPECT_NEAR(p.sigmaNormal, 2 * 1.5 * 0.01, 1e-12);
    EXPECT_EQ(p.regionThreshold, p.sigmaNormal);
    EXPECT_NEAR(p.fitNormalWeight, 0.3 * 30 * 30, 1e-9);
    EXPECT_EQ(p.fitMembraneWeight, 4.0);
    EXPECT_EQ(p.solver, (int)TRILATERAL_MESH_SOLVER_LEAST_SQUARES);
    EXPECT_EQ(p.iterations, 0);
    // A cube of 10 squares a side has two thirds of its vertices within two edges of an edge:
    // they raise the estimate.
    const Mesh small = makeCube(10);
    EXPECT_LT(stages::deriveMeshParams(small.V, small.F).distanceNoise / meanEdge(small), 0.15);
    // An explicit sigma and overrides; the paper's tuning.
    TrilateralMeshParams o;
    o.regionThreshold = 0.123;
    const TrilateralMeshParams q = stages::deriveMeshParams(small.V, small.F, 0.5, 0.1, TRILATERAL_TUNING_PAPER,
                                                            TRILATERAL_MESH_SOLVER_CLOSED_FORM, o);
    EXPECT_EQ(q.sigmaSpace, 0.5);
    EXPECT_EQ(q.regionThreshold, 0.123);
    EXPECT_NEAR(q.sigmaNormal, 0.1 * q.normalSpread, 1e-12);
    EXPECT_EQ(q.solver, (int)TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    EXPECT_EQ(q.iterations, 2);
    EXPECT_EQ(q.fitMembraneWeight, 0.0);
}

TEST(TrilateralMesh, identical_results_for_1_and_N_threads)
{
    // Large enough to be split into several stripes (7 k faces).
    const Mesh noisy = addNoiseAlongNormals(makeCube(24), 0.25, 3);
    const int saved = getNumThreads();
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Mat a, b, na, nb;
        // N threads first: some parallel back-ends cannot grow again after a limit of one.
        setNumThreads(std::max(4, saved));
        trilateralMeshFilter(noisy.V, noisy.F, a, 0, s, noArray(), na);
        setNumThreads(1);
        trilateralMeshFilter(noisy.V, noisy.F, b, 0, s, noArray(), nb);
        EXPECT_EQ(cv::norm(a, b, NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(na, nb, NORM_INF), 0.0);
        EXPECT_GT(cv::norm(a, noisy.V, NORM_INF), 0.0);
    }
    setNumThreads(saved);
}

// The filter depends on distances and normal differences only: a rotated and shifted mesh gives
// the rotated and shifted result.
TEST(TrilateralMesh, rotation_and_translation_commute_with_the_filter)
{
    const Mesh noisy = addNoiseAlongNormals(makeCube(8), 0.2, 5);
    const Matx33d Rm = rotation(Vec3d(0.3, -0.5, 0.8), 0.7);
    const Vec3d shift(10, -4, 2.5);
    Mesh moved = transformed(noisy, Rm, shift);
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Mat a, b;
        trilateralMeshFilter(noisy.V, noisy.F, a, 0, s);
        trilateralMeshFilter(moved.V, moved.F, b, 0, s);
        Mesh ra{Mat(), noisy.F};
        ra.V = a;
        const Mesh expect = transformed(ra, Rm, shift);
        EXPECT_LT(cv::norm(expect.V, b, NORM_INF), 1e-6);
    }
}

TEST(TrilateralMesh, layouts_and_depths)
{
    const Mesh noisy = addNoiseAlongNormals(makeCube(6), 0.2, 9);
    Mat ref;
    trilateralMeshFilter(noisy.V, noisy.F, ref, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    ASSERT_EQ(ref.type(), CV_64FC1);
    ASSERT_EQ(ref.size(), noisy.V.size());
    // N x 1 three-channel vertices and faces: same result, same layout out.
    Mat out3;
    trilateralMeshFilter(noisy.V.reshape(3), noisy.F.reshape(3), out3, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    EXPECT_EQ(out3.type(), CV_64FC3);
    EXPECT_EQ(out3.rows, noisy.V.rows);
    EXPECT_EQ(cv::norm(out3.reshape(1), ref, NORM_INF), 0.0);
    // std::vector<Point3f> in, the same vector type out.
    std::vector<Point3f> pts(noisy.V.rows), res;
    for (int i = 0; i < noisy.V.rows; i++)
        pts[i] = Point3f((float)noisy.V.at<double>(i, 0), (float)noisy.V.at<double>(i, 1), (float)noisy.V.at<double>(i, 2));
    std::vector<Vec3i> tris(noisy.F.rows);
    for (int i = 0; i < noisy.F.rows; i++)
        tris[i] = Vec3i(noisy.F.at<int>(i, 0), noisy.F.at<int>(i, 1), noisy.F.at<int>(i, 2));
    trilateralMeshFilter(pts, tris, res, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    ASSERT_EQ(res.size(), pts.size());
    double d = 0;
    for (size_t i = 0; i < res.size(); i++)
        for (int k = 0; k < 3; k++)
            d = std::max(d, std::abs((double)(&res[i].x)[k] - ref.at<double>((int)i, k)));
    EXPECT_LT(d, 1e-3);   // single precision in, single precision out
    // In place.
    Mat inplace = noisy.V.clone();
    trilateralMeshFilter(inplace, noisy.F, inplace, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    EXPECT_EQ(cv::norm(inplace, ref, NORM_INF), 0.0);
}

TEST(TrilateralMesh, given_normals_are_used_and_output_normals_are_unit)
{
    const Mesh clean = makeCube(8);
    const Mesh noisy = addNoiseAlongNormals(clean, 0.2, 13);
    Mat est;
    stages::meshVertexNormals(noisy.V, noisy.F, est);
    Mat a, b, na, nb;
    trilateralMeshFilter(noisy.V, noisy.F, a, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM, noArray(), na);
    // The estimated normals given explicitly: the same result; scaled ones too (they are normalised).
    trilateralMeshFilter(noisy.V, noisy.F, b, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM, est * 3.0, nb);
    EXPECT_LT(cv::norm(a, b, NORM_INF), 1e-12);
    // Other normals change the result.
    Mat other;
    stages::meshVertexNormals(clean.V, clean.F, other);
    trilateralMeshFilter(noisy.V, noisy.F, b, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM, other);
    EXPECT_GT(cv::norm(a, b, NORM_INF), 1e-6);
    ASSERT_EQ(na.size(), noisy.V.size());
    for (int i = 0; i < na.rows; i++)
        ASSERT_NEAR(cv::norm(na.row(i)), 1.0, 1e-9) << "row " << i;
}

TEST(TrilateralMesh, algorithm_parameters_and_persistence)
{
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0.5, TRILATERAL_MESH_SOLVER_CLOSED_FORM, 3);
    f->setSigmaNormal(0.4);
    f->setRegionThreshold(0.3);
    f->setSigmaNormalRange(0.2);
    f->setSigmaDistance(0.05);
    f->setFitNormalWeight(0.5);
    f->setFitTangentWeight(2.0);
    f->setBeta(0.2);
    f->setTuning(TRILATERAL_TUNING_PAPER);
    const Mesh noisy = addNoiseAlongNormals(makeCube(6), 0.2, 1);
    Mat out;
    f->filter(noisy.V, noisy.F, out);
    const TrilateralMeshParams p = f->getUsedParams();
    EXPECT_EQ(p.sigmaSpace, 0.5);
    EXPECT_EQ(p.windowRadius, 1.0);
    EXPECT_EQ(p.iterations, 3);
    EXPECT_EQ(p.solver, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    EXPECT_EQ(p.sigmaNormal, 0.4);
    EXPECT_EQ(p.regionThreshold, 0.3);
    EXPECT_EQ(p.sigmaNormalRange, 0.2);
    EXPECT_EQ(p.sigmaDistance, 0.05);
    EXPECT_EQ(p.fitNormalWeight, 0.5);
    EXPECT_EQ(p.fitTangentWeight, 2.0);
    Mat regions;
    f->getRegionSize(regions);
    ASSERT_EQ(regions.rows, noisy.V.rows);
    EXPECT_EQ(regions.type(), CV_32SC1);
    double mn, mx;
    minMaxLoc(regions, &mn, &mx);
    EXPECT_GE(mn, 3.0);    // at least the faces around the vertex (4 or more on this cube)

    FileStorage fs("mesh_filter.yml", FileStorage::WRITE | FileStorage::MEMORY);
    f->write(fs);
    const String text = fs.releaseAndGetString();
    Ptr<TrilateralMeshFilter> g = createTrilateralMeshFilter();
    FileStorage in(text, FileStorage::READ | FileStorage::MEMORY);
    g->read(in.root());
    EXPECT_EQ(g->getSigmaSpace(), 0.5);
    EXPECT_EQ(g->getIterations(), 3);
    EXPECT_EQ(g->getBeta(), 0.2);
    EXPECT_EQ(g->getTuning(), (int)TRILATERAL_TUNING_PAPER);
    EXPECT_EQ(g->getSolver(), (int)TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    EXPECT_EQ(g->getSigmaNormal(), 0.4);
    EXPECT_EQ(g->getSigmaDistance(), 0.05);
    EXPECT_EQ(g->getFitTangentWeight(), 2.0);
    Mat out2;
    g->filter(noisy.V, noisy.F, out2);
    EXPECT_EQ(cv::norm(out, out2, NORM_INF), 0.0);
}

TEST(TrilateralMesh, iterations_zero_copies_the_input)
{
    const Mesh noisy = addNoiseAlongNormals(makeCube(5), 0.2, 2);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_CLOSED_FORM, 0);
    Mat out, normals, est;
    f->filter(noisy.V, noisy.F, out, noArray(), normals);
    EXPECT_EQ(cv::norm(out, noisy.V, NORM_INF), 0.0);
    stages::meshVertexNormals(noisy.V, noisy.F, est);
    EXPECT_EQ(cv::norm(normals, est, NORM_INF), 0.0);
    Mat regions;
    f->getRegionSize(regions);
    EXPECT_TRUE(regions.empty());
}

// Eqs. 4-5 against a direct transcription: every vertex joined to v by a path of edges inside the
// window, weighted by two Gaussians.
TEST(TrilateralMeshStages, smoothMeshNormals_matches_the_equations)
{
    const Mesh noisy = addNoiseAlongNormals(makeCube(5), 0.3, 21);
    Mat N, S;
    stages::meshVertexNormals(noisy.V, noisy.F, N);
    const double sc = 0.3, sn = 0.4, r = 0.45;
    stages::smoothMeshNormals(noisy.V, noisy.F, N, S, sc, sn, r);
    const std::vector<std::vector<int> > adj = vertexNeighbours(noisy);
    double worst = 0;
    for (int v = 0; v < noisy.V.rows; v++)
    {
        const Vec3d x = rowOf(noisy.V, v), n = rowOf(N, v);
        Vec3d sum;
        for (int u : connectedWithin(adj, noisy.V, v, r))
        {
            const double w = std::exp(-cv::norm(rowOf(noisy.V, u) - x, NORM_L2SQR) / (2 * sc * sc) -
                                      cv::norm(rowOf(N, u) - n, NORM_L2SQR) / (2 * sn * sn));
            sum += rowOf(N, u) * w;
        }
        worst = std::max(worst, cv::norm(sum * (1.0 / cv::norm(sum)) - rowOf(S, v)));
    }
    EXPECT_LT(worst, 1e-9);
}

// Eqs. 12-19 against a direct transcription on a small mesh.
TEST(TrilateralMeshStages, trilateralMeshVertices_matches_the_equations)
{
    const Mesh noisy = addNoiseAlongNormals(makeCube(5), 0.3, 22);
    Mat N, S;
    stages::meshVertexNormals(noisy.V, noisy.F, N);
    stages::smoothMeshNormals(noisy.V, noisy.F, N, S, 0.3, 0.4, 0.6);
    TrilateralMeshParams p;
    p.sigmaSpace = 0.3;
    p.windowRadius = 0.6;
    p.regionThreshold = 0.35;
    p.sigmaNormalRange = 0.3;
    p.sigmaDistance = 0.02;
    Mat out, outN, regions;
    stages::trilateralMeshVertices(noisy.V, noisy.F, S, out, outN, p, regions);
    const FaceData fd = faceData(noisy);
    const std::vector<std::vector<int> > vf = vertexFaces(noisy), ff = faceNeighbours(noisy);
    double worstX = 0, worstN = 0;
    int regionsChecked = 0;
    for (int v = 0; v < noisy.V.rows; v++)
    {
        const Vec3d x = rowOf(noisy.V, v), nt = rowOf(S, v);
        // Eq. 12 by breadth-first search from the faces around v.
        std::vector<int> region = vf[v], queue = vf[v];
        std::set<int> seen(vf[v].begin(), vf[v].end());
        for (size_t h = 0; h < queue.size(); h++)
            for (int q : ff[queue[h]])
                if (seen.insert(q).second && cv::norm(fd.n[q] - nt) <= p.regionThreshold && cv::norm(fd.c[q] - x) <= p.windowRadius)
                {
                    queue.push_back(q);
                    region.push_back(q);
                }
        regionsChecked += (int)region.size() == regions.at<int>(v);
        Vec3d sumN;
        double sumD = 0, sumW = 0;
        for (int f : region)
        {
            const Vec3d c = fd.c[f];
            const Vec3d nd = fd.n[f] - nt;                         // Eq. 14
            sumN += nd * std::exp(-cv::norm(c - x, NORM_L2SQR) / (2 * p.sigmaSpace * p.sigmaSpace) -
                                  nd.dot(nd) / (2 * p.sigmaNormalRange * p.sigmaNormalRange));
            const double d = (c - x).dot(nt);                      // Eq. 17, signed
            const Vec3d proj = c - nt * d;                         // p on P_V (Eq. 13)
            const double w = std::exp(-cv::norm(proj - x, NORM_L2SQR) / (2 * p.sigmaSpace * p.sigmaSpace) -
                                      d * d / (2 * p.sigmaDistance * p.sigmaDistance));
            sumD += w * d;
            sumW += w;
        }
        double kN = 0;
        for (int f : region)
        {
            const Vec3d nd = fd.n[f] - nt;
            kN += std::exp(-cv::norm(fd.c[f] - x, NORM_L2SQR) / (2 * p.sigmaSpace * p.sigmaSpace) -
                           nd.dot(nd) / (2 * p.sigmaNormalRange * p.sigmaNormalRange));
        }
        Vec3d nout = nt + sumN * (1.0 / kN);                       // Eqs. 15-16
        nout *= 1.0 / cv::norm(nout);
        worstN = std::max(worstN, cv::norm(nout - rowOf(outN, v)));
        worstX = std::max(worstX, cv::norm(x + nt * (sumD / sumW) - rowOf(out, v)));   // Eqs. 18-19
    }
    EXPECT_EQ(regionsChecked, noisy.V.rows);
    EXPECT_LT(worstN, 1e-9);
    EXPECT_LT(worstX, 1e-9);
    // The regions must be selective on this mesh for the test to mean something.
    double mn, mx;
    minMaxLoc(regions, &mn, &mx);
    EXPECT_LT(mn, mx);
}

// Eq. 12 at faces: on a clean cube, with a window larger than a side and R below the difference
// of two sides' normals, the region of a face in the middle of a side is that whole side.
TEST(TrilateralMeshStages, face_regions_stop_at_sharp_edges)
{
    const int n = 6;
    const Mesh cube = makeCube(n);
    TrilateralMeshParams p;
    p.sigmaSpace = 2.0;
    p.windowRadius = 4.0;   // the whole cube
    p.sigmaNormal = p.sigmaNormalRange = 0.3;
    p.regionThreshold = 0.5;
    Mat fn, regions;
    stages::trilateralMeshFaceNormals(cube.V, cube.F, fn, p, regions);
    ASSERT_EQ(regions.rows, cube.F.rows);
    const FaceData d = faceData(cube);
    int checked = 0;
    for (int f = 0; f < cube.F.rows; f++)
    {
        // Faces whose vertices all lie inside their side: their seeds stay on it.
        bool inner = true;
        for (int k = 0; k < 3; k++)
        {
            const Vec3d v = rowOf(cube.V, cube.F.at<int>(f, k));
            for (int c = 0; c < 3; c++)
                if (std::abs(d.n[f][c]) < 0.5 && std::abs(std::abs(v[c]) - 1) < 1e-9)
                    inner = false;
        }
        if (!inner)
            continue;
        EXPECT_EQ(regions.at<int>(f), 2 * n * n) << "face " << f;
        // Its filtered normal is its side's.
        EXPECT_LT(cv::norm(rowOf(fn, f) - d.n[f]), 1e-12) << "face " << f;
        checked++;
    }
    EXPECT_GT(checked, 6 * 2 * (n - 2) * (n - 2) / 2);
}

TEST(TrilateralMeshStages, face_normal_filter_keeps_sharp_edges)
{
    const Mesh clean = makeCube(8);
    const Mesh noisy = addNoiseAlongNormals(clean, 0.15, 4);
    const TrilateralMeshParams p = stages::deriveMeshParams(noisy.V, noisy.F);
    Mat fn;
    stages::trilateralMeshFaceNormals(noisy.V, noisy.F, fn, p);
    ASSERT_EQ(fn.rows, noisy.F.rows);
    const FaceData truth = faceData(clean), before = faceData(noisy);
    double errBefore = 0, errAfter = 0;
    for (int f = 0; f < fn.rows; f++)
    {
        errBefore += angleDeg(before.n[f], truth.n[f]);
        errAfter += angleDeg(rowOf(fn, f), truth.n[f]);
    }
    EXPECT_LT(errAfter, 0.5 * errBefore);
}

// The fit against the minimiser of its energy, solved densely: each face's edges orthogonal to
// its normal, plus the anchor terms (see TRILATERAL_MESH_SOLVER_LEAST_SQUARES).
TEST(TrilateralMeshStages, least_squares_fit_minimises_its_energy)
{
    const Mesh noisy = addNoiseAlongZ(makeGrid(8), 0.3, 17);
    // Target: a roof, two planes meeting along x = 3.5, so that the anchor normals (area-weighted
    // means of the targets around each vertex) differ from face to face along the ridge.
    const Vec3d left(-0.6, 0.0, 0.8), right(0.6, 0.0, 0.8);
    const FaceData d = faceData(noisy);
    Mat fn(noisy.F.rows, 3, CV_64F);
    std::vector<Vec3d> target(noisy.F.rows);
    for (int f = 0; f < fn.rows; f++)
    {
        target[f] = d.c[f][0] < 3.5 ? left : right;
        for (int c = 0; c < 3; c++)
            fn.at<double>(f, c) = target[f][c];
    }
    TrilateralMeshParams p;
    p.fitNormalWeight = 0.1;
    p.fitTangentWeight = 2.0;
    p.meanEdgeLength = 1.0;
    Mat out;
    stages::fitMeshToFaceNormals(noisy.V, noisy.F, fn, noisy.V, out, p);
    const int nv = noisy.V.rows;
    std::vector<Vec3d> m(nv);
    for (int f = 0; f < noisy.F.rows; f++)
    {
        const Vec3d a = rowOf(noisy.V, noisy.F.at<int>(f, 0)), b = rowOf(noisy.V, noisy.F.at<int>(f, 1)),
                    c = rowOf(noisy.V, noisy.F.at<int>(f, 2));
        const double area = 0.5 * cv::norm((b - a).cross(c - a));
        for (int k = 0; k < 3; k++)
            m[noisy.F.at<int>(f, k)] += target[f] * area;
    }
    Mat A = Mat::zeros(3 * nv, 3 * nv, CV_64F), b = Mat::zeros(3 * nv, 1, CV_64F);
    auto add = [&](int i, int j, const Matx33d& w) {
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                A.at<double>(3 * i + r, 3 * j + c) += w(r, c);
    };
    for (int f = 0; f < noisy.F.rows; f++)
    {
        const Matx33d nn = target[f] * target[f].t();
        for (int k = 0; k < 3; k++)
        {
            // (n_f . (x_j - x_i))^2
            const int i = noisy.F.at<int>(f, k), j = noisy.F.at<int>(f, (k + 1) % 3);
            add(i, i, nn);
            add(j, j, nn);
            add(i, j, -nn);
            add(j, i, -nn);
        }
    }
    for (int v = 0; v < nv; v++)
    {
        const Vec3d mv = m[v] * (1.0 / cv::norm(m[v]));
        const Matx33d mm = mv * mv.t();
        const Matx33d W = mm * p.fitNormalWeight + (Matx33d::eye() - mm) * p.fitTangentWeight;
        add(v, v, W);
        const Vec3d wa = W * rowOf(noisy.V, v);
        for (int c = 0; c < 3; c++)
            b.at<double>(3 * v + c) += wa[c];
    }
    Mat x;
    ASSERT_TRUE(solve(A, b, x, DECOMP_CHOLESKY));
    const Mat exact = x.reshape(1, nv);
    const double startErr = cv::norm(noisy.V, exact, NORM_INF);
    ASSERT_GT(startErr, 0.1);
    EXPECT_LT(cv::norm(out, exact, NORM_INF), 0.05 * startErr);
}

}} // namespace opencv_test::<anonymous>
