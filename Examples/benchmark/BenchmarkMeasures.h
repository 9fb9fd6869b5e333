// surftrack_benchmark: what is timed, and how.
//
// Every timing is wall-clock (std::chrono::steady_clock) around work whose inputs already exist:
// the frames are sampled before (BenchmarkScenes.h), so a "step" is MeshTracker::Step alone,
// through the core's ParallelFor on vtkSMPTools with the current backend. The phases of each
// step (derivatives, solve, projection, fairing: surftrack::StepTimings) are timed by Step itself;
// their sum is compared with the measured Step (the rest is Step's own set-up), and the fairing
// share is cross-checked by Step with FairingIterations 10 minus Step with 0.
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

/// The options vtkSurfaceTracker gives the core with its defaults, the given method and fairing
/// (fairingProjection: a vtkSurfaceTracker::FairingProjections value, or < 0 for the default).
surftrack::TrackerOptions DefaultOptions(
  surftrack::VelocityMethod method, int fairingIterations, int fairingProjection = -1);

/// Short method names: normal, total, curvature, rigid, band.
const char* MethodName(surftrack::VelocityMethod method);

/// vtkSurfaceTracker's default velocity method (the one the targets speak of).
surftrack::VelocityMethod DefaultMethod();

/// The tracker started on frame 0 as vtkSurfaceTracker starts it (the module's SMPFor and point
/// locator search): the mesh projected onto it, and for RigidCompletion the neighbourhoods.
surftrack::MeshTracker StartTracker(const surftrack::GridField& frame0,
  const std::vector<surftrack::Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
  const surftrack::TrackerOptions& options);

struct TrackRun
{
  std::vector<double> stepMs; ///< the timed steps (after warm-up), ms
  /// CPU time of the process over the timed steps / (their wall time * threads): about 1 when
  /// the run had its cores to itself, less when other work on the machine took them.
  double cpuShare = 0.0;
  surftrack::StepTimings phases;       ///< each phase's median over the timed steps, ms
  std::vector<surftrack::Vec3> points; ///< the mesh after the last step
};

/// warmup + steps steps from frame 0 (frames.fields.size() >= warmup + steps + 1), on
/// `threads` threads, with the options the tracker was started with.
TrackRun Track(
  const surftrack::MeshTracker& start, const Frames& frames, int warmup, int steps, int threads);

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
  int fairingIterations, int fairingProjection, int warmup, int steps);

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
