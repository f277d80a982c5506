// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The trilateral mesh filter's two pipelines on a noisy torus of 20k and 100k triangles (the size
// of the speed bar). Quote the ratio of the two medians, or of a size to the other: both run in
// this one process.

#include "perf_precomp.hpp"

namespace opencv_test { namespace {

struct TorusMesh
{
    Mat clean, noisy, faces;
};

//! A torus of 2 n m triangles (radii 3 and 1) and a copy with Gaussian noise of 0.3 mean edge
//! lengths along the normals: the noise level of the evaluation pairs.
TorusMesh makeTorus(int n, int m)
{
    TorusMesh t;
    t.clean.create(n * m, 3, CV_64F);
    Mat normals(n * m, 3, CV_64F);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++)
        {
            const double u = 2 * CV_PI * i / n, w = 2 * CV_PI * j / m;
            double* p = t.clean.ptr<double>(i * m + j);
            double* q = normals.ptr<double>(i * m + j);
            p[0] = (3 + std::cos(w)) * std::cos(u);
            p[1] = (3 + std::cos(w)) * std::sin(u);
            p[2] = std::sin(w);
            q[0] = std::cos(w) * std::cos(u);
            q[1] = std::cos(w) * std::sin(u);
            q[2] = std::sin(w);
        }
    t.faces.create(2 * n * m, 3, CV_32S);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++)
        {
            const int a = i * m + j, b = ((i + 1) % n) * m + j;
            const int c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
            int* f = t.faces.ptr<int>(2 * a);
            f[0] = a; f[1] = b; f[2] = c;
            f[3] = a; f[4] = c; f[5] = d;
        }
    const double edge = 2 * CV_PI * 3 / n;   // about the mean edge length for n ~ 1.25 m
    Mat noise(n * m, 1, CV_64F);
    RNG rng(0x3e54);
    rng.fill(noise, RNG::NORMAL, 0.0, 0.3 * edge);
    t.noisy = t.clean.clone();
    for (int k = 0; k < 3; k++)
        t.noisy.col(k) += noise.mul(normals.col(k));
    return t;
}

//! The honest part of a sanity check without reference data: most of the noise is gone.
void expectDenoised(const TorusMesh& t, const Mat& dst)
{
    const double before = cv::norm(t.noisy, t.clean, NORM_L2), after = cv::norm(dst, t.clean, NORM_L2);
    EXPECT_LT(after, 0.7 * before) << "L2 distance to the noise-free torus: input " << before << ", output " << after;
}

typedef tuple<int, int> Faces_Solver;
typedef TestBaseWithParam<Faces_Solver> TrilateralMesh;

PERF_TEST_P(TrilateralMesh, trilateralMeshFilter,
            Combine(Values(20000, 100000),
                    Values((int)TRILATERAL_MESH_SOLVER_CLOSED_FORM, (int)TRILATERAL_MESH_SOLVER_CERES)))
{
    const int faces = get<0>(GetParam()), solver = get<1>(GetParam());
    // n x m grid with n = 1.25 m and 2 n m = faces.
    const int m = cvRound(std::sqrt(faces / 2.5)), n = faces / (2 * m);
    const TorusMesh t = makeTorus(n, m);
    if (solver == TRILATERAL_MESH_SOLVER_CERES &&
        stages::deriveMeshParams(t.noisy, t.faces).solver != TRILATERAL_MESH_SOLVER_CERES)
        throw SkipTestException("built without Ceres");
    Mat dst(t.noisy.size(), t.noisy.type());

    declare.in(t.noisy, t.faces).out(dst).time(solver == TRILATERAL_MESH_SOLVER_CERES ? 60 : 20);

    TEST_CYCLE() trilateralMeshFilter(t.noisy, t.faces, dst, 0, solver);

    expectDenoised(t, dst);
    SANITY_CHECK_NOTHING();
}

}} // namespace
