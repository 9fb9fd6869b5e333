#include "BenchmarkScenes.h"

#include "SceneField.h"
#include "SurfaceTrackerInput.h"
#include "vtkMetaballField.h"
#include "vtkPaperSceneSource.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace surftrack_benchmark
{
namespace
{
using surftrack::GridField;
using surftrack::Vec3;

// Half-width of the cube holding the balls' rest centres, in sigma.
constexpr double BallsHalfWidth = 3.5;
// Largest per-ball motion amplitude and radius, in sigma.
constexpr double BallsAmplitude = 0.3;
constexpr double BallsMaxRadius = 1.2;

// A fixed linear congruential generator (the same scene on every machine and library).
struct Lcg
{
  std::uint64_t state = 0x2545F4914F6CDD1DULL;
  double Uniform(double lo, double hi)
  {
    this->state = this->state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(this->state >> 11) * 0x1.0p-53;
  }
};

struct Ball
{
  Vec3 centre, amplitude;
  double radius, phase;
};

std::vector<Ball> BallsScene()
{
  Lcg random;
  std::vector<Ball> balls(BallCount);
  for (Ball& b : balls)
  {
    for (int a = 0; a < 3; ++a)
    {
      b.centre[a] = random.Uniform(-BallsHalfWidth, BallsHalfWidth);
    }
    for (int a = 0; a < 3; ++a)
    {
      b.amplitude[a] = random.Uniform(-BallsAmplitude, BallsAmplitude) / std::sqrt(3.0);
    }
    b.radius = random.Uniform(0.8, BallsMaxRadius);
    b.phase = random.Uniform(0.0, 1.0);
  }
  return balls;
}

// The balls at time t: centre + amplitude sin(2 pi (t + phase)), with Radius and Weight arrays.
vtkSmartPointer<vtkPolyData> BallsAt(const std::vector<Ball>& balls, double t)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("Radius");
  vtkNew<vtkDoubleArray> weight;
  weight->SetName("Weight");
  vtkNew<vtkCellArray> verts;
  for (const Ball& b : balls)
  {
    const Vec3 p = b.centre + std::sin(2.0 * M_PI * (t + b.phase)) * b.amplitude;
    verts->InsertNextCell(1);
    verts->InsertCellPoint(points->InsertNextPoint(p.data()));
    radius->InsertNextValue(b.radius);
    weight->InsertNextValue(1.0);
  }
  auto particles = vtkSmartPointer<vtkPolyData>::New();
  particles->SetPoints(points);
  particles->SetVerts(verts);
  particles->GetPointData()->AddArray(radius);
  particles->GetPointData()->AddArray(weight);
  return particles;
}

// The field of a frame, as vtkSurfaceTracker takes it.
GridField FieldOf(vtkImageData* image)
{
  std::string error;
  vtkIdType nonFinite = 0;
  GridField field =
    surftrack::adapter::FrameField(image, image->GetPointData()->GetScalars(), error, nonFinite);
  if (field.Empty())
  {
    throw std::runtime_error("the frame of vtkMetaballField: " + error);
  }
  return field;
}
}

bool ParseConfig(const std::string& name, SceneConfig& config)
{
  const size_t dash = name.find('-');
  if (dash == std::string::npos)
  {
    return false;
  }
  config.name = name;
  config.scene = name.substr(0, dash);
  if (config.scene != "rotation" && config.scene != "balls")
  {
    return false;
  }
  std::string rest = name.substr(dash + 1);
  bool wide = false;
  const std::string suffix = "-wide";
  if (rest.size() > suffix.size() &&
    rest.compare(rest.size() - suffix.size(), suffix.size(), suffix) == 0)
  {
    wide = true;
    rest.resize(rest.size() - suffix.size());
  }
  if (rest.empty() || rest.find_first_not_of("0123456789") != std::string::npos)
  {
    return false;
  }
  config.grid = std::stoi(rest);
  config.pad = wide ? config.grid / 2 : 0;
  return config.grid >= 16 && config.grid <= 2048;
}

double Frames::MegaBytes() const
{
  double bytes = 0.0;
  for (const GridField& f : this->fields)
  {
    bytes += 8.0 * f.Values().size();
  }
  return bytes / (1024.0 * 1024.0);
}

void AppendFrames(const SceneConfig& config, int first, int count, Frames& frames)
{
  // The programs' scene -> field wiring (the rotation, one revolution); the balls scene goes
  // through the same field (the rotation's threshold) over its own box.
  const int n = config.Dimension();
  const surftrack_common::SceneField wired =
    surftrack_common::MakeSceneField(vtkPaperSceneSource::ROTATION, 1.0, FramesPerUnitTime, n);
  vtkMetaballField* field = wired.Field;
  const bool rotation = config.scene == "rotation";
  const std::vector<Ball> balls = BallsScene();

  // The scene's own box, sampled on grid^3 points, then padded by pad samples per side.
  double bounds[6];
  field->GetModelBounds(bounds);
  if (!rotation)
  {
    const double h = BallsHalfWidth + BallsAmplitude + BallsMaxRadius + 0.1;
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = -h;
      bounds[2 * a + 1] = h;
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    const double spacing = (bounds[2 * a + 1] - bounds[2 * a]) / (config.grid - 1);
    bounds[2 * a] -= config.pad * spacing;
    bounds[2 * a + 1] += config.pad * spacing;
  }
  field->SetModelBounds(bounds);

  for (int k = first; k < first + count; ++k)
  {
    const double t = static_cast<double>(k) / FramesPerUnitTime;
    if (rotation)
    {
      field->UpdateTimeStep(t);
    }
    else
    {
      field->SetInputData(BallsAt(balls, t));
      field->Update();
    }
    frames.fields.push_back(FieldOf(field->GetOutput()));
    frames.times.push_back(t);
    field->GetOutput()->ReleaseData(); // copied: free it before sampling the next frame
  }
}

vtkSmartPointer<vtkImageData> WrapAsImage(const GridField& field)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const auto& d = field.Dimensions();
  image->SetDimensions(d[0], d[1], d[2]);
  image->SetOrigin(field.Origin().data());
  image->SetSpacing(field.Spacing().data());
  vtkNew<vtkDoubleArray> values;
  values->SetName("Metaball");
  // save = 1: VTK reads the field's own samples and never frees them (nothing writes to them).
  values->SetArray(
    const_cast<double*>(field.Values().data()), static_cast<vtkIdType>(field.Values().size()), 1);
  image->GetPointData()->SetScalars(values);
  return image;
}

void ContourMesh(
  const GridField& field, std::vector<Vec3>& points, std::vector<std::array<int, 3>>& triangles)
{
  vtkSmartPointer<vtkImageData> image = WrapAsImage(field);
  surftrack::adapter::InitialMesh mesh =
    surftrack::adapter::MakeInitialMesh(nullptr, image, image->GetPointData()->GetScalars(), 0.0);
  points = std::move(mesh.points);
  triangles = std::move(mesh.triangles);
}
}
