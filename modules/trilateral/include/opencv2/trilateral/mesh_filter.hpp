// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_TRILATERAL_MESH_FILTER_HPP
#define OPENCV_TRILATERAL_MESH_FILTER_HPP

#include "opencv2/core.hpp"
#include "opencv2/trilateral/trilateral_filter.hpp"

namespace cv {
namespace trilateral {

//! @addtogroup trilateral_mesh
//! @{

/** @brief The two pipelines of TrilateralMeshFilter: how normals are filtered and vertices moved. */
enum TrilateralMeshSolver
{
    /** The default, TRILATERAL_MESH_SOLVER_LEAST_SQUARES, in every build. */
    TRILATERAL_MESH_SOLVER_AUTO = -1,
    /** The paper's pipeline @cite Choudhury2003 §4.2: trilateral filtering of vertex normals and the
    closed-form trilateral vertex filter (Eqs. 17-19). Fast; it blunts sharp creases (see
    trilateralMeshFilter). */
    TRILATERAL_MESH_SOLVER_CLOSED_FORM = 0,
    /** The normal filter of §4.2.1 centred at every face, then the vertex positions fitted to the
    filtered face normals by sparse linear least squares. Every edge \f$(i, j)\f$ of a face
    \f$f\f$ should be orthogonal to its filtered normal \f$n_f\f$ (the energy of @cite Sun2007),
    and every vertex stays near its input position \f$a_v\f$:
    \f[\sum_f \sum_{(i,j) \in f} \big(n_f \cdot (x_i - x_j)\big)^2 / \ell_f^2
       + \sum_v \Big(w_n \big((x_v - a_v) \cdot m_v\big)^2 + w_t \big|(x_v - a_v) - ((x_v - a_v) \cdot m_v)\, m_v\big|^2\Big) / \ell_v^2\f]
    with \f$m_v\f$ the area-weighted mean of the filtered normals around v, \f$\ell_v\f$ the mean
    length of the edges at v (\f$\ell_f\f$ the mean over the face's vertices), \f$w_n\f$ =
    fitNormalWeight and \f$w_t\f$ = fitTangentWeight, both in inverse proportion to the estimated
    noise variance: vertices of a mesh with light noise stay near their input. The normal
    equations are solved by conjugate gradients with a 3 x 3 block-Jacobi preconditioner,
    matrix-free and warm-started from the previous pass. Keeps sharp creases. */
    TRILATERAL_MESH_SOLVER_LEAST_SQUARES = 1,
    /** The name of TRILATERAL_MESH_SOLVER_LEAST_SQUARES in earlier versions, which solved the
    fit with the Ceres solver; kept so that code and stored parameters using it still work. */
    TRILATERAL_MESH_SOLVER_CERES = TRILATERAL_MESH_SOLVER_LEAST_SQUARES
};

/** @brief The parameters of the trilateral mesh filter, as derived for one mesh.

Lengths are in the units of the vertex coordinates; normal differences are Euclidean norms of
differences of unit vectors (2 sin(angle/2)). TrilateralMeshFilter::getUsedParams returns the
values of the first pass; cv::trilateral::stages::deriveMeshParams computes them.

**Scale.** Unless the user gives sigmaSpace, the filter works at the scale of the local edges:
at a vertex, \f$\sigma_c = \sigma_{c\theta} = k\,\ell_v\f$ with \f$\ell_v\f$ the mean length of the
edges at the vertex (at a face, the mean over its vertices) and k = 1 for the least-squares
pipeline, 1.5 for the closed form; the window radius and the length sigmaDistance scale with it.
sigmaSpace, windowRadius and sigmaDistance here are the values at the mean edge length
\f$\ell\f$. So the parts of a mesh are each filtered at their own scale: a part a thousand times
larger than another gives what it gives alone, and costs no more.

**Impulses.** With TRILATERAL_TUNING_NOISE_AWARE (the default), vertices displaced alone far
beyond the mesh's noise are first moved back onto the surface of their neighbours
(stages::removeMeshImpulses); the filter starts from the result.

**Noise.** With TRILATERAL_TUNING_NOISE_AWARE, everything else follows the noise of the input
along its normals, \f$\hat\nu\f$ in local edge lengths (stages::estimateMeshNoise, after the
impulses; distanceNoise is \f$\hat\nu\,\ell\f$), which the surface's own curvature does not enter.
What a clean tessellation reads as noise (its irregular sampling, detail at the scale of its
edges) is not removed, so that a clean mesh comes back nearly unchanged. The least-squares
pipeline's estimate across scales tells that shape from noise itself (it reads 0 on the clean CAD
meshes the constants were chosen on), and its parameters follow it as it is. The closed form's
fine-scale estimate reads up to 0.036 edge lengths on those meshes, so its parameters follow
\f$\nu = \sqrt{\max(0, \hat\nu^2 - 0.04^2)}\f$. In what follows \f$\hat\nu\f$ stands for the noise
the parameters follow (but in normalNoise and distanceNoise, which report the estimate):
- the ranges: \f$\sigma_{s\theta} = R = \sigma_{sN} = c \cdot 1.5\,\hat\nu\f$ and
  \f$\sigma_{sV} = c\,\hat\nu\,\ell\f$, where \f$1.5\,\hat\nu\f$ is the median difference
  of adjacent face normals that noise of deviation \f$\hat\nu\f$ causes on a plane, and c = 2 for
  the least-squares pipeline, 1 for the closed form. Differences of normals up to the noise's
  are averaged, larger ones are kept as features: light noise gets narrow ranges. From its second
  pass on, the least-squares pipeline narrows its ranges as the noise left on its own output
  (estimated the same way) decreases, down to the paper's value \f$\beta\f$ normalSpread (or the
  first pass's, when that is lower): coarse to fine, wide ranges first to remove heavy noise,
  then narrow ones to sharpen the features again;
- the fit weights (least squares): fitNormalWeight \f$= 0.3\,(0.3/\hat\nu)^2\f$, in inverse
  proportion to the noise variance, so that the vertices of a mesh with light noise stay near
  their input; fitTangentWeight \f$= (0.3/\hat\tau)^2\f$ with \f$\hat\tau\f$ the noise across the
  normals, estimated likewise but at most \f$\hat\nu\f$ (a mesh sampled unevenly along its surface
  is not noisy for that); fitMembraneWeight 4;
- at least 0.01 edge lengths of noise is assumed, so that a noise-free mesh gets finite
  parameters (and its vertices held 900 times as firmly as at the reference noise, 0.3);
- iterations (at most): 6 for the least-squares pipeline, which stops earlier when a pass moves
  no vertex by more than 0.001 local edge lengths; 2 for the closed form; none for either when
  \f$\hat\nu\f$ is 0 (no noise beyond the tessellation's own: the output is the input after the
  impulse removal); for the least-squares pipeline, pass n runs only when \f$\hat\nu\f$ is at
  least n times 0.3 of the shape's excess at the coarse scale, \f$\sqrt{c^2 - f^2}\f$ with f and c
  the fine- and coarse-scale estimates of the noise (a coarse mesh whose features lie at the scale
  of its edges loses more shape to a pass than it has noise to lose; each pass takes about as much
  shape as the one before, while the noise left to it falls).

TRILATERAL_TUNING_PAPER keeps the rules of §3.3 with normals for gradients: \f$\sigma_{s\theta} =
\beta\f$ normalSpread (Eq. 11), \f$R = \sigma_{sN} = \sigma_{s\theta}\f$, \f$\sigma_{sV} = \sigma_{s\theta}\,\ell\f$,
fit weights 0.3 and 1, no membrane. normalSpread stands for \f$\max G_{avg} - \min G_{avg}\f$ with
vectors: the vertex normals are averaged over the vertices within \f$\sigma_{c\theta}\f$ of each
vertex, and normalSpread is twice the largest distance of such an average from their mean
(between one and two times the diameter of the set, and unchanged by a rotation of the mesh).
It is about 2 for a closed surface, and small for a noisy plane, which §3.3's rules therefore
hardly smooth.

The constants were chosen on half of the meshes of the module's evaluation (see
doc/mesh_denoising.md, which also gives the measurements behind them and where they fail).
*/
struct CV_EXPORTS_W_SIMPLE TrilateralMeshParams
{
    CV_WRAP TrilateralMeshParams();

