// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Mesh files <-> cv::Mat for the samples, through OpenMesh's readers and writers (OBJ, OFF, PLY
// ascii and binary, STL, OM). The file's vertex order and face list are kept exactly: faces that
// OpenMesh's own half-edge mesh would reject or split (non-manifold, degenerate, out of range)
// reach the caller unchanged, so that results can be compared vertex by vertex.

#ifndef TRILATERAL_SAMPLES_MESH_IO_HPP
#define TRILATERAL_SAMPLES_MESH_IO_HPP

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace mesh_io {

struct Mesh
{
    cv::Mat vertices;                        //!< N x 3, CV_64F
    cv::Mat normals;                         //!< N x 3, CV_64F; empty when the file has none
    std::vector<std::vector<int> > polygons; //!< faces as read, any number of corners
};

//! Reads a mesh; throws std::runtime_error when the file cannot be read.
Mesh read(const std::string& path);

//! Writes a mesh; the format follows the extension. Normals are written when @p mesh has them
//! and the format stores them. PLY and STL are written binary unless @p ascii.
void write(const std::string& path, const Mesh& mesh, bool ascii = false);

//! Fan triangulation of the polygons: M x 3 CV_32S, and for each triangle the polygon it came
//! from. Polygons with fewer than 3 corners give no triangle.
cv::Mat triangulate(const std::vector<std::vector<int> >& polygons, std::vector<int>* polygonOf = nullptr);

} // namespace mesh_io

#endif
