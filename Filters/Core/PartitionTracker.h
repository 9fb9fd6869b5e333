// SurfaceTracking core: MeshTracker on one process's part of a mesh distributed over processes
// (Partition.h; the design: docs/PARALLEL.md). Every process calls each method at the same point
// (they exchange messages and sums), with the same options and frames' geometry; the union of
// the owned vertices is then the serial run's mesh, with the serial run's numbers.
#ifndef SurfaceTracking_PartitionTracker_h
#define SurfaceTracking_PartitionTracker_h

#include "Partition.h"

#include <memory>

namespace surftrack
{
class PartitionTracker
{
public:
  PartitionTracker(Communicator& comm, Decomposition decomposition);

  /// The points this process knows (any that lie in its box, and more: a contour of its piece
  /// with ghost layers, or a whole surface), by global id with their positions, and the
  /// triangles around them.
  struct Mesh
  {
    std::vector<GlobalId> ids;
    std::vector<Vec3> points;
    std::vector<GlobalTriangle> triangles;
    /// With options.remeshing.enabled: the point arrays to carry (each a tuple per point, in
    /// the order of `points`; values interpolated on splits, Linear, or copied, Nearest), which
    /// the output gives back (Output::carried). Cell arrays are carried as each triangle's input
    /// cell (GlobalTriangle::cell), from which a new triangle takes its parent's.
    std::vector<Channel> channels;
  };

  /// Starts on the first frame (a window of the grid holding this process's box and
  /// ghostCells more cells on each side): keeps the points in this box, projects them, moves
  /// those the projection took out of it, measures the length scale over all processes, builds
  /// the rings and (rigid completion, band flow) the fit neighbourhoods exactly as the serial
  /// run does.
  /// With options.remeshing.enabled the start is then remeshed (RemeshMesh below).
  /// False on every process when no process has a point.
  /// Topology change (options.remeshing.topologyChange) is not distributed: the caller gathers.
  bool Start(const GridField& field, Mesh mesh, const TrackerOptions& options, int ghostCells,
    const ParallelFor& parallelFor = SerialFor, const NeighbourSearch& search = ExhaustiveSearch);

  /// One step (MeshTracker::Step on the owned vertices), then the vertices that left this box
  /// move to their new owners. With options.remeshing.enabled, when an edge on any process left
  /// [4/5, 4/3] of the target length, the mesh is then remeshed (RemeshMesh below).
  void Step(const GridField& f0, const GridField& f1, double dt,
    const ParallelFor& parallelFor = SerialFor, StepTimings* timings = nullptr);

  /// What this process outputs: its owned vertices and the triangles whose lowest-id vertex it
  /// owns, plus the ghost vertices those use (owned = 0), every array filled.
  struct Output
  {
    std::vector<GlobalId> ids;
    std::vector<char> owned;
    std::vector<Vec3> points, input, velocity;
    std::vector<double> residual, determinacy, fairing, normalSpeed, surfaceDistance;
    std::vector<VertexStatus> status;
    std::vector<std::array<int, 3>> triangles; ///< indices into the arrays above
    std::vector<GlobalId> cells;               ///< each triangle's input cell (-1: contoured)
    /// With remeshing: each vertex's carried point arrays (Mesh::channels, their components in
    /// order; `width` per vertex).
    std::vector<double> carried;
    int width = 0;
  };
  /// On `field`, the frame of the last Start() or Step().
  Output MakeOutput(const GridField& field, const ParallelFor& parallelFor = SerialFor);

  /// The row-scaling length, the same on every process.
  double LengthScale() const { return this->Length; }
  /// Vertices (summed over the processes, since the start) that could not move to the process
  /// owning their position or whose ghosts no neighbour owned: more than the ghost reach in one
  /// step. The same on every process.
  long long Stranded() const { return this->Stuck; }
  /// The vertices this process owns.
  long long OwnedCount() const;
  const MeshTracker& Tracker() const { return this->T; }
  /// Where this process's time went since the start (Start included).
  const PartitionTimes& Times() const { return this->Spent; }
  PartitionedMesh& Part() { return *this->P; }
  /// What remeshing did in the last Start() or Step(), summed over the processes.
  const MeshChanges& Changes() const { return this->Change; }
  /// True once remeshing changed the mesh (the output's points are no longer the input's).
  bool MeshHasChanged() const { return this->Changed; }
  /// Remeshings (summed over the processes) in which the remesher refused a process's part
  /// (Remesh.h's RemeshCounts::error: it stayed as it was).
  long long RemeshRefused() const { return this->Refused; }
  /// Remeshing's projections (this process's, since the start) refused because the field's
  /// window could not serve them (not counted as the steps' window misses).
  long long RemeshWindowRefusals() const { return this->WindowRefusals; }

  /// Remeshes this process's part (Remesh.h, with the tracker's options) where nothing another
  /// process holds can change: the ghosts and the owned vertices next to one are locked (never
  /// moved, collapsed away or on a split or flipped edge; docs/PARALLEL.md), and a vertex
  /// stopped outside the grid as in a serial run. Then the strips along the boundaries, round by
  /// round (a colouring of the processes whose boxes touch): each process not a centre of the
  /// round hands its vertices within 4 L of a centre's box to it, every process remeshes again,
  /// and the migration by position gives them back. New vertices take ids of this
  /// process's own residue (above every id given so far, in steps of the process count); the
  /// connectivity is then derived again as at the start, the rest lengths from the carried rest
  /// positions as a serial run's after a change. `start`: the start's remeshing (the remeshed
  /// points become the rest and input positions). Collective.
  void RemeshMesh(const GridField& field, int iterations, Relaxation relaxation, bool start,
    const ParallelFor& parallelFor);

private:
  // One pass of RemeshMesh, after moving the owned vertices that have a destination there
  // (destinations: per local vertex, as Migrate's; null: no move, on every process).
  void RemeshPass(const GridField& field, int iterations, Relaxation relaxation, bool start,
    const ParallelFor& parallelFor, const std::vector<int>* destinations);
  // The start's pieces.
  void BuildRings(TrackerState& state);
  void BuildNeighbourhoods(TrackerState& state, const NeighbourSearch& search, double radius);

  PartitionTimes Spent;
  TimedCommunicator Timed;
  std::unique_ptr<PartitionedMesh> P;
  MeshTracker T;
  TrackerOptions Opt;
  double Length = 1.0;
  long long Stuck = 0;
  // Remeshing: the carried arrays' layout (the rest position first, then Mesh::channels, with
  // no values), their values between steps, the neighbour search of the start, the next fresh
  // id's base (every process's fresh ids so far lie below it), the vertex cap.
  std::vector<Channel> Layout;
  std::vector<double> Carried;
  int Width = 0;
  NeighbourSearch Search;
  double Radius = 0.0; // the fit neighbourhoods' (0: none)
  long long Refused = 0;
  long long WindowRefusals = 0;
  GlobalId IdBase = 0;
  std::size_t Cap = 0;
  MeshChanges Change;
  bool Changed = false;
};
}

#endif