    //! \f$\sigma_c = \sigma_{c\theta}\f$: standard deviation of the domain Gaussians (3-D
    //! distance), at the mean edge length when derived (see above).
    CV_PROP_RW double sigmaSpace;
    //! Neighbours farther than this from the centre take no part (\f$2\sigma_c\f$).
    CV_PROP_RW double windowRadius;
    //! \f$\sigma_{s\theta}\f$: range of the bilateral filtering of normals (Eqs. 4-5).
    CV_PROP_RW double sigmaNormal;
    //! \f$R\f$ of Eq. 12: a face joins a region when its normal differs from \f$N_{\theta V}\f$ by at most R.
    CV_PROP_RW double regionThreshold;
    //! Range of \f$s_N\f$ in the trilateral normal filter (Eqs. 15-16).
    CV_PROP_RW double sigmaNormalRange;
    //! Range of \f$s_V\f$ in the trilateral vertex filter (Eqs. 18-19), a length.
    CV_PROP_RW double sigmaDistance;
    //! Filter passes, at most; each recomputes the normals from the positions of the previous pass.
    CV_PROP_RW int iterations;
    //! The TrilateralMeshSolver used (never TRILATERAL_MESH_SOLVER_AUTO in used parameters).
    CV_PROP_RW int solver;
    //! Least-squares fit: weight of a vertex's motion along its normal, against the edge terms;
    //! values below 1e-6 act as 1e-6, so that the fit stays well posed on flat patches.
    CV_PROP_RW double fitNormalWeight;
    //! Least-squares fit: weight of a vertex's motion across its normal; at least 1e-6 likewise.
    CV_PROP_RW double fitTangentWeight;
    //! Least-squares fit: weight of the membrane term, which evens the vertices out along the
    //! surface (see TRILATERAL_MESH_SOLVER_LEAST_SQUARES); 0 with TRILATERAL_TUNING_PAPER.
    CV_PROP_RW double fitMembraneWeight;
    //! \f$\ell\f$: mean edge length of the input.
    CV_PROP_RW double meanEdgeLength;
    //! The spread of averaged normals of Eq. 11 (see above).
    CV_PROP_RW double normalSpread;
    //! The median difference of adjacent face normals the estimated noise causes,
    //! \f$1.5\,\hat\nu\f$; 0 in TRILATERAL_TUNING_PAPER mode.
    CV_PROP_RW double normalNoise;
    //! The estimated noise along the normals, \f$\hat\nu\,\ell\f$ (a length); 0 in
    //! TRILATERAL_TUNING_PAPER mode.
    CV_PROP_RW double distanceNoise;
};

/** @brief What TrilateralMeshFilter found in the last mesh it filtered. */
struct CV_EXPORTS_W_SIMPLE TrilateralMeshStatistics
{
    CV_WRAP TrilateralMeshStatistics();

