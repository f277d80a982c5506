// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The parameters of the mesh filter: §3.3's rules carried over to normals, the noise floors of
// TRILATERAL_TUNING_NOISE_AWARE, and the statistics they are derived from.

#include "precomp.hpp"
#include "mesh_stages.hpp"

#include "opencv2/core/utils/tls.hpp"

namespace cv {
namespace trilateral {

TrilateralMeshParams::TrilateralMeshParams()
    : sigmaSpace(0), windowRadius(0), sigmaNormal(0), regionThreshold(0), sigmaNormalRange(0),
      sigmaDistance(0), iterations(0), solver(TRILATERAL_MESH_SOLVER_AUTO), fitNormalWeight(0),
      fitTangentWeight(0), fitMembraneWeight(0), meanEdgeLength(0), normalSpread(0), normalNoise(0), distanceNoise(0)
{
}

namespace mesh {

namespace {

double median(std::vector<double>& d) { return impl::quantile(d, 0.5); }

} // namespace

void vertexEdgeLengths(const Topology& t, const std::vector<Vec3d>& X, std::vector<double>& out)
{
    const int nv = t.numVertices;
    out.assign(nv, 0.0);
    for (int v = 0; v < nv; v++)
    {
        double sum = 0;
        for (const int* u = t.vertexVertices.begin(v); u != t.vertexVertices.end(v); ++u)
            sum += std::sqrt(dist2(X[*u], X[v]));
        if (t.vertexVertices.count(v) > 0)
            out[v] = sum / t.vertexVertices.count(v);
    }
}

void vertexResiduals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                     const std::vector<double>& edge, std::vector<Residual>& out)
{
    const int nv = t.numVertices;
    const Adjacency& A = t.vertexVertices;
    // Interior: no irregular edge at the vertex, and a normal; r needs the neighbours' offsets too.
    std::vector<uchar> interior(nv, 0);
    for (int v = 0; v < nv; v++)
        interior[v] = A.count(v) > 0 && !t.onIrregularEdge[v] && N[v] != Vec3d() && edge[v] > 0;
    // The offset of each vertex from the mean of its neighbours.
    std::vector<Vec3d> offset(nv);
    for (int v = 0; v < nv; v++)
    {
        if (!interior[v])
            continue;
        Vec3d c;
        for (const int* u = A.begin(v); u != A.end(v); ++u)
            c += X[*u];
        offset[v] = X[v] - c * (1.0 / A.count(v));
    }
    out.assign(nv, Residual());
    // Row v of (I - A)^2 = I - 2 A + A^2, accumulated over the two rings of v, in one row per
    // thread (cleared after each vertex).
    struct Row
    {
        std::vector<double> row;
        std::vector<int> touched;
    };
    TLSData<Row> rows;
    parallel_for_(Range(0, nv), [&](const Range& range) {
        Row& rw = rows.getRef();
        if (rw.row.empty())
            rw.row.assign(nv, 0.0);
        std::vector<double>& row = rw.row;
        std::vector<int>& touched = rw.touched;
        for (int v = range.start; v < range.end; v++)
        {
            bool ok = interior[v];
            for (const int* u = A.begin(v); ok && u != A.end(v); ++u)
                ok = interior[*u];
            if (!ok)
                continue;
            const double av = 1.0 / A.count(v);
            Vec3d mean;
            touched.assign(1, v);
            row[v] = 1.0;
            for (const int* u = A.begin(v); u != A.end(v); ++u)
            {
                mean += offset[*u];
                if (row[*u] == 0.0)
                    touched.push_back(*u);
                row[*u] -= 2.0 * av;
                const double au = 1.0 / A.count(*u);
                for (const int* w = A.begin(*u); w != A.end(*u); ++w)
                {
                    if (row[*w] == 0.0)
                        touched.push_back(*w);
                    row[*w] += av * au;
                }
            }
            double g2 = 0;
            for (int w : touched)
            {
                // An entry may be listed twice when it cancelled to zero on the way: it is added
                // once before being cleared.
                g2 += row[w] * row[w];
                row[w] = 0.0;
            }
            if (!(g2 > 0))
                continue;
            const Vec3d r = offset[v] - mean * av, n = N[v];
            Residual& o = out[v];
            o.along = r.dot(n);
            o.scale = std::sqrt(g2) * edge[v];
            o.across = norm(r - n * o.along) / o.scale;
            o.r = r;
        }
    }, stripesFor(nv));
}

void noiseResiduals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                    const std::vector<double>& edge, std::vector<double>& along, std::vector<double>& across)
{
    std::vector<Residual> r;
    vertexResiduals(t, X, N, edge, r);
    along.assign(r.size(), -1.0);
    across.assign(r.size(), -1.0);
    for (size_t v = 0; v < r.size(); v++)
        if (r[v].scale > 0)
        {
            along[v] = std::abs(r[v].along) / r[v].scale;
            across[v] = r[v].across;
        }
}

namespace {

//! A Gaussian's deviation from the absolute residuals of the vertices that have one (>= 0; the
//! others hold -1): 1.4826 times their median.
double deviationOfResiduals(const std::vector<double>& r)
{
    std::vector<double> d;
    for (double x : r)
        if (x >= 0)
            d.push_back(x);
    return 1.4826 * median(d);
}

} // namespace

double positionNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                     const std::vector<double>& edge)
{
    std::vector<double> along, across;
    noiseResiduals(t, X, N, edge, along, across);
    return deviationOfResiduals(along);
}

double coarseScaleNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                        const std::vector<double>& edge)
{
    const int nv = t.numVertices;
    const Adjacency& A = t.vertexVertices;
    std::vector<uchar> interior(nv, 0);
    for (int v = 0; v < nv; v++)
        interior[v] = A.count(v) > 0 && !t.onIrregularEdge[v] && N[v] != Vec3d() && edge[v] > 0;
    // R = (I - A)^2 A^k X: the second difference of the positions averaged k times (A commutes
    // with I - A). Vertices of no neighbour keep their position under A.
    auto average = [&](const std::vector<Vec3d>& P, std::vector<Vec3d>& Q) {
        Q.resize(nv);
        for (int v = 0; v < nv; v++)
        {
            if (A.count(v) == 0)
            {
                Q[v] = P[v];
                continue;
            }
            Vec3d c;
            for (const int* u = A.begin(v); u != A.end(v); ++u)
                c += P[*u];
            Q[v] = c * (1.0 / A.count(v));
        }
    };
    std::vector<Vec3d> P = X, Q;
    for (int k = 0; k < kCoarseAveraging; k++)
    {
        average(P, Q);
        P.swap(Q);
    }
    average(P, Q);
    for (int v = 0; v < nv; v++)
        Q[v] = P[v] - Q[v];             // (I - A) P
    average(Q, P);
    for (int v = 0; v < nv; v++)
        P[v] = Q[v] - P[v];             // (I - A)^2 P
    // The vertices of positionNoise, evenly subsampled to at most kCoarseSamples: the exact gain
    // of a vertex costs its 2 + k rings.
    std::vector<int> sample;
    for (int v = 0; v < nv; v++)
    {
        bool ok = interior[v];
        for (const int* u = A.begin(v); ok && u != A.end(v); ++u)
            ok = interior[*u];
        if (ok)
            sample.push_back(v);
    }
    const size_t stride = std::max<size_t>(1, (sample.size() + kCoarseSamples - 1) / kCoarseSamples);
    std::vector<int> chosen;
    for (size_t i = 0; i < sample.size(); i += stride)
        chosen.push_back(sample[i]);
    std::vector<double> d(chosen.size(), -1.0);
    parallel_for_(Range(0, (int)chosen.size()), [&](const Range& range) {
        // Row v of (I - A)^2 A^k, as a sparse vector over a dense buffer.
        std::vector<double> row(nv, 0.0), next(nv, 0.0);
        std::vector<int> touched, touchedNext;
        std::vector<uchar> in(nv, 0), inNext(nv, 0);
        auto add = [](std::vector<double>& r, std::vector<uchar>& mark, std::vector<int>& list, int w, double x) {
            if (!mark[w])
            {
                mark[w] = 1;
                list.push_back(w);
            }
            r[w] += x;
        };
        for (int i = range.start; i < range.end; i++)
        {
            const int v = chosen[i];
            // e_v (I - A), then (I - A) again, then A k times: x A spreads entry w over A's row w.
            touched.clear();
            add(row, in, touched, v, 1.0);
            for (int step = 0; step < 2 + kCoarseAveraging; step++)
            {
                const bool difference = step < 2;
                touchedNext.clear();
                for (int w : touched)
                {
                    const double x = row[w];
                    if (A.count(w) == 0)
                    {
                        // A keeps such a vertex: I - A is 0 there.
                        if (!difference)
                            add(next, inNext, touchedNext, w, x);
                        continue;
                    }
                    if (difference)
                        add(next, inNext, touchedNext, w, x);
                    const double share = (difference ? -x : x) / A.count(w);
                    for (const int* u = A.begin(w); u != A.end(w); ++u)
                        add(next, inNext, touchedNext, *u, share);
                }
                for (int w : touched)
                {
                    row[w] = 0.0;
                    in[w] = 0;
                }
                row.swap(next);
                in.swap(inNext);
                touched.swap(touchedNext);
            }
            double g2 = 0;
            for (int w : touched)
            {
                g2 += row[w] * row[w];
                row[w] = 0.0;
                in[w] = 0;
            }
            if (g2 > 0)
                d[i] = std::abs(P[v].dot(N[v])) / (std::sqrt(g2) * edge[v]);
        }
    }, stripesFor((int)chosen.size()));
    return deviationOfResiduals(d);
}

