// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The stages of the trilateral mesh filter (§4.2) on the internal mesh representation.

#ifndef OPENCV_TRILATERAL_MESH_STAGES_HPP
#define OPENCV_TRILATERAL_MESH_STAGES_HPP

#include "opencv2/trilateral/mesh_filter.hpp"
#include "mesh_topology.hpp"

namespace cv {
namespace trilateral {
namespace mesh {

inline double dist2(const Vec3d& a, const Vec3d& b)
{
    const double x = a[0] - b[0], y = a[1] - b[1], z = a[2] - b[2];
    return x * x + y * y + z * z;
}

//! Traversal state of one worker: the tag of the last search that reached each item, the items
//! found, and room for the exponents of their weights.
struct Scratch
{
    std::vector<int> mark;
    std::vector<int> queue;
    std::vector<double> a, b;
    explicit Scratch(size_t items) : mark(items, -1) {}

    //! Starts a search tagged @p tag from @p centre alone.
    void start(int centre, int tag)
    {
        queue.assign(1, centre);
        mark[centre] = tag;
    }
};

/** The breadth-first region search that every stage shares: from the items already queued (and
marked with @p tag), every neighbour in @p adj not yet marked is marked, and joins the region
when accept(item) holds; the region grows from the items it holds. On return s.queue holds the
region in the order found (the seeds first). An item is tested once per search. */
template<typename Accept>
void growRegion(const Adjacency& adj, int tag, Scratch& s, const Accept& accept)
{
    for (size_t h = 0; h < s.queue.size(); h++)
        for (const int* q = adj.begin(s.queue[h]); q != adj.end(s.queue[h]); ++q)
            if (s.mark[*q] != tag)
            {
                s.mark[*q] = tag;
                if (accept(*q))
                    s.queue.push_back(*q);
            }
}

//! Stripes for parallel_for_ over n items: enough to balance, few enough that the per-stripe
//! Scratch stays cheap. Results do not depend on it.
int stripesFor(int n);

/** The spatial scale of the filter at each centre (vertex or face): the domain sigma, from which
the window radius (windowPerSigma times it) and the lengths of the range Gaussians follow. It is
the user's sigmaSpace everywhere when given, else proportional to the local edge length, so that
parts of a mesh at different scales are each filtered at their own. */
struct LocalScale
{
    std::vector<double> sigma;
    double windowPerSigma = 2.0;
    double lengthPerSigma = 0;      //!< a length parameter (sigmaDistance) per unit of sigma

    double window(int i) const { return windowPerSigma * sigma[i]; }
};

/** Eqs. 4-5 with vertex normals in place of gradients: each normal becomes the normalised sum of
the normals of the vertices around it (those joined to it by edges within its window), weighted
by a Gaussian of its sigma on the 3-D distance and one of sigmaNormal on the difference of
normals. Zero normals stay zero and take no part. */
void smoothVertexNormals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                         const LocalScale& scale, double sigmaNormal, std::vector<Vec3d>& out);

/** Eq. 12 (the region of every vertex: its valid faces, grown by breadth-first search over shared
edges to faces whose normal differs from Ntheta by at most regionThreshold and whose centroid lies
within the vertex's window), Eqs. 14-16 (Nout) and Eqs. 17-19 (Xout, moved along Ntheta), with
the sigmaNormalRange and regionThreshold of @p p and the vertex scales of @p scale (the distance
range is scale.lengthPerSigma times the vertex's sigma). regionSize, when given, receives the
number of faces in each region. */
void filterVertices(const Topology& t, const std::vector<Vec3d>& X, const FaceGeometry& g,
                    const std::vector<Vec3d>& Ntheta, const TrilateralMeshParams& p, const LocalScale& scale,
                    std::vector<Vec3d>& Nout, std::vector<Vec3d>& Xout, std::vector<int>* regionSize);

/** The normal filter of §4.2.1 centred at each face (centroid and normal of the face in place of
the vertex), with the face scales of @p scale and the sigmaNormal, regionThreshold and
sigmaNormalRange of @p p: Eqs. 4-5 over the faces connected to it within its window, then the
region of Eq. 12 grown from the faces that share a vertex with it, then Eqs. 14-16. */
void filterFaceNormals(const Topology& t, const FaceGeometry& g, const TrilateralMeshParams& p,
                       const LocalScale& scale, std::vector<Vec3d>& out, std::vector<int>* regionSize);

//! Per active face, the normalised sum of its vertices' normals (the closed form's filtered
//! normal of a face); 0 where the sum vanishes and for inactive faces.
void faceMeanNormals(const Topology& t, const std::vector<Vec3d>& vertexNormals, std::vector<Vec3d>& out);

/** The fold-over safeguard (see stages::guardMeshFoldOvers): while a face that has an area at X
is, at Xnew, of zero area or more than 90 degrees both from its target and from its normal at X,
the moves X -> Xnew of its vertices are halved, up to three times, then cancelled. Returns the
number of vertices whose move was shortened or cancelled. */
int guardFoldOvers(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& target,
                   std::vector<Vec3d>& Xnew);

/** One relaxation step along the surface for the faces turned over (see
stages::relaxMeshFoldOvers): the vertices of every face more than 90 degrees from its non-zero
target, or of zero area, move to the mean of their neighbours projected on the plane orthogonal
to the mean target of their faces, through guardFoldOvers; vertices on boundary or non-manifold
edges stay. Returns the number of vertices moved (before the guard). */
int relaxFoldedFaces(const Topology& t, const std::vector<Vec3d>& target, std::vector<Vec3d>& X);

//! Per vertex, the mean length of the edges at it; 0 for a vertex of no edge.
void vertexEdgeLengths(const Topology& t, const std::vector<Vec3d>& X, std::vector<double>& out);

/** The noise of the vertex positions along the normals, in units of the local edge length: a
robust estimate that the surface's own curvature does not enter (see stages::estimateMeshNoise).
Per vertex v, the offset of v from the mean of its neighbours along its normal, d_v, is compared
with the mean of its neighbours' offsets: r_v = d_v - mean d_u. A smooth surface gives offsets
that vary slowly, so r cancels them; independent noise of deviation s along the normals gives
r_v a deviation of s times the norm of row v of (I - A)^2 (A the averaging over neighbours),
computed exactly per vertex. The estimate is the median of |r_v| / (norm_v l_v) over the interior
vertices (of no boundary or non-manifold edge, nor next to one), scaled by 1.4826 (a Gaussian's
median absolute deviation). */
double positionNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                     const std::vector<double>& edge);

/** positionNoise measured on the positions averaged kCoarseAveraging times over the neighbours
(the residual (I - A)^2 A^k X, its gain computed exactly per vertex, on at most kCoarseSamples
evenly spaced interior vertices). Independent noise reads the same as with positionNoise; the
surface's shape, whose energy grows towards coarser scales, reads more. */
double coarseScaleNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                        const std::vector<double>& edge);