    //! Rows of the vertices.
    CV_PROP_RW int vertices;
    //! Rows of the faces, the ignored ones included.
    CV_PROP_RW int faces;
    //! Distinct edges of the active faces.
    CV_PROP_RW int edges;
    //! Edges of one face.
    CV_PROP_RW int boundaryEdges;
    //! Edges of three or more faces.
    CV_PROP_RW int nonManifoldEdges;
    //! Faces that name a vertex twice (ignored).
    CV_PROP_RW int repeatedIndexFaces;
    //! Faces with the three vertices of an earlier face, in any order (ignored).
    CV_PROP_RW int duplicateFaces;
    //! Faces of zero area in the input (they have no normal; ignored).
    CV_PROP_RW int zeroAreaFaces;
    //! Vertices of no face (copied unchanged).
    CV_PROP_RW int isolatedVertices;
    //! Vertices taken for impulses and moved back onto the surface of their neighbours before
    //! the passes (TRILATERAL_TUNING_NOISE_AWARE; see TrilateralMeshParams).
    CV_PROP_RW int impulseVertices;
    //! Vertices of folded faces moved along the surface to unfold them, summed over the
    //! passes (see stages::relaxMeshFoldOvers).
    CV_PROP_RW int relaxedVertices;
    //! Vertices whose displacement by the filter the final fold-over safeguard shortened or
    //! cancelled (see stages::guardMeshFoldOvers).
    CV_PROP_RW int guardedVertices;
    //! Passes run: TrilateralMeshParams::iterations, or fewer when the positions had converged.
    CV_PROP_RW int passes;
    //! Conjugate-gradient iterations of the least-squares fits, summed over the passes.
    CV_PROP_RW int solverIterations;
};

/** @brief Receives the progress of TrilateralMeshFilter::filter (see
TrilateralMeshFilter::setProgressCallback).

report() is called from the thread that called filter(), after each step: the parameter
derivation, and the normal filter, vertex update and fold-over step of each pass. @p done is the
fraction of the work done so far, from 0 to 1, counted in passes of TrilateralMeshParams::iterations
(it reaches 1 early when the positions converge); @p stage names the step that ended. An exception
thrown by report() ends the filtering and reaches the caller of filter(). */
class CV_EXPORTS TrilateralMeshProgress
{
public:
    virtual ~TrilateralMeshProgress() {}
    /** @brief Called after each step of the filtering.
    @param done fraction of the work done so far, in [0, 1], never decreasing.
    @param stage name of the step that ended. */
    virtual void report(double done, const String& stage) = 0;
};

/** @brief Denoises a triangle mesh with the trilateral filter of @cite Choudhury2003 §4.2.

The vertex positions are smoothed towards a piecewise-smooth surface whose sharp edges are kept:
normals are smoothed only over an adaptive region of faces similar to the vertex's, grown by
breadth-first search, so that no smoothing crosses a sharp crease.

**The paper's pipeline** (TRILATERAL_MESH_SOLVER_CLOSED_FORM), per pass:
-# vertex normals \f$N_V\f$: the given ones in the first pass, else the area-weighted means
   of the incident face normals;
-# \f$N_{\theta V}\f$: bilateral filtering of the vertex normals (Eqs. 4-5 with normals for
   gradients), domain Gaussian on the 3-D distance, over the vertices joined to V by edges within
   windowRadius;
-# the region \f$f_\theta\f$ of V (Eq. 12): breadth-first search over faces sharing an edge,
   within windowRadius, while \f$|N_{\theta V} - N_F| \le R\f$;
-# the plane \f$P_V\f$ through V orthogonal to \f$N_{\theta V}\f$ (Eq. 13);
-# \f$N_{V,out}\f$: the trilateral normal filter (Eqs. 14-16), domain weight on the distance of the
   face centroid to V, range weight on \f$|N_F - N_{\theta V}|\f$, normalised;
-# the trilateral vertex filter (Eqs. 17-19): the signed distances of the region's face
   centroids to \f$P_V\f$, weighted by a domain Gaussian on the distance from V to their
   projections on \f$P_V\f$ and a range Gaussian of sigmaDistance, are averaged, and V moves by the
   mean.

**The least-squares pipeline** (TRILATERAL_MESH_SOLVER_LEAST_SQUARES, the default), per pass:
the same normal filter (Eqs. 4-5, 12, 14-16) centred at each face (its centroid and normal in
place of V's; Eqs. 4-5 leave the face's own normal out when it has neighbours, so that a face
turned by noise, an impulse or a face flipped in its plane, does not keep its normal for want of
a similar one), then the vertices fitted to the filtered face normals (see
TRILATERAL_MESH_SOLVER_LEAST_SQUARES), anchored to the input positions. The passes approach a
fixed point; they stop when one moves no vertex by more than 0.001 local edge lengths.

**Fold-overs** (both pipelines; not in the paper). Every face has a filtered normal, the normal
the vertex update aims at: the face's own in the least-squares pipeline, the normalised sum of
\f$N_{V,out}\f$ over its corners in the closed form (TrilateralMeshFilter::getFilteredFaceNormals).
- After the vertex update of each pass, the faces more than 90 degrees from their filtered
  normal are relaxed once along the surface (stages::relaxMeshFoldOvers). Neither update can
  undo such a fold: the closed form moves vertices along normals, and the fit's edge terms are
  as low for a face lying in its target plane the wrong way round as for one lying the right way.
- After the last pass, the whole displacement goes through the fold-over safeguard
  (stages::guardMeshFoldOvers) with the last filtered normals: where a face would end more than
  90 degrees both from its input orientation and from its filtered normal, or without area, the
  displacements of its vertices are halved, up to three times, then cancelled. So no face of the
  output is turned over by the filter, for any input. Faces folded in the input may stay folded
  where the filtered normals agree with them (an input fold is not always distinguishable from
  a feature).

**Interpretations** (each covered by a test; doc/mesh_denoising.md has the measurements):
- every \f$\sigma\f$ is a standard deviation; weights are Gaussians \f$e^{-d^2/2\sigma^2}\f$;
  normals are unit vectors and every filtered normal is normalised;
- breadth-first searches follow the mesh's connectivity: vertices through edges, faces through
  shared edges (at a non-manifold edge every two of its faces are adjacent); a surface that
  passes near another without sharing an edge does not take part;
- a region always holds the faces around its centre (around V; for a face, those sharing a
  vertex with it) and grows from them by Eq. 12. The paper starts the search "at vertex V";
  testing the first ring too leaves a vertex whose own faces are all outliers with an empty
  region, so that it never moves;
- Eq. 18 moves V along \f$N_{V,out}\f$ by a distance measured along \f$N_{\theta V}\f$; here V moves
  along \f$N_{\theta V}\f$, the direction the distance was measured in, which places it on the
  weighted mean plane parallel to \f$P_V\f$; \f$N_{V,out}\f$ is the output normal;
- passes re-estimate the normals from the new positions (the paper shows a single pass);
- at a sharp crease the faces around a vertex lie on both sides, so the single plane
  \f$P_V\f$ of the closed form cuts the crease: on a noisy cube its 90-degree edges come out
  near 55 degrees, and the closed form blunts them even on a clean cube. The least-squares
  pipeline, which gives every face its own plane, keeps them within a few degrees.

**Meshes.** vertices: N x 3 (one channel) or N x 1 / 1 x N (three channels), CV_32F or CV_64F;
faces: M x 3 (or M x 1 / 1 x M three-channel) CV_32S vertex indices from 0, counter-clockwise
seen from outside (the filter needs consistent orientation, not a particular one). dst has the
layout and type of vertices and the same vertex order; the faces are not changed. Bad input:
- an index outside [0, N), a non-finite coordinate or normal, a wrong layout or type: cv::Exception;
- an empty vertex set: dst (and dstNormals) are released; faces must then be empty;
- faces that name a vertex twice, repeated copies of a face (the same vertices in any order) and
  faces of zero area in the input (no normal): ignored, as if absent, and kept in the face list.
  A face whose area vanishes during the passes takes no part while it has none;
- boundaries: filtered like the rest with one-sided neighbourhoods; vertices move along normals,
  so open borders do not shrink inwards (the fold-over relaxation leaves vertices on boundary and
  non-manifold edges in place);
- non-manifold edges and vertices: allowed; see the adjacency above;
- vertices of no valid face (isolated): copied unchanged; their output normal is the given one
  (normalised) or zero.

**Limits.** Work is bounded for every argument that passes the checks (which throw a
cv::Exception naming the argument):
- sigmaSpace (finite, >= 0): the window searches cost the vertices they reach. A window as large
  as the mesh makes every search cover its connected part; a call whose windows would reach more
  than \f$2^{32}\f$ (about 4.3e9) vertices in one stage, estimated from the windows of 32 evenly
  spaced vertices before any search, is refused with a cv::Exception naming sigmaSpace, e.g. a
  sigmaSpace as large as the mesh on a mesh of more than about 65000 vertices. Below that, a
  sigmaSpace far larger than the mesh gives flat domain weights (the result of any sigmaSpace
  beyond about 1e8 times the mesh's size, in double precision), and a tiny one gives every
  neighbour a weight of 0. The derived sigmaSpace follows the local edge lengths and stays far
  below the ceiling. The functions of cv::trilateral::stages that search windows have the same
  ceiling, on their windowRadius.
- iterations: at most 100 passes (TrilateralMeshFilter::setIterations); the least-squares
  pipeline stops earlier when it has converged. Each pass costs about the same.
- beta and the overrides (finite, >= 0) do not change the cost of the searches. A range whose
  square overflows acts as an infinite one (weights of 1; for regionThreshold, no region ends),
  one whose square underflows as 0. The fit's conjugate gradients stop after a fixed number of
  iterations whatever the weights; weights of any finite size give finite positions.

@param vertices input positions.
@param faces triangles.
@param dst output positions, same layout and type as vertices.
@param sigmaSpace \f$\sigma_{c\theta}\f$ in model units, the same everywhere; 0 derives it from the
local edge lengths (see TrilateralMeshParams); must be finite and >= 0.
@param solver one of TrilateralMeshSolver.
@param normals optional vertex normals, same layout as vertices (any length; a zero row means
unknown). Used as \f$N_V\f$ in the first pass (the noise estimate and, in the closed form, the
normal filter); the least-squares pipeline filters face normals, which come from the positions.
@param dstNormals optional output: the filtered vertex normals (\f$N_{V,out}\f$ of the last
closed-form pass; for the least-squares pipeline the area-weighted means of the filtered face normals
around each vertex), unit length (zero for a vertex without a face of non-zero area), layout and
type of vertices.
*/
CV_EXPORTS_W void trilateralMeshFilter(InputArray vertices, InputArray faces, OutputArray dst,
                                       double sigmaSpace = 0, int solver = TRILATERAL_MESH_SOLVER_AUTO,
                                       InputArray normals = noArray(), OutputArray dstNormals = noArray());

/** @brief The trilateral mesh filter as an Algorithm: parameters with overrides, the statistics of
the last mesh and the sizes of its regions. See trilateralMeshFilter for the method.

Overrides: sigmaNormal, regionThreshold, sigmaNormalRange, sigmaDistance, fitNormalWeight and
fitTangentWeight, fitMembraneWeight replace the derived value in every pass when set > 0;
sigmaSpace 0 and iterations -1 derive. Setters throw cv::Exception for values out of range.
*/
class CV_EXPORTS_W TrilateralMeshFilter : public Algorithm
{
public:
    /** @brief Filters a mesh; see trilateralMeshFilter for the arguments. */
    CV_WRAP virtual void filter(InputArray vertices, InputArray faces, OutputArray dst,
                                InputArray normals = noArray(), OutputArray dstNormals = noArray()) = 0;

