#include "SurfaceTrackerRemeshing.h"

#include "SurfaceTrackerInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExtractVOI.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>

namespace surftrack
{
namespace adapter
{
namespace
{
// The numeric arrays of `from` as channels (and empty copies in `prototype`), in order; the
// others named in `dropped`. `skip` is not carried.
std::vector<Channel> Channels(vtkDataSetAttributes* from, vtkDataSetAttributes* prototype,
  std::vector<std::string>& dropped, const char* skip)
{
  std::vector<Channel> channels;
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* abstract = from->GetAbstractArray(a);
    vtkDataArray* array = vtkDataArray::SafeDownCast(abstract);
    const char* name = abstract->GetName() ? abstract->GetName() : "";
    if (!array)
    {
      dropped.emplace_back(name);
      continue;
    }
    if (skip && std::string(name) == skip)
    {
      continue;
    }
    Channel c;
    c.name = name;
    c.components = array->GetNumberOfComponents();
    const int type = array->GetDataType();
    c.mode = (type == VTK_FLOAT || type == VTK_DOUBLE) ? ChannelMode::Linear : ChannelMode::Nearest;
    const vtkIdType n = array->GetNumberOfTuples();
    c.values.resize(static_cast<size_t>(n) * c.components);
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int k = 0; k < c.components; ++k)
      {
        c.values[i * c.components + k] = array->GetComponent(i, k);
      }
    }
    channels.push_back(std::move(c));
    vtkSmartPointer<vtkDataArray> empty = vtk::TakeSmartPointer(array->NewInstance());
    empty->SetName(array->GetName());
    empty->SetNumberOfComponents(array->GetNumberOfComponents());
    const int role = from->IsArrayAnAttribute(a);
    const int index = prototype->AddArray(empty);
    if (role >= 0)
    {
      prototype->SetActiveAttribute(index, role);
    }
  }
  return channels;
}
}

// The channels (as many as the prototype's arrays, in order) as arrays of the prototype's types.
void Restore(const std::vector<Channel>& channels, vtkDataSetAttributes* prototype, vtkIdType n,
  vtkDataSetAttributes* to)
{
  for (int a = 0; a < prototype->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* like = prototype->GetArray(a);
    vtkSmartPointer<vtkDataArray> out = vtk::TakeSmartPointer(like->NewInstance());
    out->SetName(like->GetName());
    const int m = like->GetNumberOfComponents();
    out->SetNumberOfComponents(m);
    out->SetNumberOfTuples(n);
    const std::vector<double>& v = channels[a].values;
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (int k = 0; k < m; ++k)
      {
        out->SetComponent(i, k, v[i * m + k]);
      }
    }
    const int index = to->AddArray(out);
    const int role = prototype->IsArrayAnAttribute(a);
    if (role >= 0)
    {
      to->SetActiveAttribute(index, role);
    }
  }
}

MeshAttributes CarryArrays(
  vtkPolyData* mesh, const std::vector<Vec3>& inputPoints, CarriedArrays& carried)
{
  carried.prototype = vtkSmartPointer<vtkPolyData>::New();
  carried.dropped.clear();
  MeshAttributes attributes;
  vtkPointData* pd = mesh->GetPointData();
  vtkDataArray* ids = pd->GetArray(TrackedPointIdName);
  const bool haveIds = ids && ids->GetNumberOfComponents() == 1 &&
    ids->GetDataType() != VTK_FLOAT && ids->GetDataType() != VTK_DOUBLE &&
    ids->GetNumberOfTuples() == static_cast<vtkIdType>(inputPoints.size());
  if (haveIds)
  {
    attributes.ids.resize(inputPoints.size());
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      attributes.ids[i] = static_cast<std::int64_t>(ids->GetComponent(i, 0));
    }
    std::vector<std::int64_t> sorted = attributes.ids;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      attributes.ids.clear(); // not ids if repeated: fresh ones
    }
  }
  attributes.point = Channels(
    pd, carried.prototype->GetPointData(), carried.dropped, haveIds ? TrackedPointIdName : nullptr);
  attributes.cell =
    Channels(mesh->GetCellData(), carried.prototype->GetCellData(), carried.dropped, nullptr);
  Channel input{ "input position", 3, ChannelMode::Linear, {} };
  input.values.reserve(3 * inputPoints.size());
  for (const Vec3& x : inputPoints)
  {
    input.values.insert(input.values.end(), x.data(), x.data() + 3);
  }
  attributes.point.push_back(std::move(input));
  attributes.startPositions = static_cast<int>(attributes.point.size()) - 1;
  return attributes;
}

vtkSmartPointer<vtkPoints> MakePoints(const std::vector<Vec3>& X)
{
  const vtkIdType n = static_cast<vtkIdType>(X.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, X[i].data());
  }
  return points;
}

