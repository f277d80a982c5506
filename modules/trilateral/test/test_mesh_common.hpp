// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Synthetic meshes and measurements for the mesh filter's tests.

#ifndef OPENCV_TRILATERAL_TEST_MESH_COMMON_HPP
#define OPENCV_TRILATERAL_TEST_MESH_COMMON_HPP

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <vector>

namespace opencv_test {
namespace mesh_test {

struct Mesh
{
    Mat V;   //!< N x 3 CV_64F
    Mat F;   //!< M x 3 CV_32S
};

inline Vec3d rowOf(const Mat& m, int i)
{
    Mat r;
    m.row(i).convertTo(r, CV_64F);
    return Vec3d(r.ptr<double>(0));
}

inline Mat fromRows(const std::vector<Vec3d>& v)
{
    return Mat(v, true).reshape(1, (int)v.size());
}

inline Mat fromRows(const std::vector<Vec3i>& v)
{
    return Mat(v, true).reshape(1, (int)v.size());
}

inline double angleDeg(const Vec3d& a, const Vec3d& b)
{
    const double c = a.dot(b) / std::max(cv::norm(a) * cv::norm(b), 1e-300);
    return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / CV_PI;
}

//! n x n vertices at unit spacing in the plane z = 0, two triangles per square, normal +z.
inline Mesh makeGrid(int n)
{
    std::vector<Vec3d> v;
    std::vector<Vec3i> f;
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++)
            v.push_back(Vec3d(x, y, 0));
    for (int y = 0; y + 1 < n; y++)
        for (int x = 0; x + 1 < n; x++)
        {
            const int a = y * n + x, b = a + 1, c = a + n, d = c + 1;
            f.push_back(Vec3i(a, b, d));
            f.push_back(Vec3i(a, d, c));
        }
    return Mesh{fromRows(v), fromRows(f)};
}

//! The surface of the cube [-1, 1]^3, every side an n x n grid of squares split in two triangles,
//! vertices shared along the cube's edges, faces oriented outwards.
inline Mesh makeCube(int n)
{
    std::map<std::tuple<int, int, int>, int> index;
    std::vector<Vec3d> v;
    std::vector<Vec3i> f;
    auto vertex = [&](int i, int j, int k) {
        const auto key = std::make_tuple(i, j, k);
        auto it = index.find(key);
        if (it != index.end())
            return it->second;
        v.push_back(Vec3d(2.0 * i / n - 1, 2.0 * j / n - 1, 2.0 * k / n - 1));
        index[key] = (int)v.size() - 1;
        return (int)v.size() - 1;
    };
    for (int axis = 0; axis < 3; axis++)
        for (int side = 0; side < 2; side++)
        {
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            for (int a = 0; a < n; a++)
                for (int b = 0; b < n; b++)
                {
                    int q[4];
                    const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
                    for (int c = 0; c < 4; c++)
                    {
                        int p[3];
                        p[axis] = side * n;
                        p[u] = a + du[c];
                        p[w] = b + dw[c];
                        q[c] = vertex(p[0], p[1], p[2]);
                    }
                    // (u, w, axis) is right-handed: counter-clockwise in (u, w) faces +axis.
                    if (side == 1)
                    {
                        f.push_back(Vec3i(q[0], q[1], q[2]));
                        f.push_back(Vec3i(q[0], q[2], q[3]));
                    }
                    else
                    {
                        f.push_back(Vec3i(q[0], q[2], q[1]));
                        f.push_back(Vec3i(q[0], q[3], q[2]));
                    }
                }
        }
    return Mesh{fromRows(v), fromRows(f)};
}

//! A sheet folded along the ridge x = 0: two strips of n x n unit squares (two triangles each),
//! sloping down from the ridge so that they meet at @p opening degrees. Normals point up and
//! out; the border is open.
inline Mesh makeRidge(int n, double opening)
{
    std::vector<Vec3d> v;
    std::vector<Vec3i> f;
    const double slope = (180 - opening) / 2 * CV_PI / 180;
    for (int j = 0; j <= n; j++)
        for (int i = -n; i <= n; i++)
            v.push_back(Vec3d(i * std::cos(slope), j, -std::abs(i) * std::sin(slope)));
    const int w = 2 * n + 1;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < 2 * n; i++)
        {
            const int a = j * w + i, b = a + 1, c = a + w, d = c + 1;
            f.push_back(Vec3i(a, b, d));
            f.push_back(Vec3i(a, d, c));
        }
    return Mesh{fromRows(v), fromRows(f)};
}

