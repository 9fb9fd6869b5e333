// SurfaceTracking: what vtkSurfaceTracker hands to the core for remeshing and topology change,
// and how it comes back: the input mesh's arrays as the core's channels (MeshAttributes) and
// back in their own types, and the core's RegionContour on vtkFlyingEdges3D.
//
// Private to the module (not installed, not wrapped).
#ifndef SurfaceTrackerRemeshing_h
#define SurfaceTrackerRemeshing_h

#include "MeshTracker.h"

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkDataSetAttributes;
class vtkPoints;
class vtkPolyData;

namespace surftrack
{
namespace adapter
{
/// The input mesh's point and cell arrays as the core carries them.
struct CarriedArrays
{
  /// The input's point and cell arrays without tuples: names, types, components, roles.
  vtkSmartPointer<vtkPolyData> prototype;
  /// Arrays that cannot be carried (not numeric, e.g. strings), by name.
  std::vector<std::string> dropped;
};

/// The name of the point array of persistent vertex ids (input and output).
constexpr const char* TrackedPointIdName = "TrackedPointId";

/// Every numeric point and cell array of `mesh` as a channel (floating-point arrays Linear,
/// integer ones Nearest: copied, never blended), then the input positions (#V, for Displacement)
/// as a last Linear point channel (the remeshed start's points once remeshed: startPositions). A
/// one-component integer point array TrackedPointId gives the ids (and is not a channel).
MeshAttributes CarryArrays(
  vtkPolyData* mesh, const std::vector<Vec3>& inputPoints, CarriedArrays& carried);

/// Channels (each n tuples) back as arrays of the prototype's names, types and roles, added
/// to `to`.
void Restore(const std::vector<Channel>& channels, vtkDataSetAttributes* prototype, vtkIdType n,
  vtkDataSetAttributes* to);

/// The point array TrackedPointId of `ids`, added to `output`'s point data, and the field data
/// counts of each tracked frame (`changes`, the start first) as AddChangeArrays gives them.
void AddChangeArrays(
  const std::vector<std::int64_t>& ids, const std::vector<MeshChanges>& changes, vtkPolyData* output);

/// Double-precision vtkPoints of `X`.
vtkSmartPointer<vtkPoints> MakePoints(const std::vector<Vec3>& X);

/// The tracker's mesh as `output`: its points, its triangles, and the carried arrays in their
/// own types and roles; the input positions carried along (interpolated on new vertices) in
/// `inputPoints`, for Displacement.
void RemeshedOutput(const MeshTracker& tracker, const CarriedArrays& carried, vtkPolyData* output,
  std::vector<Vec3>& inputPoints);

/// The point array TrackedPointId (the tracker's persistent ids) and the field data counts of
/// each tracked frame (`changes`, the start first): RemeshSplits, RemeshCollapses, RemeshFlips,
/// TopologyEvents, TopologyFallbacks, and TopologyDetections (2 components: triangles off the
/// surface, uncovered cells of the field's surface).
void AddChangeArrays(
  const MeshTracker& tracker, const std::vector<MeshChanges>& changes, vtkPolyData* output);

/// A warning when the step's remeshing stopped splitting at the tracker's vertex cap
/// (MeshTracker's VertexCap: the surface grew 8-fold, or the mesh folds onto itself); else empty.
std::string CapWarning(const MeshChanges& changes, double time);

/// The core's RegionContour: vtkFlyingEdges3D on the block `extent` of the field's grid (a
/// vtkImageData viewing the field's values, no copy; vtkExtractVOI for a block), without the
/// triangles that touch a non-finite value.
void ContourRegion(const GridField& field, double iso, const std::array<int, 6>& extent,
  std::vector<Vec3>& points, std::vector<std::array<int, 3>>& triangles);
}
}

#endif