double whiteNoise(double fine, double coarse)
{
    // Noise independent from vertex to vertex reads the same at both scales; the surface's own
    // shape reads more at the coarse one, and its share at the fine one is taken as
    // kFineShapeShare of that increase.
    const double shape = std::max(0.0, coarse * coarse - fine * fine);
    return std::sqrt(std::max(0.0, fine * fine - kFineShapeShare * shape));
}

double meshNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                 const std::vector<double>& edge)
{
    return whiteNoise(positionNoise(t, X, N, edge), coarseScaleNoise(t, X, N, edge));
}

double tangentNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                    const std::vector<double>& edge)
{
    std::vector<double> along, across, d;
    noiseResiduals(t, X, N, edge, along, across);
    for (double x : across)
        if (x >= 0)
            d.push_back(x);
    // The median of the length of a 2-D Gaussian vector is 1.1774 times its deviation per axis.
    return median(d) / 1.1774;
}

double normalVariation(const Topology& t, const FaceGeometry& g)
{
    std::vector<double> d;
    d.reserve(t.edgeList.size());
    const int nf = (int)t.faces.size();
    for (int f = 0; f < nf; f++)
    {
        if (!g.valid[f])
            continue;
        for (const int* q = t.faceFaces.begin(f); q != t.faceFaces.end(f); ++q)
            if (*q > f && g.valid[*q])
                d.push_back(std::sqrt(dist2(g.normal[f], g.normal[*q])));
    }
    return median(d);
}

