// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#include "mesh_io.hpp"
#include "sample_utils.hpp"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/exporter/BaseExporter.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace mesh_io {

namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::VertexHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec3ui;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;
using OpenMesh::Vec4ui;
using StatusInfo = OpenMesh::Attributes::StatusInfo;

// OpenMesh's readers talk to a BaseImporter. This one records what they report, in order, instead
// of building a half-edge mesh (which would drop or split faces it cannot represent).
class ArrayImporter : public OpenMesh::IO::BaseImporter
{
public:
    std::vector<Vec3d> points;
    std::vector<Vec3d> normals;
    std::vector<std::vector<int> > faces;
    bool anyNormal = false;

    VertexHandle add_vertex(const Vec3f& p) override { return add_vertex(Vec3d(p)); }
    VertexHandle add_vertex(const Vec3d& p) override
    {
        points.push_back(p);
        normals.push_back(Vec3d(0, 0, 0));
        return VertexHandle((int)points.size() - 1);
    }
    VertexHandle add_vertex() override { return add_vertex(Vec3d(0, 0, 0)); }
    FaceHandle add_face(const VHandles& idx) override
    {
        std::vector<int> f(idx.size());
        for (size_t i = 0; i < idx.size(); i++)
            f[i] = idx[i].idx();
        faces.push_back(f);
        return FaceHandle((int)faces.size() - 1);
    }
    void set_point(VertexHandle v, const Vec3f& p) override
    {
        if (valid(v))
            points[v.idx()] = Vec3d(p);
    }
    void set_normal(VertexHandle v, const Vec3f& n) override { set_normal(v, Vec3d(n)); }
    void set_normal(VertexHandle v, const Vec3d& n) override
    {
        if (valid(v))
        {
            normals[v.idx()] = n;
            anyNormal = true;
        }
    }
    size_t n_vertices() const override { return points.size(); }
    size_t n_faces() const override { return faces.size(); }
    size_t n_edges() const override { return 0; }

    // Half-edge connectivity, texture coordinates, colours and status are not kept.
    HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
    FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
    void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
    void set_face_texindex(FaceHandle, int) override {}
    void set_halfedge(VertexHandle, HalfedgeHandle) override {}
    void set_color(VertexHandle, const Vec3uc&) override {}
    void set_color(VertexHandle, const Vec4uc&) override {}
    void set_color(VertexHandle, const Vec3f&) override {}
    void set_color(VertexHandle, const Vec4f&) override {}
    void set_texcoord(VertexHandle, const Vec2f&) override {}
    void set_texcoord(VertexHandle, const Vec3f&) override {}
    void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
    void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
    void set_status(VertexHandle, const StatusInfo&) override {}
    void set_status(HalfedgeHandle, const StatusInfo&) override {}
    void set_status(EdgeHandle, const StatusInfo&) override {}
    void set_status(FaceHandle, const StatusInfo&) override {}
    void set_next(HalfedgeHandle, HalfedgeHandle) override {}
    void set_face(HalfedgeHandle, FaceHandle) override {}
    void request_face_texcoords2D() override {}
    void set_color(EdgeHandle, const Vec3uc&) override {}
    void set_color(EdgeHandle, const Vec4uc&) override {}
    void set_color(EdgeHandle, const Vec3f&) override {}
    void set_color(EdgeHandle, const Vec4f&) override {}
    void set_normal(FaceHandle, const Vec3f&) override {}
    void set_normal(FaceHandle, const Vec3d&) override {}
    void set_color(FaceHandle, const Vec3uc&) override {}
    void set_color(FaceHandle, const Vec4uc&) override {}
    void set_color(FaceHandle, const Vec3f&) override {}
    void set_color(FaceHandle, const Vec4f&) override {}
    void add_texture_information(int, std::string) override {}
    // Some readers (PLY) store custom properties in a kernel: offer one that is never read.
    OpenMesh::BaseKernel* kernel() override { return &ignoredProperties_; }

private:
    OpenMesh::BaseKernel ignoredProperties_;
    bool valid(VertexHandle v) const { return v.idx() >= 0 && (size_t)v.idx() < points.size(); }
};

