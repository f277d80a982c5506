// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The trilateral mesh filter's two pipelines on a noisy torus of 20k, 100k (the size of the speed
// bar) and 500k triangles, and on a mesh of two parts at scales a thousand times apart. Quote
// ratios of medians measured in one process: a size to another, a pipeline to the other, the
// two-part mesh to its smaller part.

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

//! The torus with about @p faces triangles: an n x m grid with n = 1.25 m.
TorusMesh torusOf(int faces)
{
    const int m = cvRound(std::sqrt(faces / 2.5)), n = faces / (2 * m);
    return makeTorus(n, m);
}

//! The honest part of a sanity check without reference data: most of the noise is gone.
void expectDenoised(const Mat& clean, const Mat& noisy, const Mat& dst)
{
    const double before = cv::norm(noisy, clean, NORM_L2), after = cv::norm(dst, clean, NORM_L2);
    EXPECT_LT(after, 0.7 * before) << "L2 distance to the noise-free torus: input " << before << ", output " << after;
}

typedef tuple<int, int> Faces_Solver;
typedef TestBaseWithParam<Faces_Solver> TrilateralMesh;

PERF_TEST_P(TrilateralMesh, trilateralMeshFilter,
            Combine(Values(20000, 100000, 500000),
                    Values((int)TRILATERAL_MESH_SOLVER_CLOSED_FORM, (int)TRILATERAL_MESH_SOLVER_LEAST_SQUARES)))
{
    const int faces = get<0>(GetParam()), solver = get<1>(GetParam());
    const TorusMesh t = torusOf(faces);
    Mat dst(t.noisy.size(), t.noisy.type());

    declare.in(t.noisy, t.faces).out(dst).time(faces > 100000 ? 120 : 30);

    TEST_CYCLE() trilateralMeshFilter(t.noisy, t.faces, dst, 0, solver);

    expectDenoised(t.clean, t.noisy, dst);
    SANITY_CHECK_NOTHING();
}

// Two copies of the 20k torus, one a thousand times the other: each part is filtered at the
// scale of its own edges, so this takes twice the time of one part (see the 20k case), not the
// time of windows sized for the mean edge of both.
typedef TestBaseWithParam<int> TrilateralMeshTwoScales;

PERF_TEST_P(TrilateralMeshTwoScales, trilateralMeshFilter, Values((int)TRILATERAL_MESH_SOLVER_LEAST_SQUARES))
{
    const TorusMesh t = torusOf(20000);
    Mat clean, noisy, faces;
    vconcat(t.clean, t.clean * 1000.0, clean);
    vconcat(t.noisy, t.noisy * 1000.0, noisy);
    Mat shifted = t.faces + Scalar::all(t.clean.rows);
    vconcat(t.faces, shifted, faces);
    Mat dst(noisy.size(), noisy.type());

    declare.in(noisy, faces).out(dst).time(60);

    TEST_CYCLE() trilateralMeshFilter(noisy, faces, dst, 0, GetParam());

    expectDenoised(clean.rowRange(0, t.clean.rows), noisy.rowRange(0, t.clean.rows), dst.rowRange(0, t.clean.rows));
    SANITY_CHECK_NOTHING();
}

}} // namespace