/** The noise of a mesh told from its shape by how it reads across scales: from the fine and
coarse estimates (positionNoise, coarseScaleNoise), sqrt(fine^2 - kFineShapeShare (coarse^2 -
fine^2)), at least 0. A coarse mesh whose features lie at the scale of its edges reads as noisy
at the fine scale, but much more so at the coarse one, which independent noise does not. */
double whiteNoise(double fine, double coarse);

//! whiteNoise of the positions (see stages::estimateMeshNoise).
double meshNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                 const std::vector<double>& edge);

//! The second difference of a vertex position (see positionNoise), for the noise estimates and
//! the impulse removal. scale is 0 where it is not defined.
struct Residual
{
    double along = 0;   //!< r_v . N_v, a length
    double across = 0;  //!< |r_v - (r_v . N_v) N_v| / scale
    double scale = 0;   //!< norm_v l_v: the deviation of r_v . N_v for noise of one local edge
    Vec3d r;            //!< the residual vector
};

//! The residuals r_v of positionNoise at every vertex (interior vertices of interior neighbours).
void vertexResiduals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                     const std::vector<double>& edge, std::vector<Residual>& out);

/** Impulse removal: a vertex whose residual along its normal exceeds kImpulseThreshold times the
mesh's noise (positionNoise, at least kNoiseFloor) and is the largest around it is taken for an
impulse when the residuals around it are those an impulse at it alone would cause: an impulse h
along N_v gives every vertex w the residual h (I - A)^2_wv N_v, and the residuals of v's two rings
(v and its neighbours) must follow that pattern to kImpulseFit of their energy (a vertex of a crease or a ridge has
neighbours along it whose residuals have its sign, where an impulse's are of the opposite sign).
It is moved by -h N_v, h fitted to the pattern. kImpulseRounds rounds, each on the positions the
last one left. Returns the number of vertices moved. */
int removeImpulses(const Topology& t, std::vector<Vec3d>& X, const std::vector<double>& edge);

//! The median difference |n_f - n_g| of the normals of adjacent valid faces: how much the
//! tessellation's normals vary from face to face, shape and noise together.
double normalVariation(const Topology& t, const FaceGeometry& g);

//! Per vertex, |r_v| / (norm_v l_v) of positionNoise (along the normal) and the same for the
//! component of the vector residual across the normal; -1 where not defined.
void noiseResiduals(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                    const std::vector<double>& edge, std::vector<double>& along, std::vector<double>& across);

//! The deviation per tangent axis of the noise across the normals, as positionNoise estimates it
//! along them.
double tangentNoise(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                    const std::vector<double>& edge);

