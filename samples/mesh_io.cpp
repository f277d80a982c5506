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
#include <cstdint>
#include <fstream>
#include <sstream>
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


// ---- Checks of a file before OpenMesh reads it --------------------------------------------------
// OpenMesh's readers trust the counts in a file: a PLY or OFF header that declares more vertices
// or faces than the file holds, or a face that lists more corners than its line or the rest of
// the file holds, makes them allocate for it (std::bad_alloc, or gigabytes) or loop over missing
// data; a file of another format behind a known extension reaches them too. These checks walk the
// file's structure without storing it, and throw std::runtime_error with one line naming the path.

[[noreturn]] void malformed(const std::string& path, const std::string& why)
{
    throw std::runtime_error(path + ": " + why);
}

uint64_t fileSize(const std::string& path)
{
    std::ifstream f(path, std::ios::binary | std::ios::ate);
    if (!f)
        throw std::runtime_error("cannot read the mesh " + path);
    return (uint64_t)f.tellg();
}

//! A non-negative count read from text, at most `limit`.
bool parseCount(const std::string& s, uint64_t limit, uint64_t& v)
{
    if (s.empty() || s.size() > 19 || !std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit((unsigned char)c); }))
        return false;
    v = std::stoull(s);
    return v <= limit;
}

int plyTypeSize(const std::string& t)
{
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
}

