// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The paper's closed-form vertex step (§4.2.1-4.2.2): the adaptive region of each vertex
// (Eq. 12), its filtered normal (Eqs. 14-16) and its new position (Eqs. 17-19).

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "mesh_stages.hpp"

#include "opencv2/core/hal/hal.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

void filterVertices(const Topology& t, const std::vector<Vec3d>& X, const FaceGeometry& g,
                    const std::vector<Vec3d>& Ntheta, const TrilateralMeshParams& p, const LocalScale& scale,
                    std::vector<Vec3d>& Nout, std::vector<Vec3d>& Xout, std::vector<int>* regionSize)
{
    const int nv = t.numVertices, nf = (int)t.faces.size();
    Nout.resize(nv);
    Xout.resize(nv);
    if (regionSize)
        regionSize->assign(nv, 0);
    const double kn = impl::negInvTwoSigma2(p.sigmaNormalRange, 1);
    const double R2 = p.regionThreshold * p.regionThreshold;
    parallel_for_(Range(0, nv), [&](const Range& range) {
        Scratch s(nf);
        std::vector<double> dist;
        for (int v = range.start; v < range.end; v++)
        {
            const Vec3d x = X[v], nt = Ntheta[v];
            Nout[v] = nt;
            Xout[v] = x;
            if (nt == Vec3d())
                continue;
            const double r2 = scale.window(v) * scale.window(v), kc = impl::negInvTwoSigma2(scale.sigma[v], 1);
            const double kd = impl::negInvTwoSigma2(scale.lengthPerSigma * scale.sigma[v], 1);
            // Eq. 12. The region always holds the valid faces around v (the smallest one that
            // holds a plane through v: without them, a vertex whose own faces are outliers would
            // never move) and grows over edges to faces whose normal is within R of N_theta.
            s.queue.clear();
            for (const int* f = t.vertexFaces.begin(v); f != t.vertexFaces.end(v); ++f)
            {
                s.mark[*f] = v;
                if (g.valid[*f])
                    s.queue.push_back(*f);
            }
            growRegion(t.faceFaces, v, s, [&](int q) {
                return g.valid[q] && dist2(g.normal[q], nt) <= R2 && dist2(g.centroid[q], x) <= r2;
            });
            const int n = (int)s.queue.size();
            if (regionSize)
                (*regionSize)[v] = n;
            if (n == 0)
                continue;
            s.a.resize(n);
            s.b.resize(n);
            dist.resize(n);
            for (int i = 0; i < n; i++)
            {
                const int f = s.queue[i];
                const Vec3d& c = g.centroid[f];
                const double c2 = dist2(c, x);
                // Eq. 14: N_delta = N_f - N_theta; Eq. 17: X_delta, the signed distance of the
                // centroid to the plane P_V (Eq. 13), whose projection p lies at
                // |p - x|^2 = |c - x|^2 - X_delta^2 from the vertex.
                const double d = (c - x).dot(nt);
                dist[i] = d;
                s.a[i] = kc * c2 + kn * dist2(g.normal[f], nt);
                s.b[i] = kc * std::max(c2 - d * d, 0.0) + kd * d * d;
            }
            hal::exp64f(s.a.data(), s.a.data(), n);
            hal::exp64f(s.b.data(), s.b.data(), n);
            Vec3d sumN;
            double sumD = 0, sumW = 0;
            for (int i = 0; i < n; i++)
            {
                sumN += g.normal[s.queue[i]] * s.a[i];
                sumD += s.b[i] * dist[i];
                sumW += s.b[i];
            }
            // Eq. 15 (normalised): N_theta plus the weighted mean of N_delta.
            const double len = norm(sumN);
            if (len > 0)
                Nout[v] = sumN * (1.0 / len);
            // Eqs. 18-19. The distance is measured along N_theta (the normal of P_V), so the
            // vertex moves along N_theta; see TrilateralMeshFilter for why not along N_out.
            if (sumW > 0)
                Xout[v] = x + nt * (sumD / sumW);
        }
    }, stripesFor(nv));
}

}}} // namespace cv::trilateral::mesh