struct FaceData
{
    std::vector<Vec3d> n, c;
};

inline FaceData faceData(const Mesh& m)
{
    FaceData d;
    for (int f = 0; f < m.F.rows; f++)
    {
        const Vec3d a = rowOf(m.V, m.F.at<int>(f, 0)), b = rowOf(m.V, m.F.at<int>(f, 1)), c = rowOf(m.V, m.F.at<int>(f, 2));
        const Vec3d n = (b - a).cross(c - a);
        d.n.push_back(cv::norm(n) > 0 ? n * (1.0 / cv::norm(n)) : Vec3d());
        d.c.push_back((a + b + c) * (1.0 / 3));
    }
    return d;
}

inline double meanEdge(const Mesh& m)
{
    double s = 0;
    for (int f = 0; f < m.F.rows; f++)
        for (int k = 0; k < 3; k++)
            s += cv::norm(rowOf(m.V, m.F.at<int>(f, k)) - rowOf(m.V, m.F.at<int>(f, (k + 1) % 3)));
    return s / (3.0 * m.F.rows);
}

inline Mesh addNoiseAlongZ(const Mesh& m, double sigmaEdges, uint64 seed)
{
    Mesh r{m.V.clone(), m.F};
    RNG rng(seed);
    const double s = sigmaEdges * meanEdge(m);
    for (int i = 0; i < r.V.rows; i++)
        r.V.at<double>(i, 2) += rng.gaussian(s);
    return r;
}

//! Gaussian noise along the area-weighted vertex normals, sigma in mean edge lengths.
inline Mesh addNoiseAlongNormals(const Mesh& m, double sigmaEdges, uint64 seed)
{
    Mesh r{m.V.clone(), m.F};
    const FaceData d = faceData(m);
    std::vector<Vec3d> vn(m.V.rows);
    for (int f = 0; f < m.F.rows; f++)
        for (int k = 0; k < 3; k++)
            vn[m.F.at<int>(f, k)] += d.n[f];
    RNG rng(seed);
    const double s = sigmaEdges * meanEdge(m);
    for (int i = 0; i < r.V.rows; i++)
    {
        const Vec3d n = vn[i] * (1.0 / cv::norm(vn[i]));
        const double e = rng.gaussian(s);
        for (int k = 0; k < 3; k++)
            r.V.at<double>(i, k) += e * n[k];
    }
    return r;
}

//! A torus of 2 n m triangles (radii 3 and 1, n steps around the axis, m around the tube).
inline Mesh makeTorus(int n, int m)
{
    std::vector<Vec3d> v;
    std::vector<Vec3i> f;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++)
        {
            const double u = 2 * CV_PI * i / n, w = 2 * CV_PI * j / m;
            v.push_back(Vec3d((3 + std::cos(w)) * std::cos(u), (3 + std::cos(w)) * std::sin(u), std::sin(w)));
        }
    for (int i = 0; i < n; i++)
        for (int j = 0; j < m; j++)
        {
            const int a = i * m + j, b = ((i + 1) % n) * m + j;
            const int c = ((i + 1) % n) * m + (j + 1) % m, d = i * m + (j + 1) % m;
            f.push_back(Vec3i(a, b, c));
            f.push_back(Vec3i(a, c, d));
        }
    return Mesh{fromRows(v), fromRows(f)};
}

