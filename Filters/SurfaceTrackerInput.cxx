#include "SurfaceTrackerInput.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArrayRange.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surftrack
{
namespace adapter
{
namespace
{
// Copies component 0 of any numeric array into doubles; counts non-finite values.
struct CopyToDouble
{
  std::vector<double>& Out;
  vtkIdType NonFinite = 0;
  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto range = vtk::DataArrayTupleRange(array);
    this->Out.resize(range.size());
    vtkIdType bad = 0;
    vtkIdType i = 0;
    for (const auto tuple : range)
    {
      const double v = static_cast<double>(tuple[0]);
      bad += std::isfinite(v) ? 0 : 1;
      this->Out[i++] = v;
    }
    this->NonFinite = bad;
  }
};

// The triangles of a polydata (3-point cells; those with point ids out of range are counted
// in dropped); false when there are none.

// The mesh without the triangles that use non-finite points, and without unused points.
vtkSmartPointer<vtkPolyData> WithoutNonFinitePoints(vtkPolyData* mesh)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  std::vector<bool> finite(np);
  bool all = true;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    finite[i] = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    all = all && finite[i];
  }
  if (all)
  {
    return mesh;
  }
  vtkNew<vtkCellArray> kept;
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (std::all_of(ids, ids + npts, [&](vtkIdType id) { return finite[id]; }))
    {
      kept->InsertNextCell(npts, ids);
    }
  }
  vtkNew<vtkPolyData> filtered;
  filtered->SetPoints(mesh->GetPoints());
  filtered->GetPointData()->PassData(mesh->GetPointData());
  filtered->SetPolys(kept);
  vtkNew<vtkCleanPolyData> clean; // drops the unused points, merges nothing
  clean->SetInputData(filtered);
  clean->PointMergingOff();
  clean->Update();
  return clean->GetOutput();
}

// The surface input with triangles only, and what was changed.
vtkSmartPointer<vtkPolyData> Triangulated(vtkPolyData* surface, std::vector<std::string>& warnings)
{
  const bool polygons =
    surface->GetNumberOfPolys() > 0 && surface->GetPolys()->IsHomogeneous() != 3;
  const bool onlyTriangles = surface->GetNumberOfVerts() == 0 && surface->GetNumberOfLines() == 0 &&
    surface->GetNumberOfStrips() == 0 && !polygons;
  if (onlyTriangles)
  {
    return surface;
  }
  if (surface->GetNumberOfVerts() || surface->GetNumberOfLines())
  {
    warnings.emplace_back("the surface input has vertex or line cells: they are dropped");
  }
  if (surface->GetNumberOfStrips() || polygons)
  {
    warnings.emplace_back("the surface input has polygons or strips: they are triangulated");
  }
  vtkNew<vtkTriangleFilter> tri;
  tri->SetInputData(surface);
  tri->PassVertsOff();
  tri->PassLinesOff();
  tri->Update();
  return tri->GetOutput();
}

// The contour of the field at iso, without the triangles that touch non-finite values.
vtkSmartPointer<vtkPolyData> Contour(
  vtkImageData* image, vtkDataArray* scalars, double iso, std::vector<std::string>& warnings)
{
  vtkNew<vtkImageData> copy;
  copy->ShallowCopy(image);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(copy);
  contour->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, scalars->GetName());
  contour->SetValue(0, iso);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> mesh = WithoutNonFinitePoints(contour->GetOutput());
  if (mesh->GetNumberOfPoints() != contour->GetOutput()->GetNumberOfPoints())
  {
    warnings.emplace_back("the contour of the first frame crosses non-finite field values: its "
                          "triangles there are dropped");
  }
  return mesh;
}
}

bool TriangleMesh(vtkPolyData* mesh, std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& triangles, vtkIdType& dropped)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  points.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    points[i] = Vec3(p[0], p[1], p[2]);
  }
  triangles.clear();
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  dropped = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts != 3)
    {
      continue;
    }
    if (std::any_of(ids, ids + 3, [&](vtkIdType id) { return id < 0 || id >= np; }))
    {
      ++dropped;
      continue;
    }
    triangles.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  return !triangles.empty();
}

