// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#include "precomp.hpp"
#include "mesh_solver.hpp"

#ifdef HAVE_CERES
#include <ceres/ceres.h>
#include <memory>
#endif

namespace cv {
namespace trilateral {
namespace mesh {

#ifdef HAVE_CERES

namespace {

// The three edges of one face against its filtered normal: r_k = n . (x_{k+1} - x_k) / scale.
// The residuals are linear in the positions, so the Jacobian is constant.
class FaceEdgesCost CV_FINAL : public ceres::SizedCostFunction<3, 3, 3, 3>
{
public:
    FaceEdgesCost(const Vec3d& n, double scale) : n_(n * (1.0 / scale)) {}

    bool Evaluate(double const* const* x, double* r, double** J) const CV_OVERRIDE
    {
        for (int k = 0; k < 3; k++)
        {
            const double* a = x[k];
            const double* b = x[(k + 1) % 3];
            r[k] = n_[0] * (b[0] - a[0]) + n_[1] * (b[1] - a[1]) + n_[2] * (b[2] - a[2]);
        }
        if (J)
        {
            // J[block][residual * 3 + coordinate]
            for (int blk = 0; blk < 3; blk++)
            {
                if (!J[blk])
                    continue;
                for (int k = 0; k < 3; k++)
                {
                    // residual k uses +x_{k+1} and -x_k
                    const double sgn = blk == (k + 1) % 3 ? 1.0 : blk == k ? -1.0 : 0.0;
                    for (int c = 0; c < 3; c++)
                        J[blk][k * 3 + c] = sgn * n_[c];
                }
            }
        }
        return true;
    }

private:
    Vec3d n_;
};

// A (x - anchor) / scale with A = sqrt(wn) n n^T + sqrt(wt) (I - n n^T): motion along the normal
// n costs wn, motion across it wt.
class AnchorCost CV_FINAL : public ceres::SizedCostFunction<3, 3>
{
public:
    AnchorCost(const Vec3d& anchor, const Vec3d& n, double wn, double wt, double scale) : a_(anchor)
    {
        const double sn = std::sqrt(wn) / scale, st = std::sqrt(wt) / scale;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++)
                A_(i, j) = sn * n[i] * n[j] + st * ((i == j ? 1.0 : 0.0) - n[i] * n[j]);
    }

    bool Evaluate(double const* const* x, double* r, double** J) const CV_OVERRIDE
    {
        const Vec3d d(x[0][0] - a_[0], x[0][1] - a_[1], x[0][2] - a_[2]);
        for (int i = 0; i < 3; i++)
            r[i] = A_(i, 0) * d[0] + A_(i, 1) * d[1] + A_(i, 2) * d[2];
        if (J && J[0])
            for (int i = 0; i < 9; i++)
                J[0][i] = A_(i / 3, i % 3);
        return true;
    }

private:
    Vec3d a_;
    Matx33d A_;
};

} // namespace

bool haveCeres() { return true; }

void fitVerticesToNormals(const Topology& t, const std::vector<uchar>& validFaces,
                          const std::vector<Vec3d>& faceNormals, const std::vector<Vec3d>& anchor,
                          const std::vector<Vec3d>& vertexNormals, const FitSettings& s, std::vector<Vec3d>& X)
{
    ceres::Problem::Options po;
    // The cost objects are owned here.
    po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    std::vector<std::unique_ptr<ceres::CostFunction> > costs;
    std::vector<uchar> used(t.numVertices, 0);
    const int nf = (int)t.faces.size();
    costs.reserve(nf + t.numVertices);
    for (int f = 0; f < nf; f++)
    {
        if (!validFaces[f])
            continue;
        const Vec3i& v = t.faces[f];
        costs.emplace_back(new FaceEdgesCost(faceNormals[f], s.edgeScale));
        problem.AddResidualBlock(costs.back().get(), nullptr, X[v[0]].val, X[v[1]].val, X[v[2]].val);
        used[v[0]] = used[v[1]] = used[v[2]] = 1;
    }
    for (int v = 0; v < t.numVertices; v++)
    {
        if (!used[v])
        {
            X[v] = anchor[v];
            continue;
        }
        costs.emplace_back(new AnchorCost(anchor[v], vertexNormals[v], s.normalWeight, s.tangentWeight, s.edgeScale));
        problem.AddResidualBlock(costs.back().get(), nullptr, X[v].val);
    }
    if (problem.NumResidualBlocks() == 0)
        return;
    ceres::Solver::Options o;
    // The problem is linear and starts near its solution: conjugate gradients on the normal
    // equations, warm-started, reach it in a few steps, where a sparse Cholesky factorisation
    // costs 4x more time here (measured on the fandisk pair).
    o.linear_solver_type = ceres::CGNR;
    o.max_num_iterations = 2;
    // One thread: the result must not depend on the number of threads.
    o.num_threads = 1;
    o.logging_type = ceres::SILENT;
    o.minimizer_progress_to_stdout = false;
    ceres::Solver::Summary summary;
    ceres::Solve(o, &problem, &summary);
    if (!summary.IsSolutionUsable())
        CV_Error_(Error::StsInternal, ("the Ceres vertex fit failed: %s", summary.message.c_str()));
}

#else

bool haveCeres() { return false; }

void fitVerticesToNormals(const Topology&, const std::vector<uchar>&, const std::vector<Vec3d>&,
                          const std::vector<Vec3d>&, const std::vector<Vec3d>&, const FitSettings&, std::vector<Vec3d>&)
{
    requireCeres();
}

#endif

void requireCeres()
{
    if (!haveCeres())
        CV_Error(Error::StsNotImplemented,
                 "TRILATERAL_MESH_SOLVER_CERES needs a build with the Ceres solver (Debian: libceres-dev); "
                 "use TRILATERAL_MESH_SOLVER_CLOSED_FORM");
}

}}} // namespace cv::trilateral::mesh
