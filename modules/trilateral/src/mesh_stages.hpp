// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The stages of the trilateral mesh filter (§4.2) on the internal mesh representation.

#ifndef OPENCV_TRILATERAL_MESH_STAGES_HPP
#define OPENCV_TRILATERAL_MESH_STAGES_HPP

#include "opencv2/trilateral/mesh_filter.hpp"
#include "mesh_topology.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

inline double dist2(const Vec3d& a, const Vec3d& b)
{
    const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return x * x + y * y + z * z;
}

//! Traversal state of one worker: the tag of the last search that reached each item, the items
//! found, and room for the exponents of their weights.
struct Scratch
{
    std::vector<int> mark;
    std::vector<int> queue;
    std::vector<double> a, b;
    explicit Scratch(size_t items) : mark(items, -1) {}
};

//! Stripes for parallel_for_ over n items: enough to balance, few enough that the per-stripe
//! Scratch stays cheap. Results do not depend on it.
int stripesFor(int n);

/** Eqs. 4-5 with vertex normals in place of gradients: each normal becomes the normalised sum of
the normals of the vertices around it (those joined to it by edges within windowRadius),
weighted by a Gaussian of sigmaSpace on the 3-D distance and one of sigmaNormal on the difference
of normals. Zero normals stay zero and take no part. */
void smoothVertexNormals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                         double sigmaSpace, double sigmaNormal, double windowRadius, std::vector<Vec3d>& out);

/** Eq. 12 (the region of every vertex: its valid faces, grown by breadth-first search over shared
edges to faces whose normal differs from Ntheta by at most regionThreshold and whose centroid lies
within windowRadius), Eqs. 14-16 (Nout) and Eqs. 17-19 (Xout, moved along Ntheta).
regionSize, when given, receives the number of faces in each region. */
void filterVertices(const Topology& t, const std::vector<Vec3d>& X, const FaceGeometry& g,
                    const std::vector<Vec3d>& Ntheta, const TrilateralMeshParams& p,
                    std::vector<Vec3d>& Nout, std::vector<Vec3d>& Xout, std::vector<int>* regionSize);

/** The normal filter of §4.2.1 centred at each face (centroid and normal of the face in place of
the vertex): Eqs. 4-5 over the faces connected to it within windowRadius, then the region of
Eq. 12 grown from the faces that share a vertex with it, then Eqs. 14-16. */
void filterFaceNormals(const Topology& t, const FaceGeometry& g, const TrilateralMeshParams& p,
                       std::vector<Vec3d>& out, std::vector<int>* regionSize);

//! Per active face, the normalised sum of its vertices' normals (the closed form's filtered
//! normal of a face); 0 where the sum vanishes and for inactive faces.
void faceMeanNormals(const Topology& t, const std::vector<Vec3d>& vertexNormals, std::vector<Vec3d>& out);

/** The fold-over safeguard (see stages::guardMeshFoldOvers): while a face that has an area at X
is, at Xnew, of zero area or more than 90 degrees both from its target and from its normal at X,
the moves X -> Xnew of its vertices are halved, up to three times, then cancelled. Returns the
number of vertices whose move was shortened or cancelled. */
int guardFoldOvers(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& target,
                   std::vector<Vec3d>& Xnew);

/** One relaxation step along the surface for the faces turned over (see
stages::relaxMeshFoldOvers): the vertices of every face more than 90 degrees from its non-zero
target, or of zero area, move to the mean of their neighbours projected on the plane orthogonal
to the mean target of their faces, through guardFoldOvers; vertices on boundary or non-manifold
edges stay. Returns the number of vertices moved (before the guard). */
int relaxFoldedFaces(const Topology& t, const std::vector<Vec3d>& target, std::vector<Vec3d>& X);

//! Median of |n_f - n_g| over the edges between two valid faces (robust scale of normal noise).
double normalNoise(const Topology& t, const FaceGeometry& g);

//! Median distance from each vertex to the plane through the mean of its neighbours, orthogonal
//! to its normal (robust scale of position noise).
double distanceNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N);

//! The mesh analogue of max G_avg - min G_avg (Eq. 11): the normals averaged over the vertices
//! within @p radius of each vertex; twice the largest distance of one of them from their mean.
double normalSpread(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N, double radius);

//! The derived parameters for one iteration (see TrilateralMeshParams); spread is fixed per mesh.
TrilateralMeshParams deriveIterationParams(const TrilateralMeshParams& base, double beta, int tuning,
                                           double normalNoise, double distanceNoise,
                                           const TrilateralMeshParams& overrides);

}}} // namespace cv::trilateral::mesh

#endif