//! Unit area-weighted vertex normals (the faces' cross products summed).
inline std::vector<Vec3d> areaNormals(const Mesh& m)
{
    std::vector<Vec3d> vn(m.V.rows);
    for (int f = 0; f < m.F.rows; f++)
    {
        const Vec3d a = rowOf(m.V, m.F.at<int>(f, 0)), b = rowOf(m.V, m.F.at<int>(f, 1)), c = rowOf(m.V, m.F.at<int>(f, 2));
        for (int k = 0; k < 3; k++)
            vn[m.F.at<int>(f, k)] += (b - a).cross(c - a);
    }
    for (Vec3d& n : vn)
        n *= 1.0 / std::max(cv::norm(n), 1e-300);
    return vn;
}

//! The three kinds of noise of the evaluation (scripts/eval_mesh.py), sigma in mean edge lengths:
//! Gaussian along the normals, Gaussian in random directions, and impulsive (5 % of the vertices,
//! Gaussian along the normal).
enum NoiseKind { NOISE_ALONG_NORMALS, NOISE_RANDOM_DIRECTIONS, NOISE_IMPULSIVE };

inline Mesh addNoise(const Mesh& m, NoiseKind kind, double sigmaEdges, uint64 seed)
{
    Mesh r{m.V.clone(), m.F};
    const std::vector<Vec3d> vn = areaNormals(m);
    RNG rng(seed);
    const double s = sigmaEdges * meanEdge(m);
    for (int i = 0; i < r.V.rows; i++)
    {
        Vec3d d = vn[i];
        if (kind == NOISE_RANDOM_DIRECTIONS)
        {
            d = Vec3d(rng.gaussian(1.0), rng.gaussian(1.0), rng.gaussian(1.0));
            d *= 1.0 / cv::norm(d);
        }
        else if (kind == NOISE_IMPULSIVE && rng.uniform(0.0, 1.0) >= 0.05)
            continue;
        const double e = rng.gaussian(s);
        for (int k = 0; k < 3; k++)
            r.V.at<double>(i, k) += e * d[k];
    }
    return r;
}

//! The triangles of an OBJ ("v", "f") or OFF file; empty when it cannot be read.
inline Mesh readMeshFile(const std::string& path)
{
    std::ifstream in(path.c_str());
    std::vector<Vec3d> v;
    std::vector<Vec3i> f;
    if (!in.is_open())
        return Mesh();
    const bool off = path.size() > 4 && path.substr(path.size() - 4) == ".off";
    std::string line;
    if (off)
    {
        int nv = 0, nf = 0, ne = 0;
        std::getline(in, line);   // "OFF"
        in >> nv >> nf >> ne;
        for (int i = 0; i < nv; i++)
        {
            Vec3d p;
            in >> p[0] >> p[1] >> p[2];
            v.push_back(p);
        }
        for (int i = 0; i < nf; i++)
        {
            int k;
            Vec3i t;
            in >> k >> t[0] >> t[1] >> t[2];
            CV_Assert(k == 3);
            f.push_back(t);
        }
    }
    else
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
    if (v.empty() || f.empty())
        return Mesh();
    return Mesh{fromRows(v), fromRows(f)};
}

inline std::vector<std::vector<int> > vertexFaces(const Mesh& m)
{
    std::vector<std::vector<int> > vf(m.V.rows);
    for (int f = 0; f < m.F.rows; f++)
        for (int k = 0; k < 3; k++)
            vf[m.F.at<int>(f, k)].push_back(f);
    return vf;
}

inline std::map<std::pair<int, int>, std::vector<int> > edgeFaces(const Mesh& m)
{
    std::map<std::pair<int, int>, std::vector<int> > e;
    for (int f = 0; f < m.F.rows; f++)
        for (int k = 0; k < 3; k++)
        {
            const int a = m.F.at<int>(f, k), b = m.F.at<int>(f, (k + 1) % 3);
            e[std::make_pair(std::min(a, b), std::max(a, b))].push_back(f);
        }
    return e;
}

inline std::vector<std::vector<int> > faceNeighbours(const Mesh& m)
{
    std::vector<std::vector<int> > ff(m.F.rows);
    for (const auto& e : edgeFaces(m))
        for (int a : e.second)
            for (int b : e.second)
                if (a != b)
                    ff[a].push_back(b);
    return ff;
}

