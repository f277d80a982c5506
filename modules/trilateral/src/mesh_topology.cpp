// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#include "precomp.hpp"
#include "mesh_topology.hpp"

#include <numeric>

namespace cv {
namespace trilateral {
namespace mesh {

namespace {

//! Rows of an (n x 3) one-channel or (n x 1 / 1 x n) three-channel matrix as a continuous n x 3
//! one-channel matrix; an empty Mat when the layout is another.
Mat asRows3(const Mat& m)
{
    Mat r;
    if (m.dims == 2 && m.channels() == 1 && m.cols == 3)
        r = m;
    else if (m.dims == 2 && m.channels() == 3 && (m.cols == 1 || m.rows == 1))
        r = m.reshape(1, (int)m.total());
    else
        return Mat();
    return r.isContinuous() ? r : r.clone();
}

//! Compressed lists from the (owner, item) pairs that visit(emit) emits, in their order: visit
//! runs twice, to count and to fill, so that no list of pairs is stored.
template<typename Visit>
void buildAdjacency(int n, const Visit& visit, Adjacency& a)
{
    a.start.assign((size_t)n + 1, 0);
    visit([&](int owner, int) { a.start[owner + 1]++; });
    std::partial_sum(a.start.begin(), a.start.end(), a.start.begin());
    a.items.resize(a.start[n]);
    std::vector<int> fill(a.start.begin(), a.start.end() - 1);
    visit([&](int owner, int item) { a.items[fill[owner]++] = item; });
}

} // namespace

Mat pointsAsRows(InputArray pointsArr, const char* name)
{
    const Mat m = pointsArr.getMat();
    if (m.empty())
        return Mat();
    const int depth = m.depth();
    if (depth != CV_32F && depth != CV_64F)
        CV_Error_(Error::StsUnsupportedFormat, ("%s must be CV_32F or CV_64F, got %s", name, typeToString(m.type()).c_str()));
    const Mat r = asRows3(m);
    if (r.empty())
        CV_Error_(Error::StsBadSize, ("%s must be N x 3 (one channel) or N x 1 / 1 x N (three channels), got %d x %d with %d channel(s)",
                                      name, m.rows, m.cols, m.channels()));
    return r;
}

void readPoints(InputArray pointsArr, const char* name, std::vector<Vec3d>& out)
{
    const Mat r = pointsAsRows(pointsArr, name);
    out.resize(r.rows);
    for (int i = 0; i < r.rows; i++)
    {
        Vec3d& p = out[i];
        if (r.depth() == CV_64F)
            p = Vec3d(r.ptr<double>(i));
        else
            p = Vec3d(r.ptr<float>(i)[0], r.ptr<float>(i)[1], r.ptr<float>(i)[2]);
        if (!(impl::isFinite(p[0]) && impl::isFinite(p[1]) && impl::isFinite(p[2])))
            CV_Error_(Error::StsBadArg, ("%s: row %d is not finite; every coordinate must be a finite number", name, i));
    }
}

void writePoints(const std::vector<Vec3d>& P, InputArray like, OutputArray dst)
{
    const Mat m = like.getMat();
    dst.create(m.rows, m.cols, m.type());
    Mat d = dst.getMat();
    Mat r = d.channels() == 3 ? d.reshape(1, (int)d.total()) : d;
    CV_Assert(r.rows == (int)P.size() && r.cols == 3);
    for (int i = 0; i < r.rows; i++)
    {
        if (r.depth() == CV_64F)
        {
            double* p = r.ptr<double>(i);
            p[0] = P[i][0]; p[1] = P[i][1]; p[2] = P[i][2];
        }
        else
        {
            float* p = r.ptr<float>(i);
            p[0] = (float)P[i][0]; p[1] = (float)P[i][1]; p[2] = (float)P[i][2];
        }
    }
}

bool faceNormal(const Vec3d& a, const Vec3d& b, const Vec3d& c, Vec3d& n, double& area)
{
    const Vec3d cr = (b - a).cross(c - a);
    const double len = cv::norm(cr);
    // Zero area to the precision of the coordinates (|cr| is |ab| |ac| sin of the angle at a).
    const double longest2 = std::max(std::max(normL2Sqr<double, double>((b - a).val, 3),
                                              normL2Sqr<double, double>((c - b).val, 3)),
                                     normL2Sqr<double, double>((a - c).val, 3));
    if (!(len > 1e-12 * longest2))
        return false;
    n = cr * (1.0 / len);
    area = 0.5 * len;
    return true;
}

Topology buildTopology(InputArray facesArr, const std::vector<Vec3d>& X)
{
    Topology t;
    const int numVertices = (int)X.size();
    t.numVertices = numVertices;
    const Mat m = facesArr.getMat();
    if (!m.empty())
    {
        if (m.depth() != CV_32S)
            CV_Error_(Error::StsUnsupportedFormat, ("faces must be CV_32S, got %s", typeToString(m.type()).c_str()));
        const Mat r = asRows3(m);
        if (r.empty())
            CV_Error_(Error::StsBadSize, ("faces must be M x 3 (one channel) or M x 1 / 1 x M (three channels) vertex indices, got %d x %d with %d channel(s)",
                                          m.rows, m.cols, m.channels()));
        t.faces.resize(r.rows);
        for (int f = 0; f < r.rows; f++)
        {
            const int* p = r.ptr<int>(f);
            for (int k = 0; k < 3; k++)
                if (p[k] < 0 || p[k] >= numVertices)
                    CV_Error_(Error::StsOutOfRange, ("faces: row %d has vertex index %d, outside [0, %d) (indices count the rows of vertices from 0)",
                                                     f, p[k], numVertices));
            t.faces[f] = Vec3i(p[0], p[1], p[2]);
        }
    }
    const int nf = (int)t.faces.size();

    // Faces that repeat an index, or have no area in the input, are inactive.
    t.active.assign(nf, 1);
    for (int f = 0; f < nf; f++)
    {
        const Vec3i& v = t.faces[f];
        Vec3d n;
        double area;
        if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
        {
            t.active[f] = 0;
            t.repeatedIndexFaces++;
        }
        else if (!faceNormal(X[v[0]], X[v[1]], X[v[2]], n, area))
        {
            t.active[f] = 0;
            t.zeroAreaFaces++;
        }
    }

    // Edges grouped by their lower vertex: for each vertex a, the (b, face) pairs of the edges
    // (a, b) with a < b, sorted by b then face. The lists are short, so sorting them is linear.
    struct Half { int b, f; };
    std::vector<Half> half;
    {
        std::vector<int> cnt(numVertices + 1, 0);
        for (int f = 0; f < nf; f++)
            if (t.active[f])
                for (int k = 0; k < 3; k++)
                    cnt[std::min(t.faces[f][k], t.faces[f][(k + 1) % 3]) + 1]++;
        std::partial_sum(cnt.begin(), cnt.end(), cnt.begin());
        half.resize(cnt[numVertices]);
        std::vector<int> fill(cnt.begin(), cnt.end() - 1);
        for (int f = 0; f < nf; f++)
            if (t.active[f])
                for (int k = 0; k < 3; k++)
                {
                    const int a = t.faces[f][k], b = t.faces[f][(k + 1) % 3];
                    half[fill[std::min(a, b)]++] = Half{std::max(a, b), f};
                }
        for (int a = 0; a < numVertices; a++)
            std::sort(half.begin() + cnt[a], half.begin() + cnt[a + 1],
                      [](const Half& x, const Half& y) { return x.b != y.b ? x.b < y.b : x.f < y.f; });

        // A face is a duplicate when an earlier face has the same three vertices: it then shares
        // its edge (lower, middle) with that face; compare the third vertices.
        auto third = [&](int f, int a, int b) {
            const Vec3i& v = t.faces[f];
            return v[0] + v[1] + v[2] - a - b;
        };
        for (int a = 0; a < numVertices; a++)
            for (int i = cnt[a]; i < cnt[a + 1]; i++)
            {
                const Half& h = half[i];
                if (!t.active[h.f])
                    continue;
                Vec3i s = t.faces[h.f];
                std::sort(s.val, s.val + 3);
                if (s[0] != a || s[1] != h.b)
                    continue;   // check each face once, through its edge (lowest, middle)
                for (int j = cnt[a]; j < i && half[j].b <= h.b; j++)
                    if (half[j].b == h.b && t.active[half[j].f] && third(half[j].f, a, h.b) == s[2])
                    {
                        t.active[h.f] = 0;
                        t.duplicateFaces++;
                        break;
                    }
            }

        // Edges: the runs of equal b in each vertex's list that hold an active face.
        auto forEachEdge = [&](auto body) {
            for (int a = 0; a < numVertices; a++)
                for (int i = cnt[a]; i < cnt[a + 1];)
                {
                    int j = i, n = 0;
                    for (; j < cnt[a + 1] && half[j].b == half[i].b; j++)
                        n += t.active[half[j].f];
                    if (n > 0)
                        body(a, half[i].b, i, j, n);
                    i = j;
                }
        };
        t.onIrregularEdge.assign(numVertices, 0);
        forEachEdge([&](int a, int b, int, int, int n) {
            t.edgeList.push_back(Vec2i(a, b));
            if (n == 1)
                t.boundaryEdges++;
            else if (n > 2)
                t.nonManifoldEdges++;
            if (n != 2)
                t.onIrregularEdge[a] = t.onIrregularEdge[b] = 1;
        });
        buildAdjacency(numVertices, [&](auto emit) {
            for (const Vec2i& e : t.edgeList)
            {
                emit(e[0], e[1]);
                emit(e[1], e[0]);
            }
        }, t.vertexVertices);
        // Every two faces on an edge are adjacent, at non-manifold edges too.
        buildAdjacency(nf, [&](auto emit) {
            forEachEdge([&](int, int, int i, int j, int) {
                for (int p = i; p < j; p++)
                    for (int q = i; q < j; q++)
                        if (p != q && t.active[half[p].f] && t.active[half[q].f])
                            emit(half[p].f, half[q].f);
            });
        }, t.faceFaces);
    }
    // Neighbours in increasing order (the lists are short): traversals, and so results, do not
    // depend on the order in which the pairs were found.
    for (int v = 0; v < numVertices; v++)
        std::sort(t.vertexVertices.items.begin() + t.vertexVertices.start[v],
                  t.vertexVertices.items.begin() + t.vertexVertices.start[v + 1]);
    for (int f = 0; f < nf; f++)
        std::sort(t.faceFaces.items.begin() + t.faceFaces.start[f],
                  t.faceFaces.items.begin() + t.faceFaces.start[f + 1]);
    // Faces around each vertex in increasing order.
    buildAdjacency(numVertices, [&](auto emit) {
        for (int f = 0; f < nf; f++)
            if (t.active[f])
                for (int k = 0; k < 3; k++)
                    emit(t.faces[f][k], f);
    }, t.vertexFaces);
    for (int v = 0; v < numVertices; v++)
        if (t.vertexFaces.count(v) == 0)
            t.isolatedVertices++;
    return t;
}

void computeFaceGeometry(const Topology& topo, const std::vector<Vec3d>& X, FaceGeometry& g)
{
    const int nf = (int)topo.faces.size();
    g.normal.resize(nf);
    g.centroid.resize(nf);
    g.area.resize(nf);
    g.valid.resize(nf);
    // Face by face: the same for any number of threads.
    parallel_for_(Range(0, nf), [&](const Range& r) {
        for (int f = r.start; f < r.end; f++)
        {
            const Vec3i& v = topo.faces[f];
            const Vec3d &a = X[v[0]], &b = X[v[1]], &c = X[v[2]];
            g.centroid[f] = (a + b + c) * (1.0 / 3.0);
            g.normal[f] = Vec3d();
            g.area[f] = 0.0;
            g.valid[f] = topo.active[f] && faceNormal(a, b, c, g.normal[f], g.area[f]);
        }
    }, std::max(1, std::min(nf / 4096, 16)));
}

void areaWeightedVertexNormals(const Topology& topo, const FaceGeometry& g, const std::vector<Vec3d>& faceNormals,
                               std::vector<Vec3d>& n)
{
    const int nv = topo.numVertices;
    n.resize(nv);
    parallel_for_(Range(0, nv), [&](const Range& r) {
        for (int v = r.start; v < r.end; v++)
        {
            Vec3d s;
            for (const int* f = topo.vertexFaces.begin(v); f != topo.vertexFaces.end(v); ++f)
                if (g.valid[*f])
                    s += faceNormals[*f] * g.area[*f];
            const double len = norm(s);
            n[v] = len > 0 ? s * (1.0 / len) : Vec3d();
        }
    }, std::max(1, std::min(nv / 4096, 16)));
}

double meanEdgeLength(const Topology& topo, const FaceGeometry& g, const std::vector<Vec3d>& X)
{
    double s = 0;
    size_t n = 0;
    for (size_t f = 0; f < topo.faces.size(); f++)
    {
        if (!g.valid[f])
            continue;
        const Vec3i& v = topo.faces[f];
        s += norm(X[v[0]] - X[v[1]]) + norm(X[v[1]] - X[v[2]]) + norm(X[v[2]] - X[v[0]]);
        n += 3;
    }
    return n ? s / (double)n : 0.0;
}

}}} // namespace cv::trilateral::mesh
