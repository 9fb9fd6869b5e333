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

#include "Fairing.h"
#include "RigidCompletion.h"
#include "TrackerOptions.h"
#include "Velocity.h"

#include <array>
#include <cstdint>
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
  double Sum() const { return this->derivatives + this->solve + this->projection + this->fairing; }
};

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
  void Start(const GridField& field, std::vector<Vec3> points,
    std::vector<std::array<int, 3>> triangles, const TrackerOptions& options,
    const ParallelFor& parallelFor = SerialFor, const NeighbourSearch& search = ExhaustiveSearch);

  /// Advance from f0 (time t0) to f1 (t0 + dt), dt > 0, the two grids of equal geometry. With
  /// `timings`, the phases are timed into it (their sum is the whole step but its set-up).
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

private:
  /// Everything that follows from the points and triangles: the rings (rest lengths: the current
  /// edge lengths) and, for rigid completion, the neighbourhoods. A change of the mesh's
  /// connectivity calls it again.
  void DeriveConnectivity();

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
  double Length = 1.0;
  // The mesh and what follows from it.
  std::vector<Vec3> X;
  std::vector<std::array<int, 3>> Tris;
  MeshRings Ring;
  Neighbourhoods Near;
  // The state of each vertex after the last step.
  std::vector<Vec3> V;
  std::vector<double> Res, Det, FairDisp;
  std::vector<VertexStatus> Stat;
};
}

#endif