// The constants of the derivation (see TrilateralMeshParams). They were chosen on the "tune" half
// of the meshes of scripts/eval_mesh.py; kNormalNoisePerNoise is a calibration on a noisy plane.
const double kSigmaSpacePerEdge = 1.0;      //!< sigmaSpace in local edge lengths (least squares)
const double kClosedFormSigmaPerEdge = 1.5; //!< the same for the closed form
const double kWindowPerSigma = 2.0;         //!< window radius in sigmas
const double kNormalNoisePerNoise = 1.5;    //!< median |n_f - n_g| of adjacent faces per unit of noise (in edges)
const double kRangePerNormalNoise = 2.0;    //!< the first pass's ranges in units of that normal noise
const double kClosedFormRangePerNormalNoise = 1.0;  //!< the closed form's ranges, likewise
const double kNoiseFloor = 0.01;            //!< the least noise assumed, in edges
const double kReferenceNoise = 0.3;         //!< the noise at which the fit weights are kFit*Weight
const double kFitNormalWeight = 0.3;
const double kFitTangentWeight = 1.0;
const double kMembraneWeight = 4.0;         //!< weight of the tangential membrane term of the fit
const int kLeastSquaresPasses = 6, kClosedFormPasses = 2;
const double kImpulseThreshold = 4.0;       //!< an impulse's residual, in deviations of the noise
const double kImpulseFit = 0.7;             //!< share of the residual energy an impulse's pattern must explain
const double kImpulseShapePower = 0.5;     //!< the bar's rise with the fine over the white noise estimate
const double kImpulsePlaneOffset = 2.0;     //!< an impulse's least offset from its neighbours' planes, in deviations of the noise
const int kCoarseAveraging = 4;            //!< averagings of the coarse scale of the noise estimate
const int kCoarseSamples = 8192;            //!< vertices at most whose coarse residual is measured
const double kFineShapeShare = 0.11;        //!< fine-scale share of the shape's coarse-scale excess
const double kDetailNoise = 0.04;           //!< noise a clean tessellation reads in the fine-scale estimate, in edges: not removed
const int kImpulseRounds = 3;
const double kShapeGate = 0.3;              //!< pass n runs only when the noise exceeds n times this share of the shape's coarse-scale excess
const int kMaxIterations = 100;             //!< passes at most (TrilateralMeshFilter's limits)
//! The cost ceiling of the window searches: the vertices reached, summed over the centres of one
//! search stage (2^32; the face stages reach about four times as many faces).
const double kMaxWindowVisits = 4294967296.0;
const double kConvergence = 1e-3;           //!< a pass moving no vertex by more edges than this ends the passes
const double kFitTolerance = 1e-3;          //!< relative (preconditioned) residual of the fit

/** Refuses (cv::Exception naming @p what) windows that would reach more than kMaxWindowVisits
vertices in one stage: the vertices within the window of evenly spaced sample centres (at most 32
searches) times the number of vertices. A window as large as the mesh makes every search cover
its connected part, a cost quadratic in its size. */
void checkWindowWork(const Topology& t, const std::vector<Vec3d>& X, const LocalScale& scale, const char* what);

//! The derived sigmaSpace in local edge lengths for a pipeline.
inline double sigmaPerEdge(int solver)
{
    return solver == TRILATERAL_MESH_SOLVER_CLOSED_FORM ? kClosedFormSigmaPerEdge : kSigmaSpacePerEdge;
}

//! What the derivation of the parameters reads from a mesh.
struct MeshMeasures
{
    double meanEdge = 0;    //!< mean edge length
    double spread = 0;      //!< normalSpread
    double noise = 0;       //!< meshNoise, in local edge lengths
    double tangentNoise = 0;    //!< tangentNoise, in local edge lengths
    double normalVariation = 0; //!< normalVariation of the input
    double coarseShape = 0;     //!< the coarse-scale excess sqrt(coarse^2 - fine^2) of the noise estimates, in local edge lengths
    double tessellationNoise = 0;   //!< what a clean tessellation reads in `noise`: kDetailNoise for the fine-scale estimate, 0 across scales
};

/** The noise the defaults remove, in local edge lengths: sqrt(noise^2 - tessellationNoise^2), the
estimate less what a clean tessellation reads as noise (see TrilateralMeshParams); 0 below it. */
double noiseToRemove(const MeshMeasures& m);

//! The range parameters of @p p (sigmaNormal, regionThreshold, sigmaNormalRange, sigmaDistance)
//! for a noise level (in local edge lengths); overrides (> 0) win.
void setRanges(TrilateralMeshParams& p, double beta, int tuning, double noise, const TrilateralMeshParams& overrides);

//! The parameters (see TrilateralMeshParams) from the measures of a mesh; overrides (> 0) win.
TrilateralMeshParams deriveParams(const MeshMeasures& m, double sigmaSpace, double beta, int tuning, int solver,
                                  int iterations, const TrilateralMeshParams& overrides);

//! The mesh analogue of max G_avg - min G_avg (Eq. 11): the normals averaged over the vertices
//! within each vertex's sigma; twice the largest distance of one of them from their mean.
double normalSpread(const Topology& t, const std::vector<Vec3d>& X, const std::vector<Vec3d>& N,
                    const LocalScale& scale);

}}} // namespace cv::trilateral::mesh

#endif
