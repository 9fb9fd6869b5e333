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
/// A box of grid points { i0, i1, j0, j1, k0, k1 } (inclusive).
using Box = std::array<int, 6>;

/// The box n points larger on every side (n < 0: smaller).
inline Box Grow(const Box& b, int n)
{
  return { { b[0] - n, b[1] + n, b[2] - n, b[3] + n, b[4] - n, b[5] + n } };
}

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
  /// Topology change (options.remeshing.topologyChange) needs `contour`.
  bool Start(const GridField& field, Mesh mesh, const TrackerOptions& options, int ghostCells,
    const ParallelFor& parallelFor = SerialFor, const NeighbourSearch& search = ExhaustiveSearch,
    const RegionContour& contour = RegionContour());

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
  /// Topology regions a pass left as they were (summed over the processes and the passes, since
  /// the start): a locked vertex in them, or a contour beyond the process's box or window (the
  /// strip rounds then take most of those of the first pass), or a fallback (Topology.h) a
  /// distributed run does not take.
  long long TopologySkipped() const { return this->Skipped; }
  /// Topology regions left as they were at the end of a mesh change (since the start): no
  /// process's field window holds them (RegionRounds). A serial run replaces them.
  long long TopologyUndone() const { return this->Undone; }
  /// Remeshing's projections (this process's, since the start) refused because the field's
  /// window could not serve them (not counted as the steps' window misses).
  long long RemeshWindowRefusals() const { return this->WindowRefusals; }

  /// Remeshes this process's part (Remesh.h, with the tracker's options) where nothing another
  /// process holds can change: the ghosts and the owned vertices next to one are locked (never
  /// moved, collapsed away or on a split or flipped edge; docs/PARALLEL.md), and a vertex
  /// stopped outside the grid as in a serial run. Then the strips along the boundaries, pair by
  /// pair of touching boxes (in rounds: each process in one pair per round), by the lower
  /// process after the upper's vertices in the strip moved to it. New vertices take ids of this
  /// process's own residue (above every id given so far, in steps of the process count); the
  /// connectivity is then derived again as at the start, the rest lengths from the carried rest
  /// positions as a serial run's after a change. `start`: the start's remeshing (the remeshed
  /// points become the rest and input positions). Collective.
  /// `topology`: first the topology change (Topology.h) on this process's part, where a region
  /// and the vertices around it are unlocked and its contour lies in the field's window (else
  /// left for the strip rounds, or as it is); `remesh`: remesh even where the topology did not
  /// change (an edge out of band). A pass in which no process changed anything changes nothing.
  void RemeshMesh(const GridField& field, int iterations, Relaxation relaxation, bool start,
    bool topology, bool remesh, const ParallelFor& parallelFor);

private:
  // One pass of RemeshMesh, after moving the owned vertices that have a destination there
  // (destinations: per local vertex, as Migrate's; null: no move, on every process).
  // True when any process changed its part or left a topology region. scan: the grid points
  // where this process looks for and may replace topology regions (null: none in this pass);
  // skippedRegions: where this process's regions left as they were go (their boxes).
  bool RemeshPass(const GridField& field, int iterations, Relaxation relaxation, bool start,
    bool topology, bool remesh, const ParallelFor& parallelFor,
    const std::vector<int>* destinations, const Box* scan, std::vector<Box>* skippedRegions);
  // After the strip rounds: each region no pass could replace (the grid-point boxes of every
  // process's `skipped`, merged where the vertices they move would meet) goes to one process
  // whose field window holds it; the owned vertices near it move there, it replaces the region
  // (scanning only there) and remeshes, in rounds of one region per process. Twice at most
  // (what the first time left); a region no window holds stays, counted in TopologyUndone.
  void RegionRounds(const GridField& field, int iterations, Relaxation relaxation, bool start,
    const ParallelFor& parallelFor, std::vector<Box> skipped);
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
  RegionContour Contour;
  double StartEdge = 0.0;
  double Radius = 0.0; // the fit neighbourhoods' (0: none)
  long long Refused = 0;
  long long Skipped = 0;
  long long Undone = 0;
  long long WindowRefusals = 0;
  GlobalId IdBase = 0;
  std::size_t Cap = 0;
  MeshChanges Change;
  bool Changed = false;
};
}

#endif
