// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Fold-overs: the mesh filter turns no face over (more than 90 degrees from both its input
// orientation and its filtered normal), and undoes folds it can; the vertex updates alone do not,
// the relaxation step and the safeguard are what makes the difference.

#include "test_precomp.hpp"
#include "test_mesh_common.hpp"

namespace opencv_test { namespace {

using namespace mesh_test;

//! Faces of V more than 90 degrees from their target (the non-zero rows of T) and, when @p before
//! is given, from their normal in @p before as well.
int turnedOver(const Mat& V, const Mat& F, const Mat& T, const Mat& before = Mat())
{
    const FaceData d = faceData(Mesh{V, F});
    FaceData b;
    if (!before.empty())
        b = faceData(Mesh{before, F});
    int n = 0;
    for (int f = 0; f < F.rows; f++)
    {
        const Vec3d t = rowOf(T, f);
        if (t != Vec3d() && d.n[f].dot(t) <= 0 && (before.empty() || d.n[f].dot(b.n[f]) <= 0))
            n++;
    }
    return n;
}

//! Faces of @p m more than 90 degrees from the corresponding face of @p truth.
int turnedFromTruth(const Mesh& m, const Mesh& truth)
{
    const FaceData a = faceData(m), b = faceData(truth);
    int n = 0;
    for (size_t f = 0; f < a.n.size(); f++)
        n += a.n[f].dot(b.n[f]) <= 0;
    return n;
}

//! Per face, the normalised sum of the vertex normals N at its corners.
Mat faceMeans(const Mat& F, const Mat& N)
{
    Mat T(F.rows, 3, CV_64F);
    for (int f = 0; f < F.rows; f++)
    {
        Vec3d s = rowOf(N, F.at<int>(f, 0)) + rowOf(N, F.at<int>(f, 1)) + rowOf(N, F.at<int>(f, 2));
        s *= 1.0 / cv::norm(s);
        for (int k = 0; k < 3; k++)
            T.at<double>(f, k) = s[k];
    }
    return T;
}

//! A thin sharp feature (a 30-degree ridge) under heavy noise (0.7 mean edge lengths along the
//! normals): the input has faces turned over, and the vertex updates alone turn more over.
Mesh cleanRidge() { return makeRidge(10, 30); }
Mesh noisyRidge() { return addNoiseAlongNormals(cleanRidge(), 0.7, 11); }

// At a 60-degree ridge under heavy noise, the closed form with wide ranges (as the noise floors
// of earlier versions set them) leaves a few faces turned over from both their input orientation
// and their filtered normal; the safeguard moves their vertices back.
TEST(TrilateralMeshFoldOvers, safeguard_acts_where_the_passes_turn_faces_over)
{
    const Mesh clean = makeRidge(10, 60), noisy = addNoiseAlongNormals(clean, 0.7, 11);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    f->setSigmaNormal(1.6);
    f->setRegionThreshold(1.6);
    f->setSigmaNormalRange(1.6);
    Mesh out{Mat(), noisy.F};
    f->filter(noisy.V, noisy.F, out.V);
    Mat fn;
    f->getFilteredFaceNormals(fn);
    EXPECT_GT(f->getStatistics().guardedVertices, 0);
    EXPECT_EQ(turnedOver(out.V, noisy.F, fn, noisy.V), 0);
    EXPECT_LE(turnedFromTruth(out, clean), turnedFromTruth(noisy, clean));
}

TEST(TrilateralMeshFoldOvers, no_face_turned_over_at_a_noisy_sharp_ridge)
{
    const Mesh clean = cleanRidge(), noisy = noisyRidge();
    const int noisyTurned = turnedFromTruth(noisy, clean);
    ASSERT_GT(noisyTurned, 0);
    const double noisyError = meanNormalError(noisy, clean);
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, s);
        Mesh out{Mat(), noisy.F};
        f->filter(noisy.V, noisy.F, out.V);
        Mat fn;
        f->getFilteredFaceNormals(fn);
        ASSERT_EQ(fn.rows, noisy.F.rows);
        // No fold-over made by the filter; of the input's, none left by the default pipeline
        // (every face within 90 degrees of its filtered normal and of the truth), no more than
        // the input's by the closed form.
        EXPECT_EQ(turnedOver(out.V, noisy.F, fn, noisy.V), 0);
        if (s == TRILATERAL_MESH_SOLVER_LEAST_SQUARES)
        {
            EXPECT_EQ(turnedOver(out.V, noisy.F, fn), 0);
            EXPECT_EQ(turnedFromTruth(out, clean), 0) << "input: " << noisyTurned;
        }
        else
            EXPECT_LE(turnedFromTruth(out, clean), noisyTurned);
        EXPECT_GT(f->getStatistics().relaxedVertices, 0);
        EXPECT_LT(meanNormalError(out, clean), 0.5 * noisyError);
    }
}

