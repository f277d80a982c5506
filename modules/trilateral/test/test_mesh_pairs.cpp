// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The mesh filter with default parameters on two of the evaluation pairs (noisy input, clean
// ground truth, same connectivity): regression bounds on the mean face-normal error, no
// shrinkage, no more faces turned from the truth than in the input, no fold-over made by the
// filter. Skipped without the evaluation data.

#include "test_precomp.hpp"
#include "test_mesh_common.hpp"

#include <fstream>
#include <sstream>

namespace opencv_test { namespace {

using namespace mesh_test;

//! The "v" and "f" records of a triangle OBJ file (the evaluation pairs' format).
Mesh readObj(const std::string& path)
{
    std::ifstream in(path.c_str());
    CV_Assert(in.is_open());
    std::vector<Vec3d> v;
    std::vector<Vec3i> f;
    std::string line;
    while (std::getline(in, line))
    {
        std::istringstream ls(line);
        std::string tag;
        ls >> tag;
        if (tag == "v")
        {
            Vec3d p;
            ls >> p[0] >> p[1] >> p[2];
            v.push_back(p);
        }
        else if (tag == "f")
        {
            Vec3i t;
            for (int k = 0; k < 3; k++)
            {
                std::string corner;
                ls >> corner;
                const int i = std::stoi(corner.substr(0, corner.find('/')));
                t[k] = i > 0 ? i - 1 : (int)v.size() + i;
            }
            f.push_back(t);
        }
    }
    return Mesh{fromRows(v), fromRows(f)};
}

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
    double closedBound, ceresBound;   // mean normal error, degrees; measured in the comments below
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
    const Mesh noisy = readObj(base + "/Noisy.obj"), truth = readObj(base + "/Original.obj");
    ASSERT_EQ(noisy.F.rows, truth.F.rows);
    ASSERT_EQ(cv::norm(noisy.F, truth.F, NORM_INF), 0.0);
    const Scores before = score(noisy, truth);

    std::vector<int> solvers{TRILATERAL_MESH_SOLVER_CLOSED_FORM};
    if (stages::deriveMeshParams(noisy.V, noisy.F).solver == TRILATERAL_MESH_SOLVER_LEAST_SQUARES)
        solvers.push_back(TRILATERAL_MESH_SOLVER_LEAST_SQUARES);
    for (int s : solvers)
    {
        SCOPED_TRACE(s == TRILATERAL_MESH_SOLVER_LEAST_SQUARES ? "ceres" : "closed form");
        Mesh out{Mat(), noisy.F};
        Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, s);
        f->filter(noisy.V, noisy.F, out.V);
        const Scores after = score(out, truth);
        EXPECT_LT(after.ea, s == TRILATERAL_MESH_SOLVER_LEAST_SQUARES ? c.ceresBound : c.closedBound);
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

INSTANTIATE_TEST_CASE_P(Evaluation, TrilateralMeshPairs,
                        testing::Values(PairCase{"gd_Fandisk0.3", 8.0, 3.5},     // 6.9 / 2.5
                                        PairCase{"gd_Fandisk0.7", 13.5, 7.0},     // 12.4 / 6.3, the most folds
                                        PairCase{"gd_Twelve0.5Impulsive", 7.5, 3.0}));   // 6.2 / 2.0

}} // namespace opencv_test::<anonymous>
