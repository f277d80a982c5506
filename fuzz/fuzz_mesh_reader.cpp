// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// libFuzzer target: the samples' mesh reader (samples/mesh_io.cpp, OpenMesh's OBJ, OFF and PLY
// readers, behind the reader's own checks of a file's structure) on fuzzed file bytes, then the
// mesh filter on what it read, as trilateral_mesh does.
// An unreadable file must give std::runtime_error (the reader's contract) and a bad mesh a
// cv::Exception; nothing may crash.

#include "fuzz_common.hpp"
#include "mesh_io.hpp"

#include <opencv2/trilateral.hpp>

#include <cstring>
#include <stdexcept>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
    // Input limit: 64 KiB of file.
    if (size < 1 || size > 65536)
        return 0;
    // The first byte: the extension (mod 3) and the solver of the filter run on what was read.
    static const char* extensions[] = {".obj", ".off", ".ply"};
    const int solver = (data[0] / 3) % 2 ? cv::trilateral::TRILATERAL_MESH_SOLVER_AUTO
                                         : cv::trilateral::TRILATERAL_MESH_SOLVER_CLOSED_FORM;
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
        // Input limit of the filter: 1000 vertices and 2000 faces.
        if (mesh.vertices.rows <= 1000 && faces.rows <= 2000)
        {
            cv::Mat dst;
            cv::trilateral::trilateralMeshFilter(mesh.vertices, faces, dst, 0, solver);
            FUZZ_EXPECT(dst.empty() || dst.size() == mesh.vertices.size());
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