// OpenMesh's writers read from a BaseExporter; this one serves the arrays of a Mesh.
class ArrayExporter : public OpenMesh::IO::BaseExporter
{
public:
    explicit ArrayExporter(const Mesh& m) : m_(m) {}

    Vec3f point(VertexHandle v) const override { return Vec3f(pointd(v)); }
    Vec3d pointd(VertexHandle v) const override { return row(m_.vertices, v.idx()); }
    bool is_point_double() const override { return true; }
    Vec3f normal(VertexHandle v) const override { return Vec3f(normald(v)); }
    Vec3d normald(VertexHandle v) const override
    {
        return m_.normals.empty() ? Vec3d(0, 0, 0) : row(m_.normals, v.idx());
    }
    bool is_normal_double() const override { return true; }
    bool has_vertex_normals() const override { return !m_.normals.empty(); }
    unsigned int get_vhandles(FaceHandle f, std::vector<VertexHandle>& out) const override
    {
        const std::vector<int>& p = m_.polygons[f.idx()];
        out.resize(p.size());
        for (size_t i = 0; i < p.size(); i++)
            out[i] = VertexHandle(p[i]);
        return (unsigned int)p.size();
    }
    size_t n_vertices() const override { return (size_t)m_.vertices.rows; }
    size_t n_faces() const override { return m_.polygons.size(); }
    size_t n_edges() const override { return 0; }
    bool is_triangle_mesh() const override
    {
        return std::all_of(m_.polygons.begin(), m_.polygons.end(),
                           [](const std::vector<int>& p) { return p.size() == 3; });
    }

    // Nothing else is stored: neutral values.
    Vec3uc color(VertexHandle) const override { return Vec3uc(0, 0, 0); }
    Vec4uc colorA(VertexHandle) const override { return Vec4uc(0, 0, 0, 0); }
    Vec3ui colori(VertexHandle) const override { return Vec3ui(0, 0, 0); }
    Vec4ui colorAi(VertexHandle) const override { return Vec4ui(0, 0, 0, 0); }
    Vec3f colorf(VertexHandle) const override { return Vec3f(0, 0, 0); }
    Vec4f colorAf(VertexHandle) const override { return Vec4f(0, 0, 0, 0); }
    Vec2f texcoord(VertexHandle) const override { return Vec2f(0, 0); }
    Vec2f texcoord(HalfedgeHandle) const override { return Vec2f(0, 0); }
    StatusInfo status(VertexHandle) const override { return StatusInfo(); }
    HalfedgeHandle getHeh(FaceHandle, VertexHandle) const override { return HalfedgeHandle(); }
    unsigned int get_face_texcoords(std::vector<Vec2f>&) const override { return 0; }
    Vec3f normal(FaceHandle) const override { return Vec3f(0, 0, 0); }
    Vec3d normald(FaceHandle) const override { return Vec3d(0, 0, 0); }
    Vec3uc color(FaceHandle) const override { return Vec3uc(0, 0, 0); }
    Vec4uc colorA(FaceHandle) const override { return Vec4uc(0, 0, 0, 0); }
    Vec3ui colori(FaceHandle) const override { return Vec3ui(0, 0, 0); }
    Vec4ui colorAi(FaceHandle) const override { return Vec4ui(0, 0, 0, 0); }
    Vec3f colorf(FaceHandle) const override { return Vec3f(0, 0, 0); }
    Vec4f colorAf(FaceHandle) const override { return Vec4f(0, 0, 0, 0); }
    StatusInfo status(FaceHandle) const override { return StatusInfo(); }
    Vec3uc color(EdgeHandle) const override { return Vec3uc(0, 0, 0); }
    Vec4uc colorA(EdgeHandle) const override { return Vec4uc(0, 0, 0, 0); }
    Vec3ui colori(EdgeHandle) const override { return Vec3ui(0, 0, 0); }
    Vec4ui colorAi(EdgeHandle) const override { return Vec4ui(0, 0, 0, 0); }
    Vec3f colorf(EdgeHandle) const override { return Vec3f(0, 0, 0); }
    Vec4f colorAf(EdgeHandle) const override { return Vec4f(0, 0, 0, 0); }
    StatusInfo status(EdgeHandle) const override { return StatusInfo(); }
    int get_halfedge_id(VertexHandle) override { return -1; }
    int get_halfedge_id(FaceHandle) override { return -1; }
    int get_next_halfedge_id(HalfedgeHandle) override { return -1; }
    int get_to_vertex_id(HalfedgeHandle) override { return -1; }
    int get_face_id(HalfedgeHandle) override { return -1; }
    StatusInfo status(HalfedgeHandle) const override { return StatusInfo(); }
    // Some writers (PLY) look for custom properties in a kernel: offer one that holds none.
    const OpenMesh::BaseKernel* kernel() override { return &noProperties_; }

private:
    static Vec3d row(const cv::Mat& m, int i)
    {
        const double* p = m.ptr<double>(i);
        return Vec3d(p[0], p[1], p[2]);
    }
    const Mesh& m_;
    OpenMesh::BaseKernel noProperties_;
};

