/**
 * Tracking: driving vtkSurfaceTracker one time step at a time, and measuring it against a paper
 * scene's exact motion.
 */
#ifndef SurfaceTracking_Tracking_h
#define SurfaceTracking_Tracking_h

#include "vtkSmartPointer.h"

#include <vector>

class vtkDataArray;
class vtkPaperSceneSource;
class vtkPoints;
class vtkPolyData;
class vtkSurfaceTracker;

namespace surftrack_common
{
class MessageLog;

/// The tracker's time steps (from its StartTime on), by an information pass. Throws
/// std::runtime_error with the first VTK error kept by `log` (may be null), or when there are
/// none.
std::vector<double> TrackerTimeSteps(vtkSurfaceTracker* tracker, MessageLog* log);

/// tracker->UpdateTimeStep(t), checked: returns the tracker's output, the mesh tracked to t.
/// Throws std::runtime_error "tracking failed at time t: first VTK error" (the errors kept by
/// `log`, which may be null), "nothing to track" for an empty mesh, or "tracking stopped before
/// time t".
vtkPolyData* TrackTo(vtkSurfaceTracker* tracker, double t, MessageLog* log);

/// The distance of each tracked vertex from its exact position under a paper scene's rigid
/// motion.
class ExactError
{
public:
  /// `start`: the tracked mesh at time t0. Its points, carried back to time 0 by the inverse
  /// motion, x0 = R(t0)^T (x(t0) - c(t0)), are the material points the scene's motion moves.
  ExactError(vtkPaperSceneSource* scene, double t0, vtkPolyData* start);

  struct Distances
  {
    double Mean = 0; ///< scene length units
    double Max = 0;
  };

  /// The distances of the vertices of `mesh`, the tracked mesh at time t (the points of the start
  /// mesh, moved; or, when the tracker changed the mesh (its field data counts splits,
  /// collapses, flips or topology events), each vertex's start x(t0) = x - Displacement); with
  /// `addArray` also as the double point array ExactPositionError of `mesh`. Throws std::runtime_error when a mesh that was not remeshed has another number of
  /// points than the start mesh.
  Distances Measure(double t, vtkPolyData* mesh, bool addArray) const;

  /// A length in % of the scene's ball radius.
  double Percent(double length) const;

private:
  /// The points of `mesh` (less `displacement`, if given) carried back to time 0.
  vtkSmartPointer<vtkPoints> Unmoved(vtkPolyData* mesh, vtkDataArray* displacement) const;

  vtkSmartPointer<vtkPaperSceneSource> Scene;
  vtkSmartPointer<vtkPoints> Material;
  double R0[9], C0[3]; ///< the scene's motion at t0
};

/// vtkSMPTools on the machine's cores: the STDThread backend with its default thread count
/// (every core, or VTK_SMP_MAX_THREADS), unless VTK_SMP_BACKEND_IN_USE chose a backend. The
/// tracker's results do not depend on the backend or the thread count.
void UseEveryCore();
}

#endif
