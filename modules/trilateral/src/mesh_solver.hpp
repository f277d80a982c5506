// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Vertex positions fitted to filtered face normals: the least-squares vertex update of the mesh
// filter, solved with Ceres where the build found it (HAVE_CERES).

#ifndef OPENCV_TRILATERAL_MESH_SOLVER_HPP
#define OPENCV_TRILATERAL_MESH_SOLVER_HPP

#include "mesh_topology.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

struct FitSettings
{
    double normalWeight;    //!< weight of motion along the vertex normal, against the edge terms
    double tangentWeight;   //!< weight of motion across the vertex normal
    double edgeScale;       //!< lengths are measured in units of it (the mean edge length)
};

/** Minimises, over the vertex positions x,
    sum over valid faces f and their edges (i, j) of (n_f . (x_i - x_j))^2
  + sum over vertices v of valid faces of normalWeight ((x_v - a_v) . m_v)^2
                                          + tangentWeight |(x_v - a_v) - ((x_v - a_v) . m_v) m_v|^2,
all lengths in units of edgeScale, with a the anchor and m the unit vertex normals. X is the
starting point on input and the solution on output (two Gauss-Newton steps with conjugate
gradients: enough when X starts near the solution, as in the filter's passes); vertices of no
valid face get their anchor. Throws StsNotImplemented in builds without Ceres. */
void fitVerticesToNormals(const Topology& t, const std::vector<uchar>& validFaces,
                          const std::vector<Vec3d>& faceNormals, const std::vector<Vec3d>& anchor,
                          const std::vector<Vec3d>& vertexNormals, const FitSettings& s, std::vector<Vec3d>& X);

//! True when the build has the Ceres solver.
bool haveCeres();

//! Throws StsNotImplemented, naming the remedy, in builds without Ceres.
void requireCeres();

}}} // namespace cv::trilateral::mesh

#endif
