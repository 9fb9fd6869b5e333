// SurfaceTracking core: a triangle mesh carried through a time series of fields.
//
// One step from frame f0 (time t0) to frame f1 (t1 = t0 + dt), per vertex:
//  - the field between frames is the linear interpolation f(x, t0 + a dt) = (1-a) f0 + a f1, so
//    its time derivatives are the frame differences (f1 - f0)/dt (second-order accurate at the
//    midpoint a = 1/2, docs/METHOD.md "Time derivatives from two frames");
//  - explicit midpoint rule: v0 = v(x0, a=0), xh = x0 + dt/2 v0, vh = v(xh, a=1/2),
//    x1 = x0 + dt vh;
//  - Newton projection of x1 onto f1 = iso (paper Eq. 12);
// then fairing of the whole mesh on f1 (paper Sec. 3.4, Fairing.h).
// Every move stays in the grid's box, and a vertex on a face of it (the mesh's boundary where
// the surface meets the grid's boundary) moves within the face (Projection.h). Where Newton finds
// no surface (a flat region of the field), it is searched for along the vertex's mesh normal,
// then from its neighbours (SurfaceRecovery.h). A vertex of the input mesh outside the grid stays
// there (status OutsideGrid, for good); one with a zero or non-finite gradient, a step longer
// than 4 grid cells out of the grid, or no surface found stops for the step (status Degenerate).
#ifndef SurfaceTracking_MeshTracker_h
#define SurfaceTracking_MeshTracker_h

