// SurfaceTracking: vtkSurfaceTracker's inputs cleaned up for the core: the field of a frame as a
// GridField, and the initial triangle mesh (the surface input triangulated, or the contour of the
// first frame without its non-finite parts).
//
// Private to the module (not installed, not wrapped). Exported only for surftrack_benchmark,
// which drives the core directly and must give it exactly what the filter gives it.
#ifndef SurfaceTrackerInput_h
#define SurfaceTrackerInput_h

#include "SurfaceTrackingFiltersModule.h" // For export macro

#include "GridField.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

class vtkDataArray;
class vtkImageData;
class vtkPolyData;

namespace surftrack
{
namespace adapter
{
/// The field of one frame: component 0 of `scalars` (any numeric type) on the image's grid, or
/// an empty field and the reason in `error` (no scalars, several components, an oriented image,
/// fewer than 6 points along an axis, a value count that does not match, a non-positive
/// spacing). nonFinite counts the non-finite values copied.
/// With wholeExtent (the pipeline's WHOLE_EXTENT, when the image is a piece of it): the field is
/// the window of the whole grid that the image covers (GridField's window), placed on the whole
/// grid's indices. `recycled`: a buffer (an older frame's samples) whose memory the copy reuses.
SURFACETRACKINGFILTERS_EXPORT GridField FrameField(vtkImageData* image, vtkDataArray* scalars,
  std::string& error, vtkIdType& nonFinite, const int* wholeExtent = nullptr,
  std::vector<double> recycled = {});

/// The error for a field array asked for by `name` (SetInputArrayToProcess) that `image` does
/// not have as a numeric array, with the numeric point arrays it has; empty when name is null.
SURFACETRACKINGFILTERS_EXPORT std::string MissingArray(vtkImageData* image, const char* name);

/// The warning for `outside` of the `total` vertices of the surface input outside the grid of
/// `image`, with its bounds.
SURFACETRACKINGFILTERS_EXPORT std::string OutsideGridWarning(
  vtkImageData* image, std::size_t outside, std::size_t total);

/// The points of `mesh` and its triangles (polygons of 3 points; other cells skipped, triangles
/// with point ids out of range counted in `dropped`); false when it has no triangle.
bool TriangleMesh(vtkPolyData* mesh, std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& triangles, vtkIdType& dropped);
/// The same, with each triangle's cell index in mesh (#F).
bool TriangleMesh(vtkPolyData* mesh, std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& triangles, std::vector<long long>& cells, vtkIdType& dropped);

/// The mesh the tracker starts from.
struct InitialMesh
{
  vtkSmartPointer<vtkPolyData> mesh;         ///< triangles only: the output's cells and arrays
  std::vector<Vec3> points;                  ///< its points (#V), non-finite ones as given
  std::vector<std::array<int, 3>> triangles; ///< its triangles (#F); empty: nothing to track
  /// Global ids of the points (#V), given a whole extent: a contour point's grid-edge key (the
  /// serial contour's point order, docs/PARALLEL.md), a surface point's index.
  std::vector<long long> ids;
  /// Each triangle's cell index in mesh (#F).
  std::vector<long long> cells;
  /// A contour whose points could not be given global ids (no triangles then).
  bool unnumbered = false;
  /// What was dropped or changed, in order, for the filter to report; when there is nothing to
  /// track, the last says why.
  std::vector<std::string> warnings;
};

/// The surface input (vertices and lines dropped, polygons and strips triangulated, triangles
/// with point ids out of range ignored), or without one (surface null) the vtkFlyingEdges3D
/// contour of the first frame `image` at `iso` (array `scalars`) without the triangles that touch
/// non-finite values.
/// With a window of the whole grid (`field`, the image's FrameField with the whole extent), the
/// points also get their global ids; a contour whose points do not follow the crossed grid edges
/// in Flying Edges' order is an error (no triangles, the reason last in warnings).
SURFACETRACKINGFILTERS_EXPORT InitialMesh MakeInitialMesh(vtkPolyData* surface, vtkImageData* image,
  vtkDataArray* scalars, double iso, const GridField* field = nullptr);
}
}

#endif
