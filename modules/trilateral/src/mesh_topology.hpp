// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Triangle meshes given as cv::Mat: checks, adjacency and per-face geometry, shared by the mesh
// filter's stages.

#ifndef OPENCV_TRILATERAL_MESH_TOPOLOGY_HPP
#define OPENCV_TRILATERAL_MESH_TOPOLOGY_HPP

#include "opencv2/core.hpp"

#include <vector>

namespace cv {
namespace trilateral {
namespace mesh {

//! Compressed adjacency lists: the neighbours of item i are items[start[i] .. start[i+1]).
struct Adjacency
{
    std::vector<int> start;
    std::vector<int> items;

    int count(int i) const { return start[i + 1] - start[i]; }
    const int* begin(int i) const { return items.data() + start[i]; }
    const int* end(int i) const { return items.data() + start[i + 1]; }
};

//! Connectivity of a triangle mesh. Faces that repeat a vertex index, faces of zero area in the
//! input, and repeated copies of a face (the same three vertices in any order) are inactive: they
//! stay in the face list but take no part in adjacency or filtering.
struct Topology
{
    int numVertices = 0;
    std::vector<Vec3i> faces;
    std::vector<uchar> active;      //!< per face
    Adjacency vertexFaces;          //!< active faces around each vertex, increasing
    Adjacency vertexVertices;       //!< vertices joined to each vertex by an edge of an active face
    Adjacency faceFaces;            //!< active faces sharing an edge with each active face
    std::vector<Vec2i> edgeList;    //!< every edge of the active faces once, (lower, higher)
    std::vector<uchar> onIrregularEdge; //!< per vertex: on a boundary or non-manifold edge

    int repeatedIndexFaces = 0;
    int zeroAreaFaces = 0;
    int duplicateFaces = 0;
    int boundaryEdges = 0;          //!< edges of one active face
    int nonManifoldEdges = 0;       //!< edges of three or more active faces
    int isolatedVertices = 0;       //!< vertices of no active face
};

/** The points (N x 3 one-channel, or N x 1 / 1 x N three-channel; CV_32F or CV_64F) as a
continuous N x 3 one-channel matrix of the same depth; empty for empty input. Throws a
cv::Exception naming @p name for any other layout or depth. */
Mat pointsAsRows(InputArray points, const char* name);

//! pointsAsRows, then the rows as doubles; throws when a coordinate is not finite.
void readPoints(InputArray points, const char* name, std::vector<Vec3d>& out);

//! Writes the points in the layout and depth of @p like.
void writePoints(const std::vector<Vec3d>& points, InputArray like, OutputArray dst);

/** Checks the faces (M x 3 one-channel or M x 1 / 1 x M three-channel CV_32S, every index in
[0, X.size())) and builds the topology for the vertex positions X. */
Topology buildTopology(InputArray faces, const std::vector<Vec3d>& X);

//! Unit normal and area of a triangle; false when its area is zero to the precision of the
//! coordinates.
bool faceNormal(const Vec3d& a, const Vec3d& b, const Vec3d& c, Vec3d& n, double& area);

//! Geometry of the faces for one set of vertex positions.
struct FaceGeometry
{
    std::vector<Vec3d> normal;      //!< unit normal, 0 for inactive and zero-area faces
    std::vector<Vec3d> centroid;
    std::vector<double> area;
    std::vector<uchar> valid;       //!< active and of non-zero area for these positions
};

void computeFaceGeometry(const Topology& topo, const std::vector<Vec3d>& X, FaceGeometry& g);

//! Mean of @p faceNormals over the valid faces around each vertex, weighted by their areas in
//! @p g, normalised; 0 where a vertex has no valid face.
void areaWeightedVertexNormals(const Topology& topo, const FaceGeometry& g, const std::vector<Vec3d>& faceNormals,
                               std::vector<Vec3d>& n);

//! Mean length of the edges of the valid faces, each face's three edges (so an edge between two
//! faces counts twice, as it does on a closed mesh); 0 without valid faces. Invalid faces do not
//! change it.
double meanEdgeLength(const Topology& topo, const FaceGeometry& g, const std::vector<Vec3d>& X);

}}} // namespace cv::trilateral::mesh

#endif
