// Helpers of the C++ robustness drivers: a temporal image source from a C++ function, a message
// log for a VTK object's errors and warnings, meshes built by hand (only the modules the project
// already finds), and the invariants every vtkSurfaceTracker output must satisfy (the same as
// Testing/Robustness/robustness_utils.py): finite points (except the given mesh's own non-finite
// points, Status 2) and arrays, the tracker's arrays with one tuple per point, Status in
// {0, 1, 2, 3}, and every point and cell array of the given mesh still there.
#ifndef SurfaceTracking_RobustnessTestUtilities_h
#define SurfaceTracking_RobustnessTestUtilities_h

#include "TemporalImageSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace robustness
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Outputs checked by CheckOutput().
inline int& Checked()
{
  static int checked = 0;
  return checked;
}

/// Records (and prints) a failure of the current case when cond is false.
inline bool Check(bool cond, const std::string& what)
{
  if (!cond)
  {
    ++Failures();
    std::printf("FAIL: %s\n", what.c_str());
  }
  return cond;
}

/// A temporal vtkImageData source (the programs' TemporalImageSource, Examples/common): point
/// scalars "f" = Function(x, y, z, t) (stored as ScalarType), on Dimensions/Origin/Spacing,
/// optionally changed per time by Geometry(t); the times are SetTimeSteps' (0, 0.1, 0.2 unless
/// set).
class FunctionSource : public surftrack_common::TemporalImageSource
{
public:
  static FunctionSource* New();
  vtkTypeMacro(FunctionSource, surftrack_common::TemporalImageSource);

  std::function<double(double, double, double, double)> Function;
  std::function<void(double t, std::array<int, 3>&, std::array<double, 3>&, std::array<double, 3>&)>
    Geometry;
  std::array<int, 3> Dimensions{ { 32, 32, 32 } };
  std::array<double, 3> Origin{ { -1.0, -1.0, -1.0 } };
  std::array<double, 3> Spacing{ { 2.0 / 31, 2.0 / 31, 2.0 / 31 } };
  int ScalarType = VTK_DOUBLE;

protected:
  FunctionSource()
  {
    this->SetTimeSteps({ 0.0, 0.1, 0.2 });
    this->SetGridFunction([this](vtkInformation* info) {
      const std::vector<double>& times = this->GetTimeSteps();
      std::array<int, 3> d;
      std::array<double, 3> o, s;
      this->GeometryAt(times.empty() ? 0.0 : times[0], d, o, s);
      info->Set(
        vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1);
      info->Set(vtkDataObject::ORIGIN(), o.data(), 3);
      info->Set(vtkDataObject::SPACING(), s.data(), 3);
      vtkDataObject::SetPointDataActiveScalarInfo(info, this->ScalarType, 1);
      return std::string();
    });
    this->SetFrameFunction([this](std::size_t, double t, vtkImageData* image) {
      this->Sample(t, image);
      return std::string();
    });
  }

  void GeometryAt(
    double t, std::array<int, 3>& d, std::array<double, 3>& o, std::array<double, 3>& s) const
  {
    d = this->Dimensions;
    o = this->Origin;
    s = this->Spacing;
    if (this->Geometry)
    {
      this->Geometry(t, d, o, s);
    }
  }

  void Sample(double t, vtkImageData* image) const
  {
    std::array<int, 3> d;
    std::array<double, 3> o, s;
    this->GeometryAt(t, d, o, s);
    image->SetDimensions(d.data());
    image->SetOrigin(o.data());
    image->SetSpacing(s.data());
    vtkSmartPointer<vtkDataArray> values =
      vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(this->ScalarType));
    values->SetName("f");
    values->SetNumberOfTuples(static_cast<vtkIdType>(d[0]) * d[1] * d[2]);
    vtkIdType i = 0;
    for (int k = 0; k < d[2]; ++k)
    {
      for (int j = 0; j < d[1]; ++j)
      {
        for (int l = 0; l < d[0]; ++l)
        {
          values->SetTuple1(
            i++, this->Function(o[0] + l * s[0], o[1] + j * s[1], o[2] + k * s[2], t));
        }
      }
    }
    image->GetPointData()->SetScalars(values);
  }

