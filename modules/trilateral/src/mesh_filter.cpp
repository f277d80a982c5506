// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The trilateral mesh filter: the two pipelines, the public function, the Algorithm and the
// stages as public units.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "mesh_stages.hpp"
#include "mesh_solver.hpp"

namespace cv {
namespace trilateral {

TrilateralMeshStatistics::TrilateralMeshStatistics()
    : vertices(0), faces(0), edges(0), boundaryEdges(0), nonManifoldEdges(0), repeatedIndexFaces(0),
      duplicateFaces(0), zeroAreaFaces(0), isolatedVertices(0), relaxedVertices(0), guardedVertices(0)
{
}

namespace mesh {

namespace {

const int kClosedFormIterations = 2, kCeresIterations = 8;
const double kSigmaSpacePerEdge = 1.5, kWindowPerSigma = 2.0;
const double kFitNormalWeight = 0.3, kFitTangentWeight = 1.0;

bool finite(double v) { return cvIsNaN(v) == 0 && cvIsInf(v) == 0; }

void checkNonNegative(double v, const char* name, bool zeroDerives = true)
{
    if (!(finite(v) && v >= 0))
        CV_Error_(Error::StsOutOfRange, ("%s must be finite and >= 0%s, got %g", name, zeroDerives ? " (0: derive)" : "", v));
}

int resolveSolver(int solver)
{
    CV_Check(solver, solver == TRILATERAL_MESH_SOLVER_AUTO || solver == TRILATERAL_MESH_SOLVER_CLOSED_FORM ||
                     solver == TRILATERAL_MESH_SOLVER_CERES,
             "solver must be TRILATERAL_MESH_SOLVER_AUTO, _CLOSED_FORM or _CERES");
    if (solver == TRILATERAL_MESH_SOLVER_AUTO)
        return haveCeres() ? TRILATERAL_MESH_SOLVER_CERES : TRILATERAL_MESH_SOLVER_CLOSED_FORM;
    return solver;
}

void checkOverrides(const TrilateralMeshParams& o)
{
    checkNonNegative(o.sigmaNormal, "sigmaNormal");
    checkNonNegative(o.regionThreshold, "regionThreshold");
    checkNonNegative(o.sigmaNormalRange, "sigmaNormalRange");
    checkNonNegative(o.sigmaDistance, "sigmaDistance");
    checkNonNegative(o.fitNormalWeight, "fitNormalWeight");
    checkNonNegative(o.fitTangentWeight, "fitTangentWeight");
}

//! A mesh read from the arguments, with its topology and the geometry of its input positions.
struct Input
{
    Mat like;                   //!< the vertices as given (layout and type of the outputs)
    std::vector<Vec3d> X;
    Topology topo;
    FaceGeometry geom;
};

void loadMesh(InputArray vertices, InputArray faces, Input& in)
{
    in.like = vertices.getMat();
    readPoints(vertices, "vertices", in.X);
    in.topo = buildTopology(faces, in.X);
    computeFaceGeometry(in.topo, in.X, in.geom);
}

//! Unit rows of the given normals, which must have n rows; zero rows stay zero.
void loadNormals(InputArray normals, int n, const char* name, std::vector<Vec3d>& N)
{
    readPoints(normals, name, N);
    if ((int)N.size() != n)
        CV_Error_(Error::StsBadSize, ("%s must have %d rows, got %d", name, n, (int)N.size()));
    for (Vec3d& v : N)
    {
        const double len = norm(v);
        v = len > 0 ? v * (1.0 / len) : Vec3d();
    }
}

//! Per-iteration parameters with everything fixed per mesh: sigma, window, spread, iterations.
TrilateralMeshParams baseParams(const Input& in, const std::vector<Vec3d>& N, double sigmaSpace, int solver,
                                int iterations, const TrilateralMeshParams& o)
{
    TrilateralMeshParams p;
    p.solver = solver;
    p.meanEdgeLength = meanEdgeLength(in.topo, in.geom, in.X);
    p.sigmaSpace = sigmaSpace > 0 ? sigmaSpace : kSigmaSpacePerEdge * p.meanEdgeLength;
    p.windowRadius = kWindowPerSigma * p.sigmaSpace;
    p.iterations = iterations >= 0 ? iterations
                 : solver == TRILATERAL_MESH_SOLVER_CERES ? kCeresIterations : kClosedFormIterations;
    p.fitNormalWeight = o.fitNormalWeight > 0 ? o.fitNormalWeight : kFitNormalWeight;
    p.fitTangentWeight = o.fitTangentWeight > 0 ? o.fitTangentWeight : kFitTangentWeight;
    p.normalSpread = p.sigmaSpace > 0 ? normalSpread(in.topo, in.X, N, p.sigmaSpace) : 0.0;
    return p;
}

TrilateralMeshStatistics statisticsOf(const Input& in)
{
    TrilateralMeshStatistics s;
    s.vertices = in.topo.numVertices;
    s.faces = (int)in.topo.faces.size();
    s.edges = (int)in.topo.edgeList.size();
    s.boundaryEdges = in.topo.boundaryEdges;
    s.nonManifoldEdges = in.topo.nonManifoldEdges;
    s.repeatedIndexFaces = in.topo.repeatedIndexFaces;
    s.duplicateFaces = in.topo.duplicateFaces;
    s.zeroAreaFaces = in.topo.zeroAreaFaces;
    s.isolatedVertices = in.topo.isolatedVertices;
    return s;
}

struct Outcome
{
    TrilateralMeshParams used;
    TrilateralMeshStatistics stats;
    std::vector<int> regionSize;
    std::vector<Vec3d> faceNormals;     //!< the targets of the last iteration
};

Outcome run(InputArray vertices, InputArray faces, OutputArray dst, InputArray normalsArr, OutputArray dstNormals,
            double sigmaSpace, double beta, int tuning, int solver, int iterations, const TrilateralMeshParams& o)
{
    checkNonNegative(sigmaSpace, "sigmaSpace");
    impl::checkBeta(beta);
    impl::checkTuning(tuning);
    CV_CheckGE(iterations, -1, "iterations must be >= 0 (-1: derive)");
    checkOverrides(o);
    solver = resolveSolver(solver);
    if (solver == TRILATERAL_MESH_SOLVER_CERES)
        requireCeres();

    Input in;
    loadMesh(vertices, faces, in);
    Outcome out;
    out.stats = statisticsOf(in);
    const int nv = (int)in.X.size();
    if (nv == 0)
    {
        dst.release();
        if (dstNormals.needed())
            dstNormals.release();
        return out;
    }

    const Topology& t = in.topo;
    std::vector<Vec3d> X = in.X, N;
    FaceGeometry g = in.geom;
    areaWeightedVertexNormals(t, g, g.normal, N);
    std::vector<Vec3d> given;
    if (!normalsArr.empty())
    {
        loadNormals(normalsArr, nv, "normals", given);
        for (int v = 0; v < nv; v++)
            if (given[v] != Vec3d())
                N[v] = given[v];
    }
    const TrilateralMeshParams base = baseParams(in, N, sigmaSpace, solver, iterations, o);
    out.used = deriveIterationParams(base, beta, tuning, normalNoise(t, g), distanceNoise(t, X, N), o);

    std::vector<Vec3d> Nout = N, Xnext, Ntheta, target;
    const bool active = base.sigmaSpace > 0;
    for (int it = 0; active && it < base.iterations; it++)
    {
        const TrilateralMeshParams p = it == 0 ? out.used
                                     : deriveIterationParams(base, beta, tuning, normalNoise(t, g), distanceNoise(t, X, N), o);
        // The vertex update, and the filtered face normals it aims at.
        if (solver == TRILATERAL_MESH_SOLVER_CLOSED_FORM)
        {
            smoothVertexNormals(t, X, N, p.sigmaSpace, p.sigmaNormal, p.windowRadius, Ntheta);
            filterVertices(t, X, g, Ntheta, p, Nout, Xnext, &out.regionSize);
            faceMeanNormals(t, Nout, target);
        }
        else
        {
            filterFaceNormals(t, g, p, target, &out.regionSize);
            std::vector<Vec3d> anchorNormals;
            areaWeightedVertexNormals(t, g, target, anchorNormals);
            const FitSettings fs{p.fitNormalWeight, p.fitTangentWeight, p.meanEdgeLength};
            Xnext = X;
            fitVerticesToNormals(t, g.valid, target, in.X, anchorNormals, fs, Xnext);
        }
        // Neither update can unfold a face lying in its target plane the wrong way round (the
        // closed form moves vertices along normals; the fit's energy does not see orientation).
        out.stats.relaxedVertices += relaxFoldedFaces(t, target, Xnext);
        X.swap(Xnext);
        computeFaceGeometry(t, X, g);
        if (solver == TRILATERAL_MESH_SOLVER_CERES)
            areaWeightedVertexNormals(t, g, target, Nout);
        areaWeightedVertexNormals(t, g, g.normal, N);
    }
    if (!target.empty())
    {
        // No face may end turned over both from the input and from its filtered normal.
        out.stats.guardedVertices = guardFoldOvers(t, in.X, target, X);
        if (out.stats.guardedVertices > 0 && solver == TRILATERAL_MESH_SOLVER_CERES)
        {
            computeFaceGeometry(t, X, g);
            areaWeightedVertexNormals(t, g, target, Nout);
        }
    }
    out.faceNormals = target;
    // Isolated vertices (of no active face) keep their given normal.
    for (int v = 0; v < nv; v++)
        if (t.vertexFaces.count(v) == 0)
            Nout[v] = given.empty() ? Vec3d() : given[v];
    writePoints(X, in.like, dst);
    if (dstNormals.needed())
        writePoints(Nout, in.like, dstNormals);
    return out;
}

void regionsToMat(const std::vector<int>& r, OutputArray dst)
{
    if (!dst.needed())
        return;
    if (r.empty())
    {
        dst.release();
        return;
    }
    Mat(r, true).copyTo(dst);
}

//! Per-face rows as M x 3 of the given depth; empty when there are none.
void faceRowsToMat(const std::vector<Vec3d>& rows, int depth, OutputArray dst)
{
    if (!dst.needed())
        return;
    if (rows.empty())
    {
        dst.release();
        return;
    }
    writePoints(rows, Mat((int)rows.size(), 3, depth), dst);
}

class TrilateralMeshFilterImpl CV_FINAL : public TrilateralMeshFilter
{
public:
    TrilateralMeshFilterImpl(double sigmaSpace, int solver, int iterations)
    {
        setSigmaSpace(sigmaSpace);
        setSolver(solver);
        setIterations(iterations);
    }

