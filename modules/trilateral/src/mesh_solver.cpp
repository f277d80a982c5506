// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The least-squares vertex update of the mesh filter: positions fitted to filtered face normals,
// anchored to the input, solved by block-Jacobi preconditioned conjugate gradients on the normal
// equations, matrix-free and deterministic for any number of threads.

#include "precomp.hpp"
#include "mesh_solver.hpp"
#include "mesh_stages.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

namespace {

//! Vertices per block of the reductions: partial sums are formed per block and added in block
//! order, so that dot products, and so the iterates, do not depend on the number of threads.
const int kBlock = 1024;

struct System
{
    const Topology& t;
    int blocks;                         //!< blocks of kBlock vertices
    std::vector<uchar> free;            //!< vertices of a face with a target (the others keep their anchor)
    std::vector<uchar> interior;        //!< vertices with a membrane term (M non-zero)
    std::vector<double> invCount;       //!< 1 / the number of neighbours of each vertex
    std::vector<Vec3d> scaledNormal;    //!< per face with a target n_f / l_f, 0 otherwise
    std::vector<Matx33d> W;             //!< anchor weight of each vertex
    std::vector<Matx33d> M;             //!< membrane weight of each vertex: mu P_v / l_v^2, 0 off the interior
    std::vector<Matx33d> Dinv;          //!< inverse of the diagonal block of each vertex
    mutable std::vector<Vec3d> y;       //!< the membrane's intermediate M_v (x_v - mean of neighbours)

    explicit System(const Topology& topo) : t(topo), blocks((topo.numVertices + kBlock - 1) / kBlock) {}

    //! body(i) for the vertices of each block, the blocks in parallel.
    template<typename F>
    void forEachVertex(const F& body) const
    {
        const int nv = t.numVertices;
        parallel_for_(Range(0, blocks), [&](const Range& r) {
            for (int i = r.start * kBlock, e = std::min(nv, r.end * kBlock); i < e; i++)
                body(i);
        });
    }

    /** out = H x for the free vertices (0 for the others); and, with @p dot, the partial sums of
    x . out per block, in dot[block], each added in vertex order (see blockSum). */
    void apply(const std::vector<Vec3d>& x, std::vector<Vec3d>& out, std::vector<double>* dot = nullptr) const
    {
        const int nv = t.numVertices;
        const Adjacency& A = t.vertexVertices;
        if (!M.empty())
        {
            y.resize(nv);
            forEachVertex([&](int v) {
                if (!interior[v])
                {
                    y[v] = Vec3d();
                    return;
                }
                Vec3d c;
                for (const int* u = A.begin(v); u != A.end(v); ++u)
                    c += x[*u];
                y[v] = M[v] * (x[v] - c * invCount[v]);
            });
        }
        if (dot)
            dot->assign(blocks, 0.0);
        parallel_for_(Range(0, blocks), [&](const Range& r) {
            for (int b = r.start; b < r.end; b++)
            {
                double d = 0;
                for (int i = b * kBlock, e = std::min(nv, (b + 1) * kBlock); i < e; i++)
                {
                    if (!free[i])
                    {
                        out[i] = Vec3d();
                        continue;
                    }
                    Vec3d s = W[i] * x[i];
                    for (const int* f = t.vertexFaces.begin(i); f != t.vertexFaces.end(i); ++f)
                    {
                        const Vec3d& n = scaledNormal[*f];
                        if (n == Vec3d())
                            continue;
                        const Vec3i& v = t.faces[*f];
                        for (int k = 0; k < 3; k++)
                            if (v[k] != i)
                                s += n * n.dot(x[i] - x[v[k]]);
                    }
                    if (!M.empty())
                    {
                        // L^T y: the vertex's own term, less its share in each neighbour's.
                        s += y[i];
                        for (const int* w = A.begin(i); w != A.end(i); ++w)
                            s -= y[*w] * invCount[*w];
                    }
                    out[i] = s;
                    d += x[i].dot(s);
                }
                if (dot)
                    (*dot)[b] = d;
            }
        });
    }
};

//! The sum of the partial sums, in block order.
double total(const std::vector<double>& partial)
{
    double s = 0;
    for (double p : partial)
        s += p;
    return s;
}

//! Sum over blocks of f(i) for i in the block, added in block order.
template<typename F>
double blockSum(int n, const F& f, std::vector<double>& partial)
{
    const int blocks = (n + kBlock - 1) / kBlock;
    partial.assign(blocks, 0.0);
    parallel_for_(Range(0, blocks), [&](const Range& r) {
        for (int b = r.start; b < r.end; b++)
        {
            double s = 0;
            for (int i = b * kBlock, e = std::min(n, (b + 1) * kBlock); i < e; i++)
                s += f(i);
            partial[b] = s;
        }
    });
    return total(partial);
}

} // namespace