double normalSpread(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                    const LocalScale& scale)
{
    const int nv = t.numVertices;
    std::vector<Vec3d> avg(nv);
    std::vector<uchar> has(nv, 0);
    parallel_for_(Range(0, nv), [&](const Range& range) {
        Scratch s(nv);
        for (int v = range.start; v < range.end; v++)
        {
            if (N[v] == Vec3d() || t.vertexFaces.count(v) == 0)
                continue;
            const double r2 = scale.sigma[v] * scale.sigma[v];
            s.start(v, v);
            growRegion(t.vertexVertices, v, s, [&](int w) { return dist2(X[w], X[v]) <= r2 && N[w] != Vec3d(); });
            Vec3d sum;
            for (int u : s.queue)
                sum += N[u];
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

double noiseToRemove(const MeshMeasures& m)
{
    // What a clean tessellation reads as noise (its sampling, its fine detail) is not removed: the
    // variances subtract.
    return std::sqrt(std::max(0.0, m.noise * m.noise - m.tessellationNoise * m.tessellationNoise));
}

void setRanges(TrilateralMeshParams& p, double beta, int tuning, double noise, const TrilateralMeshParams& o)
{
    const bool noiseAware = tuning == TRILATERAL_TUNING_NOISE_AWARE;
    noise = std::max(noise, kNoiseFloor);
    // §3.3 with normals for gradients: sigma_s_theta = beta * spread (Eq. 11) and
    // R = sigma_s = sigma_s_theta; the distance range is a length, the normal scale times the sample
    // spacing (the mean edge), as sigma_s = sigma_s_theta equates the two for images at one sample
    // per pixel. Noise-aware: the ranges follow the normal noise the position noise causes, so
    // that differences of normals up to it are averaged and larger ones kept.
    const double perNoise = p.solver == TRILATERAL_MESH_SOLVER_CLOSED_FORM ? kClosedFormRangePerNormalNoise
                                                                           : kRangePerNormalNoise;
    const double theta = noiseAware ? perNoise * kNormalNoisePerNoise * noise : beta * p.normalSpread;
    p.sigmaNormal = o.sigmaNormal > 0 ? o.sigmaNormal : theta;
    p.regionThreshold = o.regionThreshold > 0 ? o.regionThreshold : theta;
    p.sigmaNormalRange = o.sigmaNormalRange > 0 ? o.sigmaNormalRange : theta;
    p.sigmaDistance = o.sigmaDistance > 0 ? o.sigmaDistance
                    : noiseAware ? perNoise * noise * p.meanEdgeLength : theta * p.meanEdgeLength;
}

TrilateralMeshParams deriveParams(const MeshMeasures& m, double sigmaSpace, double beta, int tuning, int solver,
                                  int iterations, const TrilateralMeshParams& o)
{
    TrilateralMeshParams p;
    p.solver = solver;
    p.meanEdgeLength = m.meanEdge;
    p.sigmaSpace = sigmaSpace > 0 ? sigmaSpace : sigmaPerEdge(solver) * m.meanEdge;
    p.windowRadius = kWindowPerSigma * p.sigmaSpace;
    p.normalSpread = m.spread;
    const bool noiseAware = tuning == TRILATERAL_TUNING_NOISE_AWARE;
    const bool leastSquares = solver == TRILATERAL_MESH_SOLVER_LEAST_SQUARES;
    p.iterations = iterations >= 0 ? iterations : leastSquares ? kLeastSquaresPasses : kClosedFormPasses;
    // The noise floor keeps the derivation finite on a noise-free mesh.
    const double removed = noiseToRemove(m);
    // No noise beyond what a clean tessellation reads: nothing to filter (the impulses are gone).
    if (noiseAware && iterations < 0 && removed == 0)
        p.iterations = 0;
    // Noise far below the shape's energy at the coarse scale (a coarse mesh whose features lie at
    // the scale of its edges): the passes would take away shape with the noise. Every pass takes
    // about as much shape as the one before, while the noise left to it falls (about as 1 / n
    // after n passes): pass n runs only when the noise exceeds n times the gate.
    if (noiseAware && leastSquares && iterations < 0 && m.coarseShape > 0)
    {
        const double passes = std::floor(removed / (kShapeGate * m.coarseShape));
        if (passes < p.iterations)
            p.iterations = (int)passes;
    }
    const double noise = std::max(removed, kNoiseFloor);
    p.distanceNoise = noiseAware ? m.noise * m.meanEdge : 0.0;
    p.normalNoise = noiseAware ? kNormalNoisePerNoise * m.noise : 0.0;
    setRanges(p, beta, tuning, removed, o);
    // The fit trusts the input positions in inverse proportion to the noise variance.
    // Across the normal, the noise is at most what the offsets across the normals show, and at most
    // the noise along them (isotropic noise): on a mesh with noise along its normals only, the
    // irregular sampling of the surface is not taken for noise.
    const double across = std::max(std::min(m.tangentNoise, removed), kNoiseFloor);
    const double trust = noiseAware ? (kReferenceNoise / noise) * (kReferenceNoise / noise) : 1.0;
    const double trustAcross = noiseAware ? (kReferenceNoise / across) * (kReferenceNoise / across) : 1.0;
    p.fitNormalWeight = o.fitNormalWeight > 0 ? o.fitNormalWeight : kFitNormalWeight * trust;
    p.fitTangentWeight = o.fitTangentWeight > 0 ? o.fitTangentWeight : kFitTangentWeight * trustAcross;
    p.fitMembraneWeight = o.fitMembraneWeight > 0 ? o.fitMembraneWeight
                        : noiseAware && leastSquares ? kMembraneWeight : 0.0;
    return p;
}

}}} // namespace cv::trilateral::mesh
