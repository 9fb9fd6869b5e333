/**
 * @class   vtkSurfaceMeshMeasures
 * @brief   figures of a triangle mesh for judging a tracked surface: quality, components,
 *          self-intersections, distances to another surface
 *
 * Static functions on a vtkPolyData's triangles (other cells are ignored), the measures the
 * remeshing targets are stated in (Examples/RESULTS.md):
 * - MeasureQuality: the smallest triangle angle (minimum and 1st percentile, degrees) and the
 *   edge lengths' 1st percentile, median and 99th percentile;
 * - CountComponents: connected components (vertices joined by edges);
 * - CountSelfIntersections: pairs of triangles that share no vertex and intersect (a uniform grid
 *   over the triangles' boxes, then a separating-axis test per pair);
 * - Distances: each point of one data set's distance to the triangles of another
 *   (vtkStaticCellLocator), e.g. a fresh contour's points to the tracked mesh (coverage) and back.
 *
 * @sa vtkSurfaceTracker
 */
#ifndef vtkSurfaceMeshMeasures_h
#define vtkSurfaceMeshMeasures_h

#include "SurfaceTrackingFiltersModule.h" // For export macro
#include "vtkObject.h"

class vtkDoubleArray;
class vtkPointSet;
class vtkPolyData;

class SURFACETRACKINGFILTERS_EXPORT vtkSurfaceMeshMeasures : public vtkObject
{
public:
  static vtkSurfaceMeshMeasures* New();
  vtkTypeMacro(vtkSurfaceMeshMeasures, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// quality = { smallest angle, 1st percentile of the triangles' smallest angles (degrees),
  /// edge length 1st percentile, median, 99th percentile }; zeros for no triangle.
  static void MeasureQuality(vtkPolyData* mesh, double quality[5]);

  /// Connected components of the triangles.
  static int CountComponents(vtkPolyData* mesh);

  /// Pairs of intersecting triangles that share no vertex (at most 100000 are counted). cell:
  /// the grid's cell size; 0 takes twice the median edge length.
  static vtkIdType CountSelfIntersections(vtkPolyData* mesh, double cell = 0.0);

  /// distances (resized to the points of `from`): each point's distance to the triangles of
  /// `surface`. False (distances empty) when the surface has no cell.
  static bool Distances(vtkPointSet* from, vtkPolyData* surface, vtkDoubleArray* distances);

protected:
  vtkSurfaceMeshMeasures() = default;
  ~vtkSurfaceMeshMeasures() override = default;

private:
  vtkSurfaceMeshMeasures(const vtkSurfaceMeshMeasures&) = delete;
  void operator=(const vtkSurfaceMeshMeasures&) = delete;
};

#endif
