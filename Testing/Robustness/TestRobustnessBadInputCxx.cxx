// vtkSurfaceTracker on bad input from C++, for the sanitizer job (.ci/sanitize.sh runs it under
// AddressSanitizer + UndefinedBehaviorSanitizer with leak checking): NaN/Inf fields, empty and
// cell-less meshes, meshes off and partly off the grid, vertices leaving the grid, constant
// fields, a grid change, bad time steps, non-triangle, degenerate and non-manifold meshes,
// non-finite mesh points, out-of-range point ids, extreme parameters, an iso value outside the
// field's range, with every velocity method. Each case checks the invariants of
// RobustnessTestUtilities.h and its documented message (docs/ROBUSTNESS.md).
//
// Usage: TestRobustnessBadInputCxx
#include "RobustnessTestUtilities.h"

#include "vtkSurfaceTracker.h"

#include <cstring>
#include <limits>

using namespace robustness;

namespace
{
constexpr double Speed = 0.4;
const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();

struct Run
{
  vtkNew<FunctionSource> source;
  vtkNew<vtkSurfaceTracker> tracker;
  vtkNew<MessageLog> log;
  vtkSmartPointer<vtkPolyData> mesh;

  Run()
  {
    this->source->Function = Ball([](double t) { return -0.2 + Speed * t; });
    this->tracker->SetInputConnection(this->source->GetOutputPort());
    this->log->Watch(this->tracker);
    this->log->Watch(this->tracker->GetExecutive());
  }
  void SetMesh(vtkSmartPointer<vtkPolyData> m)
  {
    this->mesh = m;
    this->tracker->SetSurfaceData(m);
  }
  vtkPolyData* Update(double t = 0.2)
  {
    this->tracker->UpdateTimeStep(t);
    return this->tracker->GetOutput();
  }
};

vtkSmartPointer<vtkPolyData> DefaultSphere()
{
  return Sphere({ -0.2, 0.0, 0.0 }, 0.6);
}

double MeanDx(vtkPolyData* out)
{
  vtkDataArray* d = out->GetPointData()->GetArray("Displacement");
  double sum = 0.0;
  for (vtkIdType i = 0; i < d->GetNumberOfTuples(); ++i)
  {
    sum += d->GetComponent(i, 0);
  }
  return d->GetNumberOfTuples() ? sum / d->GetNumberOfTuples() : 0.0;
}

std::string Method(const std::string& name, int method)
{
  return name + " (method " + std::to_string(method) + ")";
}

void NonFiniteField()
{
  for (double bad : { NaN, Inf, -Inf })
  {
    for (int method = 0; method < 4; ++method)
    {
      for (bool given : { true, false })
      {
        Run r;
        const auto ball = r.source->Function;
        r.source->Function = [=](double x, double y, double z, double t) {
          return (x > 0.1 && y > 0.1 && t > 0.05) ? bad : ball(x, y, z, t);
        };
        r.tracker->SetVelocityMethod(method);
        if (given)
        {
          r.SetMesh(DefaultSphere());
        }
        const std::string name = Method(std::string("non-finite field ") + std::to_string(bad) +
            (given ? ", given mesh" : ", contour"),
          method);
        const auto counts = CheckOutput(name, r.Update(), r.mesh, false);
        Check(r.log->Has(r.log->Warnings, "non-finite field values"), name + ": no warning");
        Check(counts[2] > 0 && counts[0] + counts[3] > 0, name + ": expected some Status 2");
      }
    }
  }
  // A whole frame of NaN, then a good one.
  for (int method = 0; method < 4; ++method)
  {
    Run r;
    const auto ball = r.source->Function;
    r.source->Function = [=](double x, double y, double z, double t) {
      return std::abs(t - 0.1) < 1e-9 ? NaN : ball(x, y, z, t);
    };
    r.tracker->SetVelocityMethod(method);
    r.SetMesh(DefaultSphere());
    const std::string name = Method("all-NaN frame", method);
    const auto counts = CheckOutput(name, r.Update(0.1), r.mesh, false);
    Check(counts[2] == r.mesh->GetNumberOfPoints(), name + ": expected all Status 2");
    CheckOutput(name + " then a finite frame", r.Update(0.2), r.mesh, false);
  }
}

void EmptyMeshes()
{
  {
    Run r;
    auto empty = vtkSmartPointer<vtkPolyData>::New();
    Label(empty);
    r.SetMesh(empty);
    CheckOutput("empty mesh", r.Update(), r.mesh, true);
    Check(r.log->Has(r.log->Warnings, "surface input is empty"), "empty mesh: no warning");
  }
  {
    Run r;
    auto mesh = DefaultSphere();
    mesh->SetPolys(vtkNew<vtkCellArray>());
    mesh->GetCellData()->Initialize();
    r.SetMesh(mesh);
    CheckOutput("points without cells", r.Update(), r.mesh, true);
    Check(
      r.log->Has(r.log->Warnings, "surface input is empty"), "points without cells: no warning");
  }
  {
    Run r;
    auto mesh = DefaultSphere();
    vtkNew<vtkCellArray> verts, lines;
    for (vtkIdType i = 0; i + 1 < mesh->GetNumberOfPoints(); ++i)
    {
      verts->InsertNextCell(1, &i);
      const vtkIdType l[2] = { i, i + 1 };
      lines->InsertNextCell(2, l);
    }
    mesh->SetPolys(vtkNew<vtkCellArray>());
    mesh->SetVerts(verts);
    mesh->SetLines(lines);
    mesh->GetCellData()->Initialize();
    Label(mesh);
    r.SetMesh(mesh);
    CheckOutput("only vertices and lines", r.Update(), r.mesh, true);
    Check(r.log->Has(r.log->Warnings, "no triangles"), "only vertices and lines: no warning");
  }
  {
    // No surface in the first frame: the contour is empty.
    Run r;
    r.source->Function = [](double, double, double, double) { return -0.3; };
    CheckOutput("constant field, contour", r.Update(), nullptr, true);
    Check(r.log->Has(r.log->Warnings, "no surface at the iso value"), "constant field: no warning");
  }
}

void OffGridMeshes()
{
  for (int method = 0; method < 4; ++method)
  {
    {
      Run r;
      r.tracker->SetVelocityMethod(method);
      r.SetMesh(Sphere({ 3.0, 0.0, 0.0 }, 0.6));
      const std::string name = Method("mesh outside the grid", method);
      const auto counts = CheckOutput(name, r.Update(), r.mesh, false);
      Check(counts[1] == r.mesh->GetNumberOfPoints(), name + ": expected all Status 1");
    }
    {
      Run r;
      r.source->Function = Ball([](double) { return 0.6; });
      r.tracker->SetVelocityMethod(method);
      r.SetMesh(Sphere({ 0.6, 0.0, 0.0 }, 0.6));
      const std::string name = Method("mesh partly outside the grid", method);
      const auto counts = CheckOutput(name, r.Update(), r.mesh, false);
      Check(counts[1] > 0 && counts[0] + counts[3] > 0, name + ": expected some Status 1");
    }
    {
      Run r;
      std::vector<double> times;
      for (int k = 0; k < 25; ++k)
      {
        times.push_back(0.05 * k);
      }
      r.source->SetTimeSteps(times);
      r.source->Function = Ball([](double t) { return -0.2 + 1.5 * t; });
      r.tracker->SetVelocityMethod(method);
      r.SetMesh(DefaultSphere());
      // The surface leaves the grid: the vertices stay in its box (their moves stop on its
      // faces); once the ball has left there is no surface, and they stop (Status 2).
      const std::string name = Method("the surface leaves the grid", method);
      const auto counts = CheckOutput(name, r.Update(1.2), r.mesh, false);
      Check(counts[1] == 0 && counts[2] > 0, name + ": expected Status 2, none Status 1");
    }
    {
      Run r;
      r.tracker->SetVelocityMethod(method);
      r.SetMesh(Sphere({ -0.2, 0.0, 0.0 }, 0.05));
      const std::string name = Method("mesh far inside the surface", method);
      CheckOutput(name, r.Update(), r.mesh, false);
    }
  }
}

void ConstantFields()
{
  for (int method = 0; method < 4; ++method)
  {
    Run r;
    r.source->Function = [](double, double, double, double) { return 0.25; };
    r.tracker->SetVelocityMethod(method);
    r.SetMesh(DefaultSphere());
    const std::string name = Method("constant field", method);
    const auto counts = CheckOutput(name, r.Update(), r.mesh, false);
    Check(counts[2] == r.mesh->GetNumberOfPoints(), name + ": expected all Status 2");
  }
  for (int method = 0; method < 4; ++method)
  {
    Run r;
    r.tracker->SetVelocityMethod(method);
    r.SetMesh(Sphere({ 0.75, 0.75, 0.6 }, 0.1));
    const std::string name = Method("mesh in the constant region of a metaball", method);
    const auto counts = CheckOutput(name, r.Update(), r.mesh, false);
    Check(counts[2] == r.mesh->GetNumberOfPoints(), name + ": expected all Status 2");
  }
  // A field equal to the iso value everywhere: value and gradient are round-off.
  for (int method = 0; method < 4; ++method)
  {
    Run r;
    r.source->Function = [](double, double, double, double) { return 0.25; };
    r.tracker->SetIsoValue(0.25);
    r.tracker->SetVelocityMethod(method);
    r.SetMesh(DefaultSphere());
    const std::string name = Method("constant field equal to the iso value", method);
    const auto counts = CheckOutput(name, r.Update(), r.mesh, false);
    Check(counts[2] == r.mesh->GetNumberOfPoints(), name + ": expected all Status 2");
  }
  // An iso value above the field's maximum: no surface; a warning, and no vertex "tracked".
  {
    Run r;
    r.tracker->SetIsoValue(5.0);
    r.SetMesh(DefaultSphere());
    const auto counts = CheckOutput("iso value above the maximum", r.Update(), r.mesh, false);
    Check(counts[2] == r.mesh->GetNumberOfPoints(),
      "iso value above the maximum: expected all Status 2");
    Check(
      r.log->Has(r.log->Warnings, "outside the range"), "iso value above the maximum: no warning");
  }
}

void GridAndTime()
{
  for (int change = 0; change < 3; ++change)
  {
    Run r;
    r.source->SetTimeSteps({ 0.0, 0.1, 0.2, 0.3 });
    r.source->Geometry = [change](double t, std::array<int, 3>& d, std::array<double, 3>& o,
                           std::array<double, 3>& s) {
      if (t > 0.15)
      {
        if (change == 0)
          o[0] -= 0.01;
        else if (change == 1)
          s[2] *= 1.05;
        else
          d[1] += 1;
      }
    };
    r.SetMesh(DefaultSphere());
    const std::string name = std::string("grid change of the ") +
      (change == 0      ? "origin"
          : change == 1 ? "spacing"
                        : "dimensions");
    vtkPolyData* out = r.Update(0.3);
    CheckOutput(name, out, r.mesh, false);
    Check(r.log->Has(r.log->Errors, "different from the previous frame"), name + ": no error");
    Check(std::abs(TrackedTime(out) - 0.1) < 1e-12, name + ": tracking did not stop at 0.1");
  }
  for (const auto& times :
    { std::vector<double>{ 0.0, 0.1, 0.05, 0.2 }, std::vector<double>{ 0.0, 0.1, 0.1, 0.2 } })
  {
    Run r;
    r.source->SetTimeSteps(times);
    r.SetMesh(DefaultSphere());
    CheckOutput("time steps not increasing", r.Update(0.2), r.mesh, false);
    Check(r.log->Has(r.log->Errors, "time steps must increase"), "bad time steps: no error");
  }
  for (const auto& times : { std::vector<double>{ 0.0 }, std::vector<double>{} })
  {
    Run r;
    r.source->SetTimeSteps(times);
    r.source->Function = Ball([](double) { return -0.2; });
    r.SetMesh(DefaultSphere());
    CheckOutput("single time step", r.Update(1.0), r.mesh, false);
    Check(r.log->Has(r.log->Warnings, "single time step"), "single time step: no warning");
  }
  {
    Run r;
    r.source->SetTimeSteps({ 0.0, 0.003, 0.05, 0.06, 0.2, 0.21, 0.5 });
    r.SetMesh(DefaultSphere());
    vtkPolyData* out = r.Update(0.5);
    CheckOutput("non-uniform time steps", out, r.mesh, false);
    Check(std::abs(MeanDx(out) - Speed * 0.5) < 0.005, "non-uniform time steps: wrong motion");
  }
}

void OddMeshes()
{
  for (int method = 0; method < 4; ++method)
  {
    // Strips, polygons, vertices and lines besides the triangles.
    Run r;
    auto mesh = DefaultSphere();
    vtkNew<vtkCellArray> strips, verts, lines;
    const vtkIdType strip[6] = { 1, 17, 2, 18, 3, 19 };
    strips->InsertNextCell(6, strip);
    const vtkIdType v = 5, line[3] = { 6, 7, 8 };
    verts->InsertNextCell(1, &v);
    lines->InsertNextCell(3, line);
    const vtkIdType quad[4] = { 20, 21, 37, 36 }, pentagon[5] = { 50, 51, 52, 68, 67 };
    mesh->GetPolys()->InsertNextCell(4, quad);
    mesh->GetPolys()->InsertNextCell(5, pentagon);
    // Degenerate triangles: a repeated id, one point three times, and a collinear one.
    const vtkIdType a = 30, b = 31;
    double pa[3], pb[3];
    mesh->GetPoint(a, pa);
    mesh->GetPoint(b, pb);
    const vtkIdType m = mesh->GetPoints()->InsertNextPoint(
      0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2]));
    const vtkIdType d1[3] = { a, a, b }, d2[3] = { a, a, a }, d3[3] = { a, b, m };
    mesh->GetPolys()->InsertNextCell(3, d1);
    mesh->GetPolys()->InsertNextCell(3, d2);
    mesh->GetPolys()->InsertNextCell(3, d3);
    // Non-manifold: three fins on one edge.
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType f =
        mesh->GetPoints()->InsertNextPoint(0.5 * (pa[0] + pb[0]) + (k == 0) * 0.05,
          0.5 * (pa[1] + pb[1]) + (k == 1) * 0.05, 0.5 * (pa[2] + pb[2]) + (k == 2) * 0.05);
      const vtkIdType fin[3] = { a, b, f };
      mesh->GetPolys()->InsertNextCell(3, fin);
    }
    // An unused point, and two non-finite ones.
    mesh->GetPoints()->InsertNextPoint(0.3, 0.3, 0.3);
    mesh->GetPoints()->InsertNextPoint(NaN, 0.0, 0.0);
    mesh->GetPoints()->InsertNextPoint(0.0, Inf, 0.0);
    mesh->SetStrips(strips);
    mesh->SetVerts(verts);
    mesh->SetLines(lines);
    mesh->GetPointData()->Initialize();
    mesh->GetCellData()->Initialize();
    Label(mesh);
    r.tracker->SetVelocityMethod(method);
    r.SetMesh(mesh);
    const std::string name = Method("mixed, degenerate, non-manifold mesh", method);
    CheckOutput(name, r.Update(), r.mesh, false);
    Check(r.log->Has(r.log->Warnings, "triangulated"), name + ": no warning");
  }
}