void checkPly(const std::string& path)
{
    const uint64_t size = fileSize(path);
    std::ifstream in(path, std::ios::binary);
    std::string line;
    if (!std::getline(in, line) || (line != "ply" && line != "ply\r"))
        malformed(path, "not a PLY file (its first line is not 'ply')");
    struct Property { bool list; bool countSigned; int countSize, itemSize; };
    struct Element { std::string name; uint64_t count; std::vector<Property> props; };
    std::vector<Element> elements;
    std::string format;
    bool ended = false;
    while (!ended && std::getline(in, line))
    {
        if ((uint64_t)in.tellg() > (1u << 20))
            malformed(path, "no end_header in the first MiB: not a PLY file, or a damaged header");
        // OpenMesh's header parser loops forever on some malformed lines (a version or a count
        // that is not a number, control bytes): only the lines of the PLY format pass.
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (std::any_of(line.begin(), line.end(), [](char c) { return (unsigned char)c < 0x20 && c != '\t'; }) ||
            std::any_of(line.begin(), line.end(), [](char c) { return (unsigned char)c >= 0x7f; }))
            malformed(path, "the PLY header holds a line with control or non-ASCII bytes");
        std::istringstream ls(line);
        std::string word;
        ls >> word;
        // OpenMesh reads a header line word by word across line ends: a word too many (an element
        // line that runs on into a property) makes it loop forever on what follows.
        const auto noMoreWords = [&]() {
            std::string extra;
            if (ls >> extra)
                malformed(path, "the PLY header has a word too many ('" + extra + "') on the line '" + line + "'");
        };
        if (word == "format")
        {
            std::string version;
            ls >> format >> version;
            if (version != "1.0")
                malformed(path, "the PLY header's format line has version '" + version + "' (1.0 expected)");
            noMoreWords();
        }
        else if (word == "comment" || word == "obj_info")
            continue;
        else if (word == "element")
        {
            Element e;
            std::string count;
            ls >> e.name >> count;
            if (!parseCount(count, UINT64_MAX / 16, e.count))
                malformed(path, "the header's element '" + e.name + "' has no count (got '" + count + "')");
            noMoreWords();
            elements.push_back(e);
        }
        else if (word == "property")
        {
            if (elements.empty())
                malformed(path, "a property before any element in the header");
            std::string type, countType, itemType;
            ls >> type;
            Property p;
            p.list = type == "list";
            std::string name;
            if (p.list)
            {
                ls >> countType >> itemType;
                p.countSize = plyTypeSize(countType);
                p.countSigned = countType == "char" || countType == "short" || countType == "int" ||
                                countType.compare(0, 3, "int") == 0;
                p.itemSize = plyTypeSize(itemType);
            }
            else
            {
                p.countSigned = false;
                p.countSize = 0;
                p.itemSize = plyTypeSize(type);
            }
            if (p.itemSize == 0 || (p.list && p.countSize == 0))
                malformed(path, "the header has a property of unknown type: '" + line + "'");
            if (!(ls >> name))
                malformed(path, "the header has a property without a name: '" + line + "'");
            noMoreWords();
            elements.back().props.push_back(p);
        }
        else if (word == "end_header")
        {
            noMoreWords();
            ended = true;
        }
        else
            malformed(path, "the PLY header has a line that is not format, comment, obj_info, element, property "
                            "or end_header: '" + line + "'");
    }
    if (!ended)
        malformed(path, "the PLY header has no end_header (truncated?)");
    const bool ascii = format == "ascii";
    const bool little = format == "binary_little_endian";
    if (!ascii && !little && format != "binary_big_endian")
        malformed(path, "unknown PLY format '" + format + "' (ascii, binary_little_endian or binary_big_endian)");
    const uint64_t body = size - (uint64_t)in.tellg();
    // Lower bound of the body's size from the counts alone: a value takes at least 2 characters
    // in ascii ("0 "), its size in binary; a list at least its count.
    uint64_t least = 0;
    for (const Element& e : elements)
    {
        uint64_t item = 0;
        for (const Property& p : e.props)
            item += ascii ? 2 : (uint64_t)(p.list ? p.countSize : p.itemSize);
        if (item > 0 && e.count > body / item)
            malformed(path, "the header declares " + std::to_string(e.count) + " " + e.name + " records, more than the " +
                                std::to_string(body) + " bytes after the header can hold (truncated?)");
        least += e.count * item;
    }
    if (least > body)
        malformed(path, "the header declares more data than the " + std::to_string(body) +
                            " bytes after it can hold (truncated?)");
    // Walk every record: list lengths are checked against what is left of the file.
    std::string token;
    char scratch[256];
    auto skip = [&](uint64_t n) {
        if (n <= sizeof(scratch))
            return (bool)in.read(scratch, (std::streamsize)n);
        return (bool)in.seekg((std::streamoff)n, std::ios::cur) && (uint64_t)in.tellg() <= size;
    };
    for (const Element& e : elements)
    {
        const bool fixed = std::none_of(e.props.begin(), e.props.end(), [](const Property& p) { return p.list; });
        if (!ascii && fixed)
        {
            uint64_t item = 0;
            for (const Property& p : e.props)
                item += (uint64_t)p.itemSize;
            if (!in.seekg((std::streamoff)(e.count * item), std::ios::cur) || (uint64_t)in.tellg() > size)
                malformed(path, "the file ends inside the " + e.name + " records (truncated)");
            continue;
        }
        for (uint64_t i = 0; i < e.count; i++)
            for (const Property& p : e.props)
            {
                uint64_t items = 1;
                int itemSize = p.itemSize;
                if (p.list)
                {
                    if (ascii)
                    {
                        if (!(in >> token) || !parseCount(token, size, items))
                            malformed(path, e.name + " " + std::to_string(i) + ": bad list length '" + token + "'");
                    }
                    else
                    {
                        unsigned char b[8] = {};
                        if (!in.read((char*)b, p.countSize))
                            malformed(path, "the file ends inside " + e.name + " " + std::to_string(i) + " (truncated)");
                        items = 0;
                        for (int k = 0; k < p.countSize; k++)
                            items |= (uint64_t)b[little ? k : p.countSize - 1 - k] << (8 * k);
                        if (p.countSigned && (b[little ? p.countSize - 1 : 0] & 0x80))
                            malformed(path, e.name + " " + std::to_string(i) + ": negative list length");
                    }
                    const uint64_t left = size - std::min<uint64_t>(size, (uint64_t)in.tellg());
                    if (items > left / (ascii ? 1 : (uint64_t)itemSize))
                        malformed(path, e.name + " " + std::to_string(i) + " lists " + std::to_string(items) +
                                            " values, more than the rest of the file holds");
                }
                if (ascii)
                {
                    for (uint64_t k = 0; k < items; k++)
                        if (!(in >> token))
                            malformed(path, "the file ends inside " + e.name + " " + std::to_string(i) + " (truncated)");
                }
                else if (!skip(items * (uint64_t)itemSize))
                    malformed(path, "the file ends inside " + e.name + " " + std::to_string(i) + " (truncated)");
            }
    }
    if (!ascii && (uint64_t)in.tellg() > size)
        malformed(path, "the file ends before the data its header declares (truncated)");
}

