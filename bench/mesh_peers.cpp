// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The mesh denoisers that scripts/eval_mesh.py compares: this module's filter and two peers, the
// bilateral normal filter of Zheng et al. 2011 (written here from the paper) and OpenMesh's
// Laplacian smoother, each with its published or documented settings. One run per call:
//
//   trilateral_mesh_peers METHOD INPUT OUTPUT [--threads=T]
//
// METHOD: trilateral (the module's defaults), trilateral-closed (its closed form),
// bilateral-normal, openmesh-laplace. Prints the filter's wall-clock time ("ms=...").

#include "../samples/mesh_io.hpp"
#include "../samples/sample_utils.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Smoother/JacobiLaplaceSmootherT.hh>

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/trilateral.hpp>

#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace {

namespace tri = cv::trilateral;

struct Tri
{
    std::vector<cv::Vec3d> X;
    std::vector<cv::Vec3i> F;
};

Tri fromMats(const cv::Mat& V, const cv::Mat& F)
{
    Tri m;
    m.X.resize(V.rows);
    for (int i = 0; i < V.rows; i++)
        m.X[i] = cv::Vec3d(V.ptr<double>(i));
    m.F.resize(F.rows);
    for (int f = 0; f < F.rows; f++)
        m.F[f] = cv::Vec3i(F.ptr<int>(f));
    return m;
}

cv::Mat toMat(const std::vector<cv::Vec3d>& X)
{
    cv::Mat m((int)X.size(), 3, CV_64F);
    for (size_t i = 0; i < X.size(); i++)
        for (int k = 0; k < 3; k++)
            m.at<double>((int)i, k) = X[i][k];
    return m;
}

/** Bilateral normal filtering, the local iterative scheme of Zheng, Fu, Au and Tai, "Bilateral
Normal Filtering for Mesh Denoising", IEEE TVCG 17(10), 2011, with the settings of the
implementation that accompanies Zhang et al. 2015 (guided mesh normal filtering), which produced
the comparison figures quoted in the issue tracker: neighbours are the faces sharing a vertex
with the face, sigma_c the mean distance between the centroids of faces sharing an edge,
sigma_s 0.35, 20 normal iterations, then 10 iterations of the vertex update of Eq. 12 (Sun et al.
2007), boundary vertices fixed. */
std::vector<cv::Vec3d> bilateralNormalFilter(const Tri& m)
{
    const int nv = (int)m.X.size(), nf = (int)m.F.size();
    const double sigmaS = 0.35;
    const int normalIterations = 20, vertexIterations = 10;
    std::vector<std::vector<int> > vf(nv);
    for (int f = 0; f < nf; f++)
        for (int k = 0; k < 3; k++)
            vf[m.F[f][k]].push_back(f);
    // Boundary vertices: on an edge of one face.
    std::vector<uchar> boundary(nv, 0);
    std::vector<std::vector<int> > edgeFaces;   // faces sharing an edge with each face
    edgeFaces.resize(nf);
    for (int v = 0; v < nv; v++)
    {
        // For each edge (v, w) with v < w, the faces around v that hold w.
        std::vector<std::pair<int, int> > ends;
        for (int f : vf[v])
            for (int k = 0; k < 3; k++)
            {
                const int w = m.F[f][k];
                if (w > v)
                    ends.push_back(std::make_pair(w, f));
            }
        std::sort(ends.begin(), ends.end());
        for (size_t i = 0; i < ends.size();)
        {
            size_t j = i;
            while (j < ends.size() && ends[j].first == ends[i].first)
                j++;
            if (j - i == 1)
                boundary[v] = boundary[ends[i].first] = 1;
            for (size_t a = i; a < j; a++)
                for (size_t b = i; b < j; b++)
                    if (a != b)
                        edgeFaces[ends[a].second].push_back(ends[b].second);
            i = j;
        }
    }
    std::vector<std::vector<int> > ring(nf);   // faces sharing a vertex with each face
    for (int f = 0; f < nf; f++)
    {
        std::set<int> s;
        for (int k = 0; k < 3; k++)
            for (int g : vf[m.F[f][k]])
                if (g != f)
                    s.insert(g);
        ring[f].assign(s.begin(), s.end());
    }

    std::vector<cv::Vec3d> X = m.X, n(nf), c(nf);
    std::vector<double> area(nf);
    auto geometry = [&]() {
        for (int f = 0; f < nf; f++)
        {
            const cv::Vec3d &a = X[m.F[f][0]], &b = X[m.F[f][1]], &d = X[m.F[f][2]];
            const cv::Vec3d cr = (b - a).cross(d - a);
            const double len = cv::norm(cr);
            n[f] = len > 0 ? cr * (1.0 / len) : cv::Vec3d();
            area[f] = 0.5 * len;
            c[f] = (a + b + d) * (1.0 / 3.0);
        }
    };
    geometry();
    double sigmaC = 0;
    size_t pairs = 0;
    for (int f = 0; f < nf; f++)
        for (int g : edgeFaces[f])
        {
            sigmaC += cv::norm(c[f] - c[g]);
            pairs++;
        }
    sigmaC = pairs ? sigmaC / (double)pairs : 1.0;

    std::vector<cv::Vec3d> filtered(nf);
    for (int it = 0; it < normalIterations; it++)
    {
        cv::parallel_for_(cv::Range(0, nf), [&](const cv::Range& r) {
            for (int f = r.start; f < r.end; f++)
            {
                cv::Vec3d s;
                for (int g : ring[f])
                {
                    const double dc = cv::norm(c[f] - c[g]), dn = cv::norm(n[f] - n[g]);
                    s += n[g] * (area[g] * std::exp(-0.5 * dc * dc / (sigmaC * sigmaC)) *
                                 std::exp(-0.5 * dn * dn / (sigmaS * sigmaS)));
                }
                const double len = cv::norm(s);
                filtered[f] = len > 0 ? s * (1.0 / len) : n[f];
            }
        });
        n.swap(filtered);
    }
    // Vertex update: each vertex moves towards the planes of its faces' filtered normals
    // through their centroids.
    std::vector<cv::Vec3d> next(nv);
    for (int it = 0; it < vertexIterations; it++)
    {
        for (int f = 0; f < nf; f++)
            c[f] = (X[m.F[f][0]] + X[m.F[f][1]] + X[m.F[f][2]]) * (1.0 / 3.0);
        cv::parallel_for_(cv::Range(0, nv), [&](const cv::Range& r) {
            for (int v = r.start; v < r.end; v++)
            {
                next[v] = X[v];
                if (boundary[v] || vf[v].empty())
                    continue;
                cv::Vec3d d;
                for (int f : vf[v])
                    d += n[f] * n[f].dot(c[f] - X[v]);
                next[v] = X[v] + d * (1.0 / (double)vf[v].size());
            }
        });
        X.swap(next);
    }
    return X;
}

