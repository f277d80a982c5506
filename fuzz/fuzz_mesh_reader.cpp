// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// libFuzzer target: the samples' mesh reader (samples/mesh_io.cpp, OpenMesh's OBJ, OFF and PLY
// readers) on fuzzed file bytes, then the mesh filter on what it read, as trilateral_mesh does.
// An unreadable file must give std::runtime_error (the reader's contract) and a bad mesh a
// cv::Exception; nothing may crash.

#include "fuzz_common.hpp"
#include "mesh_io.hpp"

#include <opencv2/trilateral.hpp>

#include <cctype>
#include <cstring>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace {

// Open faults of OpenMesh 9.0's PLY header parser (see corpus/open-faults/README.md): it writes
// through the last element of an empty list when a "property" comes before the first "element"
// (crash), and it never stops reading a header that ends early or whose version or element count
// is not a number (hang). Until mesh_io::read checks headers, only well-formed ones are given to
// it: printable lines "ply", then "format FORMAT 1.0", "comment", "obj_info", "element NAME COUNT"
// and "property [list T T] T NAME" (after an element), then "end_header".
bool plyHeaderOpenMeshCannotRead(const uint8_t* data, size_t size)
{
    static const std::set<std::string> types = {"char", "uchar", "short", "ushort", "int", "uint", "float",
                                                "double", "int8", "uint8", "int16", "uint16", "int32",
                                                "uint32", "float32", "float64"};
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    std::string line;
    bool first = true, element = false;
    while (std::getline(in, line))
    {
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        for (char ch : line)
            if (ch < 0x20 || ch > 0x7e)
                return true;
        std::istringstream words(line);
        std::string w, a, b, c, d, extra;
        words >> w;
        if (first)
        {
            if (w != "ply" || (words >> extra))
                return true;
            first = false;
            continue;
        }
        if (w == "end_header")
            return false;
        if (w == "comment" || w == "obj_info")
            continue;
        words >> a >> b;
        if (w == "format")
        {
            if ((a != "ascii" && a != "binary_little_endian" && a != "binary_big_endian") || b != "1.0" || (words >> extra))
                return true;
        }
        else if (w == "element")
        {
            if (a.empty() || b.empty() || b.size() > 9 || b.find_first_not_of("0123456789") != std::string::npos ||
                (words >> extra))
                return true;
            element = true;
        }
        else if (w == "property")
        {
            if (!element)
                return true;
            if (a == "list")
            {
                words >> c >> d;
                if (!types.count(b) || !types.count(c) || d.empty() || (words >> extra))
                    return true;
            }
            else if (!types.count(a) || b.empty() || (words >> extra))
                return true;
        }
        else
            return true;
    }
    return true;   // no end_header
}

// Open fault (corpus/open-faults/README.md): OpenMesh 9.0's OBJ reader fails an assertion (abort)
// on a face corner without a vertex index ("f /1 2"). Skipped until mesh_io::read rejects it.
bool objCornerWithoutVertex(const uint8_t* data, size_t size)
{
    const std::string text(reinterpret_cast<const char*>(data), size);
    size_t pos = 0;
    while (pos < text.size())
    {
        size_t eol = text.find('\n', pos);
        if (eol == std::string::npos)
            eol = text.size();
        std::istringstream line(text.substr(pos, eol - pos));
        std::string word;
        if (line >> word && word == "f")
            while (line >> word)
                if (word[0] == '/')
                    return true;
        pos = eol + 1;
    }
    return false;
}

// Open fault (corpus/open-faults/README.md): OpenMesh 9.0's OFF reader takes its vertex and face
// counts from the header without checking that they were read, and then adds that many faces
// whatever the file holds: an OFF file whose counts are not three numbers can hang. Skipped (as
// is binary OFF, whose counts cannot be checked here) until mesh_io::read bounds the counts.
bool offCountsUnreadable(const uint8_t* data, size_t size)
{
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    std::string keyword, word;
    if (!(in >> keyword) || keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
        return true;
    for (int k = 0; k < 3; k++)
    {
        if (!(in >> word) || word.empty() || word.size() > 9 ||
            word.find_first_not_of("0123456789") != std::string::npos || std::stoul(word) > size)
            return true;
    }
    return false;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    // Input limit: 64 KiB of file.
    if (size < 1 || size > 65536)
        return 0;
    static const char* extensions[] = {".obj", ".off", ".ply"};
    if (data[0] % 3 == 2 && plyHeaderOpenMeshCannotRead(data + 1, size - 1))
        return 0;
    if (data[0] % 3 == 0 && objCornerWithoutVertex(data + 1, size - 1))
        return 0;
    if (data[0] % 3 == 1 && offCountsUnreadable(data + 1, size - 1))
        return 0;
    const std::string path = "/tmp/trilateral_fuzz_mesh_" + std::to_string(getpid()) + extensions[data[0] % 3];
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f)
        return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
    try
    {
        const mesh_io::Mesh mesh = mesh_io::read(path);
        FUZZ_EXPECT(mesh.vertices.empty() || (mesh.vertices.cols == 3 && mesh.vertices.type() == CV_64F));
        FUZZ_EXPECT(mesh.normals.empty() || mesh.normals.size() == mesh.vertices.size());
        std::vector<int> polygonOf;
        const cv::Mat faces = mesh_io::triangulate(mesh.polygons, &polygonOf);
        FUZZ_EXPECT((size_t)faces.rows == polygonOf.size());
        if (mesh.vertices.rows <= 2000 && faces.rows <= 4000)
        {
            cv::Mat dst;
            cv::trilateral::trilateralMeshFilter(mesh.vertices, faces, dst, 0,
                                                 cv::trilateral::TRILATERAL_MESH_SOLVER_CLOSED_FORM);
        }
    }
    catch (const std::runtime_error&)
    {
    }
    catch (const cv::Exception&)
    {
    }
    std::remove(path.c_str());
    return 0;
}
