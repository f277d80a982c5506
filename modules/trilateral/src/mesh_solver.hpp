// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Vertex positions fitted to filtered face normals: the least-squares vertex update of the mesh
// filter.

#ifndef OPENCV_TRILATERAL_MESH_SOLVER_HPP
#define OPENCV_TRILATERAL_MESH_SOLVER_HPP

#include "mesh_topology.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

//! The least anchor weight the fit uses, in units of the edge terms' (lengths in local edge
//! lengths). Both FitSettings weights act as at least this: below it (0 included) a vertex whose
//! faces are coplanar could slide along them unchecked, and the system would be singular.
const double kMinFitWeight = 1e-6;

struct FitSettings
{
    double normalWeight;            //!< weight of motion along the vertex normal, against the edge terms
    double tangentWeight;           //!< weight of motion across the vertex normal (both: >= kMinFitWeight in effect)
    std::vector<double> scale;      //!< per vertex: lengths are measured in units of it (local edge length)
    std::vector<double> weight;     //!< per vertex: factor of both anchor weights; empty: 1
    double membraneWeight = 0;      //!< weight of the tangential membrane term
    double tolerance = 1e-6;        //!< stop when |residual| <= tolerance |right-hand side|
    int maxIterations = 500;
};

/** Minimises, over the vertex positions x,
    sum over valid faces f with a target and their edges (i, j) of (n_f . (x_i - x_j))^2 / l_f^2
  + sum over their vertices v of k_v [normalWeight ((x_v - a_v) . m_v)^2
                                      + tangentWeight |(x_v - a_v) - ((x_v - a_v) . m_v) m_v|^2] / l_v^2,
  + membraneWeight sum over interior vertices v of |P_v (x_v - mean of its neighbours)|^2 / l_v^2,
with a the anchor, m the unit vertex normals, P_v = I - m_v m_v^T, l_v = scale[v], l_f the mean
of its vertices' and k = weight (1 when empty). The membrane term evens out the vertices along
the surface without moving them across it; interior: a free vertex of no boundary or
non-manifold edge whose neighbours are all free. The normal equations are solved by conjugate gradients with a 3 x 3
block-Jacobi preconditioner, from X (which receives the solution); vertices of no face with a
target get their anchor. Returns the number of iterations. */
int fitVerticesToNormals(const Topology& t, const std::vector<uchar>& validFaces,
                         const std::vector<Vec3d>& faceNormals, const std::vector<Vec3d>& anchor,
                         const std::vector<Vec3d>& vertexNormals, const FitSettings& s, std::vector<Vec3d>& X);

}}} // namespace cv::trilateral::mesh

#endif
