#include "vtkSurfaceMeshMeasures.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include "MeshQuality.h"
#include "SurfaceTrackerInput.h"

#include <cmath>

vtkStandardNewMacro(vtkSurfaceMeshMeasures);

namespace
{
bool Triangles(vtkPolyData* mesh, std::vector<surftrack::Vec3>& points,
  std::vector<std::array<int, 3>>& triangles)
{
  vtkIdType dropped = 0;
  return mesh && surftrack::adapter::TriangleMesh(mesh, points, triangles, dropped);
}
}

void vtkSurfaceMeshMeasures::MeasureQuality(vtkPolyData* mesh, double quality[5])
{
  std::vector<surftrack::Vec3> p;
  std::vector<std::array<int, 3>> t;
  const surftrack::MeshQuality q =
    Triangles(mesh, p, t) ? surftrack::MeasureQuality(p, t) : surftrack::MeshQuality();
  const double values[5] = { q.minAngleMin, q.minAngleP1, q.edgeP1, q.edgeMedian, q.edgeP99 };
  std::copy(values, values + 5, quality);
}

int vtkSurfaceMeshMeasures::CountComponents(vtkPolyData* mesh)
{
  std::vector<surftrack::Vec3> p;
  std::vector<std::array<int, 3>> t;
  return Triangles(mesh, p, t) ? surftrack::CountComponents(p.size(), t) : 0;
}

vtkIdType vtkSurfaceMeshMeasures::CountSelfIntersections(vtkPolyData* mesh, double cell)
{
  std::vector<surftrack::Vec3> p;
  std::vector<std::array<int, 3>> t;
  if (!Triangles(mesh, p, t))
  {
    return 0;
  }
  if (!(cell > 0.0))
  {
    cell = 2.0 * surftrack::MeasureQuality(p, t).edgeMedian;
  }
  if (!(cell > 0.0))
  {
    return 0;
  }
  return static_cast<vtkIdType>(surftrack::SelfIntersections(p, t, cell, 100000).size());
}

bool vtkSurfaceMeshMeasures::Distances(
  vtkPointSet* from, vtkPolyData* surface, vtkDoubleArray* distances)
{
  distances->SetNumberOfTuples(0);
  if (!from || !surface || surface->GetNumberOfCells() == 0)
  {
    return false;
  }
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  const vtkIdType n = from->GetNumberOfPoints();
  distances->SetNumberOfComponents(1);
  distances->SetNumberOfTuples(n);
  // Serial: the locator's closest-point query keeps its scratch cell in the locator.
  double closest[3], d2;
  vtkIdType cellId;
  int subId;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    from->GetPoint(i, x);
    locator->FindClosestPoint(x, closest, cellId, subId, d2);
    distances->SetValue(i, std::sqrt(d2));
  }
  return true;
}

void vtkSurfaceMeshMeasures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
