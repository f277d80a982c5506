// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The trilateral mesh filter: the two pipelines, the public function, the Algorithm and the
// stages as public units.

#include "precomp.hpp"
#include "stages_impl.hpp"
#include "mesh_stages.hpp"
#include "mesh_solver.hpp"
#include "algorithm_io.hpp"

namespace cv {
namespace trilateral {

TrilateralMeshStatistics::TrilateralMeshStatistics()
    : vertices(0), faces(0), edges(0), boundaryEdges(0), nonManifoldEdges(0), repeatedIndexFaces(0),
      duplicateFaces(0), zeroAreaFaces(0), isolatedVertices(0), impulseVertices(0), relaxedVertices(0), guardedVertices(0), passes(0),
      solverIterations(0)
{
}

namespace mesh {

namespace {

void checkNonNegative(double v, const char* name, bool zeroDerives = true)
{
    if (!(impl::isFinite(v) && v >= 0))
        CV_Error_(Error::StsOutOfRange, ("%s must be finite and >= 0%s, got %g", name, zeroDerives ? " (0: derive)" : "", v));
}

int resolveSolver(int solver)
{
    CV_Check(solver, solver == TRILATERAL_MESH_SOLVER_AUTO || solver == TRILATERAL_MESH_SOLVER_CLOSED_FORM ||
                     solver == TRILATERAL_MESH_SOLVER_LEAST_SQUARES,
             "solver must be TRILATERAL_MESH_SOLVER_AUTO, _CLOSED_FORM or _LEAST_SQUARES");
    return solver == TRILATERAL_MESH_SOLVER_AUTO ? TRILATERAL_MESH_SOLVER_LEAST_SQUARES : solver;
}

void checkOverrides(const TrilateralMeshParams& o)
{
    checkNonNegative(o.sigmaNormal, "sigmaNormal");
    checkNonNegative(o.regionThreshold, "regionThreshold");
    checkNonNegative(o.sigmaNormalRange, "sigmaNormalRange");
    checkNonNegative(o.sigmaDistance, "sigmaDistance");
    checkNonNegative(o.fitNormalWeight, "fitNormalWeight");
    checkNonNegative(o.fitTangentWeight, "fitTangentWeight");
    checkNonNegative(o.fitMembraneWeight, "fitMembraneWeight");
}

//! A mesh read from the arguments, with its topology and the geometry of its input positions.
struct Input
{
    Mat like;                   //!< the vertices as given (layout and type of the outputs)
    std::vector<Vec3d> X;       //!< the positions the filter starts from (impulses removed)
    std::vector<Vec3d> given;   //!< the positions as given, when X differs from them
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

/** Step 0: impulses removed from the input positions (see removeImpulses); the filter then
treats the result as its input. Returns the number of vertices moved. */
int removeInputImpulses(Input& in)
{
    std::vector<double> edge;
    vertexEdgeLengths(in.topo, in.X, edge);
    std::vector<Vec3d> X = in.X;
    const int n = removeImpulses(in.topo, X, edge);
    if (n > 0)
    {
        in.given.swap(in.X);
        in.X.swap(X);
        computeFaceGeometry(in.topo, in.X, in.geom);
    }
    return n;
}

//! What one call of the filter is asked to do.
struct Settings
{
    double sigmaSpace = 0, beta = 0.15;
    int tuning = TRILATERAL_TUNING_NOISE_AWARE, solver = TRILATERAL_MESH_SOLVER_AUTO, iterations = -1;
    TrilateralMeshParams overrides;
    Ptr<TrilateralMeshProgress> progress;
};

void checkIterations(int iterations)
{
    CV_CheckGE(iterations, -1, "iterations must be >= 0 (-1: derive)");
    CV_CheckLE(iterations, kMaxIterations, "iterations must be at most 100 (the passes' cost ceiling)");
}

void checkSettings(const Settings& s)
{
    checkNonNegative(s.sigmaSpace, "sigmaSpace");
    impl::checkBeta(s.beta);
    impl::checkTuning(s.tuning);
    checkIterations(s.iterations);
    checkOverrides(s.overrides);
    resolveSolver(s.solver);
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

//! The vertex normals of the first pass: the given ones where given (non-zero), else area-weighted.
void initialNormals(const Input& in, InputArray normalsArr, std::vector<Vec3d>& N, std::vector<Vec3d>& given)
{
    areaWeightedVertexNormals(in.topo, in.geom, in.geom.normal, N);
    given.clear();
    if (normalsArr.empty())
        return;
    loadNormals(normalsArr, in.topo.numVertices, "normals", given);
    for (int v = 0; v < in.topo.numVertices; v++)
        if (given[v] != Vec3d())
            N[v] = given[v];
}

//! The domain sigma at every vertex and face: @p sigma everywhere, or (derived) @p sigma at the
//! mean edge length and proportional to the mean length of the edges at the vertex elsewhere (for
//! a face: the mean over its vertices).
void localScales(const Topology& t, const std::vector<double>& edge, double sigma, double meanEdge, bool derived,
                 LocalScale& atVertex, LocalScale& atFace)
{
    const int nv = t.numVertices, nf = (int)t.faces.size();
    atVertex.sigma.assign(nv, sigma);
    atFace.sigma.assign(nf, sigma);
    if (!derived || !(meanEdge > 0))
        return;
    for (int v = 0; v < nv; v++)
        atVertex.sigma[v] = sigma * edge[v] / meanEdge;
    for (int f = 0; f < nf; f++)
    {
        const Vec3i& v = t.faces[f];
        atFace.sigma[f] = (atVertex.sigma[v[0]] + atVertex.sigma[v[1]] + atVertex.sigma[v[2]]) * (1.0 / 3.0);
    }
}

//! The window radius and the distance range of @p p, as multiples of the local sigma.
void scaleRanges(const TrilateralMeshParams& p, LocalScale& atVertex, LocalScale& atFace)
{
    atVertex.windowPerSigma = atFace.windowPerSigma = p.sigmaSpace > 0 ? p.windowRadius / p.sigmaSpace : 0.0;
    atVertex.lengthPerSigma = atFace.lengthPerSigma = p.sigmaSpace > 0 ? p.sigmaDistance / p.sigmaSpace : 0.0;
}

/** Step 1: the parameters, from the mean and local edge lengths, the spread of the normals and
the noise of the input, and the local scales that go with them. */
TrilateralMeshParams deriveForMesh(const Input& in, const std::vector<Vec3d>& N, const Settings& s, int solver,
                                   std::vector<double>& edge, LocalScale& atVertex, LocalScale& atFace)
{
    const Topology& t = in.topo;
    vertexEdgeLengths(t, in.X, edge);
    MeshMeasures m;
    m.meanEdge = meanEdgeLength(t, in.geom, in.X);
    const double sigma = s.sigmaSpace > 0 ? s.sigmaSpace : sigmaPerEdge(solver) * m.meanEdge;
    localScales(t, edge, sigma, m.meanEdge, s.sigmaSpace == 0, atVertex, atFace);
    // Before the first search (the spread's, within sigma): the filter's windows are 2 sigma wide.
    LocalScale windows = atVertex;
    windows.windowPerSigma = kWindowPerSigma;
    checkWindowWork(t, in.X, windows, "sigmaSpace");
    m.spread = sigma > 0 ? normalSpread(t, in.X, N, atVertex) : 0.0;
    // The closed form's constants were chosen with the fine-scale estimate alone.
    const double fine = positionNoise(t, in.X, N, edge);
    // The fine estimate reads a clean tessellation's sampling and detail as noise (kDetailNoise);
    // the estimate across scales takes the shape out itself (it reads 0 on clean CAD meshes).
    if (solver == TRILATERAL_MESH_SOLVER_CLOSED_FORM)
    {
        m.noise = fine;
        m.tessellationNoise = kDetailNoise;
    }
    else
    {
        const double coarse = coarseScaleNoise(t, in.X, N, edge);
        m.noise = whiteNoise(fine, coarse);
        m.coarseShape = std::sqrt(std::max(0.0, coarse * coarse - fine * fine));
    }
    m.tangentNoise = tangentNoise(t, in.X, N, edge);
    m.normalVariation = normalVariation(t, in.geom);
    const TrilateralMeshParams p = deriveParams(m, s.sigmaSpace, s.beta, s.tuning, solver, s.iterations, s.overrides);
    scaleRanges(p, atVertex, atFace);
    return p;
}

//! Reports the progress of a call, counted in passes.
class Progress
{
public:
    Progress(const Ptr<TrilateralMeshProgress>& p, int passes) : p_(p), passes_(std::max(passes, 1)) {}

    void step(int pass, double partOfPass, const char* stage)
    {
        if (p_)
            p_->report(std::min(1.0, (pass + partOfPass) / passes_),
                       partOfPass > 0 ? format("pass %d of at most %d: %s", pass + 1, passes_, stage) : String(stage));
    }
    void done(const char* stage)
    {
        if (p_)
            p_->report(1.0, stage);
    }

private:
    Ptr<TrilateralMeshProgress> p_;
    int passes_;
};

struct Outcome
{
    TrilateralMeshParams used;
    TrilateralMeshStatistics stats;
    std::vector<int> regionSize;
    std::vector<Vec3d> faceNormals;     //!< the targets of the last pass
};

//! The state the passes carry: positions, their face geometry and vertex normals, the output
//! normals and the targets (filtered face normals) of the last pass.
struct PassState
{
    std::vector<Vec3d> X, N, Nout, target;
    FaceGeometry g;
};

//! The closed form (Eqs. 4-5, 12-19) from the state's positions and normals: new positions in
//! Xnext, the output vertex normals and their face means as targets.
void closedFormPass(const Topology& t, const TrilateralMeshParams& p, const LocalScale& atVertex, PassState& st,
                    std::vector<Vec3d>& Xnext, std::vector<int>& regionSize, Progress& progress, int pass)
{
    std::vector<Vec3d> Ntheta;
    smoothVertexNormals(t, st.X, st.N, atVertex, p.sigmaNormal, Ntheta);
    filterVertices(t, st.X, st.g, Ntheta, p, atVertex, st.Nout, Xnext, &regionSize);
    faceMeanNormals(t, st.Nout, st.target);
    progress.step(pass, 0.8, "closed-form vertex filter");
}

//! The face-centred normal filter, then the least-squares fit anchored to the input positions,
//! warm-started from the state's positions. Returns the solver's iterations.
int leastSquaresPass(const Input& in, const TrilateralMeshParams& p, const LocalScale& atFace,
                     const FitSettings& fit, PassState& st, std::vector<Vec3d>& Xnext,
                     std::vector<int>& regionSize, Progress& progress, int pass)
{
    const Topology& t = in.topo;
    filterFaceNormals(t, st.g, p, atFace, st.target, &regionSize);
    progress.step(pass, 0.5, "face normal filter");
    std::vector<Vec3d> anchorNormals;
    areaWeightedVertexNormals(t, st.g, st.target, anchorNormals);
    Xnext = st.X;
    const int n = fitVerticesToNormals(t, st.g.valid, st.target, in.X, anchorNormals, fit, Xnext);
    progress.step(pass, 0.8, "least-squares fit");
    return n;
}

//! The largest move from X to Y, in units of the local scale; 0 for a vertex of no edge.
double largestMove(const std::vector<Vec3d>& X, const std::vector<Vec3d>& Y, const std::vector<double>& edge)
{
    double m = 0;
    for (size_t v = 0; v < X.size(); v++)
        if (edge[v] > 0)
            m = std::max(m, std::sqrt(dist2(X[v], Y[v])) / edge[v]);
    return m;
}

void releaseOutputs(OutputArray dst, OutputArray dstNormals)
{
    dst.release();
    if (dstNormals.needed())
        dstNormals.release();
}

/** Step 2: the passes, from the state's positions; each recomputes the normals from the positions
of the previous one, then relaxes the faces it turned over. */
//! The ranges of pass @p pass > 0: those of the first pass @p p0, narrowed as the noise left
//! (estimated on the positions of the previous pass) decreases, down to the paper's value (or the
//! first pass's, when that is lower); overridden ranges stay.
TrilateralMeshParams narrowedRanges(const TrilateralMeshParams& p0, const Settings& s, double noiseLeft)
{
    TrilateralMeshParams q = p0;
    setRanges(q, s.beta, s.tuning, noiseLeft, s.overrides);
    const double lowest = std::min(s.beta * p0.normalSpread, p0.sigmaNormal);
    const double f = p0.sigmaNormal > 0 ? std::min(1.0, std::max(q.sigmaNormal, lowest) / p0.sigmaNormal) : 1.0;
    TrilateralMeshParams p = p0;
    const TrilateralMeshParams& o = s.overrides;
    if (o.sigmaNormal == 0)
        p.sigmaNormal *= f;
    if (o.regionThreshold == 0)
        p.regionThreshold *= f;
    if (o.sigmaNormalRange == 0)
        p.sigmaNormalRange *= f;
    if (o.sigmaDistance == 0)
        p.sigmaDistance *= f;
    return p;
}

/** Step 2: the passes, from the state's positions; each recomputes the normals from the positions
of the previous one, then relaxes the faces it turned over. The least-squares passes are
anchored to the input and narrow their ranges as the noise goes (noise-aware tuning). */
void runPasses(const Input& in, const TrilateralMeshParams& p0, const Settings& s, int solver, const std::vector<double>& edge,
               LocalScale& atVertex, LocalScale& atFace, Progress& progress, PassState& st, Outcome& out)
{
    const Topology& t = in.topo;
    const bool leastSquares = solver == TRILATERAL_MESH_SOLVER_LEAST_SQUARES;
    const bool noiseAware = s.tuning == TRILATERAL_TUNING_NOISE_AWARE;
    FitSettings fit;
    fit.normalWeight = p0.fitNormalWeight;
    fit.tangentWeight = p0.fitTangentWeight;
    fit.scale = edge;
    fit.tolerance = kFitTolerance;
    fit.membraneWeight = p0.fitMembraneWeight;
    TrilateralMeshParams p = p0;
    std::vector<Vec3d> Xnext;
    for (int pass = 0; p.sigmaSpace > 0 && pass < p.iterations; pass++)
    {
        if (pass > 0 && leastSquares && noiseAware)
        {
            p = narrowedRanges(p0, s, positionNoise(t, st.X, st.N, edge));
            scaleRanges(p, atVertex, atFace);
        }
        if (solver == TRILATERAL_MESH_SOLVER_CLOSED_FORM)
            closedFormPass(t, p, atVertex, st, Xnext, out.regionSize, progress, pass);
        else
            out.stats.solverIterations += leastSquaresPass(in, p, atFace, fit, st, Xnext, out.regionSize, progress, pass);
        // Neither update can unfold a face lying in its target plane the wrong way round (the
        // closed form moves vertices along normals; the fit's energy does not see orientation).
        out.stats.relaxedVertices += relaxFoldedFaces(t, st.target, Xnext);
        const double moved = largestMove(st.X, Xnext, edge);
        st.X.swap(Xnext);
        computeFaceGeometry(t, st.X, st.g);
        if (leastSquares)
            areaWeightedVertexNormals(t, st.g, st.target, st.Nout);
        areaWeightedVertexNormals(t, st.g, st.g.normal, st.N);
        out.stats.passes++;
        progress.step(pass, 1.0, "fold-over relaxation");
        // The least-squares passes approach a fixed point (the fit is anchored to the input):
        // stop when a pass hardly moves anything.
        if (leastSquares && moved < kConvergence)
            break;
    }
}

/** Step 3: the fold-over safeguard on the whole displacement, then the output normals (isolated
vertices keep their given normal). */
void finish(const Input& in, int solver, const std::vector<Vec3d>& given, PassState& st, Outcome& out)
{
    const Topology& t = in.topo;
    if (!st.target.empty())
    {
        // No face may end turned over both from the input as given and from its filtered normal.
        out.stats.guardedVertices = guardFoldOvers(t, in.given.empty() ? in.X : in.given, st.target, st.X);
        if (out.stats.guardedVertices > 0 && solver == TRILATERAL_MESH_SOLVER_LEAST_SQUARES)
        {
            computeFaceGeometry(t, st.X, st.g);
            areaWeightedVertexNormals(t, st.g, st.target, st.Nout);
        }
    }
    for (int v = 0; v < t.numVertices; v++)
        if (t.vertexFaces.count(v) == 0)
            st.Nout[v] = given.empty() ? Vec3d() : given[v];
    out.faceNormals = st.target;
}

Outcome run(InputArray vertices, InputArray faces, OutputArray dst, InputArray normalsArr, OutputArray dstNormals,
            const Settings& s)
{
    checkSettings(s);
    const int solver = resolveSolver(s.solver);
    Input in;
    loadMesh(vertices, faces, in);
    Outcome out;
    out.stats = statisticsOf(in);
    if (in.X.empty())
    {
        releaseOutputs(dst, dstNormals);
        return out;
    }
    if (s.tuning == TRILATERAL_TUNING_NOISE_AWARE)
        out.stats.impulseVertices = removeInputImpulses(in);
    PassState st;
    st.X = in.X;
    st.g = in.geom;
    std::vector<Vec3d> given;
    initialNormals(in, normalsArr, st.N, given);
    st.Nout = st.N;
    std::vector<double> edge;
    LocalScale atVertex, atFace;
    out.used = deriveForMesh(in, st.N, s, solver, edge, atVertex, atFace);
    Progress progress(s.progress, out.used.iterations);
    progress.step(0, 0.0, "parameters");
    runPasses(in, out.used, s, solver, edge, atVertex, atFace, progress, st, out);
    finish(in, solver, given, st, out);
    progress.done("fold-over safeguard");
    writePoints(st.X, in.like, dst);
    if (dstNormals.needed())
        writePoints(st.Nout, in.like, dstNormals);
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
        Outcome o = run(vertices, faces, dst, normals, dstNormals, s_);
        used_ = o.used;
        stats_ = o.stats;
        regions_ = std::move(o.regionSize);
        faceNormals_ = std::move(o.faceNormals);
        depth_ = vertices.depth();
    }

    double getSigmaSpace() const CV_OVERRIDE { return s_.sigmaSpace; }
    void setSigmaSpace(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaSpace"); s_.sigmaSpace = v; }
    double getBeta() const CV_OVERRIDE { return s_.beta; }
    void setBeta(double v) CV_OVERRIDE { impl::checkBeta(v); s_.beta = v; }
    int getTuning() const CV_OVERRIDE { return s_.tuning; }
    void setTuning(int v) CV_OVERRIDE { impl::checkTuning(v); s_.tuning = v; }
    int getIterations() const CV_OVERRIDE { return s_.iterations; }
    void setIterations(int v) CV_OVERRIDE
    {
        checkIterations(v);
        s_.iterations = v;
    }
    int getSolver() const CV_OVERRIDE { return s_.solver; }
    void setSolver(int v) CV_OVERRIDE { resolveSolver(v); s_.solver = v; }

    double getSigmaNormal() const CV_OVERRIDE { return s_.overrides.sigmaNormal; }
    void setSigmaNormal(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaNormal"); s_.overrides.sigmaNormal = v; }
    double getRegionThreshold() const CV_OVERRIDE { return s_.overrides.regionThreshold; }
    void setRegionThreshold(double v) CV_OVERRIDE { checkNonNegative(v, "regionThreshold"); s_.overrides.regionThreshold = v; }
    double getSigmaNormalRange() const CV_OVERRIDE { return s_.overrides.sigmaNormalRange; }
    void setSigmaNormalRange(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaNormalRange"); s_.overrides.sigmaNormalRange = v; }
    double getSigmaDistance() const CV_OVERRIDE { return s_.overrides.sigmaDistance; }
    void setSigmaDistance(double v) CV_OVERRIDE { checkNonNegative(v, "sigmaDistance"); s_.overrides.sigmaDistance = v; }
    double getFitNormalWeight() const CV_OVERRIDE { return s_.overrides.fitNormalWeight; }
    void setFitNormalWeight(double v) CV_OVERRIDE { checkNonNegative(v, "fitNormalWeight"); s_.overrides.fitNormalWeight = v; }
    double getFitTangentWeight() const CV_OVERRIDE { return s_.overrides.fitTangentWeight; }
    void setFitTangentWeight(double v) CV_OVERRIDE { checkNonNegative(v, "fitTangentWeight"); s_.overrides.fitTangentWeight = v; }
    double getFitMembraneWeight() const CV_OVERRIDE { return s_.overrides.fitMembraneWeight; }
    void setFitMembraneWeight(double v) CV_OVERRIDE { checkNonNegative(v, "fitMembraneWeight"); s_.overrides.fitMembraneWeight = v; }

    TrilateralMeshParams getUsedParams() const CV_OVERRIDE { return used_; }
    TrilateralMeshStatistics getStatistics() const CV_OVERRIDE { return stats_; }
    void getRegionSize(OutputArray r) const CV_OVERRIDE { regionsToMat(regions_, r); }
    void getFilteredFaceNormals(OutputArray n) const CV_OVERRIDE { faceRowsToMat(faceNormals_, depth_, n); }
    void setProgressCallback(const Ptr<TrilateralMeshProgress>& p) CV_OVERRIDE { s_.progress = p; }
    Ptr<TrilateralMeshProgress> getProgressCallback() const CV_OVERRIDE { return s_.progress; }

    void write(FileStorage& fs) const CV_OVERRIDE
    {
        writeFormat(fs);
        fs << "name" << getDefaultName()
           << "sigmaSpace" << s_.sigmaSpace
           << "beta" << s_.beta
           << "tuning" << s_.tuning
           << "iterations" << s_.iterations
           << "solver" << s_.solver
           << "sigmaNormal" << s_.overrides.sigmaNormal
           << "regionThreshold" << s_.overrides.regionThreshold
           << "sigmaNormalRange" << s_.overrides.sigmaNormalRange
           << "sigmaDistance" << s_.overrides.sigmaDistance
           << "fitNormalWeight" << s_.overrides.fitNormalWeight
           << "fitTangentWeight" << s_.overrides.fitTangentWeight
           << "fitMembraneWeight" << s_.overrides.fitMembraneWeight;
    }

    void read(const FileNode& fn) CV_OVERRIDE
    {
        impl::checkAlgorithmName(fn, getDefaultName());
        impl::readParam(fn, "sigmaSpace", this, &TrilateralMeshFilter::setSigmaSpace);
        impl::readParam(fn, "beta", this, &TrilateralMeshFilter::setBeta);
        impl::readParam(fn, "tuning", this, &TrilateralMeshFilter::setTuning);
        impl::readParam(fn, "iterations", this, &TrilateralMeshFilter::setIterations);
        impl::readParam(fn, "solver", this, &TrilateralMeshFilter::setSolver);
        impl::readParam(fn, "sigmaNormal", this, &TrilateralMeshFilter::setSigmaNormal);
        impl::readParam(fn, "regionThreshold", this, &TrilateralMeshFilter::setRegionThreshold);
        impl::readParam(fn, "sigmaNormalRange", this, &TrilateralMeshFilter::setSigmaNormalRange);
        impl::readParam(fn, "sigmaDistance", this, &TrilateralMeshFilter::setSigmaDistance);
        impl::readParam(fn, "fitNormalWeight", this, &TrilateralMeshFilter::setFitNormalWeight);
        impl::readParam(fn, "fitTangentWeight", this, &TrilateralMeshFilter::setFitTangentWeight);
        impl::readParam(fn, "fitMembraneWeight", this, &TrilateralMeshFilter::setFitMembraneWeight);
    }

    // A valid FileStorage key, so that Algorithm::save() works (it writes the object under this name).
    String getDefaultName() const CV_OVERRIDE { return "opencv_trilateral_TrilateralMeshFilter"; }

private:
    Settings s_;
    TrilateralMeshParams used_;
    TrilateralMeshStatistics stats_;
    std::vector<int> regions_;
    std::vector<Vec3d> faceNormals_;
    int depth_ = CV_64F;
};

void checkStageParams(const TrilateralMeshParams& p)
{
    CV_Check(p.sigmaSpace, impl::isFinite(p.sigmaSpace) && p.sigmaSpace > 0, "params.sigmaSpace must be finite and > 0");
    checkNonNegative(p.windowRadius, "params.windowRadius", false);
    checkNonNegative(p.sigmaNormal, "params.sigmaNormal", false);
    checkNonNegative(p.regionThreshold, "params.regionThreshold", false);
    checkNonNegative(p.sigmaNormalRange, "params.sigmaNormalRange", false);
    checkNonNegative(p.sigmaDistance, "params.sigmaDistance", false);
}

//! The same sigma, window and distance range at every one of n centres.
LocalScale uniformScale(int n, const TrilateralMeshParams& p)
{
    LocalScale s;
    s.sigma.assign(n, p.sigmaSpace);
    scaleRanges(p, s, s);
    return s;
}

} // namespace
} // namespace mesh

void trilateralMeshFilter(InputArray vertices, InputArray faces, OutputArray dst, double sigmaSpace, int solver,
                          InputArray normals, OutputArray dstNormals)
{
    mesh::Settings s;
    s.sigmaSpace = sigmaSpace;
    s.solver = solver;
    mesh::run(vertices, faces, dst, normals, dstNormals, s);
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
    CV_Check(sigmaSpace, impl::isFinite(sigmaSpace) && sigmaSpace > 0, "sigmaSpace must be finite and > 0");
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
    LocalScale scale;
    scale.sigma.assign(in.X.size(), sigmaSpace);
    scale.windowPerSigma = windowRadius / sigmaSpace;
    checkWindowWork(in.topo, in.X, scale, "windowRadius");
    smoothVertexNormals(in.topo, in.X, N, scale, sigmaNormal, out);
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
    const LocalScale scale = uniformScale((int)in.X.size(), params);
    checkWindowWork(in.topo, in.X, scale, "params.windowRadius");
    filterVertices(in.topo, in.X, in.geom, Nt, params, scale, Nout, Xout, &regions);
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
    checkWindowWork(in.topo, in.X, uniformScale((int)in.X.size(), params), "params.windowRadius");
    filterFaceNormals(in.topo, in.geom, params, uniformScale((int)in.topo.faces.size(), params), out, &regions);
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
    checkNonNegative(params.fitMembraneWeight, "params.fitMembraneWeight", false);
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
    FitSettings fs;
    fs.normalWeight = params.fitNormalWeight;
    fs.tangentWeight = params.fitTangentWeight;
    fs.membraneWeight = params.fitMembraneWeight;
    fs.tolerance = kFitTolerance;
    if (params.meanEdgeLength > 0)
        fs.scale.assign(in.X.size(), params.meanEdgeLength);
    else
        vertexEdgeLengths(in.topo, A, fs.scale);
    std::vector<Vec3d> X = in.X;
    fitVerticesToNormals(in.topo, valid, F, A, An, fs, X);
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
    Settings s;
    s.sigmaSpace = sigmaSpace;
    s.beta = beta;
    s.tuning = tuning;
    s.solver = solver;
    s.overrides = overrides;
    checkSettings(s);
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> N;
    areaWeightedVertexNormals(in.topo, in.geom, in.geom.normal, N);
    std::vector<double> edge;
    LocalScale atVertex, atFace;
    return deriveForMesh(in, N, s, resolveSolver(solver), edge, atVertex, atFace);
}

double estimateMeshNoise(InputArray vertices, InputArray faces)
{
    Input in;
    loadMesh(vertices, faces, in);
    std::vector<Vec3d> N;
    areaWeightedVertexNormals(in.topo, in.geom, in.geom.normal, N);
    std::vector<double> edge;
    vertexEdgeLengths(in.topo, in.X, edge);
    return meshNoise(in.topo, in.X, N, edge);
}

int removeMeshImpulses(InputArray vertices, InputArray faces, OutputArray dst)
{
    Input in;
    loadMesh(vertices, faces, in);
    if (in.X.empty())
    {
        dst.release();
        return 0;
    }
    const int n = removeInputImpulses(in);
    writePoints(in.X, in.like, dst);
    return n;
}

} // namespace stages

}} // namespace cv::trilateral
