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
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace {

// Open faults of OpenMesh 9.0's PLY header parser (see corpus/open-faults/README.md): it writes
// through the last element of an empty list when a "property" comes before the first "element"
// (crash), and it never stops reading a header without "end_header" (hang). Such files are
// skipped until mesh_io::read rejects them.
bool plyHeaderOpenMeshCannotRead(const uint8_t* data, size_t size)
{
    // OpenMesh reads the header word by word, as here.
    size_t i = 0;
    bool element = false;
    while (i < size)
    {
        while (i < size && std::isspace(data[i]))
            i++;
        size_t j = i;
        while (j < size && !std::isspace(data[j]))
            j++;
        const std::string word(reinterpret_cast<const char*>(data) + i, j - i);
        if (word == "end_header")
            return false;
        if (word == "property" && !element)
            return true;
        element = element || word == "element";
        i = j;
    }
    return true;   // no end_header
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
