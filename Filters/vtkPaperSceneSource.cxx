#include "vtkPaperSceneSource.h"

#include "vtkCellArray.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{
// A particle at time 0, in units of sigma (BallRadius).
struct Ball
{
  double Center[3];
  double Radius;
  double Weight;
};

// The balls of `scene` at time 0, in units of sigma; `circleRadius` in units of sigma.
std::vector<Ball> BallsOf(int scene, double circleRadius)
{
  // Three balls at 90, 210 and 330 degrees on a circle of radius rho in the plane z = 0.
  const auto threeOnCircle = [](double rho) {
    const double c30 = 0.5 * std::sqrt(3.0); // cos 30 degrees
    return std::vector<Ball>{ { { 0.0, rho, 0.0 }, 1.0, 1.0 },
      { { -c30 * rho, -0.5 * rho, 0.0 }, 1.0, 1.0 }, { { c30 * rho, -0.5 * rho, 0.0 }, 1.0, 1.0 } };
  };
  switch (scene)
  {
    case vtkPaperSceneSource::TRANSLATION:
      return { { { -0.5, 0.0, 0.0 }, 1.0, 1.0 } };
    case vtkPaperSceneSource::ROTATION:
      return threeOnCircle(circleRadius);
    case vtkPaperSceneSource::ORBIT:
      return { { { circleRadius, 0.0, 0.0 }, 1.0, 1.0 } };
    case vtkPaperSceneSource::FUSED_ROTATION:
      return threeOnCircle(0.8 * circleRadius);
    case vtkPaperSceneSource::SCREW:
    default:
      return { { { 0.45, 0.0, 0.0 }, 1.0, 1.0 }, { { -0.25, 0.4, 0.1 }, 0.8, 0.8 },
        { { -0.2, -0.35, -0.1 }, 0.9, 1.2 }, { { 0.05, 0.05, 0.45 }, 0.7, 0.9 } };
  }
}

// The rigid motion of a scene: R(t) = Rz(2 pi t) if Rotates, else I; c(t) = Velocity * t,
// Velocity in units of sigma per unit time.
struct Motion
{
  bool Rotates;
  double Velocity[3];
};

Motion MotionOf(int scene, double translationSpeed)
{
  switch (scene)
  {
    case vtkPaperSceneSource::TRANSLATION:
      return { false, { translationSpeed, 0.0, 0.0 } };
    case vtkPaperSceneSource::SCREW:
      return { true, { 0.0, 0.0, 0.2 } };
    default:
      return { true, { 0.0, 0.0, 0.0 } };
  }
}
} // anonymous namespace

vtkStandardNewMacro(vtkPaperSceneSource);

//------------------------------------------------------------------------------
vtkPaperSceneSource::vtkPaperSceneSource()
  : Scene(ROTATION)
  , BallRadius(1.0)
  , CircleRadius(0.5)
  , TranslationSpeed(0.5)
  , FramesPerRevolution(120)
  , Revolutions(3.0)
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
const char* vtkPaperSceneSource::GetSceneAsString()
{
  switch (this->Scene)
  {
    case TRANSLATION:
      return "Translation";
    case ROTATION:
      return "Rotation";
    case ORBIT:
      return "Orbit";
    case FUSED_ROTATION:
      return "FusedRotation";
    case SCREW:
      return "Screw";
    default:
      return "Unknown";
  }
}

//------------------------------------------------------------------------------
namespace
{
const char* const SceneNames[][2] = { { "translation", "translation" },
  { "rotation", "three-ball rotation" }, { "orbit", "orbit" }, { "fused", "fused rotation" },
  { "screw", "screw" } };
}

const char* vtkPaperSceneSource::GetSceneName(int scene)
{
  return scene >= TRANSLATION && scene <= SCREW ? SceneNames[scene][0] : nullptr;
}

const char* vtkPaperSceneSource::GetSceneTitle(int scene)
{
  return scene >= TRANSLATION && scene <= SCREW ? SceneNames[scene][1] : nullptr;
}

