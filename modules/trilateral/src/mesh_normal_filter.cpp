// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// §4.2.1 of the paper: bilateral filtering of normals (Eqs. 4-5) and the trilateral normal filter
// over an adaptive region of faces (Eqs. 12, 14-16), centred at vertices or at faces.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "mesh_stages.hpp"

#include "opencv2/core/hal/hal.hpp"
#include "opencv2/core/utils/tls.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

int stripesFor(int n)
{
    return std::max(1, std::min(n / 512, 8 * std::max(1, getNumThreads())));
}

void checkWindowWork(const Topology& t, const std::vector<Vec3d>& X, const LocalScale& scale, const char* what)
{
    const int nv = t.numVertices;
    const int samples = std::min(nv, 32);
    if (samples == 0)
        return;
    Scratch s(nv);
    double reached = 0;
    for (int k = 0; k < samples; k++)
    {
        const int v = (int)((int64)k * nv / samples);
        const double r2 = scale.window(v) * scale.window(v);
        s.start(v, v);
        growRegion(t.vertexVertices, v, s, [&](int w) { return dist2(X[w], X[v]) <= r2; });
        reached += (double)s.queue.size();
    }
    const double visits = reached / samples * nv;
    if (visits > kMaxWindowVisits)
        CV_Error_(Error::StsOutOfRange,
                  ("%s is too large for this mesh: its windows would reach about %.3g vertices per stage (at most "
                   "%.3g; see TrilateralMeshFilter's limits)", what, visits, kMaxWindowVisits));
}

void smoothVertexNormals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                         const LocalScale& scale, double sigmaNormal, std::vector<Vec3d>& out)
{
    const int nv = t.numVertices;
    out.resize(nv);
    const double ks = impl::negInvTwoSigma2(sigmaNormal, 1);
    parallel_for_(Range(0, nv), [&](const Range& range) {
        Scratch s(nv);
        for (int v = range.start; v < range.end; v++)
        {
            out[v] = N[v];
            if (N[v] == Vec3d())
                continue;
            const Vec3d& x = X[v];
            const double r2 = scale.window(v) * scale.window(v), kc = impl::negInvTwoSigma2(scale.sigma[v], 1);
            // The vertices joined to v within the window.
            s.start(v, v);
            growRegion(t.vertexVertices, v, s, [&](int w) { return dist2(X[w], x) <= r2 && N[w] != Vec3d(); });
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
                       const LocalScale& scale, std::vector<Vec3d>& out, std::vector<int>* regionSize)
{
    const int nf = (int)t.faces.size();
    out = g.normal;
    if (regionSize)
        regionSize->assign(nf, 0);
    const double ks = impl::negInvTwoSigma2(p.sigmaNormal, 1);
    const double kn = impl::negInvTwoSigma2(p.sigmaNormalRange, 1);
    const double R2 = p.regionThreshold * p.regionThreshold;
    // Centroid and normal side by side, for the searches' sake (they read both of every face
    // they reach); invalid faces have none.
    struct Face
    {
        Vec3d c, n;
        bool valid;
    };
    std::vector<Face> F(nf);
    for (int f = 0; f < nf; f++)
        F[f] = Face{g.centroid[f], g.normal[f], g.valid[f] != 0};
    // Each face's region depends on its own N_theta alone (and on the input normals), so both
    // steps run face by face, the region search reusing the window that Eqs. 4-5 found.
    // One scratch per thread for all its stripes (the tags, f and -2 - f, are unique per centre):
    // a fresh one per stripe cost more in zeroed pages than the stripe's own work on a large mesh.
    struct FaceScratch
    {
        Scratch s = Scratch(0);
        std::vector<int> inWindow;
    };
    TLSData<FaceScratch> scratch;
    parallel_for_(Range(0, nf), [&](const Range& range) {
        FaceScratch& fs = scratch.getRef();
        if (fs.inWindow.empty())
        {
            fs.s.mark.assign(nf, -1);
            fs.inWindow.assign(nf, -1);
        }
        Scratch& s = fs.s;
        std::vector<int>& inWindow = fs.inWindow;
        for (int f = range.start; f < range.end; f++)
        {
            if (!F[f].valid)
                continue;
            const Vec3d &x = F[f].c, &n0 = F[f].n;
            const double r2 = scale.window(f) * scale.window(f), kc = impl::negInvTwoSigma2(scale.sigma[f], 1);
            // Eqs. 4-5: the faces joined to f through edges, within the window.
            s.start(f, f);
            growRegion(t.faceFaces, f, s, [&](int q) { return F[q].valid && dist2(F[q].c, x) <= r2; });
            int n = (int)s.queue.size();
            s.a.resize(n);
            for (int i = 0; i < n; i++)
            {
                const int q = s.queue[i];
                inWindow[q] = f;
                s.a[i] = kc * dist2(F[q].c, x) + ks * dist2(F[q].n, n0);
            }
            hal::exp64f(s.a.data(), s.a.data(), n);
            Vec3d sum;
            // Without the centre's own normal (queue[0]) when there are others: a face turned
            // by noise (an impulse, a face flipped in its plane) would otherwise keep its normal,
            // as no other face is near it.
            for (int i = n > 1 ? 1 : 0; i < n; i++)
                sum += F[s.queue[i]].n * s.a[i];
            const double len = norm(sum);
            const Vec3d nt = len > 0 ? sum * (1.0 / len) : n0;

            // Eq. 12 and Eqs. 14-16. The region starts with the faces sharing a vertex with f,
            // the smallest neighbourhood that holds a plane around it, and grows over similar
            // faces within the window (tagged -2 - f, apart from the window's search).
            const int tag = -2 - f;
            s.queue.clear();
            for (int k = 0; k < 3; k++)
            {
                const int v = t.faces[f][k];
                for (const int* q = t.vertexFaces.begin(v); q != t.vertexFaces.end(v); ++q)
                    if (s.mark[*q] != tag)
                    {
                        s.mark[*q] = tag;
                        if (F[*q].valid)
                            s.queue.push_back(*q);
                    }
            }
            growRegion(t.faceFaces, tag, s, [&](int q) {
                return F[q].valid && dist2(F[q].n, nt) <= R2 && (inWindow[q] == f || dist2(F[q].c, x) <= r2);
            });
            n = (int)s.queue.size();
            if (regionSize)
                (*regionSize)[f] = n;
            s.a.resize(n);
            for (int i = 0; i < n; i++)
            {
                const int q = s.queue[i];
                s.a[i] = kc * dist2(F[q].c, x) + kn * dist2(F[q].n, nt);
            }
            hal::exp64f(s.a.data(), s.a.data(), n);
            // Eq. 15: N_theta + the weighted mean of (N_f - N_theta) is the weighted mean of N_f.
            sum = Vec3d();
            for (int i = 0; i < n; i++)
                sum += F[s.queue[i]].n * s.a[i];
            const double l2 = norm(sum);
            out[f] = l2 > 0 ? sum * (1.0 / l2) : nt;
        }
    }, stripesFor(nf));
}

}}} // namespace cv::trilateral::mesh