private:
  FunctionSource(const FunctionSource&) = delete;
  void operator=(const FunctionSource&) = delete;
};
vtkStandardNewMacro(FunctionSource);

/// The paper's metaball f = (1 - r^2)^3 - T inside r < 1 (radius 1), -T outside, centre
/// (cx(t), 0, 0).
inline std::function<double(double, double, double, double)> Ball(
  std::function<double(double)> cx, double threshold = 0.3)
{
  return [=](double x, double y, double z, double t) {
    const double dx = x - cx(t);
    const double r2 = dx * dx + y * y + z * z;
    return (r2 < 1.0 ? (1.0 - r2) * (1.0 - r2) * (1.0 - r2) : 0.0) - threshold;
  };
}

/// Collects the error and warning events of a VTK object (and keeps them off stderr).
class MessageLog : public vtkCommand
{
public:
  static MessageLog* New() { return new MessageLog; }
  std::vector<std::string> Errors, Warnings;
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    const std::string text = data ? static_cast<const char*>(data) : "";
    (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(text);
  }
  bool Has(const std::vector<std::string>& messages, const std::string& words) const
  {
    for (const auto& m : messages)
    {
      if (m.find(words) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }
};

/// Adds the int point array "InPointLabel" and the 2-component double cell array
/// "InCellLabel" (values = ids), whose pass-through CheckOutput() checks.
inline void Label(vtkPolyData* mesh)
{
  vtkNew<vtkIntArray> p;
  p->SetName("InPointLabel");
  p->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    p->SetValue(i, static_cast<int>(i));
  }
  mesh->GetPointData()->AddArray(p);
  vtkNew<vtkDoubleArray> c;
  c->SetName("InCellLabel");
  c->SetNumberOfComponents(2);
  c->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType i = 0; i < mesh->GetNumberOfCells(); ++i)
  {
    c->SetTuple2(i, static_cast<double>(i), -static_cast<double>(i));
  }
  mesh->GetCellData()->AddArray(c);
}

/// A UV sphere of triangles (rings x segments, poles included), labelled.
inline vtkSmartPointer<vtkPolyData> Sphere(
  const std::array<double, 3>& c, double radius, int rings = 12, int segments = 16)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->InsertNextPoint(c[0], c[1], c[2] + radius);
  for (int r = 1; r < rings; ++r)
  {
    const double th = M_PI * r / rings;
    for (int s = 0; s < segments; ++s)
    {
      const double ph = 2 * M_PI * s / segments;
      pts->InsertNextPoint(c[0] + radius * std::sin(th) * std::cos(ph),
        c[1] + radius * std::sin(th) * std::sin(ph), c[2] + radius * std::cos(th));
    }
  }
  const vtkIdType south = pts->InsertNextPoint(c[0], c[1], c[2] - radius);
  vtkNew<vtkCellArray> polys;
  auto id = [&](int r, int s) {
    return static_cast<vtkIdType>(1 + (r - 1) * segments + s % segments);
  };
  for (int s = 0; s < segments; ++s)
  {
    const vtkIdType top[3] = { 0, id(1, s), id(1, s + 1) };
    polys->InsertNextCell(3, top);
    const vtkIdType bottom[3] = { south, id(rings - 1, s + 1), id(rings - 1, s) };
    polys->InsertNextCell(3, bottom);
    for (int r = 1; r < rings - 1; ++r)
    {
      const vtkIdType a[3] = { id(r, s), id(r + 1, s), id(r + 1, s + 1) };
      const vtkIdType b[3] = { id(r, s), id(r + 1, s + 1), id(r, s + 1) };
      polys->InsertNextCell(3, a);
      polys->InsertNextCell(3, b);
    }
  }
  mesh->SetPoints(pts);
  mesh->SetPolys(polys);
  Label(mesh);
  return mesh;
}