    /** @brief \f$\sigma_{c\theta}\f$ in model units, the same everywhere (>= 0); 0 derives it from the local edge lengths. */
    CV_WRAP virtual double getSigmaSpace() const = 0;
    /** @copybrief getSigmaSpace @see getSigmaSpace */
    CV_WRAP virtual void setSigmaSpace(double sigmaSpace) = 0;
    /** @brief \f$\beta\f$ of Eq. 11, in (0, 1]; 0.15 by default. */
    CV_WRAP virtual double getBeta() const = 0;
    /** @copybrief getBeta @see getBeta */
    CV_WRAP virtual void setBeta(double beta) = 0;
    /** @brief One of TrilateralTuning: TRILATERAL_TUNING_PAPER uses §3.3 only, TRILATERAL_TUNING_NOISE_AWARE (default) adds the noise floors of TrilateralMeshParams. */
    CV_WRAP virtual int getTuning() const = 0;
    /** @copybrief getTuning @see getTuning */
    CV_WRAP virtual void setTuning(int tuning) = 0;
    /** @brief Number of passes, at most (0 to 100); -1 derives it from the solver (default). */
    CV_WRAP virtual int getIterations() const = 0;
    /** @copybrief getIterations @see getIterations */
    CV_WRAP virtual void setIterations(int iterations) = 0;
    /** @brief One of TrilateralMeshSolver. */
    CV_WRAP virtual int getSolver() const = 0;
    /** @copybrief getSolver @see getSolver */
    CV_WRAP virtual void setSolver(int solver) = 0;

