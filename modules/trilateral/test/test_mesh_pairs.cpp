// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The mesh filter with default parameters on three of the evaluation pairs (noisy input, clean
// ground truth, same connectivity): the default pipeline's mean face-normal error below that of a
// bilateral normal filter (Zheng et al. 2011, as bench/mesh_peers.cpp runs it), the closed form's
// below a third of the input's; no shrinkage, no more faces turned from the truth than in the
// input, no fold-over made by the filter. Skipped without the evaluation data.

#include "test_precomp.hpp"
#include "test_mesh_common.hpp"

namespace opencv_test { namespace {

using namespace mesh_test;

struct Scores
{
    double ea, ev;
    int turned;
};

Scores score(const Mesh& result, const Mesh& truth)
{
    const FaceData r = faceData(result), t = faceData(truth);
    Scores s{meanNormalError(result, truth), 0, 0};
    for (size_t f = 0; f < r.n.size(); f++)
        s.turned += r.n[f].dot(t.n[f]) < 0;
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++)
        minMaxLoc(truth.V.col(k), &lo[k], &hi[k]);
    const double diag = cv::norm(Vec3d(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
    for (int i = 0; i < result.V.rows; i++)
        s.ev += cv::norm(rowOf(result.V, i) - rowOf(truth.V, i));
    s.ev /= result.V.rows * diag;
    return s;
}

struct PairCase
{
    const char* name;
    double peerError;   //!< the bilateral normal filter's mean normal error on the pair, degrees
};

void PrintTo(const PairCase& c, std::ostream* os) { *os << c.name; }

class TrilateralMeshPairs : public testing::TestWithParam<PairCase> {};

TEST_P(TrilateralMeshPairs, default_parameters_denoise_without_shrinking)
{
    const std::string dir = sharedDataDir();
    if (dir.empty())
        GTEST_SKIP() << "evaluation data not found (TRILATERAL_SHARED_DIR)";
    const PairCase c = GetParam();
    const std::string base = dir + "/data/mesh/pairs/" + c.name;
    if (!cv::utils::fs::exists(base + "/Noisy.obj"))
        GTEST_SKIP() << base << " not found";
    const Mesh noisy = readMeshFile(base + "/Noisy.obj"), truth = readMeshFile(base + "/Original.obj");
    ASSERT_EQ(noisy.F.rows, truth.F.rows);
    ASSERT_EQ(cv::norm(noisy.F, truth.F, NORM_INF), 0.0);
    const Scores before = score(noisy, truth);

    for (int s : solvers())
    {
        SCOPED_TRACE(solverName(s));
        Mesh out{Mat(), noisy.F};
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, s);
        f->filter(noisy.V, noisy.F, out.V);
        const Scores after = score(out, truth);
        EXPECT_LT(after.ea, s == TRILATERAL_MESH_SOLVER_LEAST_SQUARES ? c.peerError : before.ea / 3);
        EXPECT_LT(after.ev, before.ev);
        EXPECT_LE(after.turned, before.turned);
        // No fold-over made by the filter: no face more than 90 degrees from both its input
        // orientation and its filtered normal.
        Mat fn;
        f->getFilteredFaceNormals(fn);
        ASSERT_EQ(fn.rows, noisy.F.rows);
        const FaceData r = faceData(out), in = faceData(noisy);
        int folds = 0;
        for (int k = 0; k < fn.rows; k++)
            folds += r.n[k].dot(rowOf(fn, k)) <= 0 && r.n[k].dot(in.n[k]) <= 0;
        EXPECT_EQ(folds, 0);
    }
}

// scripts/eval_mesh.py --pairs
TRILATERAL_INSTANTIATE_TEST_SUITE_P(Evaluation, TrilateralMeshPairs,
                                    testing::Values(PairCase{"gd_Fandisk0.3", 3.49},
                                                    PairCase{"gd_Fandisk0.7", 30.52},     // the most folds
                                                    PairCase{"gd_Twelve0.5Impulsive", 6.92}));

}} // namespace opencv_test::<anonymous>