int vtkPaperSceneSource::GetSceneFromName(const char* name)
{
  for (int s = TRANSLATION; name && s <= SCREW; ++s)
  {
    if (std::strcmp(name, SceneNames[s][0]) == 0)
    {
      return s;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
int vtkPaperSceneSource::GetNumberOfTimeSteps()
{
  // Clamped in double so that absurd Revolutions cannot overflow the conversion.
  const double frames = std::round(this->FramesPerRevolution * this->Revolutions);
  return static_cast<int>(std::min(frames, double(VTK_INT_MAX - 1))) + 1;
}

//------------------------------------------------------------------------------
void vtkPaperSceneSource::GetRigidMotion(double t, double rotation[9], double translation[3])
{
  const Motion motion = MotionOf(this->Scene, this->TranslationSpeed);
  // The angle from the fraction of a revolution, reduced exactly, so that whole
  // revolutions give the identity up to one rounding whatever t is.
  const double angle = motion.Rotates ? 2.0 * vtkMath::Pi() * std::remainder(t, 1.0) : 0.0;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double r[9] = { c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0 };
  if (this->Scene == ORBIT)
  {
    // A lone ball has no visible orientation: its material translates with the centre p(t),
    // x(t) = x(0) + p(t) - p(0), p(t) = Rz(2 pi t) p(0).
    const double p0 = this->CircleRadius * this->BallRadius;
    const double identity[9] = { 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0 };
    std::copy(identity, identity + 9, rotation);
    translation[0] = (c - 1.0) * p0;
    translation[1] = s * p0;
    translation[2] = 0.0;
    return;
  }
  std::copy(r, r + 9, rotation);
  for (int a = 0; a < 3; ++a)
  {
    translation[a] = motion.Velocity[a] * this->BallRadius * t;
  }
}

//------------------------------------------------------------------------------
void vtkPaperSceneSource::TransformPoint(double t, const double x0[3], double x[3])
{
  double r[9];
  double c[3];
  this->GetRigidMotion(t, r, c);
  const double p[3] = { x0[0], x0[1], x0[2] }; // x may alias x0
  for (int a = 0; a < 3; ++a)
  {
    x[a] = r[3 * a] * p[0] + r[3 * a + 1] * p[1] + r[3 * a + 2] * p[2] + c[a];
  }
}

//------------------------------------------------------------------------------
void vtkPaperSceneSource::TransformPoints(double t, vtkPoints* initial, vtkPoints* moved)
{
  if (!initial || !moved)
  {
    vtkErrorMacro("TransformPoints needs both an initial and a moved vtkPoints.");
    return;
  }
  double r[9];
  double c[3];
  this->GetRigidMotion(t, r, c);
  const vtkIdType n = initial->GetNumberOfPoints();
  moved->SetNumberOfPoints(n);
  const auto from = vtk::DataArrayTupleRange<3>(initial->GetData());
  auto to = vtk::DataArrayTupleRange<3>(moved->GetData());
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double p[3] = { from[i][0], from[i][1], from[i][2] };
    for (int a = 0; a < 3; ++a)
    {
      to[i][a] = r[3 * a] * p[0] + r[3 * a + 1] * p[1] + r[3 * a + 2] * p[2] + c[a];
    }
  }
  moved->Modified();
}

//------------------------------------------------------------------------------
void vtkPaperSceneSource::GetSuggestedBounds(double bounds[6])
{
  const double sigma = this->BallRadius;
  const Motion motion = MotionOf(this->Scene, this->TranslationSpeed);
  const double tEnd = (this->GetNumberOfTimeSteps() - 1) / double(this->FramesPerRevolution);
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = VTK_DOUBLE_MAX;
    bounds[2 * a + 1] = -VTK_DOUBLE_MAX;
  }
  for (const Ball& ball : BallsOf(this->Scene, this->CircleRadius))
  {
    // Range of the centre (units of sigma) over [0, tEnd]: a rotating centre stays within its
    // distance rho from the z axis, and the translation sweeps from 0 to Velocity * tEnd.
    const double rho = std::hypot(ball.Center[0], ball.Center[1]);
    for (int a = 0; a < 3; ++a)
    {
      double lo = ball.Center[a];
      double hi = ball.Center[a];
      if (motion.Rotates && a < 2)
      {
        lo = -rho;
        hi = rho;
      }
      const double shift = motion.Velocity[a] * tEnd;
      lo += std::min(shift, 0.0) - ball.Radius;
      hi += std::max(shift, 0.0) + ball.Radius;
      bounds[2 * a] = std::min(bounds[2 * a], lo);
      bounds[2 * a + 1] = std::max(bounds[2 * a + 1], hi);
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    bounds[2 * a] = (bounds[2 * a] - 0.1) * sigma;
    bounds[2 * a + 1] = (bounds[2 * a + 1] + 0.1) * sigma;
  }
}

//------------------------------------------------------------------------------
double vtkPaperSceneSource::GetSuggestedThreshold()
{
  return this->Scene == FUSED_ROTATION ? 0.8 : 0.3;
}

//------------------------------------------------------------------------------
int vtkPaperSceneSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  const int n = this->GetNumberOfTimeSteps();
  std::vector<double> steps(n);
  for (int k = 0; k < n; ++k)
  {
    steps[k] = k / double(this->FramesPerRevolution);
  }
  const double range[2] = { steps.front(), steps.back() };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), n);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkPaperSceneSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (!output)
  {
    vtkErrorMacro("No output vtkPolyData.");
    return 0;
  }
  const double t = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP())
    : 0.0;

  const double sigma = this->BallRadius;
  const std::vector<Ball> balls = BallsOf(this->Scene, this->CircleRadius);
  const vtkIdType n = static_cast<vtkIdType>(balls.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("Radius");
  radius->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> weight;
  weight->SetName("Weight");
  weight->SetNumberOfTuples(n);
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const Ball& ball = balls[i];
    const double x0[3] = { ball.Center[0] * sigma, ball.Center[1] * sigma, ball.Center[2] * sigma };
    double x[3];
    this->TransformPoint(t, x0, x);
    points->SetPoint(i, x);
    radius->SetValue(i, ball.Radius * sigma);
    weight->SetValue(i, ball.Weight);
    verts->InsertNextCell(1, &i);
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->AddArray(weight);
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), t);
  return 1;
}

//------------------------------------------------------------------------------
void vtkPaperSceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scene: " << this->GetSceneAsString() << "\n";
  os << indent << "BallRadius: " << this->BallRadius << "\n";
  os << indent << "CircleRadius: " << this->CircleRadius << "\n";
  os << indent << "TranslationSpeed: " << this->TranslationSpeed << "\n";
  os << indent << "FramesPerRevolution: " << this->FramesPerRevolution << "\n";
  os << indent << "Revolutions: " << this->Revolutions << "\n";
}
