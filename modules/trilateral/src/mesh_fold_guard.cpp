// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Fold-overs in the mesh filter: faces turned away from their filtered normal are relaxed along
// the surface, and moves that would turn faces over are shortened, then cancelled.

#include "precomp.hpp"
#include "mesh_stages.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

namespace {

//! A move is halved this many times before it is cancelled.
const int kMaxHalvings = 3;

//! Unit normal of face f for the positions Y; false when it has no area.
bool normalAt(const Topology& t, const std::vector<Vec3d>& Y, int f, Vec3d& n)
{
    const Vec3i& v = t.faces[f];
    double area;
    return faceNormal(Y[v[0]], Y[v[1]], Y[v[2]], n, area);
}

} // namespace

void faceMeanNormals(const Topology& t, const std::vector<Vec3d>& vertexNormals, std::vector<Vec3d>& out)
{
    const int nf = (int)t.faces.size();
    out.assign(nf, Vec3d());
    for (int f = 0; f < nf; f++)
    {
        if (!t.active[f])
            continue;
        const Vec3i& v = t.faces[f];
        const Vec3d s = vertexNormals[v[0]] + vertexNormals[v[1]] + vertexNormals[v[2]];
        const double len = norm(s);
        if (len > 0)
            out[f] = s * (1.0 / len);
    }
}

int guardFoldOvers(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& target,
                   std::vector<Vec3d>& Xnew)
{
    const int nf = (int)t.faces.size(), nv = t.numVertices;
    CV_Assert((int)X.size() == nv && (int)Xnew.size() == nv && (int)target.size() == nf);
    // Every face with an area before the move is guarded; its normal then is the second
    // direction it may stay within 90 degrees of.
    std::vector<Vec3d> before(nf);
    std::vector<uchar> guarded(nf, 0), bad(nf, 0);
    parallel_for_(Range(0, nf), [&](const Range& r) {
        for (int f = r.start; f < r.end; f++)
            guarded[f] = t.active[f] && normalAt(t, X, f, before[f]);
    }, stripesFor(nf));
    auto acceptable = [&](int f) {
        Vec3d n;
        return normalAt(t, Xnew, f, n) && (n.dot(target[f]) > 0 || n.dot(before[f]) > 0);
    };

    const std::vector<Vec3d> moved = Xnew;
    std::vector<int> level(nv, 0), vertexRound(nv, -1), faceRound(nf, -1), check, shortened;
    for (int f = 0; f < nf; f++)
        if (guarded[f])
            check.push_back(f);
    // Each round shortens the moves of the vertices of the guarded faces left unacceptable. A
    // face whose three vertices are back at X is acceptable, so the rounds end: each advances at
    // least one vertex towards the cancellation of its move.
    for (int round = 0; !check.empty(); round++)
    {
        const int n = (int)check.size();
        parallel_for_(Range(0, n), [&](const Range& r) {
            for (int i = r.start; i < r.end; i++)
                bad[check[i]] = !acceptable(check[i]);
        }, stripesFor(n));
        shortened.clear();
        for (int f : check)
            if (bad[f])
                for (int k = 0; k < 3; k++)
                {
                    const int v = t.faces[f][k];
                    if (vertexRound[v] == round || level[v] > kMaxHalvings || moved[v] == X[v])
                        continue;   // already shortened in this round, back in place, or not moving
                    vertexRound[v] = round;
                    shortened.push_back(v);
                }
        for (int v : shortened)
        {
            level[v]++;
            Xnew[v] = level[v] > kMaxHalvings ? X[v] : X[v] + (moved[v] - X[v]) * std::ldexp(1.0, -level[v]);
        }
        // Next round: the guarded faces around the vertices just moved back.
        check.clear();
        for (int v : shortened)
            for (const int* f = t.vertexFaces.begin(v); f != t.vertexFaces.end(v); ++f)
                if (guarded[*f] && faceRound[*f] != round)
                {
                    faceRound[*f] = round;
                    check.push_back(*f);
                }
    }
    int changed = 0;
    for (int v = 0; v < nv; v++)
        changed += level[v] > 0;
    return changed;
}

int relaxFoldedFaces(const Topology& t, const std::vector<Vec3d>& target, std::vector<Vec3d>& X)
{
    const int nf = (int)t.faces.size(), nv = t.numVertices;
    CV_Assert((int)X.size() == nv && (int)target.size() == nf);
    std::vector<uchar> folded(nf, 0), relax(nv, 0);
    parallel_for_(Range(0, nf), [&](const Range& r) {
        for (int f = r.start; f < r.end; f++)
        {
            Vec3d n;
            folded[f] = t.active[f] && target[f] != Vec3d() && !(normalAt(t, X, f, n) && n.dot(target[f]) > 0);
        }
    }, stripesFor(nf));
    bool any = false;
    for (int f = 0; f < nf; f++)
        if (folded[f])
        {
            any = true;
            for (int k = 0; k < 3; k++)
                relax[t.faces[f][k]] = 1;
        }
    if (!any)
        return 0;
    // Each vertex of a folded face moves to the mean of its neighbours, projected on the plane
    // orthogonal to the mean of its faces' targets: along the surface the filter estimated.
    // Vertices on a boundary or non-manifold edge stay: around them, the mean of the neighbours
    // lies off the surface's own side (inwards, or between sheets).
    std::vector<Vec3d> Xr = X;
    int count = 0;
    for (int v = 0; v < nv; v++)
    {
        if (!relax[v] || t.onIrregularEdge[v])
            continue;
        Vec3d m, c;
        for (const int* f = t.vertexFaces.begin(v); f != t.vertexFaces.end(v); ++f)
            m += target[*f];
        const double len = norm(m);
        if (len == 0)
            continue;
        m *= 1.0 / len;
        for (const int* u = t.vertexVertices.begin(v); u != t.vertexVertices.end(v); ++u)
            c += X[*u];
        const Vec3d d = c * (1.0 / t.vertexVertices.count(v)) - X[v];
        Xr[v] = X[v] + d - m * d.dot(m);
        count++;
    }
    guardFoldOvers(t, X, target, Xr);
    X.swap(Xr);
    return count;
}

}}} // namespace cv::trilateral::mesh