// One iteration of the filter is the vertex update, one relaxation step, and the safeguard over
// the whole displacement; on the ridge, the fit alone turns faces over and the rest undoes it.
TEST(TrilateralMeshFoldOvers, fit_alone_turns_faces_over_and_the_safeguard_prevents_it)
{
    const Mesh noisy = noisyRidge();
    // An explicit sigma: the same at every face, as in the stage functions.
    const double sigma = 1.5 * meanEdge(noisy);
    TrilateralMeshParams p = stages::deriveMeshParams(noisy.V, noisy.F, sigma, 0.15, TRILATERAL_TUNING_NOISE_AWARE,
                                                      TRILATERAL_MESH_SOLVER_LEAST_SQUARES);
    // The fit in units of the local edge lengths, as in the filter.
    p.meanEdgeLength = 0;
    Mat T, fit, relaxed, guarded;
    stages::trilateralMeshFaceNormals(noisy.V, noisy.F, T, p);
    stages::fitMeshToFaceNormals(noisy.V, noisy.F, T, noisy.V, fit, p);
    const int foldsOfTheFit = turnedOver(fit, noisy.F, T, noisy.V);
    ASSERT_GT(foldsOfTheFit, 0);

    // The safeguard on the fit alone: no face left turned over from both, and every vertex either
    // where the fit put it, back at its input, or at 1/2, 1/4 or 1/8 of its move.
    const int shortened = stages::guardMeshFoldOvers(noisy.V, noisy.F, T, fit, guarded);
    EXPECT_EQ(turnedOver(guarded, noisy.F, T, noisy.V), 0) << "the fit alone: " << foldsOfTheFit;
    int changed = 0;
    for (int v = 0; v < noisy.V.rows; v++)
    {
        const Vec3d x = rowOf(noisy.V, v), m = rowOf(fit, v), g = rowOf(guarded, v);
        if (g == m)
            continue;
        changed++;
        double best = cv::norm(g - x);
        for (int k = 1; k <= 3; k++)
            best = std::min(best, cv::norm(g - (x + (m - x) * std::ldexp(1.0, -k))));
        EXPECT_LT(best, 1e-12) << "vertex " << v;
    }
    EXPECT_EQ(changed, shortened);
    EXPECT_GT(shortened, 0);
    EXPECT_LT(shortened, noisy.V.rows / 10);

    // The filter's first iteration: the same targets, and the same positions.
    const int relaxedCount = stages::relaxMeshFoldOvers(fit, noisy.F, T, relaxed);
    EXPECT_GT(relaxedCount, 0);
    stages::guardMeshFoldOvers(noisy.V, noisy.F, T, relaxed, guarded);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(sigma, TRILATERAL_MESH_SOLVER_LEAST_SQUARES, 1);
    Mat out, fn;
    f->filter(noisy.V, noisy.F, out);
    f->getFilteredFaceNormals(fn);
    EXPECT_LT(cv::norm(fn, T, NORM_INF), 1e-12);
    EXPECT_LT(cv::norm(out, guarded, NORM_INF), 1e-9);
    EXPECT_EQ(f->getStatistics().relaxedVertices, relaxedCount);
    EXPECT_EQ(turnedOver(out, noisy.F, fn, noisy.V), 0);
}

