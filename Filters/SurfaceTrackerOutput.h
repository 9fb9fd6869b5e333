// SurfaceTracking: vtkSurfaceTracker's own output arrays: the tracker's per-vertex state, and the
// empty output that still has every array.
//
// Private to the module (not installed, not wrapped).
#ifndef SurfaceTrackerOutput_h
#define SurfaceTrackerOutput_h

#include "MeshTracker.h"

#include <vector>

class vtkPolyData;

namespace surftrack
{
namespace adapter
{
/// The tracker's point arrays on `output` (as many tuples as its points, the tracker's): Velocity,
/// NormalSpeed and SurfaceDistance (on `frame`), Residual, Determinacy, FairingDisplacement,
/// Displacement (from `inputPoints`), Status.
void AddTrackerArrays(vtkPolyData* output, const MeshTracker& tracker, const GridField& frame,
  const std::vector<Vec3>& inputPoints);

/// An empty output that still has every array a user filters on: the surface input's point and
/// cell arrays and the tracker's own, with no tuples.
void EmptyOutput(vtkPolyData* output, vtkPolyData* surface);
}
}

#endif