inline std::vector<std::vector<int> > vertexNeighbours(const Mesh& m)
{
    std::vector<std::vector<int> > adj(m.V.rows);
    for (const auto& e : edgeFaces(m))
    {
        adj[e.first.first].push_back(e.first.second);
        adj[e.first.second].push_back(e.first.first);
    }
    return adj;
}

//! Vertices reachable from v through edges whose vertices lie within r of v (v included).
inline std::vector<int> connectedWithin(const std::vector<std::vector<int> >& adj, const Mat& V, int v, double r)
{
    std::vector<int> out{v};
    std::set<int> seen{v};
    for (size_t h = 0; h < out.size(); h++)
        for (int u : adj[out[h]])
            if (seen.insert(u).second && cv::norm(rowOf(V, u) - rowOf(V, v)) <= r)
                out.push_back(u);
    return out;
}

inline double meanNormalError(const Mesh& result, const Mesh& truth)
{
    const FaceData a = faceData(result), b = faceData(truth);
    double s = 0;
    for (size_t f = 0; f < a.n.size(); f++)
        s += angleDeg(a.n[f], b.n[f]);
    return s / (double)a.n.size();
}

inline double meanNormalAngleTo(const Mesh& m, const Vec3d& dir)
{
    const FaceData a = faceData(m);
    double s = 0;
    for (const Vec3d& n : a.n)
        s += angleDeg(n, dir);
    return s / (double)a.n.size();
}

inline double maxAbsDeviationFromMeanZ(const Mesh& m)
{
    const double mz = mean(m.V.col(2))[0];
    double d = 0;
    for (int i = 0; i < m.V.rows; i++)
        d = std::max(d, std::abs(m.V.at<double>(i, 2) - mz));
    return d;
}

inline double extent(const Mesh& m, int axis)
{
    double lo, hi;
    minMaxLoc(m.V.col(axis), &lo, &hi);
    return hi - lo;
}

//! Mean dihedral angles (degrees) of the result over the edges that are flat in the truth and
//! over those that are sharp (90 degrees) in it.
struct EdgeAngles
{
    double flatMean, sharpMean;
};

inline EdgeAngles cubeEdgeAngles(const Mesh& result, const Mesh& truth)
{
    const FaceData r = faceData(result), t = faceData(truth);
    double flat = 0, sharp = 0;
    int nf = 0, ns = 0;
    for (const auto& e : edgeFaces(truth))
    {
        if (e.second.size() != 2)
            continue;
        const int a = e.second[0], b = e.second[1];
        const double truthAngle = angleDeg(t.n[a], t.n[b]);
        const double got = angleDeg(r.n[a], r.n[b]);
        if (truthAngle < 1)
        {
            flat += got;
            nf++;
        }
        else if (std::abs(truthAngle - 90) < 1)
        {
            sharp += got;
            ns++;
        }
    }
    return EdgeAngles{flat / std::max(nf, 1), sharp / std::max(ns, 1)};
}

//! Rotation by @p angle radians about @p axis (Rodrigues' formula).
inline Matx33d rotation(Vec3d axis, double angle)
{
    axis *= 1.0 / cv::norm(axis);
    const Matx33d K(0, -axis[2], axis[1], axis[2], 0, -axis[0], -axis[1], axis[0], 0);
    return Matx33d::eye() + K * std::sin(angle) + K * K * (1 - std::cos(angle));
}

inline Mesh transformed(const Mesh& m, const Matx33d& R, const Vec3d& t)
{
    Mesh r{m.V.clone(), m.F};
    for (int i = 0; i < r.V.rows; i++)
    {
        const Vec3d p = R * rowOf(m.V, i) + t;
        for (int k = 0; k < 3; k++)
            r.V.at<double>(i, k) = p[k];
    }
    return r;
}

//! The two pipelines.
inline std::vector<int> solvers()
{
    return std::vector<int>{TRILATERAL_MESH_SOLVER_CLOSED_FORM, TRILATERAL_MESH_SOLVER_LEAST_SQUARES};
}

inline std::string solverName(int s) { return s == TRILATERAL_MESH_SOLVER_LEAST_SQUARES ? "least squares" : "closed form"; }

}} // namespace opencv_test::mesh_test

#endif