int fitVerticesToNormals(const Topology& t, const std::vector<uchar>& validFaces,
                         const std::vector<Vec3d>& faceNormals, const std::vector<Vec3d>& anchor,
                         const std::vector<Vec3d>& vertexNormals, const FitSettings& s, std::vector<Vec3d>& X)
{
    const int nv = t.numVertices, nf = (int)t.faces.size();
    CV_Assert((int)s.scale.size() == nv && (int)X.size() == nv && (int)anchor.size() == nv);
    System sys(t);
    sys.free.assign(nv, 0);
    sys.scaledNormal.assign(nf, Vec3d());
    for (int f = 0; f < nf; f++)
    {
        if (!validFaces[f] || faceNormals[f] == Vec3d())
            continue;
        const Vec3i& v = t.faces[f];
        const double l = (s.scale[v[0]] + s.scale[v[1]] + s.scale[v[2]]) * (1.0 / 3.0);
        if (!(l > 0))
            continue;
        sys.scaledNormal[f] = faceNormals[f] * (1.0 / l);
        sys.free[v[0]] = sys.free[v[1]] = sys.free[v[2]] = 1;
    }
    sys.invCount.assign(nv, 0.0);
    for (int v = 0; v < nv; v++)
        if (t.vertexVertices.count(v) > 0)
            sys.invCount[v] = 1.0 / t.vertexVertices.count(v);
    sys.W.assign(nv, Matx33d::zeros());
    sys.Dinv.assign(nv, Matx33d::zeros());
    if (s.membraneWeight > 0)
    {
        // On interior free vertices only: at a boundary the mean of the neighbours lies inwards,
        // and the membrane would pull the border in.
        sys.M.assign(nv, Matx33d::zeros());
        sys.interior.assign(nv, 0);
        sys.forEachVertex([&](int v) {
            if (!sys.free[v] || t.onIrregularEdge[v] || t.vertexVertices.count(v) == 0)
                return;
            for (const int* u = t.vertexVertices.begin(v); u != t.vertexVertices.end(v); ++u)
                if (!sys.free[*u])
                    return;
            const Vec3d& m = vertexNormals[v];
            sys.M[v] = (Matx33d::eye() - m * m.t()) * (s.membraneWeight / (s.scale[v] * s.scale[v]));
            sys.interior[v] = 1;
        });
    }
    std::vector<Vec3d> b(nv), x(nv), r(nv), z(nv), p(nv), q(nv);
    sys.forEachVertex([&](int i) {
        if (!sys.free[i])
        {
            X[i] = anchor[i];
            return;
        }
        const Vec3d& m = vertexNormals[i];
        const Matx33d mm = m * m.t();
        const double k = s.weight.empty() ? 1.0 : s.weight[i];
        const double inv2 = k / (s.scale[i] * s.scale[i]);
        sys.W[i] = (mm * std::max(s.normalWeight, kMinFitWeight)
                    + (Matx33d::eye() - mm) * std::max(s.tangentWeight, kMinFitWeight)) * inv2;
        Matx33d D = sys.W[i];
        for (const int* f = t.vertexFaces.begin(i); f != t.vertexFaces.end(i); ++f)
        {
            const Vec3d& n = sys.scaledNormal[*f];
            // Two edges of the face meet at i.
            D += (n * n.t()) * 2.0;
        }
        if (!sys.M.empty())
        {
            D += sys.M[i];
            for (const int* w = t.vertexVertices.begin(i); w != t.vertexVertices.end(i); ++w)
            {
                const double share = 1.0 / t.vertexVertices.count(*w);
                D += sys.M[*w] * (share * share);
            }
        }
        sys.Dinv[i] = D.inv(DECOMP_CHOLESKY);
        b[i] = sys.W[i] * anchor[i];
    });

    // A face with a target makes its three vertices free, so no edge term joins a free vertex to
    // a fixed one and the fixed vertices do not enter the system. The unknown is the displacement
    // from the anchor, d = x - a: H d = W a - H a = -(edge terms) a, which a translation of the
    // mesh does not change, so that the relative tolerance means the same for any placement.
    std::vector<double> partial, partialRz(sys.blocks), partialRr(sys.blocks);
    sys.forEachVertex([&](int i) { x[i] = sys.free[i] ? anchor[i] : Vec3d(); });
    sys.apply(x, q);
    sys.forEachVertex([&](int i) {
        b[i] = sys.free[i] ? b[i] - q[i] : Vec3d();
        x[i] = sys.free[i] ? X[i] - anchor[i] : Vec3d();
    });
    sys.apply(x, q);
    // The residual, its preconditioned form z and the partial sums of r . z and r . r, in one
    // sweep (each block's sums in vertex order, as blockSum adds them).
    auto preconditionAndSum = [&](const Range& range) {
        for (int blk = range.start; blk < range.end; blk++)
        {
            double rz = 0, rr = 0;
            for (int i = blk * kBlock, e = std::min(nv, (blk + 1) * kBlock); i < e; i++)
            {
                z[i] = sys.free[i] ? sys.Dinv[i] * r[i] : Vec3d();
                rz += r[i].dot(z[i]);
                rr += r[i].dot(r[i]);
            }
            partialRz[blk] = rz;
            partialRr[blk] = rr;
        }
    };
    sys.forEachVertex([&](int i) { r[i] = sys.free[i] ? b[i] - q[i] : Vec3d(); });
    const double bb = blockSum(nv, [&](int i) { return b[i].dot(b[i]); }, partial);
    const double tol2 = s.tolerance * s.tolerance * bb;
    parallel_for_(Range(0, sys.blocks), preconditionAndSum);
    p = z;
    double rz = total(partialRz), rr = total(partialRr);
    int it = 0;
    for (; it < s.maxIterations && rr > tol2 && rz > 0; it++)
    {
        sys.apply(p, q, &partial);
        const double pq = total(partial);
        if (!(pq > 0))
            break;
        const double alpha = rz / pq;
        parallel_for_(Range(0, sys.blocks), [&](const Range& range) {
            for (int i = range.start * kBlock, e = std::min(nv, range.end * kBlock); i < e; i++)
            {
                x[i] += p[i] * alpha;
                r[i] -= q[i] * alpha;
            }
            preconditionAndSum(range);
        });
        const double rzNew = total(partialRz);
        rr = total(partialRr);
        const double beta = rzNew / rz;
        rz = rzNew;
        sys.forEachVertex([&](int i) { p[i] = z[i] + p[i] * beta; });
    }
    sys.forEachVertex([&](int i) {
        if (sys.free[i])
            X[i] = anchor[i] + x[i];
    });
    return it;
}

}}} // namespace cv::trilateral::mesh