TEST(TrilateralMeshFoldOvers, closed_form_iteration_is_step_relaxation_and_safeguard)
{
    const Mesh noisy = noisyRidge();
    // An explicit sigma: the same at every vertex, as in the stage functions.
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(meanEdge(noisy), TRILATERAL_MESH_SOLVER_CLOSED_FORM, 1);
    Mat out, fn;
    f->filter(noisy.V, noisy.F, out);
    f->getFilteredFaceNormals(fn);
    const TrilateralMeshParams p = f->getUsedParams();
    Mat N, S, step, stepNormals, relaxed, guarded;
    stages::meshVertexNormals(noisy.V, noisy.F, N);
    stages::smoothMeshNormals(noisy.V, noisy.F, N, S, p.sigmaSpace, p.sigmaNormal, p.windowRadius);
    stages::trilateralMeshVertices(noisy.V, noisy.F, S, step, stepNormals, p);
    // The closed form's filtered face normal: the normalised sum of N_out at the corners.
    const Mat T = faceMeans(noisy.F, stepNormals);
    EXPECT_LT(cv::norm(fn, T, NORM_INF), 1e-12);
    EXPECT_GT(stages::relaxMeshFoldOvers(step, noisy.F, T, relaxed), 0);
    stages::guardMeshFoldOvers(noisy.V, noisy.F, T, relaxed, guarded);
    EXPECT_LT(cv::norm(out, guarded, NORM_INF), 1e-9);
    EXPECT_EQ(turnedOver(out, noisy.F, fn, noisy.V), 0);
    // The relaxation did something: faces turned away from their target by the step alone.
    EXPECT_GT(turnedOver(step, noisy.F, T), turnedOver(out, noisy.F, fn));
}

// A move that folds faces of a flat grid: the vertex goes back until no face is turned over.
TEST(TrilateralMeshFoldOvers, safeguard_shortens_a_move_that_folds_faces)
{
    const Mesh grid = makeGrid(5);
    const Mat up = Mat(Matx13d(0, 0, 1)).reshape(1, 1);
    Mat T;
    repeat(up, grid.F.rows, 1, T);
    const int c = 2 * 5 + 2;               // the centre (2, 2)
    const Vec3d move(1.6, 0.3, 0);         // past its neighbour (3, 2): its faces fold
    Mat moved = grid.V.clone();
    moved.at<double>(c, 0) += move[0];
    moved.at<double>(c, 1) += move[1];
    ASSERT_GT(turnedOver(moved, grid.F, T, grid.V), 0);
    Mat dst;
    EXPECT_EQ(stages::guardMeshFoldOvers(grid.V, grid.F, T, moved, dst), 1);
    EXPECT_EQ(turnedOver(dst, grid.F, T, grid.V), 0);
    // Half the move keeps it inside the hexagon of its neighbours, where no face is turned over.
    Mat expect = grid.V.clone();
    expect.at<double>(c, 0) += move[0] / 2;
    expect.at<double>(c, 1) += move[1] / 2;
    EXPECT_EQ(cv::norm(dst, expect, NORM_INF), 0.0);
    // A move that turns no face over is kept as it is.
    Mat small = grid.V.clone();
    small.at<double>(c, 0) += 0.4;
    EXPECT_EQ(stages::guardMeshFoldOvers(grid.V, grid.F, T, small, dst), 0);
    EXPECT_EQ(cv::norm(dst, small, NORM_INF), 0.0);
    // Without targets a face must stay within 90 degrees of its orientation before the move:
    // the same here. Targets the folded faces agree with (pointing down) accept the move.
    EXPECT_EQ(stages::guardMeshFoldOvers(grid.V, grid.F, Mat::zeros(T.size(), T.type()), moved, dst), 1);
    EXPECT_EQ(cv::norm(dst, expect, NORM_INF), 0.0);
    EXPECT_EQ(stages::guardMeshFoldOvers(grid.V, grid.F, -T, moved, dst), 0);
    EXPECT_EQ(cv::norm(dst, moved, NORM_INF), 0.0);
}