    void filter(InputArray vertices, InputArray faces, OutputArray dst, InputArray normals, OutputArray dstNormals) CV_OVERRIDE
    {
        Outcome o = run(vertices, faces, dst, normals, dstNormals, sigmaSpace_, beta_, tuning_, solver_, iterations_, overrides_);
        used_ = o.used;
        stats_ = o.stats;
        regions_ = std::move(o.regionSize);
        faceNormals_ = std::move(o.faceNormals);
        depth_ = vertices.depth();
    }

    double getSigmaSpace() const CV_OVERRIDE { return sigmaSpace_; }
    void setSigmaSpace(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaSpace"); sigmaSpace_ = v; }
    double getBeta() const CV_OVERRIDE { return beta_; }
    void setBeta(double v) CV_OVERRIDE { impl::checkBeta(v); beta_ = v; }
    int getTuning() const CV_OVERRIDE { return tuning_; }
    void setTuning(int v) CV_OVERRIDE { impl::checkTuning(v); tuning_ = v; }
    int getIterations() const CV_OVERRIDE { return iterations_; }
    void setIterations(int v) CV_OVERRIDE
    {
        CV_CheckGE(v, -1, "iterations must be >= 0 (-1: derive)");
        iterations_ = v;
    }
    int getSolver() const CV_OVERRIDE { return solver_; }
    void setSolver(int v) CV_OVERRIDE { resolveSolver(v); solver_ = v; }

    double getSigmaNormal() const CV_OVERRIDE { return overrides_.sigmaNormal; }
    void setSigmaNormal(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaNormal"); overrides_.sigmaNormal = v; }
    double getRegionThreshold() const CV_OVERRIDE { return overrides_.regionThreshold; }
    void setRegionThreshold(double v) CV_OVERRIDE { checkNonNegative(v, "regionThreshold"); overrides_.regionThreshold = v; }
    double getSigmaNormalRange() const CV_OVERRIDE { return overrides_.sigmaNormalRange; }
    void setSigmaNormalRange(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaNormalRange"); overrides_.sigmaNormalRange = v; }
    double getSigmaDistance() const CV_OVERRIDE { return overrides_.sigmaDistance; }
    void setSigmaDistance(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaDistance"); overrides_.sigmaDistance = v; }
    double getFitNormalWeight() const CV_OVERRIDE { return overrides_.fitNormalWeight; }
    void setFitNormalWeight(double v) CV_OVERRIDE { checkNonNegative(v, "fitNormalWeight"); overrides_.fitNormalWeight = v; }
    double getFitTangentWeight() const CV_OVERRIDE { return overrides_.fitTangentWeight; }
    void setFitTangentWeight(double v) CV_OVERRIDE { checkNonNegative(v, "fitTangentWeight"); overrides_.fitTangentWeight = v; }

    TrilateralMeshParams getUsedParams() const CV_OVERRIDE { return used_; }
    TrilateralMeshStatistics getStatistics() const CV_OVERRIDE { return stats_; }
    void getRegionSize(OutputArray r) const CV_OVERRIDE { regionsToMat(regions_, r); }
    void getFilteredFaceNormals(OutputArray n) const CV_OVERRIDE { faceRowsToMat(faceNormals_, depth_, n); }

    void write(FileStorage& fs) const CV_OVERRIDE
    {
        writeFormat(fs);
        fs << "name" << getDefaultName()
           << "sigmaSpace" << sigmaSpace_
           << "beta" << beta_
           << "tuning" << tuning_
           << "iterations" << iterations_
           << "solver" << solver_
           << "sigmaNormal" << overrides_.sigmaNormal
           << "regionThreshold" << overrides_.regionThreshold
           << "sigmaNormalRange" << overrides_.sigmaNormalRange
           << "sigmaDistance" << overrides_.sigmaDistance
           << "fitNormalWeight" << overrides_.fitNormalWeight
           << "fitTangentWeight" << overrides_.fitTangentWeight;
    }

    void read(const FileNode& fn) CV_OVERRIDE
    {
        checkStoredName(fn, getDefaultName(), "TrilateralMeshFilter");
        // Through the setters, so that a bad file is reported like a bad argument.
        setSigmaSpace((double)fn["sigmaSpace"]);
        setBeta((double)fn["beta"]);
        setTuning((int)fn["tuning"]);
        setIterations((int)fn["iterations"]);
        setSolver((int)fn["solver"]);
        setSigmaNormal((double)fn["sigmaNormal"]);
        setRegionThreshold((double)fn["regionThreshold"]);
        setSigmaNormalRange((double)fn["sigmaNormalRange"]);
        setSigmaDistance((double)fn["sigmaDistance"]);
        setFitNormalWeight((double)fn["fitNormalWeight"]);
        setFitTangentWeight((double)fn["fitTangentWeight"]);
    }

    // A valid FileStorage key, so that Algorithm::save() works (it writes the object under this name).
    String getDefaultName() const CV_OVERRIDE { return "opencv_trilateral_TrilateralMeshFilter"; }

private:
    double sigmaSpace_ = 0, beta_ = 0.15;
    int tuning_ = TRILATERAL_TUNING_NOISE_AWARE, iterations_ = -1, solver_ = TRILATERAL_MESH_SOLVER_AUTO;
    TrilateralMeshParams overrides_;
    TrilateralMeshParams used_;
    TrilateralMeshStatistics stats_;
    std::vector<int> regions_;
    std::vector<Vec3d> faceNormals_;
    int depth_ = CV_64F;
};

void checkStageParams(const TrilateralMeshParams& p)
{
    CV_Check(p.sigmaSpace, finite(p.sigmaSpace) && p.sigmaSpace > 0, "params.sigmaSpace must be finite and > 0");
    checkNonNegative(p.windowRadius, "params.windowRadius", false);
    checkNonNegative(p.sigmaNormal, "params.sigmaNormal", false);
    checkNonNegative(p.regionThreshold, "params.regionThreshold", false);
    checkNonNegative(p.sigmaNormalRange, "params.sigmaNormalRange", false);
    checkNonNegative(p.sigmaDistance, "params.sigmaDistance", false);
}

} // namespace
} // namespace mesh

void trilateralMeshFilter(InputArray vertices, InputArray faces, OutputArray dst, double sigmaSpace, int solver,
                          InputArray normals, OutputArray dstNormals)
{
    mesh::run(vertices, faces, dst, normals, dstNormals, sigmaSpace, 0.15, TRILATERAL_TUNING_NOISE_AWARE, solver, -1,
              TrilateralMeshParams());
}

Ptr<TrilateralMeshFilter> TrilateralMeshFilter::create() { return createTrilateralMeshFilter(); }

Ptr<TrilateralMeshFilter> createTrilateralMeshFilter(double sigmaSpace, int solver, int iterations)
{
    return makePtr<mesh::TrilateralMeshFilterImpl>(sigmaSpace, solver, iterations);
}

namespace stages {

using namespace mesh;

void meshVertexNormals(InputArray vertices, InputArray faces, OutputArray normals)
{
    Input in;
    loadMesh(vertices, faces, in);
    if (in.X.empty())
    {
        normals.release();
        return;
    }
    std::vector<Vec3d> N;
    areaWeightedVertexNormals(in.topo, in.geom, in.geom.normal, N);
    writePoints(N, in.like, normals);
}

void smoothMeshNormals(InputArray vertices, InputArray faces, InputArray normals, OutputArray smoothed,
                       double sigmaSpace, double sigmaNormal, double windowRadius)
{
    CV_Check(sigmaSpace, finite(sigmaSpace) && sigmaSpace > 0, "sigmaSpace must be finite and > 0");
    checkNonNegative(sigmaNormal, "sigmaNormal", false);
    checkNonNegative(windowRadius, "windowRadius", false);
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> N, out;
    loadNormals(normals, (int)in.X.size(), "normals", N);
    if (in.X.empty())
    {
        smoothed.release();
        return;
    }
    smoothVertexNormals(in.topo, in.X, N, sigmaSpace, sigmaNormal, windowRadius, out);
    writePoints(out, in.like, smoothed);
}

void trilateralMeshVertices(InputArray vertices, InputArray faces, InputArray smoothedNormals, OutputArray dst,
                            OutputArray dstNormals, const TrilateralMeshParams& params, OutputArray regionSize)
{
    checkStageParams(params);
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> Nt, Nout, Xout;
    loadNormals(smoothedNormals, (int)in.X.size(), "smoothedNormals", Nt);
    if (in.X.empty())
    {
        dst.release();
        dstNormals.release();
        regionSize.release();
        return;
    }
    std::vector<int> regions;
    filterVertices(in.topo, in.X, in.geom, Nt, params, Nout, Xout, &regions);
    writePoints(Xout, in.like, dst);
    if (dstNormals.needed())
        writePoints(Nout, in.like, dstNormals);
    regionsToMat(regions, regionSize);
}

void trilateralMeshFaceNormals(InputArray vertices, InputArray faces, OutputArray faceNormals,
                               const TrilateralMeshParams& params, OutputArray regionSize)
{
    checkStageParams(params);
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> out;
    std::vector<int> regions;
    filterFaceNormals(in.topo, in.geom, params, out, &regions);
    if (out.empty())
    {
        faceNormals.release();
        regionSize.release();
        return;
    }
    faceRowsToMat(out, in.like.empty() ? CV_64F : in.like.depth(), faceNormals);
    regionsToMat(regions, regionSize);
}

void fitMeshToFaceNormals(InputArray vertices, InputArray faces, InputArray faceNormals, InputArray anchor,
                          OutputArray dst, const TrilateralMeshParams& params)
{
    checkNonNegative(params.fitNormalWeight, "params.fitNormalWeight", false);
    checkNonNegative(params.fitTangentWeight, "params.fitTangentWeight", false);
    checkNonNegative(params.meanEdgeLength, "params.meanEdgeLength");
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> A, F;
    readPoints(anchor, "anchor", A);
    if (A.size() != in.X.size())
        CV_Error_(Error::StsBadSize, ("anchor must have %d rows, got %d", (int)in.X.size(), (int)A.size()));
    loadNormals(faceNormals, (int)in.topo.faces.size(), "faceNormals", F);
    if (in.X.empty())
    {
        dst.release();
        return;
    }
    std::vector<uchar> valid(F.size());
    for (size_t f = 0; f < F.size(); f++)
        valid[f] = in.topo.active[f] && F[f] != Vec3d();
    std::vector<Vec3d> An;
    FaceGeometry g = in.geom;
    g.valid = valid;
    areaWeightedVertexNormals(in.topo, g, F, An);
    FaceGeometry ga;
    computeFaceGeometry(in.topo, A, ga);
    const double edge = params.meanEdgeLength > 0 ? params.meanEdgeLength : meanEdgeLength(in.topo, ga, A);
    std::vector<Vec3d> X = in.X;
    if (edge > 0)
    {
        const FitSettings fs{params.fitNormalWeight, params.fitTangentWeight, edge};
        fitVerticesToNormals(in.topo, valid, F, A, An, fs, X);
    }
    writePoints(X, in.like, dst);
}

int guardMeshFoldOvers(InputArray vertices, InputArray faces, InputArray targetNormals, InputArray moved,
                       OutputArray dst)
{
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> T, Xn;
    loadNormals(targetNormals, (int)in.topo.faces.size(), "targetNormals", T);
    readPoints(moved, "moved", Xn);
    if (Xn.size() != in.X.size())
        CV_Error_(Error::StsBadSize, ("moved must have %d rows, got %d", (int)in.X.size(), (int)Xn.size()));
    if (in.X.empty())
    {
        dst.release();
        return 0;
    }
    const int n = guardFoldOvers(in.topo, in.X, T, Xn);
    writePoints(Xn, in.like, dst);
    return n;
}

int relaxMeshFoldOvers(InputArray vertices, InputArray faces, InputArray targetNormals, OutputArray dst)
{
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> T;
    loadNormals(targetNormals, (int)in.topo.faces.size(), "targetNormals", T);
    if (in.X.empty())
    {
        dst.release();
        return 0;
    }
    const int n = relaxFoldedFaces(in.topo, T, in.X);
    writePoints(in.X, in.like, dst);
    return n;
}

TrilateralMeshParams deriveMeshParams(InputArray vertices, InputArray faces, double sigmaSpace, double beta,
                                      int tuning, int solver, const TrilateralMeshParams& overrides)
{
    checkNonNegative(sigmaSpace, "sigmaSpace");
    impl::checkBeta(beta);
    impl::checkTuning(tuning);
    checkOverrides(overrides);
    solver = resolveSolver(solver);
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> N;
    areaWeightedVertexNormals(in.topo, in.geom, in.geom.normal, N);
    const TrilateralMeshParams base = baseParams(in, N, sigmaSpace, solver, -1, overrides);
    return deriveIterationParams(base, beta, tuning, normalNoise(in.topo, in.geom), distanceNoise(in.topo, in.X, N),
                                 overrides);
}

} // namespace stages

}} // namespace cv::trilateral