/// Checks the invariants on a tracker output (mesh: the given mesh, or null); prints and counts
/// failures, prefixed by the case name. Returns the Status counts (index 0..3; [4]: other).
inline std::array<vtkIdType, 5> CheckOutput(
  const std::string& name, vtkPolyData* out, vtkPolyData* mesh, bool emptyOk)
{
  std::array<vtkIdType, 5> counts{};
  ++Checked();
  const vtkIdType n = out->GetNumberOfPoints();
  if (n == 0)
  {
    Check(emptyOk, name + ": empty output");
    return counts;
  }
  vtkPointData* pd = out->GetPointData();
  const char* names[] = { "Velocity", "NormalSpeed", "Residual", "Determinacy", "SurfaceDistance",
    "FairingDisplacement", "Displacement", "Status" };
  const int comps[] = { 3, 1, 1, 1, 1, 1, 3, 1 };
  for (int a = 0; a < 8; ++a)
  {
    vtkDataArray* array = pd->GetArray(names[a]);
    if (Check(array != nullptr, name + ": output array " + names[a] + " missing"))
    {
      Check(array->GetNumberOfTuples() == n && array->GetNumberOfComponents() == comps[a],
        name + ": output array " + names[a] + " has the wrong shape");
    }
  }
  vtkDataArray* status = pd->GetArray("Status");
  const bool sameMesh = mesh && mesh->GetNumberOfPoints() == n;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const int s = status ? static_cast<int>(status->GetTuple1(i)) : 4;
    ++counts[(s >= 0 && s <= 3) ? s : 4];
    double x[3];
    out->GetPoint(i, x);
    const bool finite = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
    bool givenBad = false;
    if (sameMesh)
    {
      double y[3];
      mesh->GetPoint(i, y);
      givenBad = !(std::isfinite(y[0]) && std::isfinite(y[1]) && std::isfinite(y[2]));
    }
    if (!finite && !(givenBad && s == 2))
    {
      Check(false, name + ": non-finite output point " + std::to_string(i));
      break;
    }
  }
  Check(counts[4] == 0, name + ": Status values outside {0,1,2,3}");
  for (vtkFieldData* data : { static_cast<vtkFieldData*>(out->GetPointData()),
         static_cast<vtkFieldData*>(out->GetCellData()), out->GetFieldData() })
  {
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = data->GetArray(a);
      if (!array)
      {
        continue;
      }
      // SurfaceDistance is NaN where it cannot be computed (never +-inf).
      const bool distance = data == out->GetPointData() && array->GetName() &&
        std::string(array->GetName()) == "SurfaceDistance";
      bool finite = true;
      for (vtkIdType v = 0; v < array->GetNumberOfValues() && finite; ++v)
      {
        const double value = array->GetComponent(
          v / array->GetNumberOfComponents(), static_cast<int>(v % array->GetNumberOfComponents()));
        finite = std::isfinite(value) || (distance && std::isnan(value));
      }
      Check(finite, name + ": non-finite values in array " + array->GetName());
    }
  }
  if (mesh)
  {
    for (auto pair : { std::make_pair(static_cast<vtkFieldData*>(mesh->GetPointData()),
                         static_cast<vtkFieldData*>(out->GetPointData())),
           std::make_pair(static_cast<vtkFieldData*>(mesh->GetCellData()),
             static_cast<vtkFieldData*>(out->GetCellData())) })
    {
      for (int a = 0; a < pair.first->GetNumberOfArrays(); ++a)
      {
        const char* arrayName = pair.first->GetAbstractArray(a)->GetName();
        Check(pair.second->GetAbstractArray(arrayName) != nullptr,
          name + ": input array " + arrayName + " lost");
      }
    }
  }
  return counts;
}

inline double TrackedTime(vtkPolyData* out)
{
  vtkDataArray* a = out->GetFieldData()->GetArray("TrackedTime");
  return a ? a->GetTuple1(0) : NAN;
}
}

#endif
