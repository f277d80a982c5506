// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Bad meshes and bad arguments of the trilateral mesh filter: each either throws a cv::Exception
// that names the problem or gives the documented result.

#include "test_precomp.hpp"
#include "test_mesh_common.hpp"

namespace opencv_test { namespace {

using namespace mesh_test;

//! Runs f and returns the cv::Exception's message and code; fails when nothing is thrown.
template<typename F>
cv::Exception thrown(F f)
{
    try
    {
        f();
    }
    catch (const cv::Exception& e)
    {
        return e;
    }
    ADD_FAILURE() << "no cv::Exception";
    return cv::Exception();
}

Mat filtered(const Mesh& m, int solver = TRILATERAL_MESH_SOLVER_CLOSED_FORM)
{
    Mat out;
    trilateralMeshFilter(m.V, m.F, out, 0, solver);
    return out;
}

Mesh noisyCube(uint64 seed = 3) { return addNoiseAlongNormals(makeCube(6), 0.25, seed); }

Mesh withFaces(const Mesh& m, const std::vector<Vec3i>& extra)
{
    Mat F = m.F.clone();
    for (const Vec3i& f : extra)
        F.push_back(Mat(1, 3, CV_32S, (void*)f.val).clone());
    return Mesh{m.V, F};
}

TEST(TrilateralMeshBadInput, out_of_range_and_negative_indices)
{
    const Mesh m = noisyCube();
    const int n = m.V.rows;
    for (int bad : {n, n + 5, -1, -100})
    {
        SCOPED_TRACE(bad);
        Mesh b = withFaces(m, {Vec3i(0, 1, bad)});
        const cv::Exception err = thrown([&] { filtered(b); });
        EXPECT_EQ(err.code, Error::StsOutOfRange);
        EXPECT_NE(err.err.find("faces"), std::string::npos) << err.err;
        EXPECT_NE(err.err.find(std::to_string(bad)), std::string::npos) << err.err;
    }
}

TEST(TrilateralMeshBadInput, non_finite_coordinates_and_normals)
{
    const Mesh m = noisyCube();
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    {
        Mesh b{m.V.clone(), m.F};
        b.V.at<double>(7, 1) = bad;
        cv::Exception err = thrown([&] { filtered(b); });
        EXPECT_EQ(err.code, Error::StsBadArg);
        EXPECT_NE(err.err.find("vertices: row 7"), std::string::npos) << err.err;
        // float input too
        Mat vf;
        b.V.convertTo(vf, CV_32F);
        err = thrown([&] { Mat out; trilateralMeshFilter(vf, b.F, out); });
        EXPECT_EQ(err.code, Error::StsBadArg);

        Mat normals;
        stages::meshVertexNormals(m.V, m.F, normals);
        normals.at<double>(3, 0) = bad;
        err = thrown([&] { Mat out; trilateralMeshFilter(m.V, m.F, out, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM, normals); });
        EXPECT_NE(err.err.find("normals: row 3"), std::string::npos) << err.err;
    }
}

TEST(TrilateralMeshBadInput, wrong_layouts_and_types)
{
    const Mesh m = noisyCube();
    Mat out;
    cv::Exception err = thrown([&] { trilateralMeshFilter(m.V.colRange(0, 2), m.F, out); });
    EXPECT_EQ(err.code, Error::StsBadSize);
    EXPECT_NE(err.err.find("vertices must be N x 3"), std::string::npos) << err.err;
    Mat v8;
    m.V.convertTo(v8, CV_8U);
    err = thrown([&] { trilateralMeshFilter(v8, m.F, out); });
    EXPECT_EQ(err.code, Error::StsUnsupportedFormat);
    Mat f32;
    m.F.convertTo(f32, CV_32F);
    err = thrown([&] { trilateralMeshFilter(m.V, f32, out); });
    EXPECT_EQ(err.code, Error::StsUnsupportedFormat);
    EXPECT_NE(err.err.find("faces must be CV_32S"), std::string::npos) << err.err;
    err = thrown([&] { trilateralMeshFilter(m.V, m.F.colRange(0, 2), out); });
    EXPECT_NE(err.err.find("faces must be M x 3"), std::string::npos) << err.err;
    // Normals with the wrong number of rows.
    Mat normals;
    stages::meshVertexNormals(m.V, m.F, normals);
    err = thrown([&] { trilateralMeshFilter(m.V, m.F, out, 0, TRILATERAL_MESH_SOLVER_CLOSED_FORM, normals.rowRange(0, 5)); });
    EXPECT_EQ(err.code, Error::StsBadSize);
    EXPECT_NE(err.err.find("normals must have"), std::string::npos) << err.err;
}

TEST(TrilateralMeshBadInput, bad_parameters)
{
    const Mesh m = noisyCube();
    Mat out;
    EXPECT_THROW(trilateralMeshFilter(m.V, m.F, out, -1.0), cv::Exception);
    EXPECT_THROW(trilateralMeshFilter(m.V, m.F, out, std::numeric_limits<double>::quiet_NaN()), cv::Exception);
    EXPECT_THROW(trilateralMeshFilter(m.V, m.F, out, 0, 7), cv::Exception);
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter();
    EXPECT_THROW(f->setSigmaSpace(-0.1), cv::Exception);
    EXPECT_THROW(f->setBeta(0), cv::Exception);
    EXPECT_THROW(f->setBeta(1.5), cv::Exception);
    EXPECT_THROW(f->setTuning(5), cv::Exception);
    EXPECT_THROW(f->setIterations(-2), cv::Exception);
    EXPECT_THROW(f->setSolver(2), cv::Exception);
    EXPECT_THROW(f->setSigmaNormal(-1), cv::Exception);
    EXPECT_THROW(f->setRegionThreshold(std::numeric_limits<double>::infinity()), cv::Exception);
    EXPECT_THROW(f->setSigmaNormalRange(-1), cv::Exception);
    EXPECT_THROW(f->setSigmaDistance(-1), cv::Exception);
    EXPECT_THROW(f->setFitNormalWeight(-1), cv::Exception);
    EXPECT_THROW(f->setFitTangentWeight(-1), cv::Exception);
    EXPECT_THROW(f->setFitMembraneWeight(-1), cv::Exception);
    EXPECT_THROW(createTrilateralMeshFilter(-1), cv::Exception);
    // The noise estimate checks its mesh like the filter does.
    Mat badFaces = m.F.clone();
    badFaces.at<int>(2, 1) = m.V.rows;
    EXPECT_THROW(stages::estimateMeshNoise(m.V, badFaces), cv::Exception);
    EXPECT_THROW(stages::estimateMeshNoise(m.V.reshape(1, 1), m.F), cv::Exception);
    EXPECT_THROW(stages::removeMeshImpulses(m.V, badFaces, out), cv::Exception);
    EXPECT_THROW(stages::removeMeshImpulses(m.V.reshape(1, 1), m.F, out), cv::Exception);
    TrilateralMeshParams q = stages::deriveMeshParams(m.V, m.F);
    q.fitMembraneWeight = -1;
    EXPECT_THROW(stages::fitMeshToFaceNormals(m.V, m.F, Mat::zeros(m.F.rows, 3, CV_64F), m.V, out, q), cv::Exception);
    // A stage needs a usable sigma.
    Mat normals, smoothed;
    stages::meshVertexNormals(m.V, m.F, normals);
    EXPECT_THROW(stages::smoothMeshNormals(m.V, m.F, normals, smoothed, 0, 0.3, 1), cv::Exception);
    EXPECT_THROW(stages::trilateralMeshVertices(m.V, m.F, normals, out, noArray(), TrilateralMeshParams()), cv::Exception);
}

TEST(TrilateralMeshBadInput, fold_over_stages)
{
    const Mesh m = noisyCube();
    Mat T, out;
    stages::trilateralMeshFaceNormals(m.V, m.F, T, stages::deriveMeshParams(m.V, m.F));
    // Targets: one row per face.
    cv::Exception err = thrown([&] { stages::guardMeshFoldOvers(m.V, m.F, T.rowRange(0, 5), m.V, out); });
    EXPECT_EQ(err.code, Error::StsBadSize);
    EXPECT_NE(err.err.find("targetNormals must have"), std::string::npos) << err.err;
    err = thrown([&] { stages::relaxMeshFoldOvers(m.V, m.F, T.rowRange(0, 5), out); });
    EXPECT_NE(err.err.find("targetNormals must have"), std::string::npos) << err.err;
    Mat badT = T.clone();
    badT.at<double>(4, 2) = std::numeric_limits<double>::quiet_NaN();
    err = thrown([&] { stages::relaxMeshFoldOvers(m.V, m.F, badT, out); });
    EXPECT_EQ(err.code, Error::StsBadArg);
    EXPECT_NE(err.err.find("targetNormals: row 4"), std::string::npos) << err.err;
    // Moved positions: one finite row per vertex.
    err = thrown([&] { stages::guardMeshFoldOvers(m.V, m.F, T, m.V.rowRange(1, m.V.rows), out); });
    EXPECT_EQ(err.code, Error::StsBadSize);
    EXPECT_NE(err.err.find("moved must have"), std::string::npos) << err.err;
    Mat moved = m.V.clone();
    moved.at<double>(2, 1) = std::numeric_limits<double>::infinity();
    err = thrown([&] { stages::guardMeshFoldOvers(m.V, m.F, T, moved, out); });
    EXPECT_EQ(err.code, Error::StsBadArg);
    EXPECT_NE(err.err.find("moved: row 2"), std::string::npos) << err.err;
    err = thrown([&] { stages::guardMeshFoldOvers(m.V, m.F, T, m.V.colRange(0, 2), out); });
    EXPECT_NE(err.err.find("moved must be N x 3"), std::string::npos) << err.err;
    // Bad faces, as everywhere.
    const Mesh b = withFaces(m, {Vec3i(0, 1, m.V.rows)});
    err = thrown([&] { stages::relaxMeshFoldOvers(b.V, b.F, T, out); });
    EXPECT_EQ(err.code, Error::StsOutOfRange);
    // An empty mesh: nothing to do.
    out = Mat::ones(2, 3, CV_64F);
    EXPECT_EQ(stages::guardMeshFoldOvers(Mat(), Mat(), Mat(), Mat(), out), 0);
    EXPECT_TRUE(out.empty());
    out = Mat::ones(2, 3, CV_64F);
    EXPECT_EQ(stages::relaxMeshFoldOvers(Mat(), Mat(), Mat(), out), 0);
    EXPECT_TRUE(out.empty());
}

TEST(TrilateralMeshBadInput, empty_mesh)
{
    Mat out = Mat::ones(3, 3, CV_64F), normals = Mat::ones(3, 3, CV_64F);
    trilateralMeshFilter(Mat(), Mat(), out, 0, TRILATERAL_MESH_SOLVER_AUTO, noArray(), normals);
    EXPECT_TRUE(out.empty());
    EXPECT_TRUE(normals.empty());
    trilateralMeshFilter(Mat(0, 3, CV_32F), Mat(0, 3, CV_32S), out);
    EXPECT_TRUE(out.empty());
    // Faces without vertices name vertices that do not exist.
    const cv::Exception err = thrown([&] { trilateralMeshFilter(Mat(), Mat(1, 3, CV_32S, Scalar(0)), out); });
    EXPECT_EQ(err.code, Error::StsOutOfRange);
}

TEST(TrilateralMeshBadInput, vertices_without_faces_and_isolated_vertices)
{
    const Mesh m = noisyCube();
    Mat out, normals;
    // No faces at all: the input comes back, normals zero.
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    f->filter(m.V, Mat(), out, noArray(), normals);
    EXPECT_EQ(cv::norm(out, m.V, NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(normals, NORM_INF), 0.0);
    EXPECT_EQ(f->getStatistics().isolatedVertices, m.V.rows);
    // Isolated vertices among a mesh: unchanged, and the rest as without them.
    Mesh more{m.V.clone(), m.F};
    more.V.push_back(Mat((Mat_<double>(1, 3) << 0.1, 0.2, 0.3)));
    more.V.push_back(Mat((Mat_<double>(1, 3) << 5, 5, 5)));
    for (int s : {(int)TRILATERAL_MESH_SOLVER_CLOSED_FORM, (int)TRILATERAL_MESH_SOLVER_AUTO})
    {
        f->setSolver(s);
        Mat given = Mat::zeros(more.V.rows, 3, CV_64F);
        given.at<double>(more.V.rows - 1, 0) = 2.0;
        f->filter(more.V, more.F, out, given, normals);
        EXPECT_EQ(f->getStatistics().isolatedVertices, 2);
        EXPECT_EQ(cv::norm(out.rowRange(m.V.rows, more.V.rows), more.V.rowRange(m.V.rows, more.V.rows), NORM_INF), 0.0);
        EXPECT_EQ(cv::norm(out.rowRange(0, m.V.rows), filtered(m, f->getUsedParams().solver), NORM_INF), 0.0);
        // Output normals of isolated vertices: the given one normalised, or zero.
        EXPECT_EQ(rowOf(normals, more.V.rows - 1), Vec3d(1, 0, 0));
        EXPECT_EQ(rowOf(normals, more.V.rows - 2), Vec3d(0, 0, 0));
    }
}

TEST(TrilateralMeshBadInput, repeated_index_and_duplicate_faces_are_ignored)
{
    const Mesh m = noisyCube();
    const Vec3i f0(m.F.at<int>(0, 0), m.F.at<int>(0, 1), m.F.at<int>(0, 2));
    const Vec3i f9(m.F.at<int>(9, 0), m.F.at<int>(9, 1), m.F.at<int>(9, 2));
    const Mesh bad = withFaces(m, {Vec3i(f0[0], f0[0], f0[1]), Vec3i(f9[1], f9[2], f9[0]), Vec3i(f0[2], f0[1], f0[0]),
                                   Vec3i(3, 3, 3)});
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_AUTO);
    Mat a, b;
    f->filter(m.V, m.F, a);
    f->filter(bad.V, bad.F, b);
    EXPECT_EQ(cv::norm(a, b, NORM_INF), 0.0);
    const TrilateralMeshStatistics s = f->getStatistics();
    EXPECT_EQ(s.faces, m.F.rows + 4);
    EXPECT_EQ(s.repeatedIndexFaces, 2);
    EXPECT_EQ(s.duplicateFaces, 2);   // a rotation of face 9 and face 0 reversed
    EXPECT_EQ(s.nonManifoldEdges, 0);
    EXPECT_EQ(s.boundaryEdges, 0);
}

// A face of zero area in the input has no normal: it takes no part, the rest is filtered as
// without it, and its vertex that belongs to no other face keeps its position.
TEST(TrilateralMeshBadInput, zero_area_faces)
{
    const Mesh m = noisyCube();
    Mesh bad{m.V.clone(), m.F};
    const int a = m.F.at<int>(0, 0), b = m.F.at<int>(0, 1);
    const Vec3d mid = (rowOf(m.V, a) + rowOf(m.V, b)) * 0.5;
    bad.V.push_back(Mat(1, 3, CV_64F, (void*)mid.val).clone());
    bad = withFaces(bad, {Vec3i(a, m.V.rows, b)});
    Ptr<TrilateralMeshFilter> f = createTrilateralMeshFilter(0, TRILATERAL_MESH_SOLVER_AUTO);
    Mat ref, out;
    f->filter(m.V, m.F, ref);
    f->filter(bad.V, bad.F, out);
    const TrilateralMeshStatistics s = f->getStatistics();
    EXPECT_EQ(s.zeroAreaFaces, 1);
    EXPECT_EQ(s.nonManifoldEdges, 0);
    EXPECT_EQ(s.isolatedVertices, 1);
    EXPECT_EQ(rowOf(out, m.V.rows), mid);
    EXPECT_EQ(cv::norm(out.rowRange(0, m.V.rows), ref, NORM_INF), 0.0);
}

// Three noisy flat sheets sharing one edge (a non-manifold "book"): every sheet becomes flat and
// the spine stays where it was.
TEST(TrilateralMeshBadInput, non_manifold_edges)
{
    const int n = 9;
    std::vector<Vec3d> v;
    std::vector<Vec3i> f;
    // Spine along x at y = z = 0; sheets in the directions 0, 120 and 240 degrees around it.
    std::vector<int> spine;
    for (int i = 0; i < n; i++)
    {
        spine.push_back((int)v.size());
        v.push_back(Vec3d(i, 0, 0));
    }
    std::vector<Vec3d> dirs;
    for (int k = 0; k < 3; k++)
    {
        const double t = k * 2 * CV_PI / 3;
        const Vec3d d(0, std::cos(t), std::sin(t));
        dirs.push_back(d);
        std::vector<int> prev = spine;
        for (int j = 1; j < n; j++)
        {
            std::vector<int> row;
            for (int i = 0; i < n; i++)
            {
                row.push_back((int)v.size());
                v.push_back(Vec3d(i, 0, 0) + d * j);
            }
            for (int i = 0; i + 1 < n; i++)
            {
                f.push_back(Vec3i(prev[i], prev[i + 1], row[i + 1]));
                f.push_back(Vec3i(prev[i], row[i + 1], row[i]));
            }
            prev = row;
        }
    }
    Mesh clean{fromRows(v), fromRows(f)};
    Mesh noisy{clean.V.clone(), clean.F};
    RNG rng(5);
    // Noise across each sheet (not on the spine, whose direction across is ambiguous).
    for (int k = 0; k < 3; k++)
    {
        const Vec3d across = Vec3d(1, 0, 0).cross(dirs[k]);
        for (int j = 1; j < n; j++)
            for (int i = 0; i < n; i++)
            {
                const int idx = n + (k * (n - 1) + (j - 1)) * n + i;
                const double e = rng.gaussian(0.25);
                for (int c = 0; c < 3; c++)
                    noisy.V.at<double>(idx, c) += e * across[c];
            }
    }
    for (int s : {(int)TRILATERAL_MESH_SOLVER_CLOSED_FORM, (int)TRILATERAL_MESH_SOLVER_AUTO})
    {
        SCOPED_TRACE(s);
        Ptr<TrilateralMeshFilter> flt = createTrilateralMeshFilter(0, s);
        Mat out;
        flt->filter(noisy.V, noisy.F, out);
        EXPECT_EQ(flt->getStatistics().nonManifoldEdges, n - 1);
        EXPECT_EQ(flt->getStatistics().boundaryEdges, 3 * (2 * (n - 1) + (n - 1)));
        const Mesh res{out, clean.F};
        EXPECT_LT(meanNormalError(res, clean), 0.5 * meanNormalError(noisy, clean));
        // The spine does not move far.
        EXPECT_LT(cv::norm(out.rowRange(0, n), clean.V.rowRange(0, n), NORM_INF), 0.5);
    }
}

}} // namespace opencv_test::<anonymous>
