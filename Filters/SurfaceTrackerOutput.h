// SurfaceTracking: vtkSurfaceTracker's output: the tracked points with the tracker's point
// arrays, on the initial mesh's structure (a serial run) or on a distributed run's piece.
//
// Private to the module (not installed, not wrapped).
#ifndef SurfaceTrackerOutput_h
#define SurfaceTrackerOutput_h

#include "MeshTracker.h"
#include "PartitionTracker.h"

#include <vector>

class vtkInformation;
class vtkPolyData;

namespace surftrack
{
namespace adapter
{
/// The tracked vertices' values (n each; not owned).
struct TrackedPoints
{
  std::size_t n = 0;
  const Vec3* points = nullptr;
  const Vec3* input = nullptr; ///< the initial positions, for Displacement
  const Vec3* velocity = nullptr;
  const double* residual = nullptr;
  const double* determinacy = nullptr;
  const double* fairing = nullptr;
  const double* normalSpeed = nullptr;
  const double* surfaceDistance = nullptr;
  const VertexStatus* status = nullptr;
};

/// Sets output's points (double) and adds the tracker's point arrays: Velocity, NormalSpeed,
/// Residual, Determinacy, SurfaceDistance, FairingDisplacement, Displacement, Status.
void AddTrackedPoints(vtkPolyData* output, const TrackedPoints& points);
/// The tracker's point arrays only (as many tuples as the points given).
void AddTrackerArrays(vtkPolyData* output, const TrackedPoints& points);
/// The tracker's point arrays on `output` (as many tuples as its points, the tracker's): Velocity,
/// NormalSpeed and SurfaceDistance (on `frame`), Residual, Determinacy, FairingDisplacement,
/// Displacement (from `inputPoints`), Status.
void AddTrackerArrays(vtkPolyData* output, const MeshTracker& tracker, const GridField& frame,
  const std::vector<Vec3>& inputPoints);

/// A distributed run's piece: its triangles, its vertices (owned, and the ghosts its triangles
/// use, marked vtkGhostType = DUPLICATEPOINT) with the tracker's arrays and, when `surface` is
/// the whole surface input (global ids are its point indices), its point and cell arrays.
void FillPiece(vtkPolyData* output, const PartitionTracker::Output& piece, vtkPolyData* surface);

/// An empty output that still has every array a user filters on: the surface input's point and
/// cell arrays and the tracker's own, with no tuples (and vtkGhostType when `ghosts`).
void EmptyOutput(vtkPolyData* output, vtkPolyData* surface, bool ghosts = false);

/// The field data TrackedTime and the output's time (the requested one).
void StampOutput(vtkPolyData* output, vtkInformation* outInfo, const double* trackedTime);
}
}

#endif