cv::Mat toMat(const std::vector<Vec3d>& v)
{
    cv::Mat m((int)v.size(), 3, CV_64F);
    for (size_t i = 0; i < v.size(); i++)
        for (int k = 0; k < 3; k++)
            m.at<double>((int)i, k) = v[i][k];
    return m;
}

// OpenMesh reports every file it writes on its log stream; errors still go to its error stream.
void quietLog()
{
    static const bool done = (omlog().disable(), true);
    (void)done;
}

} // namespace

Mesh read(const std::string& path)
{
    quietLog();
    ArrayImporter imp;
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    if (!OpenMesh::IO::IOManager().read(path, imp, opt))
        throw std::runtime_error("cannot read the mesh " + path);
    Mesh m;
    m.vertices = toMat(imp.points);
    if (imp.anyNormal && opt.check(OpenMesh::IO::Options::VertexNormal))
        m.normals = toMat(imp.normals);
    m.polygons = std::move(imp.faces);
    return m;
}

void write(const std::string& path, const Mesh& mesh, bool ascii)
{
    CV_Assert(mesh.vertices.type() == CV_64FC1 && mesh.vertices.cols == 3);
    CV_Assert(mesh.normals.empty() || (mesh.normals.type() == CV_64FC1 && mesh.normals.size() == mesh.vertices.size()));
    OpenMesh::IO::Options opt;
    const std::string ext = sample::lowerExtension(path);
    if (!ascii && (ext == "ply" || ext == "stl" || ext == "om"))
        opt += OpenMesh::IO::Options::Binary;
    if (!mesh.normals.empty())
        opt += OpenMesh::IO::Options::VertexNormal;
    quietLog();
    ArrayExporter exp(mesh);
    // 17 significant digits: a double survives the round trip through an ascii file.
    if (!OpenMesh::IO::IOManager().write(path, exp, opt, 17))
        throw std::runtime_error("cannot write the mesh " + path);
}

cv::Mat triangulate(const std::vector<std::vector<int> >& polygons, std::vector<int>* polygonOf)
{
    std::vector<cv::Vec3i> tris;
    if (polygonOf)
        polygonOf->clear();
    for (size_t p = 0; p < polygons.size(); p++)
    {
        const std::vector<int>& f = polygons[p];
        for (size_t k = 1; k + 1 < f.size(); k++)
        {
            tris.push_back(cv::Vec3i(f[0], f[k], f[k + 1]));
            if (polygonOf)
                polygonOf->push_back((int)p);
        }
    }
    if (tris.empty())
        return cv::Mat(0, 3, CV_32S);
    return cv::Mat(tris, true).reshape(1, (int)tris.size());
}

} // namespace mesh_io
