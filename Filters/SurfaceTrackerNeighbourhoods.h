// SurfaceTracking: the material neighbourhoods of rigid completion, found with VTK's point
// locator. Used by vtkSurfaceTracker and by surftrack_benchmark (so that the benchmark's rigid
// runs are the filter's); not wrapped, not part of the filter's public API.
#ifndef SurfaceTrackerNeighbourhoods_h
#define SurfaceTrackerNeighbourhoods_h

#include "SurfaceTrackingFiltersModule.h" // For export macro

#include "RigidCompletion.h"

#include <vector>

namespace surftrack
{
/// Fit samples spread at about radius/4 over the points X (greedy, in index order: a point
/// becomes a sample unless one lies within radius/4 of it), and for every point the samples
/// within radius, weighted by MakeNeighbourhoods(). Non-finite points (kept as given by the
/// tracker) are neither samples nor fitted: their neighbourhoods are empty. Two
/// vtkStaticPointLocator searches per point; done once per run, on the projected initial mesh.
SURFACETRACKINGFILTERS_EXPORT Neighbourhoods MaterialNeighbourhoods(
  const std::vector<Vec3>& X, double radius);
}

#endif
