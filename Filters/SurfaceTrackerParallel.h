// SurfaceTracking: vtkSurfaceTracker in parallel (docs/PARALLEL.md): how it asks its inputs for
// pieces, and the distributed run: the core's Communicator on a vtkMultiProcessController
// (point-to-point messages between neighbouring processes, sums), the pieces' boxes from
// vtkExtentTranslator (the blocks ParaView's readers and VTK's image algorithms give), and a
// PartitionTracker on this process's piece.
//
// Private to the module (not installed, not wrapped).
#ifndef SurfaceTrackerParallel_h
#define SurfaceTrackerParallel_h

#include "PartitionTracker.h"
#include "SurfaceTrackerRemeshing.h"

#include <atomic>
#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkInformation;
class vtkMultiProcessController;
class vtkPolyData;

namespace surftrack
{
namespace adapter
{
/// Ghost levels a distributed run asks of its field: 3 points of stencil reach, and 5 cells
/// that a vertex may move within one step (a step out of the grid is capped at 4).
constexpr int DistributedGhostLevels = 16;

/// Asks an input for all of its data: piece 0 of 1 without ghost levels and, for structured
/// data, the whole extent.
void WholeRequest(vtkInformation* info);

/// Why an image is not the whole grid, as a message (empty when it covers the whole extent, or
/// when the pipeline gives no whole extent to compare with).
std::string MissingExtent(vtkImageData* image, vtkInformation* info);

/// The field request of a tracker asked for `piece` of `pieces` (piece -1: not distributed):
/// the whole grid (WholeRequest), or when distributed and the input has a whole extent, the piece
/// with DistributedGhostLevels (readers split by pieces, image algorithms by extent: both get
/// vtkExtentTranslator's block, PieceExtent).
void FieldRequest(vtkInformation* info, int piece, int pieces);

/// The global controller when a request for `piece` of `pieces` can run distributed: it runs
/// one process per piece and this process is the piece's. Null otherwise.
vtkMultiProcessController* PieceController(int piece, int pieces);

/// True on every process of the controller when `mine` is true on any (collective).
bool AnyProcess(vtkMultiProcessController* controller, bool mine);

/// The extent a distributed run asks of its field on this process: vtkExtentTranslator's block
/// `piece` of `pieces` of the whole extent, with DistributedGhostLevels.
void PieceExtent(int piece, int pieces, const int whole[6], int extent[6]);

class DistributedRun
{
public:
  /// On the controller's processes, one piece each, of the grid `field` (this process's
  /// window of it, from FrameField with the whole extent).
  DistributedRun(vtkMultiProcessController* controller, const GridField& field);
  ~DistributedRun();

  /// Starts on this process's first frame from the surface input (every process has the whole
  /// surface) or, without one, the contour of its piece (collective), after checking that every
  /// process's window holds its piece with the ghost levels asked for and that the pieces tile
  /// the grid (else `error` says why). The field then counts its window misses. warnings: what
  /// this process reports. False when no process has a triangle, or on an error.
  bool Start(vtkImageData* image, vtkDataArray* scalars, GridField& field, vtkPolyData* surface,
    const TrackerOptions& options, std::vector<std::string>& warnings, vtkPolyData* structure,
    std::string& error);

  /// One step (collective); returns what to report (empty: nothing): the field evaluations that
  /// fell outside their windows and the vertices beyond the neighbours, summed over the
  /// processes. `time`: the step's end, for the message.
  std::string Step(const GridField& f0, const GridField& f1, double dt, double time);
  PartitionTracker::Output Output(const GridField& field);
  /// This process's piece of the output on `field` (FillPiece); `structure`: the surface input
  /// (no points: contoured).
  void FillOutput(vtkPolyData* output, const GridField& field, vtkPolyData* structure);

  /// The counter of window misses the frames' fields share, and its sum over the processes
  /// since the last call (collective).
  const std::shared_ptr<std::atomic<long long>>& MissCounter() const { return this->Misses; }
  long long TakeMisses();
  /// The bytes this process has sent to its neighbours since the run began.
  long long SentBytes() const;
  /// This process's seconds (wall clock or CPU) in a phase of PartitionTimes since the start.
  double PhaseSeconds(int phase, bool cpu) const;
  const PartitionTracker& Tracker() const { return *this->Run; }

private:
  struct ControllerCommunicator;
  std::unique_ptr<ControllerCommunicator> Comm;
  std::unique_ptr<PartitionTracker> Run;
  std::shared_ptr<std::atomic<long long>> Misses;
  // Remeshing: the carried arrays' prototypes, and what changed at each frame (the start first).
  CarriedArrays Carried;
  std::vector<MeshChanges> Changes;
};
}
}

#endif