// A face lying in its target plane the wrong way round: the closed-form step and the fit leave it
// folded, the relaxation step unfolds it, along the plane.
TEST(TrilateralMeshFoldOvers, relaxation_unfolds_a_face_lying_the_wrong_way_round)
{
    const int n = 7;
    const Mesh grid = makeGrid(n);
    const Mat up = Mat(Matx13d(0, 0, 1)).reshape(1, 1);
    Mat T, vertexUp;
    repeat(up, grid.F.rows, 1, T);
    repeat(up, grid.V.rows, 1, vertexUp);
    const int c = 3 * n + 3;
    Mat folded = grid.V.clone();
    folded.at<double>(c, 0) += 1.4;   // past its neighbour (4, 3), in the plane
    folded.at<double>(c, 1) += 0.3;
    const int before = turnedOver(folded, grid.F, T);
    ASSERT_GT(before, 0);

    // The paper's vertex step moves vertices along their normals: the fold stays.
    TrilateralMeshParams p;
    p.sigmaSpace = 1.5;
    p.windowRadius = 3;
    p.regionThreshold = p.sigmaNormalRange = 0.3;
    p.sigmaDistance = 0.1;
    Mat step, stepNormals;
    stages::trilateralMeshVertices(folded, grid.F, vertexUp, step, stepNormals, p);
    EXPECT_EQ(turnedOver(step, grid.F, T), before);
    // So does the fit: its edge terms vanish for a face in its target plane either way round.
    {
        TrilateralMeshParams q;
        q.fitNormalWeight = 0.3;
        q.fitTangentWeight = 1;
        Mat fit;
        stages::fitMeshToFaceNormals(folded, grid.F, T, folded, fit, q);
        EXPECT_EQ(turnedOver(fit, grid.F, T), before);
    }

    Mat relaxed;
    const int moved = stages::relaxMeshFoldOvers(folded, grid.F, T, relaxed);
    EXPECT_GT(moved, 0);
    EXPECT_EQ(turnedOver(relaxed, grid.F, T), 0);
    // Along the plane: heights unchanged; vertices of no folded face unchanged.
    EXPECT_EQ(cv::norm(relaxed.col(2), folded.col(2), NORM_INF), 0.0);
    const FaceData d = faceData(Mesh{folded, grid.F});
    std::vector<uchar> ofFolded(grid.V.rows, 0);
    for (int f = 0; f < grid.F.rows; f++)
        if (d.n[f][2] <= 0)
            for (int k = 0; k < 3; k++)
                ofFolded[grid.F.at<int>(f, k)] = 1;
    int changed = 0;
    for (int v = 0; v < grid.V.rows; v++)
    {
        const bool same = rowOf(relaxed, v) == rowOf(folded, v);
        if (!ofFolded[v])
        {
            EXPECT_TRUE(same) << "vertex " << v;
        }
        changed += !same;
    }
    EXPECT_GT(changed, 0);
    EXPECT_LE(changed, moved);
    // Nothing to do on a mesh without folds.
    EXPECT_EQ(stages::relaxMeshFoldOvers(grid.V, grid.F, T, relaxed), 0);
    EXPECT_EQ(cv::norm(relaxed, grid.V, NORM_INF), 0.0);
}

TEST(TrilateralMeshFoldOvers, identical_results_for_1_and_N_threads)
{
    const Mesh noisy = noisyRidge();
    const int saved = getNumThreads();
    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, s);
        Mat a, b;
        setNumThreads(std::max(4, saved));
        f->filter(noisy.V, noisy.F, a);
        const TrilateralMeshStatistics sa = f->getStatistics();
        setNumThreads(1);
        f->filter(noisy.V, noisy.F, b);
        const TrilateralMeshStatistics sb = f->getStatistics();
        EXPECT_EQ(cv::norm(a, b, NORM_INF), 0.0);
        EXPECT_GT(sa.relaxedVertices, 0);
        EXPECT_EQ(sa.relaxedVertices, sb.relaxedVertices);
        EXPECT_EQ(sa.guardedVertices, sb.guardedVertices);
    }
    setNumThreads(saved);
}

TEST(TrilateralMeshFoldOvers, filtered_face_normals_output)
{
    const Mesh noisy = addNoiseAlongNormals(makeCube(5), 0.2, 3);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    Mat fn;
    f->getFilteredFaceNormals(fn);
    EXPECT_TRUE(fn.empty());   // before the first call
    Mat vf, out;
    noisy.V.convertTo(vf, CV_32F);
    f->filter(vf, noisy.F, out);
    f->getFilteredFaceNormals(fn);
    ASSERT_EQ(fn.size(), Size(3, noisy.F.rows));
    EXPECT_EQ(fn.type(), CV_32FC1);
    for (int i = 0; i < fn.rows; i++)
        ASSERT_NEAR(cv::norm(fn.row(i)), 1.0, 1e-6) << "row " << i;
    f->setIterations(0);
    f->filter(vf, noisy.F, out);
    f->getFilteredFaceNormals(fn);
    EXPECT_TRUE(fn.empty());
}

}} // namespace opencv_test::<anonymous>
