// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// §4.2.1 of the paper: bilateral filtering of normals (Eqs. 4-5) and the trilateral normal filter
// over an adaptive region of faces (Eqs. 12, 14-16), centred at vertices or at faces.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "mesh_stages.hpp"

#include "opencv2/core/hal/hal.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

int stripesFor(int n)
{
    return std::max(1, std::min(n / 512, 8 * std::max(1, getNumThreads())));
}

void smoothVertexNormals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                         double sigmaSpace, double sigmaNormal, double windowRadius, std::vector<Vec3d>& out)
{
    const int nv = t.numVertices;
    out.resize(nv);
    const double kc = impl::negInvTwoSigma2(sigmaSpace, 1), ks = impl::negInvTwoSigma2(sigmaNormal, 1);
    const double r2 = windowRadius * windowRadius;
    parallel_for_(Range(0, nv), [&](const Range& range) {
        Scratch s(nv);
        for (int v = range.start; v < range.end; v++)
        {
            out[v] = N[v];
            if (N[v] == Vec3d())
                continue;
            const Vec3d& x = X[v];
            // The vertices joined to v within the window: breadth-first over edges.
            s.queue.assign(1, v);
            s.mark[v] = v;
            for (size_t h = 0; h < s.queue.size(); h++)
                for (const int* w = t.vertexVertices.begin(s.queue[h]); w != t.vertexVertices.end(s.queue[h]); ++w)
                {
                    if (s.mark[*w] == v)
                        continue;
                    s.mark[*w] = v;
                    if (dist2(X[*w], x) <= r2 && N[*w] != Vec3d())
                        s.queue.push_back(*w);
                }
            const int n = (int)s.queue.size();
            s.a.resize(n);
            for (int i = 0; i < n; i++)
            {
                const int u = s.queue[i];
                s.a[i] = kc * dist2(X[u], x) + ks * dist2(N[u], N[v]);
            }
            hal::exp64f(s.a.data(), s.a.data(), n);
            Vec3d sum;
            for (int i = 0; i < n; i++)
                sum += N[s.queue[i]] * s.a[i];
            const double len = norm(sum);
            if (len > 0)
                out[v] = sum * (1.0 / len);
        }
    }, stripesFor(nv));
}

void filterFaceNormals(const Topology& t, const FaceGeometry& g, const TrilateralMeshParams& p,
                       std::vector<Vec3d>& out, std::vector<int>* regionSize)
{
    const int nf = (int)t.faces.size();
    out = g.normal;
    if (regionSize)
        regionSize->assign(nf, 0);
    std::vector<Vec3d> theta(g.normal);
    const double kc = impl::negInvTwoSigma2(p.sigmaSpace, 1);
    const double ks = impl::negInvTwoSigma2(p.sigmaNormal, 1);
    const double kn = impl::negInvTwoSigma2(p.sigmaNormalRange, 1);
    const double r2 = p.windowRadius * p.windowRadius, R2 = p.regionThreshold * p.regionThreshold;

    // Eqs. 4-5: the faces joined to f through edges, within the window.
    parallel_for_(Range(0, nf), [&](const Range& range) {
        Scratch s(nf);
        for (int f = range.start; f < range.end; f++)
        {
            if (!g.valid[f])
                continue;
            const Vec3d &x = g.centroid[f], &n0 = g.normal[f];
            s.queue.assign(1, f);
            s.mark[f] = f;
            for (size_t h = 0; h < s.queue.size(); h++)
                for (const int* q = t.faceFaces.begin(s.queue[h]); q != t.faceFaces.end(s.queue[h]); ++q)
                {
                    if (s.mark[*q] == f)
                        continue;
                    s.mark[*q] = f;
                    if (g.valid[*q] && dist2(g.centroid[*q], x) <= r2)
                        s.queue.push_back(*q);
                }
            const int n = (int)s.queue.size();
            s.a.resize(n);
            for (int i = 0; i < n; i++)
            {
                const int q = s.queue[i];
                s.a[i] = kc * dist2(g.centroid[q], x) + ks * dist2(g.normal[q], n0);
            }
            hal::exp64f(s.a.data(), s.a.data(), n);
            Vec3d sum;
            for (int i = 0; i < n; i++)
                sum += g.normal[s.queue[i]] * s.a[i];
            const double len = norm(sum);
            theta[f] = len > 0 ? sum * (1.0 / len) : n0;
        }
    }, stripesFor(nf));

    // Eq. 12 and Eqs. 14-16. The region starts with the faces sharing a vertex with f, the
    // smallest neighbourhood that holds a plane around it, and grows over similar faces.
    parallel_for_(Range(0, nf), [&](const Range& range) {
        Scratch s(nf);
        for (int f = range.start; f < range.end; f++)
        {
            if (!g.valid[f])
                continue;
            const Vec3d &x = g.centroid[f], &nt = theta[f];
            s.queue.clear();
            for (int k = 0; k < 3; k++)
            {
                const int v = t.faces[f][k];
                for (const int* q = t.vertexFaces.begin(v); q != t.vertexFaces.end(v); ++q)
                    if (s.mark[*q] != f)
                    {
                        s.mark[*q] = f;
                        if (g.valid[*q])
                            s.queue.push_back(*q);
                    }
            }
            for (size_t h = 0; h < s.queue.size(); h++)
                for (const int* q = t.faceFaces.begin(s.queue[h]); q != t.faceFaces.end(s.queue[h]); ++q)
                {
                    if (s.mark[*q] == f)
                        continue;
                    s.mark[*q] = f;
                    if (g.valid[*q] && dist2(g.normal[*q], nt) <= R2 && dist2(g.centroid[*q], x) <= r2)
                        s.queue.push_back(*q);
                }
            const int n = (int)s.queue.size();
            if (regionSize)
                (*regionSize)[f] = n;
            s.a.resize(n);
            for (int i = 0; i < n; i++)
            {
                const int q = s.queue[i];
                s.a[i] = kc * dist2(g.centroid[q], x) + kn * dist2(g.normal[q], nt);
            }
            hal::exp64f(s.a.data(), s.a.data(), n);
            // Eq. 15: N_theta + the weighted mean of (N_f - N_theta) is the weighted mean of N_f.
            Vec3d sum;
            for (int i = 0; i < n; i++)
                sum += g.normal[s.queue[i]] * s.a[i];
            const double len = norm(sum);
            out[f] = len > 0 ? sum * (1.0 / len) : nt;
        }
    }, stripesFor(nf));
}

}}} // namespace cv::trilateral::mesh