// OpenMesh's OFF reader (OFFReader.cc) reads the counts and the numbers with operator>> on one
// stream, never checking it: a number it cannot read fails the stream, and from there every
// count keeps a stale or unset value, so a face may "list" billions of corners (gigabytes of
// std::vector) or the loops run on over nothing. This check makes the same reads in the same order
// (three counts after the first line; per vertex three numbers, three more with N, then the rest
// of the line; per face a corner count and its indices, then the rest of the line with C) and
// stops at the first one that fails, so what OpenMesh reads after it is only what was checked.
void checkOff(const std::string& path)
{
    const uint64_t size = fileSize(path);
    std::ifstream in(path, std::ios::binary);
    std::string header;
    if (!std::getline(in, header))
        malformed(path, "empty file");
    // The magic as OpenMesh parses it: [ST][C][N][4][n]OFF [BINARY].
    const auto at = [&header](size_t pos, const char* word) { return header.find(word, pos) == pos; };
    size_t p = 0;
    const bool texcoords = at(0, "ST");
    p += texcoords ? 2 : 0;
    const bool colors = p < header.size() && header[p] == 'C';
    p += colors ? 1 : 0;
    const bool normals = p < header.size() && header[p] == 'N';
    p += normals ? 1 : 0;
    if (p < header.size() && (header[p] == '4' || header[p] == 'n'))
        malformed(path, "only OFF files of 3-D vertices are supported (the header is '" + header.substr(0, 16) + "')");
    if (!at(p, "OFF"))
        malformed(path, "not an OFF file (it does not start with OFF)");
    const bool binary = at(p + 4, "BINARY");
    if (binary && (colors || texcoords))
        malformed(path, "binary OFF files with colours or texture coordinates are not supported");
    const int numbersPerVertex = normals ? 6 : 3;
    uint32_t nv = 0, nf = 0, ne = 0;
    if (binary)
        in.read((char*)&nv, 4).read((char*)&nf, 4).read((char*)&ne, 4);
    else
        in >> nv >> nf >> ne;
    if (!in)
        malformed(path, "the OFF header has no vertex, face and edge counts on the line after OFF"
                        " (comment lines there are not supported)");
    const uint64_t body = size - std::min<uint64_t>(size, (uint64_t)in.tellg());
    // ascii: "x y z" takes at least 6 characters, "3 a b c" 8; binary: 12 and 16 bytes.
    const uint64_t v = binary ? 4 * numbersPerVertex : 2 * numbersPerVertex, f = binary ? 16 : 8;
    if (nv > body / v || nf > body / f || (uint64_t)nv * v + (uint64_t)nf * f > body)
        malformed(path, "the header declares " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                            " faces, more than the " + std::to_string(body) + " bytes after it can hold (truncated?)");
    std::string rest;
    for (uint32_t i = 0; i < nv && !in.eof(); i++)
    {
        float x = 0;
        for (int k = 0; k < numbersPerVertex && in; k++)
            binary ? (void)in.read((char*)&x, 4) : (void)(in >> x);
        if (!in)
            malformed(path, "vertex " + std::to_string(i) + " does not hold " + std::to_string(numbersPerVertex) +
                                " readable numbers (a word, a number out of range, or the file ends)");
        if (!binary)
            std::getline(in, rest);
    }
    for (uint32_t i = 0; i < nf; i++)
    {
        uint32_t n = 0;
        binary ? (void)in.read((char*)&n, 4) : (void)(in >> n);
        if (!in)
            malformed(path, "face " + std::to_string(i) + " has no readable corner count (a word, a number out"
                                                          " of range, or the file ends)");
        const uint64_t left = size - std::min<uint64_t>(size, (uint64_t)in.tellg());
        if (n > left / (binary ? 4 : 2))
            malformed(path, "face " + std::to_string(i) + " lists '" + std::to_string(n) + "' corners, more than the " +
                                std::to_string(left) + " bytes after it can hold");
        for (uint32_t k = 0; k < n && in; k++)
        {
            uint32_t index = 0;
            binary ? (void)in.read((char*)&index, 4) : (void)(in >> index);
        }
        if (!in)
            malformed(path, "face " + std::to_string(i) + " does not hold " + std::to_string(n) +
                                " readable vertex indices (a word, a number out of range, or the file ends)");
        if (colors && !binary)
            std::getline(in, rest);
    }
}

void checkObj(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    char buf[65536];
    in.read(buf, sizeof(buf));
    if (std::find(buf, buf + in.gcount(), '\0') != buf + in.gcount())
        malformed(path, "not an OBJ file (OBJ is text; this file holds binary data)");
    // OpenMesh's OBJ reader asserts (aborts) on a face corner without a vertex index ("f /1 2"):
    // every corner of an f line starts with its vertex index, from 1 or negative.
    in.clear();
    in.seekg(0);
    std::string line;
    for (uint64_t n = 1; std::getline(in, line); n++)
    {
        std::istringstream ls(line);
        std::string word;
        if (!(ls >> word) || word != "f")
            continue;
        while (ls >> word)
        {
            const size_t digit = word[0] == '-' ? 1 : 0;
            if (word.size() <= digit || !std::isdigit((unsigned char)word[digit]))
                malformed(path, "line " + std::to_string(n) + ": a face corner '" + word +
                                    "' that does not start with a vertex index");
        }
    }
}

//! The checks above for the formats that have them.
void checkBeforeReading(const std::string& path)
{
    const std::string ext = sample::lowerExtension(path);
    if (ext == "ply")
        checkPly(path);
    else if (ext == "off")
        checkOff(path);
    else if (ext == "obj")
        checkObj(path);
}

} // namespace

Mesh read(const std::string& path)
{
    checkBeforeReading(path);
    quietLog();
    ArrayImporter imp;
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
    if (!OpenMesh::IO::IOManager().read(path, imp, opt))
        throw std::runtime_error("cannot read the mesh " + path);
    if (imp.points.empty())
        throw std::runtime_error(path + ": no vertices in the file (an empty mesh, or not a mesh file)");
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
