// surftrack_benchmark: what is timed, and how.
//
// Every timing is wall-clock (std::chrono::steady_clock) around work whose inputs already exist:
// the frames are sampled before (BenchmarkScenes.h), so a "step" is MeshTracker::Step alone,
// through the core's ParallelFor on vtkSMPTools with the current backend.
//
// The core has no timing hooks, so the phases of a step are timed by calling the core's public
// functions in the order MeshTracker::Step calls them, on the tracker's state before the step:
//   derivatives  MeshTracker::Sample at both midpoint stages (4 GridField::Evaluate of order 3
//                per vertex: two frames, two stages);
//   solve        SolveVelocity at both stages (RigidCompletion: VelocityRows, FitRigidVelocities,
//                then SolveVelocity, as MeshTracker::Velocities does);
//   projection   x1 = x0 + dt vh and ProjectOntoLevelSet onto the next frame;
//   fairing      FairMesh.
// Their sum is compared with the measured Step (the rest is Step's own bookkeeping), and the
// fairing share is cross-checked by Step with FairingIterations 10 minus Step with 0.
#ifndef SurfaceTracking_BenchmarkMeasures_h
#define SurfaceTracking_BenchmarkMeasures_h

#include "BenchmarkScenes.h"
#include "MeshTracker.h"

#include <functional>
#include <string>
#include <vector>

namespace surftrack_benchmark
{
/// A vtkSMPTools backend and thread count.
struct Backend
{
  std::string name; ///< "Sequential" or "STDThread"
  int threads = 1;
  std::string Label() const;
};

/// Selects the backend (vtkSMPTools::SetBackend and Initialize); false when it is not built in.
bool UseBackend(const Backend& backend);

/// The options vtkSurfaceTracker gives the core with its defaults, the given method and fairing.
surftrack::TrackerOptions DefaultOptions(surftrack::VelocityMethod method, int fairingIterations);

/// Short method names: normal, total, curvature, rigid.
const char* MethodName(surftrack::VelocityMethod method);

/// The tracker at frame 0: the mesh projected onto it and, for RigidCompletion, the material
/// neighbourhoods (of vtkSurfaceTracker's default NeighbourhoodRadius).
surftrack::MeshTracker StartTracker(const surftrack::GridField& frame0,
  const std::vector<surftrack::Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
  bool rigid);

struct TrackRun
{
  std::vector<double> stepMs; ///< the timed steps (after warm-up), ms
  /// CPU time of the process over the timed steps / (their wall time * threads): about 1 when
  /// the run had its cores to itself, less when other work on the machine took them.
  double cpuShare = 0.0;
  std::vector<surftrack::Vec3> points;     ///< the mesh after the last step
  surftrack::MeshTracker beforeFirstTimed; ///< the state the first timed step started from
};

/// warmup + steps steps from frame 0 (frames.fields.size() >= warmup + steps + 1), on
/// `threads` threads.
TrackRun Track(const surftrack::MeshTracker& start, const Frames& frames,
  const surftrack::TrackerOptions& options, int warmup, int steps, int threads);

struct PhaseTimes
{
  double derivatives = 0.0, solve = 0.0, projection = 0.0, fairing = 0.0; ///< ms
  double Sum() const { return this->derivatives + this->solve + this->projection + this->fairing; }
};

/// The phases of the step from frame `step` to `step + 1`, starting at `state`; each the median
/// over `repetitions`.
PhaseTimes SplitPhases(const surftrack::MeshTracker& state, const Frames& frames, int step,
  const surftrack::TrackerOptions& options, int repetitions);

/// vtkFlyingEdges3D (f = 0, no normals, gradients or scalars: what vtkSurfaceTracker asks for)
/// on frames [first, last), ms each.
std::vector<double> TimeFlyingEdges(const Frames& frames, int first, int last);

struct FilterRun
{
  std::vector<double> stepMs;          ///< UpdateTimeStep of each timed frame, ms
  std::vector<surftrack::Vec3> points; ///< the output after the last step
};

/// The same run through vtkSurfaceTracker (frames served by a small temporal source that holds
/// them already sampled): each timed UpdateTimeStep is one step plus the filter's own per-frame
/// work (the frame copied into the core's double grid, the output arrays).
FilterRun TrackWithFilter(const Frames& frames, surftrack::VelocityMethod method,
  int fairingIterations, int warmup, int steps);

/// The machine's own 2-thread ceiling for this kind of work: GridField::Evaluate of order 1 at
/// `points` (each `repeat` times) in one vtkSMPTools::For, nothing else (no allocation, no
/// serial part); the median over `repetitions`, ms, with the current backend.
double TimeEvaluateLoop(const surftrack::GridField& field,
  const std::vector<surftrack::Vec3>& points, int repeat, int repetitions);

double Median(std::vector<double> values);
/// Largest coordinate difference, or +inf when the sizes differ.
double MaxDifference(const std::vector<surftrack::Vec3>& a, const std::vector<surftrack::Vec3>& b);
}

#endif
