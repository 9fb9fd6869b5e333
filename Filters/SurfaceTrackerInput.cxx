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
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkTriangleFilter.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surftrack
{
namespace adapter
{
namespace
{
// Copies component 0 of any numeric array into doubles (on vtkSMPTools' threads: the copy of a
// whole grid is a large part of a cheap step); counts non-finite values.
struct CopyToDouble
{
  std::vector<double>& Out;
  vtkIdType NonFinite = 0;
  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto range = vtk::DataArrayTupleRange(array);
    this->Out.resize(range.size());
    double* out = this->Out.data();
    vtkSMPThreadLocal<vtkIdType> bad(0);
    vtkSMPTools::For(0, range.size(), [&](vtkIdType begin, vtkIdType end) {
      vtkIdType& count = bad.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        const double v = static_cast<double>(range[i][0]);
        count += std::isfinite(v) ? 0 : 1;
        out[i] = v;
      }
    });
    this->NonFinite = 0;
    for (vtkIdType count : bad)
    {
      this->NonFinite += count;
    }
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

// The point array that carries each contour point's grid-edge key through the clean-up.
const char* const EdgeKeyName = "SurfaceTrackerEdgeKey";

// The keys of the grid edges a Flying Edges contour of `field` (a window of the whole grid)
// crosses, in the order of its points: voxel rows (k, j), then the edge axis, then i; an edge is
// crossed when exactly one end has f >= iso (Flying Edges' rule). key = ((k ny + j) 3 + axis) nx
// + i in whole-grid indices. Each key is checked against its point (on the edge, between its
// ends); false when the points are not these edges.
bool EdgeKeys(const GridField& field, double iso, vtkPoints* points, vtkTypeInt64Array* keys)
{
  const auto& whole = field.Dimensions();
  const auto& b = field.WindowBegin();
  const auto& w = field.WindowDimensions();
  const std::vector<double>& f = field.Values();
  auto at = [&](int i, int j, int k) {
    return f[(static_cast<size_t>(k) * w[1] + j) * w[0] + i] >= iso;
  };
  const vtkIdType n = points->GetNumberOfPoints();
  keys->SetNumberOfTuples(n);
  vtkIdType next = 0;
  const Vec3 h = field.Spacing();
  for (int k = 0; k < w[2]; ++k)
  {
    for (int j = 0; j < w[1]; ++j)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        for (int i = 0; i < w[0]; ++i)
        {
          int q[3] = { i, j, k };
          ++q[axis];
          if (q[0] >= w[0] || q[1] >= w[1] || q[2] >= w[2] || at(i, j, k) == at(q[0], q[1], q[2]))
          {
            continue;
          }
          if (next == n)
          {
            return false;
          }
          // The point must lie on this edge (to a tenth of a cell across, within it along).
          double p[3];
          points->GetPoint(next, p);
          const int g[3] = { b[0] + i, b[1] + j, b[2] + k };
          for (int a = 0; a < 3 && std::isfinite(p[0] + p[1] + p[2]); ++a)
          {
            const double u = (p[a] - field.Origin()[a]) / h[a] - g[a];
            const bool ok = a == axis ? (u > -0.1 && u < 1.1) : std::abs(u) < 0.1;
            if (!ok)
            {
              return false;
            }
          }
          const long long row = static_cast<long long>(g[2]) * whole[1] + g[1];
          keys->SetValue(next++, (row * 3 + axis) * whole[0] + g[0]);
        }
      }
    }
  }
  return next == n;
}

// The contour of the field at iso, without the triangles that touch non-finite values; with a
// window of the whole grid, each point carries its edge key (null when they do not match).
vtkSmartPointer<vtkPolyData> Contour(vtkImageData* image, vtkDataArray* scalars, double iso,
  std::vector<std::string>& warnings, const GridField* field = nullptr)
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
  if (field)
  {
    vtkNew<vtkTypeInt64Array> keys;
    keys->SetName(EdgeKeyName);
    if (!EdgeKeys(*field, iso, contour->GetOutput()->GetPoints(), keys))
    {
      return nullptr;
    }
    contour->GetOutput()->GetPointData()->AddArray(keys);
  }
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
  std::vector<long long> cells;
  return TriangleMesh(mesh, points, triangles, cells, dropped);
}

bool TriangleMesh(vtkPolyData* mesh, std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& triangles, std::vector<long long>& cells, vtkIdType& dropped)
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
  cells.clear();
  long long cell = mesh->GetNumberOfVerts() + mesh->GetNumberOfLines() - 1;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    ++cell;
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
    cells.push_back(cell);
  }
  return !triangles.empty();
}

GridField FrameField(vtkImageData* image, vtkDataArray* scalars, std::string& error,
  vtkIdType& nonFinite, const int* wholeExtent, std::vector<double> recycled)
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
  std::vector<double> values = std::move(recycled);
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
  const int* whole = wholeExtent ? wholeExtent : ext;
  Vec3 o(origin[0] + whole[0] * spacing[0], origin[1] + whole[2] * spacing[1],
    origin[2] + whole[4] * spacing[2]);
  if (!(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
  {
    error = "the field grid needs positive spacing";
    return {};
  }
  const Vec3 h(spacing[0], spacing[1], spacing[2]);
  if (!wholeExtent)
  {
    return GridField({ dims[0], dims[1], dims[2] }, o, h, std::move(values));
  }
  std::array<int, 3> wholeDims, begin;
  for (int a = 0; a < 3; ++a)
  {
    wholeDims[a] = whole[2 * a + 1] - whole[2 * a] + 1;
    begin[a] = ext[2 * a] - whole[2 * a];
    if (begin[a] < 0 || begin[a] + dims[a] > wholeDims[a])
    {
      error = "the field's piece lies outside its whole extent";
      return {};
    }
  }
  return GridField(wholeDims, o, h, begin, { dims[0], dims[1], dims[2] }, std::move(values));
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
    << ".." << b[5] << "): they stay as given (Status OUTSIDE_GRID), and topology change leaves "
    << "such a mesh as it is; a larger grid tracks them";
  return s.str();
}

InitialMesh MakeInitialMesh(vtkPolyData* surface, vtkImageData* image, vtkDataArray* scalars,
  double iso, const GridField* field)
{
  InitialMesh m;
  if (surface && (surface->GetNumberOfPoints() == 0 || surface->GetNumberOfCells() == 0))
  {
    m.warnings.emplace_back("the surface input is empty: the output is empty");
    return m;
  }
  vtkSmartPointer<vtkPolyData> mesh =
    surface ? Triangulated(surface, m.warnings) : Contour(image, scalars, iso, m.warnings, field);
  if (field && !surface && !mesh)
  {
    m.warnings.emplace_back("the contour's points do not lie on the crossed grid edges in Flying "
                            "Edges' order: distributed tracking cannot number them");
    m.unnumbered = true;
    return m;
  }
  vtkIdType dropped = 0;
  const bool hasTriangles = TriangleMesh(mesh, m.points, m.triangles, m.cells, dropped);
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
  if (field)
  {
    vtkDataArray* keys = mesh->GetPointData()->GetArray(EdgeKeyName);
    m.ids.resize(m.points.size());
    for (size_t i = 0; i < m.points.size(); ++i)
    {
      m.ids[i] = keys ? static_cast<long long>(keys->GetComponent(static_cast<vtkIdType>(i), 0))
                      : static_cast<long long>(i);
    }
    if (keys)
    {
      mesh->GetPointData()->RemoveArray(EdgeKeyName);
    }
  }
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
