// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Impulse removal before the mesh filter: vertices displaced alone, far beyond the noise of the
// mesh, are moved back along their normal onto the surface their neighbours describe.

#include "precomp.hpp"
#include "mesh_stages.hpp"

#include <atomic>

namespace cv {
namespace trilateral {
namespace mesh {

namespace {

//! positionNoise from the residuals: 1.4826 times the median of |r_v . N_v| / scale.
double residualScale(const std::vector<Residual>& r)
{
    std::vector<double> a;
    a.reserve(r.size());
    for (const Residual& x : r)
        if (x.scale > 0)
            a.push_back(std::abs(x.along) / x.scale);
    if (a.empty())
        return 0.0;
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    return 1.4826 * a[a.size() / 2];
}

/** Whether v lies on one side of the tangent plane of every neighbour u, farther than @p limit:
the plane through u orthogonal to the area-weighted normal of u's faces that do not hold v, which
v's position does not enter. An impulse lies off them all; the tip of a cone or a vertex of a
crease lies in the planes of its neighbours along the feature lines (a tangent plane of a cone
holds its generator, the bisecting plane of a crease holds the crease). */
bool offAllNeighbourPlanes(const Topology& t, const std::vector<Vec3d>& X, int v, double limit)
{
    int side = 0;
    for (const int* u = t.vertexVertices.begin(v); u != t.vertexVertices.end(v); ++u)
    {
        Vec3d n;
        for (const int* f = t.vertexFaces.begin(*u); f != t.vertexFaces.end(*u); ++f)
        {
            const Vec3i& q = t.faces[*f];
            if (q[0] == v || q[1] == v || q[2] == v)
                continue;
            n += (X[q[1]] - X[q[0]]).cross(X[q[2]] - X[q[0]]);
        }
        const double len = norm(n);
        if (!(len > 0))
            return false;
        const double d = (X[v] - X[*u]).dot(n) / len;
        const int s = d > limit ? 1 : d < -limit ? -1 : 0;
        if (s == 0 || (side != 0 && s != side))
            return false;
        side = s;
    }
    return side != 0;
}

} // namespace

int removeImpulses(const Topology& t, std::vector<Vec3d>& X, const std::vector<double>& edge)
{
    const int nv = t.numVertices;
    const Adjacency& A = t.vertexVertices;
    std::vector<uchar> moved(nv, 0);
    double sigma = -1;
    FaceGeometry g;
    std::vector<Vec3d> N;
    std::vector<Residual> r;
    std::vector<Vec3d> shift(nv);
    for (int round = 0; round < kImpulseRounds; round++)
    {
        computeFaceGeometry(t, X, g);
        areaWeightedVertexNormals(t, g, g.normal, N);
        vertexResiduals(t, X, N, edge, r);
        // The noise of the mesh as the first round reads it: later rounds test against the same
        // level, not against the lower one that the removed impulses leave.
        // Where the fine-scale residual is mostly the surface's shape (whiteNoise well below it),
        // its outliers are mostly features: the bar rises by the ratio.
        if (sigma < 0)
        {
            const double fine = residualScale(r);
            const double white = whiteNoise(fine, coarseScaleNoise(t, X, N, edge));
            sigma = std::max(fine, kNoiseFloor) * std::max(1.0, std::pow(fine / std::max(white, kNoiseFloor), kImpulseShapePower));
        }
        const double limit = kImpulseThreshold * sigma;
        std::atomic<int> found(0);
        parallel_for_(Range(0, nv), [&](const Range& range) {
            // Column v of (I - A)^2, accumulated over the two rings of v; the fit reads it at v and
            // its neighbours (ring).
            std::vector<double> col(nv, 0.0);
            std::vector<int> touched, ring(nv, -1);
            for (int v = range.start; v < range.end; v++)
            {
                shift[v] = Vec3d();
                const Residual& x = r[v];
                if (!(x.scale > 0) || std::abs(x.along) <= limit * x.scale)
                    continue;
                const double a = std::abs(x.along) / x.scale;
                bool largest = true;
                for (const int* u = A.begin(v); largest && u != A.end(v); ++u)
                    largest = !(r[*u].scale > 0 && std::abs(r[*u].along) / r[*u].scale > a);
                if (!largest)
                    continue;
                // (I - A)^2_wv = [w = v] - 2 A_wv + sum_u A_wu A_uv, A_wu = 1 / |N(w)|.
                touched.assign(1, v);
                col[v] = 1.0;
                ring[v] = v;
                for (const int* u = A.begin(v); u != A.end(v); ++u)
                    ring[*u] = v;
                for (const int* u = A.begin(v); u != A.end(v); ++u)
                {
                    if (col[*u] == 0.0)
                        touched.push_back(*u);
                    col[*u] -= 2.0 / A.count(*u);
                    for (const int* w = A.begin(*u); w != A.end(*u); ++w)
                    {
                        if (col[*w] == 0.0)
                            touched.push_back(*w);
                        col[*w] += 1.0 / ((double)A.count(*w) * A.count(*u));
                    }
                }
                // Least-squares fit of h (I - A)^2_wv to the residuals along N_v, r_w . N_v, over v
                // and its neighbours (the second ring holds another impulse too often at a few
                // percent of impulses); each is weighted by its deviation under noise (scale), so
                // that all count alike. Their components across N_v (the tessellation's
                // irregularity) do not enter.
                double sc = 0, cc = 0, ss = 0;
                bool complete = true;
                for (int w : touched)
                {
                    const double c = col[w];
                    col[w] = 0.0;
                    if (c == 0.0 || ring[w] != v)
                        continue;
                    const Residual& y = r[w];
                    if (!(y.scale > 0))
                    {
                        complete = false;
                        continue;
                    }
                    const double inv = 1.0 / y.scale, sw = y.r.dot(N[v]) * inv, cw = c * inv;
                    sc += sw * cw;
                    cc += cw * cw;
                    ss += sw * sw;
                }
                if (!complete || !(cc > 0) || !(ss > 0) || sc * sc < kImpulseFit * cc * ss)
                    continue;
                // A vertex taken for an impulse once has passed this test: later rounds refine it.
                if (!moved[v] && !offAllNeighbourPlanes(t, X, v, kImpulsePlaneOffset * sigma * edge[v]))
                    continue;
                shift[v] = N[v] * (-sc / cc);
                found++;
            }
        }, stripesFor(nv));
        if (found == 0)
            break;
        for (int v = 0; v < nv; v++)
            if (shift[v] != Vec3d())
            {
                X[v] += shift[v];
                moved[v] = 1;
            }
    }
    int n = 0;
    for (uchar m : moved)
        n += m;
    return n;
}

}}} // namespace cv::trilateral::mesh
