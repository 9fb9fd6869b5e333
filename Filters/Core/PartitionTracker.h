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
  };

  /// Starts on the first frame (a window of the grid holding this process's box and
  /// ghostCells more cells on each side): keeps the points in this box, projects them, moves
  /// those the projection took out of it, measures the length scale over all processes, builds
  /// the rings and (rigid completion, band flow) the fit neighbourhoods exactly as the serial
  /// run does.
  /// False on every process when no process has a point.
  bool Start(const GridField& field, Mesh mesh, const TrackerOptions& options, int ghostCells,
    const ParallelFor& parallelFor = SerialFor, const NeighbourSearch& search = ExhaustiveSearch);

  /// One step (MeshTracker::Step on the owned vertices), then the vertices that left this box
  /// move to their new owners.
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

private:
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
};
}

#endif
