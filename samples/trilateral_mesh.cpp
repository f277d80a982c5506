// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Denoises a triangle mesh with the trilateral mesh filter (Choudhury & Tumblin 2003, Sec. 4.2).
// Reads and writes OBJ, OFF and PLY (ascii and binary) through OpenMesh; the output has the
// input's vertex order and faces, so that results can be compared vertex by vertex.
//
//   trilateral_mesh INPUT OUTPUT [--sigma=S] [--iterations=N] [--solver=auto|closed|least-squares] [--bench]
//                   [--check=GROUNDTRUTH]

#include "mesh_io.hpp"
#include "sample_utils.hpp"

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/trilateral.hpp>

#include <algorithm>
#include <cctype>
#include <functional>
#include <iostream>
#include <string>

namespace {

namespace tri = cv::trilateral;

const char* keys =
    "{@input     |        | input mesh: .obj, .off or .ply (ascii or binary)}"
    "{@output    |        | output mesh: .obj, .off or .ply; same vertex order and faces as the input}"
    "{sigma      | 0      | spatial sigma in model units; 0 derives it from the mean edge length}"
    "{iterations | -1     | filter passes at most; -1 derives them}"
    "{solver     | auto   | vertex update: 'closed' (the paper's vertex filter), 'least-squares' (fit to filtered face normals) or 'auto' (least-squares)}"
    "{ascii      |        | write .ply as ascii instead of binary}"
    "{bench      |        | print per-stage timings (the output may then be omitted)}"
    "{repeat     | 3      | timing runs for --bench (the median is printed)}"
    "{threads    | -1     | worker threads (cv::setNumThreads); -1 leaves OpenCV's default}"
    "{check      |        | a noise-free mesh with the input's vertices and faces: print the errors of input and output against it}"
    "{help h     |        | show this help}";

// Progress lines are printed once a run has taken this long.
const double kQuietMs = 1000;

bool supportedFormat(const std::string& path)
{
    const size_t dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
    for (char& c : ext)
        c = (char)std::tolower((unsigned char)c);
    // Formats that store shared vertices and faces, so that the vertex order survives.
    return ext == "obj" || ext == "off" || ext == "ply";
}

double nowMs() { return cv::getTickCount() * 1000.0 / cv::getTickFrequency(); }

//! Prints the filter's progress, from the first report after kQuietMs on: short runs stay quiet.
class ProgressPrinter : public cv::trilateral::TrilateralMeshProgress
{
public:
    ProgressPrinter() : start_(nowMs()) {}
    void report(double done, const cv::String& stage) CV_OVERRIDE
    {
        const double ms = nowMs() - start_;
        if (ms < kQuietMs)
            return;
        std::cout << "  [" << cvRound(100 * done) << " %, " << cvRound(ms) << " ms] " << stage << "\n" << std::flush;
    }

private:
    double start_;
};

const char* solverName(int s)
{
    return s == tri::TRILATERAL_MESH_SOLVER_LEAST_SQUARES ? "least-squares" : s == tri::TRILATERAL_MESH_SOLVER_CLOSED_FORM ? "closed" : "auto";
}

void printStatistics(const tri::TrilateralMeshStatistics& s, size_t polygons)
{
    std::cout << "  " << s.vertices << " vertices, " << s.faces << " triangles";
    if ((size_t)s.faces != polygons)
        std::cout << " (from " << polygons << " polygons, written back as read)";
    std::cout << ", " << s.edges << " edges\n"
              << "  boundary edges " << s.boundaryEdges << ", non-manifold edges " << s.nonManifoldEdges
              << ", isolated vertices " << s.isolatedVertices << "\n";
    if (s.repeatedIndexFaces || s.duplicateFaces || s.zeroAreaFaces)
        std::cout << "  ignored: " << s.repeatedIndexFaces << " faces naming a vertex twice, " << s.duplicateFaces
                  << " duplicate faces, " << s.zeroAreaFaces << " zero-area faces\n";
}

//! Unnormalised normal of a polygon (Newell's method; the cross product for a triangle).
cv::Vec3d polygonNormal(const cv::Mat& V, const std::vector<int>& p)
{
    auto row = [&](int i) { return cv::Vec3d(V.ptr<double>(i)); };
    if (p.size() == 3)
        return (row(p[1]) - row(p[0])).cross(row(p[2]) - row(p[0]));
    cv::Vec3d n;
    for (size_t k = 0; k < p.size(); k++)
    {
        const cv::Vec3d a = row(p[k]), b = row(p[(k + 1) % p.size()]);
        n += cv::Vec3d((a[1] - b[1]) * (a[2] + b[2]), (a[2] - b[2]) * (a[0] + b[0]), (a[0] - b[0]) * (a[1] + b[1]));
    }
    return n;
}

/** The usual scores of mesh denoising against a noise-free mesh of the same connectivity, as the
evaluation's meshmetrics.py computes them: Ea, the mean angle between corresponding face normals
(degrees; faces of zero area in either mesh are skipped), and Ev, the mean distance between
corresponding vertices over the diagonal of the truth's bounding box. Also: faces more than 90
degrees from the truth's normal ("turned"). */
struct Scores
{
    double ea = 0, ev = 0;
    int turned = 0;
};

Scores score(const cv::Mat& V, const mesh_io::Mesh& truth)
{
    Scores s;
    int n = 0;
    for (const std::vector<int>& p : truth.polygons)
    {
        if (p.size() < 3)
            continue;
        const cv::Vec3d a = polygonNormal(V, p), b = polygonNormal(truth.vertices, p);
        if (cv::norm(a) == 0 || cv::norm(b) == 0)
            continue;
        s.ea += std::atan2(cv::norm(a.cross(b)), a.dot(b)) * 180.0 / CV_PI;
        s.turned += a.dot(b) <= 0;
        n++;
    }
    s.ea /= std::max(n, 1);
    double lo[3], hi[3];
    for (int k = 0; k < 3; k++)
        cv::minMaxLoc(truth.vertices.col(k), &lo[k], &hi[k]);
    const double diag = cv::norm(cv::Vec3d(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
    for (int i = 0; i < V.rows; i++)
        s.ev += cv::norm(V.row(i), truth.vertices.row(i));
    s.ev /= std::max(V.rows, 1) * diag;
    return s;
}

//! Triangles more than 90 degrees from their filtered normal at the output, and those of them
//! also more than 90 degrees from their normal in the input: fold-overs the filter made.
void countTurned(const cv::Mat& input, const cv::Mat& output, const cv::Mat& faces, const cv::Mat& filtered,
                 int& fromFiltered, int& fromBoth)
{
    fromFiltered = fromBoth = 0;
    if (filtered.empty())
        return;
    for (int f = 0; f < faces.rows; f++)
    {
        const std::vector<int> tri(faces.ptr<int>(f), faces.ptr<int>(f) + 3);
        const cv::Vec3d n = polygonNormal(output, tri), t(filtered.ptr<double>(f));
        if (t == cv::Vec3d() || n.dot(t) > 0)
            continue;
        fromFiltered++;
        fromBoth += n.dot(polygonNormal(input, tri)) <= 0;
    }
}

void check(const std::string& path, const cv::Mat& input, const std::vector<std::vector<int> >& polygons,
           const cv::Mat& faces, const cv::Mat& output, const cv::Mat& filteredFaceNormals)
{
    const mesh_io::Mesh truth = mesh_io::read(path);
    if (truth.vertices.rows != input.rows || truth.polygons != polygons)
        throw std::runtime_error(path + ": --check needs a mesh with the input's vertex count and face list");
    const Scores a = score(input, truth), b = score(output, truth);
    int fromFiltered, fromBoth;
    countTurned(input, output, faces, filteredFaceNormals, fromFiltered, fromBoth);
    std::cout << "check against " << path << " (Ea: mean face-normal angle, degrees; Ev: mean vertex distance / bounding-box diagonal):\n"
              << "  input:  Ea " << a.ea << ", Ev " << a.ev << ", faces > 90 degrees from the truth " << a.turned << "\n"
              << "  output: Ea " << b.ea << ", Ev " << b.ev << ", faces > 90 degrees from the truth " << b.turned << "\n"
              << "  output triangles > 90 degrees from their filtered normal " << fromFiltered
              << ", of which also from their input normal " << fromBoth << "\n";
}

void bench(const cv::Mat& V, const cv::Mat& F, double sigma, int iterations, int repeat)
{
    cv::Mat N, Nt, out, outN, FN;
    std::cout << "bench (" << cv::getNumThreads() << " threads, median of " << repeat
              << " runs; every stage line includes its own checks and adjacency, the first line alone):\n";
    auto line = [](const std::string& name, double ms) {
        std::cout << "  " << name << std::string(name.size() < 52 ? 52 - name.size() : 1, ' ') << ms << " ms\n";
    };
    line("checks + adjacency + vertex normals", sample::medianTimeMs([&] { tri::stages::meshVertexNormals(V, F, N); }, repeat));
    line("impulse removal", sample::medianTimeMs([&] { tri::stages::removeMeshImpulses(V, F, out); }, repeat));
    tri::TrilateralMeshParams p;
    line("parameter derivation", sample::medianTimeMs([&] {
        p = tri::stages::deriveMeshParams(V, F, sigma, 0.15, tri::TRILATERAL_TUNING_NOISE_AWARE, tri::TRILATERAL_MESH_SOLVER_CLOSED_FORM);
    }, repeat));
    line("Eqs. 4-5 vertex normal smoothing", sample::medianTimeMs([&] {
        tri::stages::smoothMeshNormals(V, F, N, Nt, p.sigmaSpace, p.sigmaNormal, p.windowRadius);
    }, repeat));
    line("Eqs. 12-19 closed-form vertex step", sample::medianTimeMs([&] {
        tri::stages::trilateralMeshVertices(V, F, Nt, out, outN, p);
    }, repeat));
    line("face-centred normal filter (least-squares pipeline)", sample::medianTimeMs([&] {
        tri::stages::trilateralMeshFaceNormals(V, F, FN, p);
    }, repeat));
    // Timings only: the face-centred normals stand in for the targets of the closed-form step.
    cv::Mat moved;
    line("fold-over relaxation step", sample::medianTimeMs([&] { tri::stages::relaxMeshFoldOvers(out, F, FN, moved); }, repeat));
    line("fold-over safeguard", sample::medianTimeMs([&] { tri::stages::guardMeshFoldOvers(V, F, FN, out, moved); }, repeat));
    for (int s : {tri::TRILATERAL_MESH_SOLVER_CLOSED_FORM, tri::TRILATERAL_MESH_SOLVER_LEAST_SQUARES})
    {
        cv::Ptr<tri::TrilateralMeshFilter> f = tri::createTrilateralMeshFilter(sigma, s, iterations);
        double ms = 0;
        try
        {
            if (s == tri::TRILATERAL_MESH_SOLVER_LEAST_SQUARES)
            {
                // One fit on its own, from the input.
                tri::TrilateralMeshParams q = tri::stages::deriveMeshParams(V, F, sigma, 0.15, tri::TRILATERAL_TUNING_NOISE_AWARE, s);
                line("least-squares fit (conjugate gradients)", sample::medianTimeMs([&] { tri::stages::fitMeshToFaceNormals(V, F, FN, V, out, q); }, repeat));
            }
            ms = sample::medianTimeMs([&] { f->filter(V, F, out); }, repeat);
        }
        catch (const cv::Exception& e)
        {
            std::cout << "  " << solverName(s) << ": " << e.err << "\n";
            continue;
        }
        line(std::string("whole filter, ") + solverName(s) + ", " + std::to_string(f->getUsedParams().iterations) + " iterations", ms);
    }
}

int run(int argc, char** argv)
{
    sample::ArgParser parser(argc, argv, keys, "Trilateral mesh denoising (Choudhury & Tumblin 2003, Sec. 4.2).",
                             "trilateral_mesh INPUT.obj|.off|.ply OUTPUT [--sigma=S] [--iterations=N] "
                             "[--solver=auto|closed|least-squares] [--check=GROUNDTRUTH] [--bench]");
    if (parser.helpRequested())
        return 0;
    const std::string input = parser.get<std::string>("@input");
    const std::string output = parser.get<std::string>("@output");
    const double sigma = parser.get<double>("sigma", sample::Range::atLeast(0));
    const int iterations = parser.get<int>("iterations", sample::Range::atLeast(-1));
    // "ceres" is the earlier name of the least-squares pipeline, still accepted.
    const std::string solverArg = parser.get<std::string>("solver") == "ceres"
        ? std::string("least-squares") : parser.oneOf("solver", {"auto", "closed", "least-squares"});
    const bool doBench = parser.has("bench");
    const int repeat = parser.get<int>("repeat", sample::Range::atLeast(1));
    const int threads = parser.get<int>("threads", sample::Range::atLeast(-1));
    const std::string truthPath = parser.get<std::string>("check");
    if (input.empty() || (output.empty() && !doBench))
        throw sample::UsageError(input.empty() ? "no INPUT mesh" : "no OUTPUT mesh (only --bench runs without one)");
    for (const std::string& path : {input, output, truthPath})
        if (!path.empty() && !supportedFormat(path))
            throw sample::UsageError(path + ": the mesh formats are .obj, .off and .ply");
    const int solver = solverArg == "closed" ? tri::TRILATERAL_MESH_SOLVER_CLOSED_FORM
                     : solverArg == "least-squares" ? tri::TRILATERAL_MESH_SOLVER_LEAST_SQUARES
                                                    : tri::TRILATERAL_MESH_SOLVER_AUTO;
    if (!output.empty())
        sample::checkWritable(output);

    if (threads >= 0)
        cv::setNumThreads(threads);
    double t0 = nowMs();
    mesh_io::Mesh m = mesh_io::read(input);
    const cv::Mat faces = mesh_io::triangulate(m.polygons);
    const double readMs = nowMs() - t0;
    if (readMs > kQuietMs)
        std::cout << "read " << input << " in " << cvRound(readMs) << " ms\n" << std::flush;

    const cv::Mat vertices = m.vertices;
    cv::Ptr<tri::TrilateralMeshFilter> f = tri::createTrilateralMeshFilter(sigma, solver, iterations);
    f->setProgressCallback(cv::makePtr<ProgressPrinter>());
    cv::Mat out, outNormals;
    t0 = nowMs();
    f->filter(vertices, faces, out, m.normals, outNormals);
    const double ms = nowMs() - t0;
    f->setProgressCallback(cv::Ptr<tri::TrilateralMeshProgress>());
    const tri::TrilateralMeshParams p = f->getUsedParams();
    std::cout << input << ":\n";
    printStatistics(f->getStatistics(), m.polygons.size());
    std::cout << "  solver " << solverName(p.solver) << ", " << p.iterations << " iterations, sigmaSpace " << p.sigmaSpace
              << " (mean edge " << p.meanEdgeLength << "), window " << p.windowRadius << "\n"
              << "  first iteration: sigmaNormal " << p.sigmaNormal << ", R " << p.regionThreshold
              << ", sigmaNormalRange " << p.sigmaNormalRange << ", sigmaDistance " << p.sigmaDistance
              << " (normal spread " << p.normalSpread << ", noise " << p.normalNoise << " / " << p.distanceNoise << ")\n"
              << "  impulses removed " << f->getStatistics().impulseVertices
              << ", passes run " << f->getStatistics().passes << ", solver iterations " << f->getStatistics().solverIterations << "\n"
              << "  filtered in " << ms << " ms; vertices moved along the surface to unfold faces "
              << f->getStatistics().relaxedVertices << ", moved back by the fold-over safeguard "
              << f->getStatistics().guardedVertices << "\n";

    if (!output.empty())
    {
        t0 = nowMs();
        m.vertices = out;
        if (!m.normals.empty())
            m.normals = outNormals;
        mesh_io::write(output, m, parser.has("ascii"));
        if (nowMs() - t0 > kQuietMs)
            std::cout << "wrote " << output << " in " << cvRound(nowMs() - t0) << " ms\n";
    }
    if (!truthPath.empty())
    {
        cv::Mat filteredFaceNormals;
        f->getFilteredFaceNormals(filteredFaceNormals);
        check(truthPath, vertices, m.polygons, faces, out, filteredFaceNormals);
    }
    if (doBench)
        bench(vertices, faces, sigma, iterations, repeat);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    return sample::runMain(argc, argv, run);
}