    /** @brief Override of \f$\sigma_{s\theta}\f$ (Eqs. 4-5); 0 derives it (default). */
    CV_WRAP virtual double getSigmaNormal() const = 0;
    /** @copybrief getSigmaNormal @see getSigmaNormal */
    CV_WRAP virtual void setSigmaNormal(double sigmaNormal) = 0;
    /** @brief Override of \f$R\f$ (Eq. 12); 0 derives it (default). */
    CV_WRAP virtual double getRegionThreshold() const = 0;
    /** @copybrief getRegionThreshold @see getRegionThreshold */
    CV_WRAP virtual void setRegionThreshold(double regionThreshold) = 0;
    /** @brief Override of the range of \f$s_N\f$ (Eqs. 15-16); 0 derives it (default). */
    CV_WRAP virtual double getSigmaNormalRange() const = 0;
    /** @copybrief getSigmaNormalRange @see getSigmaNormalRange */
    CV_WRAP virtual void setSigmaNormalRange(double sigmaNormalRange) = 0;
    /** @brief Override of the range of \f$s_V\f$ (Eqs. 18-19), a length; 0 derives it (default). */
    CV_WRAP virtual double getSigmaDistance() const = 0;
    /** @copybrief getSigmaDistance @see getSigmaDistance */
    CV_WRAP virtual void setSigmaDistance(double sigmaDistance) = 0;
    /** @brief Override of TrilateralMeshParams::fitNormalWeight (least-squares fit); 0 derives it (default). */
    CV_WRAP virtual double getFitNormalWeight() const = 0;
    /** @copybrief getFitNormalWeight @see getFitNormalWeight */
    CV_WRAP virtual void setFitNormalWeight(double weight) = 0;
    /** @brief Override of TrilateralMeshParams::fitTangentWeight (least-squares fit); 0 derives it (default). */
    CV_WRAP virtual double getFitTangentWeight() const = 0;
    /** @copybrief getFitTangentWeight @see getFitTangentWeight */
    CV_WRAP virtual void setFitTangentWeight(double weight) = 0;
    /** @brief Override of TrilateralMeshParams::fitMembraneWeight; 0 derives it (default). */
    CV_WRAP virtual double getFitMembraneWeight() const = 0;
    /** @copybrief getFitMembraneWeight @see getFitMembraneWeight */
    CV_WRAP virtual void setFitMembraneWeight(double weight) = 0;

