// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The parameters of the mesh filter: §3.3's rules carried over to normals, the noise floors of
// TRILATERAL_TUNING_NOISE_AWARE, and the statistics they are derived from.

#include "precomp.hpp"
#include "mesh_stages.hpp"

namespace cv {
namespace trilateral {

TrilateralMeshParams::TrilateralMeshParams()
    : sigmaSpace(0), windowRadius(0), sigmaNormal(0), regionThreshold(0), sigmaNormalRange(0),
      sigmaDistance(0), iterations(0), solver(TRILATERAL_MESH_SOLVER_AUTO), fitNormalWeight(0),
      fitTangentWeight(0), meanEdgeLength(0), normalSpread(0), normalNoise(0), distanceNoise(0)
{
}

namespace mesh {

namespace {

double median(std::vector<double>& d)
{
    if (d.empty())
        return 0.0;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    return d[d.size() / 2];
}

} // namespace

double normalNoise(const Topology& t, const FaceGeometry& g)
{
    std::vector<double> d;
    d.reserve(t.faceFaces.items.size() / 2);
    for (int f = 0; f < (int)t.faces.size(); f++)
    {
        if (!g.valid[f])
            continue;
        for (const int* q = t.faceFaces.begin(f); q != t.faceFaces.end(f); ++q)
            if (*q > f && g.valid[*q])
                d.push_back(std::sqrt(dist2(g.normal[f], g.normal[*q])));
    }
    return median(d);
}

double distanceNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N)
{
    std::vector<double> d;
    d.reserve(t.numVertices);
    for (int v = 0; v < t.numVertices; v++)
    {
        const int n = t.vertexVertices.count(v);
        if (n == 0 || N[v] == Vec3d())
            continue;
        Vec3d c;
        for (const int* u = t.vertexVertices.begin(v); u != t.vertexVertices.end(v); ++u)
            c += X[*u];
        c *= 1.0 / n;
        d.push_back(std::abs((X[v] - c).dot(N[v])));
    }
    return median(d);
}

double normalSpread(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N, double radius)
{
    const int nv = t.numVertices;
    std::vector<Vec3d> avg(nv);
    std::vector<uchar> has(nv, 0);
    const double r2 = radius * radius;
    parallel_for_(Range(0, nv), [&](const Range& range) {
        Scratch s(nv);
        for (int v = range.start; v < range.end; v++)
        {
            if (N[v] == Vec3d() || t.vertexFaces.count(v) == 0)
                continue;
            s.queue.assign(1, v);
            s.mark[v] = v;
            Vec3d sum;
            for (size_t h = 0; h < s.queue.size(); h++)
            {
                sum += N[s.queue[h]];
                for (const int* w = t.vertexVertices.begin(s.queue[h]); w != t.vertexVertices.end(s.queue[h]); ++w)
                {
                    if (s.mark[*w] == v)
                        continue;
                    s.mark[*w] = v;
                    if (dist2(X[*w], X[v]) <= r2 && N[*w] != Vec3d())
                        s.queue.push_back(*w);
                }
            }
            avg[v] = sum * (1.0 / (double)s.queue.size());
            has[v] = 1;
        }
    }, stripesFor(nv));

    // Twice the largest distance of an averaged normal from their mean: the analogue of
    // max - min for vectors (between one and two times the diameter of the set), which a rotation
    // of the mesh does not change.
    Vec3d mean;
    int n = 0;
    for (int v = 0; v < nv; v++)
        if (has[v])
        {
            mean += avg[v];
            n++;
        }
    if (n < 2)
        return 0.0;
    mean *= 1.0 / n;
    double far2 = 0;
    for (int v = 0; v < nv; v++)
        if (has[v])
            far2 = std::max(far2, dist2(avg[v], mean));
    return 2.0 * std::sqrt(far2);
}

TrilateralMeshParams deriveIterationParams(const TrilateralMeshParams& base, double beta, int tuning,
                                           double nNoise, double dNoise, const TrilateralMeshParams& o)
{
    TrilateralMeshParams p = base;
    const bool noiseAware = tuning == TRILATERAL_TUNING_NOISE_AWARE;
    p.normalNoise = noiseAware ? nNoise : 0.0;
    p.distanceNoise = noiseAware ? dNoise : 0.0;
    // §3.3 with normals for gradients: sigma_s_theta = beta * spread (Eq. 11) and
    // R = sigma_s = sigma_s_theta. The distance range is a length: the normal scale times the
    // sample spacing (the mean edge), as sigma_s = sigma_s_theta equates the two for images at one
    // sample per pixel.
    const double theta = o.sigmaNormal > 0 ? o.sigmaNormal : beta * p.normalSpread;
    // Noise floors: two typical differences of noisy normals, and two typical vertex offsets, so
    // that noise is averaged rather than taken for features. Where the noise is small they stay
    // below the values of §3.3.
    const double floorNormal = 2.0 * p.normalNoise, floorDistance = 2.0 * p.distanceNoise;
    p.sigmaNormal = o.sigmaNormal > 0 ? o.sigmaNormal : std::max(theta, floorNormal);
    p.regionThreshold = o.regionThreshold > 0 ? o.regionThreshold : std::max(theta, floorNormal);
    p.sigmaNormalRange = o.sigmaNormalRange > 0 ? o.sigmaNormalRange : std::max(theta, floorNormal);
    p.sigmaDistance = o.sigmaDistance > 0 ? o.sigmaDistance : std::max(theta * p.meanEdgeLength, floorDistance);
    return p;
}

}}} // namespace cv::trilateral::mesh
