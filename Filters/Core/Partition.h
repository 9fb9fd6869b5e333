// SurfaceTracking core: a mesh distributed over processes, one piece of the grid each (the
// design: docs/PARALLEL.md). Plain C++17 + Eigen: the messages go through a Communicator, which
// the VTK adapter implements on vtkMultiProcessController (SurfaceTrackerParallel.h).
//
// Each process owns the vertices whose position lies in its box of grid cells, and holds ghost
// copies of the other processes' vertices its own read: their one-rings, their fit samples (rigid
// completion, band flow), the vertices of the triangles it outputs. Local vertices (owned and
// ghosts) are sorted by global id, the serial run's vertex order, so that every sum over a ring or
// a neighbourhood has the serial terms in the serial order. Messages go to neighbours only: the
// processes whose boxes lie within a reach of cells.
#ifndef SurfaceTracking_Partition_h
#define SurfaceTracking_Partition_h

#include "MeshTracker.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace surftrack
{
using GlobalId = std::int64_t;

/// Messages between the processes of a distributed run.
class Communicator
{
public:
  virtual ~Communicator() = default;
  virtual int Rank() const = 0;
  virtual int Size() const = 0;
  /// For every k, sends send[k] to process ranks[k] and receives recv[k] from it. Every process
  /// calls it at the same point, with partners that name it in turn (neighbours are symmetric).
  virtual void Exchange(const std::vector<int>& ranks, const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv) = 0;
  /// The sum of value over all processes.
  virtual long long Sum(long long value) = 0;
  /// Every process's values (the same count on each), concatenated in rank order.
  virtual std::vector<long long> AllGather(const std::vector<long long>& values) = 0;
  /// The element-wise sums of values over all processes (the same count on each); by default
  /// from AllGather.
  virtual std::vector<long long> SumEach(const std::vector<long long>& values);
};

/// Wall-clock and CPU seconds (this process's), summed over the phases of a distributed run
/// (the per-phase table of docs/PARALLEL.md). Phases nest: `Exchanges` is the time inside the
/// communicator (messages and sums: the transfer and the wait for the partners), part of the
/// others'.
struct PartitionTimes
{
  enum Phase
  {
    Start,     ///< PartitionTracker::Start
    Numerics,  ///< MeshTracker::Step on the owned vertices (its syncs included)
    Migration, ///< moving vertices to their owners (packing, the exchange, the new local set)
    Ghosts,    ///< re-deriving the ghosts (the lists, their exchange, the local connectivity)
    Import,    ///< the new ghosts' state, the local triangles, back into the tracker
    Output,    ///< MakeOutput
    Exchanges, ///< inside the communicator, during all of the above
    Count
  };
  double wall[Count] = {};
  double cpu[Count] = {};
  static const char* Name(int phase);
};

/// Adds the time from its construction to its destruction to one phase.
class PhaseTimer
{
public:
  PhaseTimer(PartitionTimes& times, PartitionTimes::Phase phase);
  ~PhaseTimer();
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

private:
  PartitionTimes& Times;
  PartitionTimes::Phase Phase;
  double Wall, Cpu;
};

/// A communicator that times every call of another into times.wall/cpu[Exchanges].
class TimedCommunicator : public Communicator
{
public:
  TimedCommunicator(Communicator& inner, PartitionTimes& times)
    : Inner(inner)
    , Times(times)
  {
  }
  int Rank() const override { return this->Inner.Rank(); }
  int Size() const override { return this->Inner.Size(); }
  void Exchange(const std::vector<int>& ranks, const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv) override;
  long long Sum(long long value) override;
  std::vector<long long> AllGather(const std::vector<long long>& values) override;
  std::vector<long long> SumEach(const std::vector<long long>& values) override;

private:
  Communicator& Inner;
  PartitionTimes& Times;
};

/// The boxes of grid cells the processes own: box[r] = { lo_x, hi_x, lo_y, hi_y, lo_z, hi_z },
/// cells lo <= c < hi; a box whose hi is the grid's last point also owns the grid's upper face.
struct Decomposition
{
  std::array<int, 3> dims{ { 0, 0, 0 } }; ///< the whole grid's points per axis
  Vec3 origin = Vec3::Zero();
  Vec3 spacing = Vec3::Ones();
  std::vector<std::array<int, 6>> boxes;

  /// Whether x belongs to process r's box (positions outside the grid: to the box nearest to
  /// them along each axis). False for non-finite x.
  bool Owns(int r, const Vec3& x) const;
  /// The owner of x among the candidates, or -1 (non-finite x, or none of them).
  int OwnerAmong(const Vec3& x, const std::vector<int>& candidates) const;
  /// Distance (length units) from x to process r's box (0 inside).
  double Distance(int r, const Vec3& x) const;
  /// The processes other than r whose boxes lie within `reach` cells of r's (symmetric).
  std::vector<int> Neighbours(int r, int reach) const;
  /// Empty when the boxes tile the grid's cells exactly once; else why not.
  std::string Check() const;
};

/// A triangle of global vertex ids; cell: its index in the input mesh (-1: contoured).
struct GlobalTriangle
{
  std::array<GlobalId, 3> v;
  GlobalId cell = -1;
};

/// One process's part of a distributed mesh and its exchanges with its neighbours.
class PartitionedMesh
{
public:
  PartitionedMesh(Communicator& comm, Decomposition decomposition);

  Communicator& Comm() { return this->C; }
  const Decomposition& Boxes() const { return this->D; }
  const std::vector<int>& NeighbourRanks() const { return this->Neighbours; }
  /// Where Migrate and RebuildGhosts add their times (none: not timed).
  void SetTimes(PartitionTimes* times) { this->Times = times; }
  /// Sets the neighbours: the processes within `reach` cells.
  void SetReach(int reach);

  ///@{ The local vertices, sorted by global id: ids, owned flags, input positions.
  const std::vector<GlobalId>& Ids() const { return this->Gid; }
  const std::vector<char>& Owned() const { return this->Own; }
  const std::vector<Vec3>& InputPoints() const { return this->Input; }
  ///@}
  /// The triangles with an owned vertex (each process keeps them; the owner of the lowest id
  /// outputs them).
  const std::vector<GlobalTriangle>& Triangles() const { return this->Tris; }
  /// Triangles() in local indices (those whose corners are all local), in their order.
  std::vector<std::array<int, 3>> LocalTriangles() const;
  /// The local index of a global id, or -1. O(1): a table of buckets of ids (IndexIds).
  int Local(GlobalId id) const
  {
    if (this->Gid.empty() || id < this->Base)
    {
      return -1;
    }
    const std::uint64_t b = static_cast<std::uint64_t>(id - this->Base) >> this->Shift;
    if (b + 1 >= this->Bucket.size())
    {
      return -1;
    }
    for (int i = this->Bucket[b], e = this->Bucket[b + 1]; i < e; ++i)
    {
      if (this->Gid[i] >= id)
      {
        return this->Gid[i] == id ? i : -1;
      }
    }
    return -1;
  }

  /// Starts from owned vertices only (ids sorted, unique, positions and input positions) and
  /// the triangles around them; connectivity is set later (SetConnectivity).
  void SetOwned(
    std::vector<GlobalId> ids, std::vector<Vec3> input, std::vector<GlobalTriangle> tris);

  /// The one-rings and fit neighbourhoods of the owned vertices, in global ids: for owned vertex
  /// o (in Ids() order among the owned), ring ids ringIds[ringOffsets[o] ..] with rest lengths,
  /// and likewise the neighbourhood samples with weights.
  struct Connectivity
  {
    std::vector<int> ringOffsets{ 0 };
    std::vector<GlobalId> ringIds;
    std::vector<double> restLengths;
    std::vector<int> nearOffsets{ 0 };
    std::vector<GlobalId> nearIds;
    std::vector<double> nearWeights;
    double radius = 0.0;
  };
  void SetConnectivity(Connectivity connectivity);
  /// The lists in the order above (a copy: internally a migration leaves the lists of the
  /// vertices that stay where they are, and appends those of the arrivals).
  Connectivity GetConnectivity() const;

  /// Re-derives the ghosts: every process asks each neighbour for the ghosts its owned vertices
  /// need (extra: more ids to hold, e.g. a geometric halo), each answers with those it owns.
  /// The local set becomes owned + needed, sorted; the per-vertex arrays of `state` are remapped
  /// (ghost entries undefined until a Sync) and its rings and neighbourhoods rebuilt in local
  /// indices. False on every process when a needed ghost is owned by no neighbour.
  bool RebuildGhosts(TrackerState& state, const std::vector<GlobalId>& extra = {});

  /// Keeps the rest lengths of the owned vertices' rings (local indices, as RebuildGhosts made
  /// them; changed since: band flow's strain) in the global lists that migrations carry.
  void StoreRestLengths(const MeshRings& ring);

  /// Makes the ghosts' entries of the arrays (#local vertices each) equal to their owners'.
  void Sync(const std::vector<VertexArray>& arrays);

  /// The core's view of this process's part (owned flags, Sync, sums), for MeshTracker.
  Distribution MakeDistribution();

  /// Moves every owned vertex whose position left this box to its owner, with its state,
  /// connectivity and triangles, then rebuilds the ghosts. Returns the number of vertices
  /// that had to move to a process that is not a neighbour (the same on every process; those
  /// stay where they are). `destinations` (per local vertex, or empty): a process (a neighbour)
  /// an owned vertex moves to whatever its position, or -1 (by its position).
  long long Migrate(TrackerState& state, const std::vector<int>& destinations = {});

private:
  // Local vertex arrays remapped from the old local order to newIds (sorted).
  void Remap(TrackerState& state, const std::vector<GlobalId>& newIds, std::vector<char> newOwned,
    std::vector<Vec3> newInput);
  // The local set before a migration, for re-deriving the ghosts after it: an owned vertex that
  // stayed reads its ring and neighbourhood through its old local lists (no id lookups) when
  // they hold every id of its global lists (none was missing).
  struct Previous
  {
    std::vector<GlobalId> ids; // the old local ids
    MeshRings ring;            // the old local lists
    Neighbourhoods near;
    std::vector<int> index; // per owned vertex (in order): its old local index, or -1
  };
  bool Rebuild(TrackerState& state, const std::vector<GlobalId>& extra, const Previous* previous);
  void LocalConnectivity(TrackerState& state, const Previous* previous);
  // Owned vertex o's lists in Topo: record Record[o] (or o when not Recorded: Topo in the owned
  // order). A migration keeps the records of the vertices that stay and appends the arrivals';
  // the leavers' entries (DeadEntries of them) stay until they are many (Compacted).
  int RecordOf(int o) const { return this->Recorded ? this->Record[o] : o; }
  int OwnedRecords() const
  {
    return this->Recorded ? static_cast<int>(this->Record.size())
                          : static_cast<int>(this->Topo.ringOffsets.size()) - 1;
  }
  // Topo in the owned order, without dead entries, into `out` (its buffers reused).
  void Compacted(Connectivity& out) const;
  // Rebuilds Local()'s table after Gid changed.
  void IndexIds();
  // The ids the owned vertices read (rings, neighbourhoods, triangles, extra) that are not
  // owned here, sorted and unique.
  std::vector<GlobalId> NeededGhosts(
    const std::vector<GlobalId>& extra, const Previous* previous) const;

  Communicator& C;
  PartitionTimes* Times = nullptr;
  Decomposition D;
  std::vector<int> Neighbours;
  std::vector<GlobalId> Gid;
  // Local(): the ids from Base on in buckets of 2^Shift ids, about one id per bucket; Gid's
  // entries of bucket b are [Bucket[b], Bucket[b + 1]).
  GlobalId Base = 0;
  int Shift = 0;
  std::vector<int> Bucket;
  std::vector<char> Own;
  std::vector<Vec3> Input;
  std::vector<GlobalTriangle> Tris;
  Connectivity Topo;
  std::vector<int> Record;
  bool Recorded = false;
  std::size_t DeadEntries = 0;
  // Buffers kept for reuse: the global lists before the last compaction, the local lists before
  // the last rebuild of the ghosts (their contents are stale).
  Connectivity SpareTopo;
  MeshRings SpareRing;
  Neighbourhoods SpareNear;
  // For each neighbour (same order): the local indices of the owned vertices it needs, and of
  // the ghosts it sends, in the order of the messages.
  std::vector<std::vector<int>> SendTo, ReceiveFrom;
};
}

#endif