    /** @brief Parameters of the first pass of the last call; all zero before the first call. */
    CV_WRAP virtual TrilateralMeshParams getUsedParams() const = 0;
    /** @brief Counts of the last mesh's elements and defects. */
    CV_WRAP virtual TrilateralMeshStatistics getStatistics() const = 0;
    /** @brief Number of faces in the adaptive region of each centre in the last pass of the
    last call, CV_32SC1: N x 1 (one per vertex) for the closed form, M x 1 (one per face) for the
    least-squares pipeline. Empty before the first call or when no pass ran. */
    CV_WRAP virtual void getRegionSize(OutputArray regionSize) const = 0;
    /** @brief The filtered face normals of the last pass of the last call, the normals the
    vertex update aimed at: M x 3, the depth of the vertices, unit rows (zero rows for faces
    without one). For the closed form, the normalised sum of \f$N_{V,out}\f$ over the face's
    vertices. Empty before the first call or when no pass ran. */
    CV_WRAP virtual void getFilteredFaceNormals(OutputArray faceNormals) const = 0;

    /** @brief An object told the progress of every later call of filter(); empty (the default) for
    none. Not part of the stored parameters (read/write) nor available from Python. */
    virtual void setProgressCallback(const Ptr<TrilateralMeshProgress>& progress) = 0;
    /** @copybrief setProgressCallback @see setProgressCallback */
    virtual Ptr<TrilateralMeshProgress> getProgressCallback() const = 0;