void ExtremeParameters()
{
  for (int method = 0; method < 4; ++method)
  {
    for (int setting = 0; setting < 10; ++setting)
    {
      Run r;
      vtkSurfaceTracker* f = r.tracker;
      f->SetVelocityMethod(method);
      switch (setting)
      {
        case 0:
          f->SetFairingIterations(0);
          break;
        case 1:
          f->SetFairingIterations(3000);
          break;
        case 2:
          f->SetLevelSetWeight(-1);
          f->SetTotalVelocityWeight(-1);
          f->SetCurvatureWeight(-1);
          break;
        case 3:
          f->SetLevelSetWeight(1e300);
          f->SetCurvatureWeight(Inf);
          break;
        case 4:
          f->SetIsoValue(5.0);
          break;
        case 5:
          f->SetIsoValue(-1.0);
          break;
        case 6:
          f->SetSingularValueThreshold(0.0);
          f->SetCompletionThreshold(0.0);
          f->SetRigidDamping(0.0);
          break;
        case 7:
          f->SetNeighbourhoodRadius(1e3);
          f->SetProjectionIterations(1000);
          break;
        case 8:
          f->SetNeighbourhoodRadius(NaN);
          f->SetCompletionThreshold(NaN);
          f->SetRigidDamping(NaN);
          break;
        default:
          f->SetLevelSetWeight(NaN);
          f->SetSingularValueThreshold(NaN);
          f->SetFairingStiffness(NaN);
          break;
      }
      r.SetMesh(Sphere({ -0.2, 0.0, 0.0 }, 0.6, setting == 1 ? 4 : 12, setting == 1 ? 6 : 16));
      CheckOutput(Method("extreme parameters #" + std::to_string(setting), method), r.Update(),
        r.mesh, false);
    }
    Run r;
    r.tracker->SetVelocityMethod(method);
    vtkPolyData* out = r.Update();
    CheckOutput(Method("contour of the first frame", method), out, nullptr, false);
  }
}

void OutOfRangePointIds()
{
  // Triangles with point ids outside [0, #points): dropped with a warning (they once made
  // Fairing.cxx BuildRings write out of bounds).
  for (vtkIdType bad : { vtkIdType(0), vtkIdType(-1) })
  {
    Run r;
    auto mesh = DefaultSphere();
    const vtkIdType ids[3] = { 0, 1, bad == 0 ? mesh->GetNumberOfPoints() : bad };
    mesh->GetPolys()->InsertNextCell(3, ids);
    mesh->GetCellData()->Initialize();
    Label(mesh);
    r.SetMesh(mesh);
    CheckOutput("out-of-range point id", r.Update(), r.mesh, false);
    Check(r.log->Has(r.log->Warnings, "do not exist"), "out-of-range point id: no warning");
  }
}
}

int main()
{
  NonFiniteField();
  EmptyMeshes();
  OffGridMeshes();
  ConstantFields();
  GridAndTime();
  OddMeshes();
  ExtremeParameters();
  OutOfRangePointIds();
  std::printf("TestRobustnessBadInputCxx: %s (%d tracker outputs checked, %d failures)\n",
    Failures() ? "FAILED" : "passed", Checked(), Failures());
  return Failures() ? 1 : 0;
}