void RemeshedOutput(const MeshTracker& tracker, const CarriedArrays& carried, vtkPolyData* output,
  std::vector<Vec3>& inputPoints)
{
  output->Initialize();
  const std::vector<Vec3>& X = tracker.Points();
  const vtkIdType n = static_cast<vtkIdType>(X.size());
  output->SetPoints(MakePoints(X));
  vtkNew<vtkCellArray> polys;
  const auto& T = tracker.Triangles();
  polys->AllocateExact(static_cast<vtkIdType>(T.size()), 3 * static_cast<vtkIdType>(T.size()));
  for (const auto& t : T)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);

  const MeshAttributes& a = tracker.Attributes();
  Restore(a.point, carried.prototype->GetPointData(), n, output->GetPointData());
  Restore(a.cell, carried.prototype->GetCellData(), static_cast<vtkIdType>(T.size()),
    output->GetCellData());
  const std::vector<double>& input = a.point.back().values; // CarryArrays' last channel
  inputPoints.resize(X.size());
  for (size_t i = 0; i < X.size(); ++i)
  {
    inputPoints[i] = Vec3(input[3 * i], input[3 * i + 1], input[3 * i + 2]);
  }
}

void AddChangeArrays(
  const MeshTracker& tracker, const std::vector<MeshChanges>& changes, vtkPolyData* output)
{
  AddChangeArrays(tracker.Attributes().ids, changes, output);
}

void AddChangeArrays(
  const std::vector<std::int64_t>& id, const std::vector<MeshChanges>& changes, vtkPolyData* output)
{
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName(TrackedPointIdName);
  ids->SetNumberOfTuples(static_cast<vtkIdType>(id.size()));
  for (size_t i = 0; i < id.size(); ++i)
  {
    ids->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(id[i]));
  }
  output->GetPointData()->AddArray(ids);
  const auto add = [&](const char* name, long MeshChanges::*count) {
    vtkNew<vtkIdTypeArray> a;
    a->SetName(name);
    for (const MeshChanges& c : changes)
    {
      a->InsertNextValue(c.*count);
    }
    output->GetFieldData()->AddArray(a);
  };
  add("RemeshSplits", &MeshChanges::splits);
  add("RemeshCollapses", &MeshChanges::collapses);
  add("RemeshFlips", &MeshChanges::flips);
  add("TopologyEvents", &MeshChanges::topologyEvents);
  add("TopologyFallbacks", &MeshChanges::globalReplacements);
  vtkNew<vtkIdTypeArray> found;
  found->SetName("TopologyDetections");
  found->SetNumberOfComponents(2);
  const char* names[2] = { "off surface", "uncovered" };
  for (int k = 0; k < 2; ++k)
  {
    found->SetComponentName(k, names[k]);
  }
  for (const MeshChanges& c : changes)
  {
    const vtkIdType tuple[2] = { c.detections[0], c.detections[1] };
    found->InsertNextTypedTuple(tuple);
  }
  output->GetFieldData()->AddArray(found);
}

std::string CapWarning(const MeshChanges& changes, double time)
{
  if (changes.cappedSplits == 0)
  {
    return std::string();
  }
  return "remeshing at time " + std::to_string(time) + " left " +
    std::to_string(changes.cappedSplits) +
    " long edges unsplit: the mesh reached its cap of 8 times the start's vertices (the surface "
    "grew that much, or the mesh folds onto itself: TopologyChange replaces such parts)";
}

void ContourRegion(const GridField& field, double iso, const std::array<int, 6>& extent,
  std::vector<Vec3>& points, std::vector<std::array<int, 3>>& triangles)
{
  const auto& d = field.Dimensions();
  vtkNew<vtkImageData> image;
  image->SetDimensions(d[0], d[1], d[2]);
  image->SetOrigin(field.Origin().data());
  image->SetSpacing(field.Spacing().data());
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  // A view of the field's samples (save = 1: VTK does not free them).
  values->SetArray(
    const_cast<double*>(field.Values().data()), static_cast<vtkIdType>(field.Values().size()), 1);
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkExtractVOI> voi;
  voi->SetInputData(image);
  voi->SetVOI(extent[0], extent[1], extent[2], extent[3], extent[4], extent[5]);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputConnection(voi->GetOutputPort());
  contour->SetValue(0, iso);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkIdType dropped = 0;
  TriangleMesh(contour->GetOutput(), points, triangles, dropped);
  triangles.erase(
    std::remove_if(triangles.begin(), triangles.end(),
      [&](const std::array<int, 3>& t) {
        return !(points[t[0]].allFinite() && points[t[1]].allFinite() && points[t[2]].allFinite());
      }),
    triangles.end());
}
}
}