    /** @brief A filter with the default parameters of createTrilateralMeshFilter; what
    `cv::Algorithm::load<cv::trilateral::TrilateralMeshFilter>(filename)` creates before reading. */
    static Ptr<TrilateralMeshFilter> create();
};

/** @brief Creates a TrilateralMeshFilter.

@param sigmaSpace \f$\sigma_{c\theta}\f$ in model units; 0 derives it.
@param solver one of TrilateralMeshSolver.
@param iterations number of passes (at most; 0 to 100); -1 derives it.
*/
CV_EXPORTS_W Ptr<TrilateralMeshFilter> createTrilateralMeshFilter(double sigmaSpace = 0,
                                                                  int solver = TRILATERAL_MESH_SOLVER_AUTO,
                                                                  int iterations = -1);

namespace stages {

/** @brief Area-weighted vertex normals (§4.2, "if normals are unknown"): per vertex, the mean of
the unit normals of its valid faces weighted by their areas, normalised; a zero row for a vertex
of no valid face. Output: layout and type of vertices. */
CV_EXPORTS void meshVertexNormals(InputArray vertices, InputArray faces, OutputArray normals);

/** @brief Eqs. 4-5 on vertex normals: \f$N_{\theta V}\f$ (see trilateralMeshFilter), normalised.

@param vertices, faces the mesh.
@param normals unit vertex normals (zero rows take no part and stay zero).
@param smoothed output, layout and type of vertices.
@param sigmaSpace domain sigma (> 0).
@param sigmaNormal range sigma on the difference of normals (>= 0).
@param windowRadius vertices farther than this take no part (>= 0).
*/
CV_EXPORTS void smoothMeshNormals(InputArray vertices, InputArray faces, InputArray normals, OutputArray smoothed,
                                  double sigmaSpace, double sigmaNormal, double windowRadius);

/** @brief One closed-form step, Eqs. 12-19: the regions, \f$N_{V,out}\f$ and the new positions,
from \f$N_{\theta V}\f$ (as smoothMeshNormals gives it) and the sigmaSpace, windowRadius,
regionThreshold, sigmaNormalRange and sigmaDistance of @p params.

@param vertices, faces the mesh.
@param smoothedNormals \f$N_{\theta V}\f$, unit rows, layout of vertices.
@param dst the new positions, layout and type of vertices.
@param dstNormals optional output: \f$N_{V,out}\f$, layout and type of vertices.
@param params the parameters (see above).
@param regionSize optional N x 1 CV_32S output: faces in each vertex's region.
*/
CV_EXPORTS void trilateralMeshVertices(InputArray vertices, InputArray faces, InputArray smoothedNormals,
                                       OutputArray dst, OutputArray dstNormals, const TrilateralMeshParams& params,
                                       OutputArray regionSize = noArray());

/** @brief The normal filter centred at each face (Eqs. 4-5, 12, 14-16) with the sigmaSpace,
windowRadius, sigmaNormal, regionThreshold and sigmaNormalRange of @p params.

@param vertices, faces the mesh.
@param faceNormals output M x 3, the depth of vertices; zero rows for faces without a normal.
@param params the parameters (see above).
@param regionSize optional M x 1 CV_32S output: faces in each face's region.
*/
CV_EXPORTS void trilateralMeshFaceNormals(InputArray vertices, InputArray faces, OutputArray faceNormals,
                                          const TrilateralMeshParams& params, OutputArray regionSize = noArray());

/** @brief The least-squares fit of TRILATERAL_MESH_SOLVER_LEAST_SQUARES: positions starting at
@p vertices whose edges are orthogonal to @p faceNormals (M x 3, zero rows ignored), anchored to
@p anchor (layout of vertices) with the fitNormalWeight and fitTangentWeight of @p params (each at
least 1e-6: 0 is taken, and acts as 1e-6), lengths
in units of params.meanEdgeLength (when 0: of the mean length of the edges at each vertex of
@p anchor), with the fitMembraneWeight of @p params, solved as in the filter (see
TRILATERAL_MESH_SOLVER_LEAST_SQUARES). */
CV_EXPORTS void fitMeshToFaceNormals(InputArray vertices, InputArray faces, InputArray faceNormals,
                                     InputArray anchor, OutputArray dst, const TrilateralMeshParams& params);

/** @brief The fold-over safeguard of trilateralMeshFilter: shortens the moves from @p vertices to
@p moved that would turn faces over.

A face is acceptable after the move when it has an area and is within 90 degrees of its target
normal or of its own normal before the move. While a face is not, the moves of its vertices are
halved, up to three times, and then cancelled. A face whose vertices are all back where they
were is acceptable, so this ends with every face that has an area in @p vertices acceptable.
The filter applies it to its whole displacement (from its input to its output, the targets being
the filtered face normals of the last pass), so that no face of its output is turned over
both from the input and from its filtered normal, and to each relaxMeshFoldOvers step.

@param vertices positions before the move.
@param faces the mesh.
@param targetNormals M x 3 (or M x 1 three-channel), one target per face (normalised here); a
zero row: the face is acceptable only within 90 degrees of its normal before the move.
@param moved positions after the move, as many rows as @p vertices, finite.
@param dst the guarded positions, layout and type of @p vertices: each row is the row of
@p moved, of @p vertices, or on the segment between them at 1/2, 1/4 or 1/8 of the move.
@return the number of vertices whose move was shortened or cancelled.
*/
CV_EXPORTS int guardMeshFoldOvers(InputArray vertices, InputArray faces, InputArray targetNormals,
                                  InputArray moved, OutputArray dst);

/** @brief One relaxation step along the surface for the faces turned over, the unfolding step of
trilateralMeshFilter's passes.

A face is turned over when it is more than 90 degrees from its (non-zero) target normal, or has
no area. Each vertex of such a face moves to the mean of its neighbours (the vertices it shares
an edge with), projected on the plane orthogonal to the mean target of its faces: it moves along
the surface the targets describe, not across it. Vertices on a boundary or non-manifold edge
stay (the mean of their neighbours lies inwards, or between sheets). The step goes through
guardMeshFoldOvers, so that no face ends it turned away from both its target and its
orientation before the step. Neither vertex update can undo such a fold by itself: the closed
form moves vertices along normals, and the fit's edge terms are as small for a face lying in
its target plane the wrong way round as for one lying the right way.

@param vertices positions.
@param faces the mesh.
@param targetNormals M x 3 (or M x 1 three-channel), one target per face (normalised here); zero
rows: faces that are not tested.
@param dst the new positions, layout and type of @p vertices (the input where no face is turned over).
@return the number of vertices moved (before guardMeshFoldOvers shortened any move).
*/
CV_EXPORTS int relaxMeshFoldOvers(InputArray vertices, InputArray faces, InputArray targetNormals, OutputArray dst);

/** @brief The parameters trilateralMeshFilter derives for the first pass (see
TrilateralMeshParams); overrides as in TrilateralMeshFilter (fields > 0 replace derived values). */
CV_EXPORTS TrilateralMeshParams deriveMeshParams(InputArray vertices, InputArray faces, double sigmaSpace = 0,
                                                 double beta = 0.15, int tuning = TRILATERAL_TUNING_NOISE_AWARE,
                                                 int solver = TRILATERAL_MESH_SOLVER_AUTO,
                                                 const TrilateralMeshParams& overrides = TrilateralMeshParams());

/** @brief The noise of a mesh's vertex positions along its normals, in units of the local edge
length, as the default parameters are derived from it (TrilateralMeshParams::distanceNoise is
this times the mean edge length).

A robust estimate that the surface's own curvature does not enter: per vertex v with neighbours
u (the vertices it shares an edge with), the offset of v from their mean along the area-weighted
normal, \f$d_v\f$, is compared with the mean of their offsets, \f$r_v = d_v - \bar d_u\f$. A smooth
surface gives offsets that vary slowly, so \f$r\f$ cancels them; independent noise of deviation
\f$s\f$ along the normals gives \f$r_v\f$ the deviation \f$s \lVert ((I - A)^2)_v \rVert\f$ (A the
averaging over neighbours), which is computed per vertex. The estimate is 1.4826 times the median
of \f$|r_v| / (\lVert ((I - A)^2)_v \rVert\, \ell_v)\f$ over the vertices of no boundary or
non-manifold edge whose neighbours are such vertices too (\f$\ell_v\f$: the mean length of the
edges at v); 0 when there is none. That is the fine-scale estimate \f$\hat\nu_f\f$. The same on the
positions averaged four times over the neighbours (the residual \f$(I - A)^2 A^4 X\f$, its norm
per vertex computed exactly, on at most 8192 evenly spaced vertices) is the coarse-scale
estimate \f$\hat\nu_c\f$: independent noise reads the same at both scales, the surface's shape
more at the coarse one. The result is \f$\sqrt{\max(0, \hat\nu_f^2 - 0.11 (\hat\nu_c^2 -
\hat\nu_f^2))}\f$, so that a coarse mesh whose features lie at the scale of its edges is not taken
for noisy (0.11: the largest ratio \f$\hat\nu_f^2 / (\hat\nu_c^2 - \hat\nu_f^2)\f$ over the clean
meshes the constants were chosen on, rounded up). The closed-form pipeline uses
\f$\hat\nu_f\f$ alone. */
CV_EXPORTS double estimateMeshNoise(InputArray vertices, InputArray faces);

/** @brief The impulse removal that trilateralMeshFilter applies to its input
(TRILATERAL_TUNING_NOISE_AWARE): vertices displaced alone along their normal, far beyond the
mesh's noise, moved back onto the surface of their neighbours.

With r_v the residual of estimateMeshNoise (the offset of v from the mean of its neighbours,
less the mean of theirs) and \f$\hat\nu\f$ its fine-scale noise estimate (at least 0.01 edge lengths), a
vertex is taken for an impulse when its residual along its normal exceeds 4 \f$\hat\nu\f$ (in
units of its deviation under noise), is the largest among its neighbours', and the residuals of
the vertex and its neighbours follow, to 70 % of their energy, the pattern an impulse h at v
alone causes, \f$h\,((I - A)^2)_{wv} N_v\f$: the neighbours' residuals then have the opposite
sign of v's, where a vertex on a crease or a ridge has neighbours along it whose residuals have
its own. It must also lie on one side of the tangent plane of every neighbour u (the plane of
u's faces that do not hold v), farther than 2 \f$\hat\nu\f$ local edge lengths: an impulse lies
off them all, where the tip of a cone or a vertex of a crease lies in the planes of its neighbours
along the feature lines. Where the estimate across scales (estimateMeshNoise) reads less than
the fine one, \f$\hat\nu\f$ here is the fine estimate times the square root of their ratio: the
outliers of a fine residual made mostly of the surface's shape are mostly features. The vertex
moves by \f$-h N_v\f$ with h fitted to that pattern. Three rounds, each on
the positions the last left (two impulses side by side are found one after the other). A
robust estimate of the positions in the sense of an M-estimator with a hard threshold: the
vertices that fit no smooth surface through their neighbours are replaced by its prediction,
the others keep theirs.

@param vertices, faces the mesh.
@param dst the positions after the removal, layout and type of vertices.
@return the number of vertices moved. */
CV_EXPORTS int removeMeshImpulses(InputArray vertices, InputArray faces, OutputArray dst);

} // namespace stages

//! @}

}} // namespace cv::trilateral

#endif