#include "BandFlow.h"
#include "Fairing.h"
#include "Projection.h"
#include "Remesh.h"
#include "RigidCompletion.h"
#include "Topology.h"
#include "TrackerOptions.h"
#include "Velocity.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace surftrack
{
enum class VertexStatus : std::uint8_t
{
  Tracked = 0,     ///< moved with a velocity of full rank
  OutsideGrid = 1, ///< outside the grid from the start (stopped for good)
  Degenerate = 2,  ///< zero, round-off or non-finite gradient or value, a step over 4 cells out
                   ///< of the grid, or no surface found (stopped for this step)
  Undetermined = 3 ///< moved, but part of the tangential velocity was not determined
};

/// Wall-clock time of the phases of one Step(), ms (for benchmarks; Step fills it when given one).
struct StepTimings
{
  double derivatives = 0.0; ///< the field's jets at the vertices, at both midpoint stages
  double solve = 0.0;       ///< the rows and their solve (rigid completion: with the fit)
  double projection = 0.0;  ///< moving the vertices: the half step, the step and their
                            ///< projections (stopped vertices onto f0, the step onto f1)
  double fairing = 0.0;     ///< FairMesh and the fairing displacements
  double remeshing = 0.0;   ///< topology change and remeshing (when enabled)
  double Sum() const
  {
    return this->derivatives + this->solve + this->projection + this->fairing + this->remeshing;
  }
};

/// The caller's attributes of the mesh given to Start(), carried through every change of the mesh
/// (Remesh.h: Linear channels interpolated, Nearest ones copied).
struct MeshAttributes
{
  std::vector<Channel> point;    ///< each #V tuples
  std::vector<Channel> cell;     ///< each #F tuples
  std::vector<std::int64_t> ids; ///< #V persistent ids, or empty: 0 .. #V-1
  /// A 3-component point channel (its index, or -1) that Start() sets to the points of the
  /// remeshed start (e.g. the positions a Displacement is measured from: the vertices of the
  /// remeshed start are the material points there, where the input's positions interpolated on
  /// them lie off the surface by the chords' sagitta).
  int startPositions = -1;
};

/// What remeshing and topology change did in one Start() or Step().
struct MeshChanges
{
  long splits = 0;
  long collapses = 0;
  long flips = 0;
  long topologyEvents = 0;     ///< regions where the mesh was replaced by the field's contour
  long globalReplacements = 0; ///< the whole mesh replaced: the fallback (Topology.h)
  /// What the topology check found (TopologyResult): triangles off the surface, uncovered cells.
  std::array<long, 2> detections{ { 0, 0 } };
  /// Long edges left unsplit because the mesh reached its cap (RemeshOptions::maxVertices).
  long cappedSplits = 0;
  /// Topology changes remeshed again with fewer iterations (RemeshAfterChange).
  long remeshRetries = 0;
};

/// The limits of a step's projections onto the surface of f: `iterations`, steps of at most 4
/// cells, converged below the smaller of 1e-9 length units and 1e-9 cells.
ProjectionLimits StepLimits(const GridField& f, int iterations);

/// The surface f = iso of `field` for Remesh (Remesh.h): Newton projection within `limits`
/// (refused where it reaches no surface), and the gradient's direction as the normal.
SurfaceCallbacks LevelSetSurface(const GridField& field, double iso, ProjectionLimits limits);

/// The median radius of curvature (inverse root mean square of the principal curvatures,
/// sqrt(2 H^2 - K)) of field at the tracked points X (status Tracked) owned here, over all
/// processes of the distribution; without any, the grid's width.
double MedianCurvatureRadius(const GridField& field, CurvatureFormula formula,
  const std::vector<Vec3>& X, const std::vector<VertexStatus>& status,
  const Distribution& distribution = Distribution());

/// The start's projection of the owned points X onto field = options.iso: Newton (allowing as
/// many capped steps as the grid is wide, plus the options' iterations), then the search along
/// the vertex's mesh normal `normals[i]` (SurfaceRecovery.h). Sets each point's status: Tracked,
/// OutsideGrid, or Degenerate (non-finite, or no surface found: the point stays as given).
/// Returns the flags of RecoverFromNeighbours: 0 on the surface, 1 to be found, 2 stays (also
/// every vertex not owned).
std::vector<char> ProjectInitialPoints(const GridField& field, const TrackerOptions& options,
  const std::vector<Vec3>& normals, std::vector<Vec3>& X, std::vector<VertexStatus>& status,
  const ParallelFor& parallelFor = SerialFor, const Distribution& distribution = Distribution());

/// The start's second search, from the neighbours (RecoverFromNeighbours with the start's
/// limits): the vertices found become Tracked.
void RecoverInitialPoints(const GridField& field, const TrackerOptions& options,
  const MeshRings& rings, const std::vector<std::array<int, 3>>& triangles, std::vector<Vec3>& X,
  std::vector<char>& lost, std::vector<VertexStatus>& status,
  const ParallelFor& parallelFor = SerialFor);

/// A tracker's per-vertex state and connectivity (#V each), moved out and in by a distributed
/// run when vertices move between processes (Partition.h).
struct TrackerState
{
  std::vector<Vec3> X, V;
  std::vector<double> Res, Det, FairDisp;
  std::vector<VertexStatus> Stat;
  MeshRings Ring;
  Neighbourhoods Near;
  std::vector<AffineMotion> Motions; ///< band flow's warm start (empty: none yet)
  /// Distributed remeshing only (PartitionTracker; MeshTracker neither reads nor exports it):
  /// CarriedWidth doubles per vertex, the carried arrays.
  std::vector<double> Carried;
  int CarriedWidth = 0;
};

class MeshTracker
{
public:
  /// Start tracking a mesh of #V points and #F triangles (indices in [0, #V)) on the first frame:
  /// move every vertex onto f = options.iso (Newton), flag failures, take the median radius of
  /// curvature of the projected mesh (inverse root mean square of the principal curvatures) as
  /// the length that scales the velocity rows, and derive the connectivity from the projected
  /// mesh: the one-ring fairing springs with their rest lengths and, for rigid completion, the
  /// material neighbourhoods of radius options.rigid.neighbourhoodRadius * LengthScale(), found
  /// with `search`. Resets all state; the options hold for every later Step().
  /// With options.remeshing.enabled the projected mesh is then remeshed (Remesh.h), carrying
  /// `attributes` (as later remeshing and topology changes do); topology changes need `contour`.
  void Start(const GridField& field, std::vector<Vec3> points,
    std::vector<std::array<int, 3>> triangles, const TrackerOptions& options,
    const ParallelFor& parallelFor = SerialFor, const NeighbourSearch& search = ExhaustiveSearch,
    MeshAttributes attributes = MeshAttributes(), const RegionContour& contour = RegionContour());

  /// Advance from f0 (time t0) to f1 (t0 + dt), dt > 0, the two grids of equal geometry. With
  /// `timings`, the phases are timed into it (their sum is the whole step but its set-up). With
  /// remeshing enabled, the mesh is then changed where the field's topology differs from it
  /// (topologyChange) and remeshed where an edge left [4/5, 4/3] L: the points, triangles and
  /// attributes change, and so do the rest lengths and neighbourhoods derived from them.
  void Step(const GridField& f0, const GridField& f1, double dt,
    const ParallelFor& parallelFor = SerialFor, StepTimings* timings = nullptr);

  /// At each point, on `field` (the frame of the last Start() or Step()): the speed along the
  /// outward normal -grad f / |grad f| (L/T; outward for fields larger inside, as metaballs) and
  /// the first-order distance (f - iso) / |grad f| to the surface (L). The speed is 0 where the
  /// gradient is zero or a value is not finite, or the point is outside the grid; the distance
  /// is NaN where it cannot be computed: there, where the gradient gives no direction
  /// (NoDirection, Projection.h), and where it would exceed the grid's diagonal (a vanishing
  /// gradient, as in the flat region of a field of compact support). #V each.
  void SurfaceMeasures(const GridField& field, std::vector<double>& normalSpeed,
    std::vector<double>& surfaceDistance, const ParallelFor& parallelFor = SerialFor) const;

  ///@{ Per-vertex state (#V each).
  const std::vector<Vec3>& Points() const { return this->X; }
  const std::vector<Vec3>& Velocity() const { return this->V; }
  const std::vector<double>& Residual() const { return this->Res; }
  const std::vector<double>& Determinacy() const { return this->Det; }
  const std::vector<double>& FairingDisplacement() const { return this->FairDisp; }
  const std::vector<VertexStatus>& Status() const { return this->Stat; }
  ///@}
  /// The mesh's triangles (#F), and the attributes given to Start() on the current mesh.
  const std::vector<std::array<int, 3>>& Triangles() const { return this->Tris; }
  const MeshAttributes& Attributes() const { return this->Attr; }
  /// What remeshing and topology change did in the last Start() or Step().
  const MeshChanges& Changes() const { return this->Change; }
  /// True when the points or triangles are no longer those given to Start() (moved along):
  /// remeshed at the start, or changed by a later remeshing or topology change.
  bool MeshHasChanged() const { return this->MeshChanged; }
  /// The options given to Start().
  const TrackerOptions& Options() const { return this->Opt; }

  ///@{
  /// Distributed runs (Partition.h): the state moves out (the tracker is then empty) and in,
  /// with the options and length scale of the run and this process's part of the distribution;
  /// Step() then computes the owned vertices and syncs the ghosts between its phases.
  void ExportState(TrackerState& state);
  /// `triangles`: the local triangles (indices of the state's vertices) around the owned
  /// vertices, for the mesh normals of the searches (SurfaceRecovery.h).
  void ImportState(TrackerState state, std::vector<std::array<int, 3>> triangles,
    const TrackerOptions& options, double length, Distribution distribution);
  const MeshRings& Rings() const { return this->Ring; }
  const Neighbourhoods& FitNeighbourhoods() const { return this->Near; }
  const Distribution& GetDistribution() const { return this->Dist; }
  ///@}
  /// The row-scaling length (see Velocity.h), measured by Start().
  double LengthScale() const { return this->Length; }
  /// The target edge length on `field`'s grid.
  double TargetLength(const GridField& field) const;
  /// Whether an edge of the mesh (not at a vertex stopped outside the grid) lies outside
  /// [4/5, 4/3] of the target length: remeshing's trigger after a step.
  bool OutOfBand(const GridField& field) const;

private:
  /// Everything that follows from the points and triangles: the rings (rest lengths: the current
  /// edge lengths, or once the mesh changed the distances of the rest positions where they are
  /// within a factor 2 of them) and, for rigid completion, the neighbourhoods. A change of the
  /// mesh's connectivity calls it again.
  void DeriveConnectivity();

  /// Fairing after a step, on f1; `before`: the points before the step (band flow bounds the
  /// fairing by the steps, BandFlowOptions::fairingShare).
  void Fair(const GridField& f1, const std::vector<Vec3>& before, const ParallelFor& parallelFor);
  /// Remesh on `field` (RemeshOptions from the tracker's), carrying the tracker's per-vertex state
  /// and the attributes; true when an operation changed the connectivity (the caller re-derives
  /// what follows from it).
  bool Remesh(const GridField& field, int iterations, Relaxation relaxation,
    std::vector<char> active, const ParallelFor& parallelFor);
  /// Remesh after a topology change (`iterations`, Relaxation::Touched from `active`). Where a
  /// neck thinner than a cell was just made (two balls fused at the first frame their contour
  /// joins), the remesher's relaxation can twist its few triangles across each other: when the
  /// result has more self-intersecting pairs than the mesh the change made, that mesh is remeshed
  /// again with eventRetryIterations, then with `iterations` and no relaxation, else kept as the
  /// change made it (counted in MeshChanges::remeshRetries). True: the topology changed.
  bool RemeshAfterChange(const GridField& field, int iterations, std::vector<char> active,
    const ParallelFor& parallelFor);
  /// Replace the mesh where it disagrees with `field` (Topology.h); true when it did. The new
  /// vertices and the seams come back in `active`.
  bool ChangeTopology(
    const GridField& field, const ParallelFor& parallelFor, std::vector<char>& active);
  /// The mesh, the attributes and the per-vertex state as one SurfaceMesh (the tracker's state
  /// as its last six point channels, the rest positions last), moved out of the tracker, and
  /// back.
  SurfaceMesh Pack();
  void Unpack(SurfaceMesh&& mesh);
  /// RemeshOptions::maxVertices: 8 times the vertices of the start's mesh, or of a mesh of edge
  /// length L over its area if more (so the surface may grow 8-fold before splits stop).
  std::size_t VertexCap(const GridField& field) const;

  /// The field's samples at positions P (#V), interpolated at a in [0, 1] between the frames;
  /// flags the vertices outside the grid or degenerate, which are not sampled (sampled[i] = 0).
  void Jets(const GridField& f0, const GridField& f1, double dt, double a,
    const std::vector<Vec3>& P, const ParallelFor& parallelFor, std::vector<FieldSample>& samples,
    std::vector<char>& sampled);
  /// The velocities at the sampled vertices (the others get an invalid result).
  void Velocities(const std::vector<Vec3>& P, const std::vector<FieldSample>& samples,
    const std::vector<char>& sampled, const ParallelFor& parallelFor,
    std::vector<VelocityResult>& results) const;

  TrackerOptions Opt;
  Distribution Dist; // the whole mesh here, unless a distributed run imported its part
  NeighbourSearch Search = ExhaustiveSearch;
  RegionContour Contour;
  double Length = 1.0;
  double Cell = 1.0; // the grid's mean spacing at the start
  // The mesh and what follows from it.
  std::vector<Vec3> X;
  std::vector<std::array<int, 3>> Tris;
  MeshRings Ring;
  Neighbourhoods Near;
  // The state of each vertex after the last step.
  std::vector<Vec3> V;
  std::vector<double> Res, Det, FairDisp;
  std::vector<VertexStatus> Stat;
  // The caller's attributes and the persistent ids, carried through remeshing.
  MeshAttributes Attr;
  std::int64_t NextId = 0;
  MeshChanges Change;
  bool MeshChanged = false;
  // Once the mesh changed: each vertex's position in the start's mesh (interpolated for new
  // vertices), whose distances are fairing's rest lengths, so that they keep the start's shape
  // through remeshing as they do without it. Empty until then.
  std::vector<Vec3> Rest;
  std::size_t MaxVertices = 0; // VertexCap at the start
  double StartEdge = 0.0;      // the start mesh's median edge length (topology change's coverage)
  std::vector<AffineMotion> Motions; // BandFlow: the fits of the last step
};
}

#endif