GridField FrameField(
  vtkImageData* image, vtkDataArray* scalars, std::string& error, vtkIdType& nonFinite)
{
  nonFinite = 0;
  if (!image || !scalars)
  {
    error = "the field input has no point scalars to track (set the array with "
            "SetInputArrayToProcess, or make one active)";
    return {};
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    error = std::string("the field array '") + (scalars->GetName() ? scalars->GetName() : "") +
      "' has " + std::to_string(scalars->GetNumberOfComponents()) + " components; it needs 1";
    return {};
  }
  vtkMatrix3x3* dir = image->GetDirectionMatrix();
  if (dir && !dir->IsIdentity())
  {
    error = "oriented images (non-identity direction matrix) are not supported";
    return {};
  }
  int dims[3];
  image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < surftrack::StencilSize)
    {
      error = "the field grid needs at least 6 points along each axis";
      return {};
    }
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error = std::string("the field array '") + (scalars->GetName() ? scalars->GetName() : "") +
      "' has " + std::to_string(scalars->GetNumberOfTuples()) + " values for " +
      std::to_string(image->GetNumberOfPoints()) + " grid points (point scalars are needed)";
    return {};
  }
  std::vector<double> values;
  CopyToDouble copy{ values };
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, copy))
  {
    copy(scalars);
  }
  nonFinite = copy.NonFinite;
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const int* ext = image->GetExtent();
  Vec3 o(origin[0] + ext[0] * spacing[0], origin[1] + ext[2] * spacing[1],
    origin[2] + ext[4] * spacing[2]);
  if (!(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
  {
    error = "the field grid needs positive spacing";
    return {};
  }
  return GridField(
    { dims[0], dims[1], dims[2] }, o, Vec3(spacing[0], spacing[1], spacing[2]), std::move(values));
}

std::string MissingArray(vtkImageData* image, const char* name)
{
  if (!name)
  {
    return std::string();
  }
  std::string names;
  vtkPointData* pd = image->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    if (pd->GetArray(a) && pd->GetArrayName(a))
    {
      names += std::string(names.empty() ? "" : ", ") + "'" + pd->GetArrayName(a) + "'";
    }
  }
  return std::string("the field input has no numeric array named '") + name +
    "' (the array to track, SetInputArrayToProcess); " +
    (names.empty() ? std::string("it has no numeric point arrays")
                   : "its numeric point arrays: " + names);
}

std::string OutsideGridWarning(vtkImageData* image, std::size_t outside, std::size_t total)
{
  double b[6];
  image->GetBounds(b);
  std::ostringstream s;
  s << outside << " of the " << total << " vertices of the surface input lie outside the field's "
    << "grid (bounds " << b[0] << ".." << b[1] << ", " << b[2] << ".." << b[3] << ", " << b[4]
    << ".." << b[5] << "): they stay as given (Status OUTSIDE_GRID); a larger grid tracks them";
  return s.str();
}

InitialMesh MakeInitialMesh(
  vtkPolyData* surface, vtkImageData* image, vtkDataArray* scalars, double iso)
{
  InitialMesh m;
  if (surface && (surface->GetNumberOfPoints() == 0 || surface->GetNumberOfCells() == 0))
  {
    m.warnings.emplace_back("the surface input is empty: the output is empty");
    return m;
  }
  vtkSmartPointer<vtkPolyData> mesh =
    surface ? Triangulated(surface, m.warnings) : Contour(image, scalars, iso, m.warnings);
  vtkIdType dropped = 0;
  const bool hasTriangles = TriangleMesh(mesh, m.points, m.triangles, dropped);
  if (dropped > 0)
  {
    m.warnings.push_back(std::to_string(dropped) +
      " triangles of the surface input refer to points that do not exist: they are ignored");
  }
  if (!hasTriangles)
  {
    m.warnings.emplace_back(
      std::string(surface ? "the surface input has no triangles"
                          : "the first frame has no surface at the iso value") +
      ": the output is empty");
    m.points.clear();
    return m;
  }
  m.mesh = mesh;
  const auto nonFinite =
    std::count_if(m.points.begin(), m.points.end(), [](const Vec3& x) { return !x.allFinite(); });
  if (nonFinite > 0)
  {
    m.warnings.push_back(std::to_string(nonFinite) +
      " points of the surface input have non-finite coordinates: they stay as given (Status "
      "DEGENERATE)");
  }
  return m;
}
}
}
