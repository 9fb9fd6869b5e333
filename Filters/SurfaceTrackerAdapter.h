// SurfaceTracking: what vtkSurfaceTracker hands to the core (Filters/Core), and how: the options
// from its properties, the core's parallel loops on vtkSMPTools and its point searches on
// vtkStaticPointLocator.
//
// Private to the module (not installed, not wrapped). Exported only for surftrack_benchmark,
// which drives the core directly and must give it exactly what the filter gives it.
#ifndef SurfaceTrackerAdapter_h
#define SurfaceTrackerAdapter_h

#include "SurfaceTrackingFiltersModule.h" // For export macro

#include "Parallel.h"
#include "RigidCompletion.h"
#include "TrackerOptions.h"

class vtkSurfaceTracker;

namespace surftrack
{
namespace adapter
{
/// The core's options from the filter's properties (a new filter gives TrackerOptions' defaults).
SURFACETRACKINGFILTERS_EXPORT TrackerOptions MakeOptions(vtkSurfaceTracker* filter);

/// The core's ParallelFor on vtkSMPTools::For (current backend and thread count).
SURFACETRACKINGFILTERS_EXPORT void SMPFor(
  std::size_t n, const std::function<void(std::size_t, std::size_t)>& body);

/// The core's NeighbourSearch on a vtkStaticPointLocator over the points.
SURFACETRACKINGFILTERS_EXPORT PointQuery LocatorSearch(const std::vector<Vec3>& points);
}
}

#endif