//! OpenMesh's default traits with double-precision points, so that vertices the smoother does not
//! move keep their input exactly.
struct DoubleTraits : public OpenMesh::DefaultTraits
{
    typedef OpenMesh::Vec3d Point;
    typedef OpenMesh::Vec3d Normal;
};

/** OpenMesh's JacobiLaplaceSmootherT as its documentation shows it: tangential and normal
components, C0 continuity, 3 steps, no local error bound (the default). Faces that OpenMesh's
half-edge mesh rejects (non-manifold) take no part. */
std::vector<cv::Vec3d> openMeshLaplace(const Tri& m)
{
    typedef OpenMesh::TriMesh_ArrayKernelT<DoubleTraits> Mesh;
    typedef OpenMesh::Smoother::JacobiLaplaceSmootherT<Mesh> Smoother;
    Mesh mesh;
    std::vector<Mesh::VertexHandle> vh;
    for (const cv::Vec3d& p : m.X)
        vh.push_back(mesh.add_vertex(Mesh::Point(p[0], p[1], p[2])));
    for (const cv::Vec3i& f : m.F)
        mesh.add_face(vh[f[0]], vh[f[1]], vh[f[2]]);
    Smoother smoother(mesh);
    smoother.initialize(Smoother::Tangential_and_Normal, Smoother::C0);
    smoother.smooth(3);
    std::vector<cv::Vec3d> X(m.X.size());
    for (size_t i = 0; i < m.X.size(); i++)
    {
        const Mesh::Point& p = mesh.point(vh[i]);
        X[i] = cv::Vec3d(p[0], p[1], p[2]);
    }
    return X;
}

int run(int argc, char** argv)
{
    const char* keys =
        "{@method  |    | trilateral, trilateral-closed, bilateral-normal or openmesh-laplace}"
        "{@input   |    | input mesh (.obj, .off, .ply)}"
        "{@output  |    | output mesh, same vertex order and faces}"
        "{threads  | -1 | worker threads (cv::setNumThreads); -1 leaves OpenCV's default}"
        "{help h   |    | show this help}";
    cv::CommandLineParser parser(argc, argv, keys);
    parser.about("Mesh denoisers for the evaluation: this module and its peers.");
    const std::string method = parser.get<std::string>("@method");
    const std::string input = parser.get<std::string>("@input"), output = parser.get<std::string>("@output");
    if (parser.has("help") || !parser.check() || input.empty() || output.empty())
    {
        parser.printMessage();
        return parser.has("help") ? 0 : 2;
    }
    if (parser.get<int>("threads") >= 0)
        cv::setNumThreads(parser.get<int>("threads"));
    mesh_io::Mesh mesh = mesh_io::read(input);
    const cv::Mat faces = mesh_io::triangulate(mesh.polygons);
    const int64 t0 = cv::getTickCount();
    cv::Mat out;
    if (method == "trilateral" || method == "trilateral-closed")
    {
        const int solver = method == "trilateral" ? tri::TRILATERAL_MESH_SOLVER_AUTO : tri::TRILATERAL_MESH_SOLVER_CLOSED_FORM;
        tri::trilateralMeshFilter(mesh.vertices, faces, out, 0, solver);
    }
    else if (method == "bilateral-normal")
        out = toMat(bilateralNormalFilter(fromMats(mesh.vertices, faces)));
    else if (method == "openmesh-laplace")
        out = toMat(openMeshLaplace(fromMats(mesh.vertices, faces)));
    else
    {
        std::cerr << "unknown method '" << method << "'\n";
        return 2;
    }
    const double ms = (cv::getTickCount() - t0) * 1000.0 / cv::getTickFrequency();
    mesh.vertices = out;
    mesh.normals.release();
    mesh_io::write(output, mesh);
    std::cout << "ms=" << ms << "\n";
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return sample::runMain(argc, argv, run);
}
