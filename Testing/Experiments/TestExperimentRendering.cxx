// Image comparison with vtkRegressionTestImage: small, fast versions of experiment 2 (the paper's
// three-ball rotation, Fig. 6) and of the attribute-advection rendering, one velocity method per
// test (Examples/experiments/ has the full-size programs).
//
//   TestExperimentRendering rotation|attributes normal|total|curvature|rigid -V baseline.png -T dir
//
// Scene: vtkPaperSceneSource ROTATION, a 32-point grid along the longest side with cubic cells,
// 48 frames per revolution, a third of a revolution (the shape is back where it started, the
// material has turned by 120 degrees), default tracker settings otherwise.
// - rotation:   the tracked mesh coloured by each vertex's distance to its exact position
//               (vtkPaperSceneSource::TransformPoints), 0..50 % of the ball radius, with edges;
// - attributes: the Flying Edges contour of frame 0, painted with 0/1 stripes (point scalars) and
//               texture coordinates, given to the tracker as its Surface input; the tracked mesh
//               with its carried stripes, and with a checker texture on its carried coordinates.
// A few numbers are checked too, so that a wrong image cannot pass for the right reason: the
// output is finite, the painted arrays pass through, rigid completion tracks the rotation (and
// keeps the stripes), normal velocity does not.
#include "vtkMetaballField.h"
#include "vtkPaperSceneSource.h"
#include "vtkSurfaceTracker.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRegressionTestImage.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkUnsignedCharArray.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace
{
constexpr int Grid = 32;
constexpr int FramesPerRevolution = 48;
constexpr int Frames = 16;           // a third of a revolution
constexpr double ErrorRange = 50.0;  // % of the ball radius, the colour scale's top
constexpr double StripeWidth = 0.25; // ball radii
constexpr double TCoordScale = 0.25; // (u, v) = (x, y) * scale + 0.5
constexpr double Background[3] = { 0.32, 0.34, 0.43 };

int Stripe(const double x[3])
{
  const double a = vtkMath::RadiansFromDegrees(20.0);
  const double s = (x[0] * std::cos(a) + x[1] * std::sin(a)) / StripeWidth;
  const long k = static_cast<long>(std::floor(s));
  return static_cast<int>(((k % 2) + 2) % 2);
}

// The contour of frame 0 with 'Stripes' (point scalars) and 'TCoords' (texture coordinates).
vtkSmartPointer<vtkPolyData> PaintedContour(vtkMetaballField* field)
{
  field->UpdateTimeStep(0.0);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(field->GetOutput());
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(contour->GetOutput());
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkNew<vtkUnsignedCharArray> stripes;
  stripes->SetName("Stripes");
  stripes->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> tcoords;
  tcoords->SetName("TCoords");
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    stripes->SetValue(i, static_cast<unsigned char>(Stripe(x)));
    tcoords->SetTuple2(i, x[0] * TCoordScale + 0.5, x[1] * TCoordScale + 0.5);
  }
  mesh->GetPointData()->AddArray(stripes);
  mesh->GetPointData()->SetTCoords(tcoords);
  return mesh;
}

vtkSmartPointer<vtkLookupTable> ErrorLookupTable()
{
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToDiverging();
  ctf->AddRGBPoint(0.0, 0.23, 0.30, 0.75);
  ctf->AddRGBPoint(0.5, 0.87, 0.87, 0.87);
  ctf->AddRGBPoint(1.0, 0.71, 0.02, 0.15);
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i)
  {
    double rgb[3];
    ctf->GetColor(i / 255.0, rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetTableRange(0.0, ErrorRange);
  lut->Build();
  return lut;
}

vtkSmartPointer<vtkLookupTable> StripeLookupTable()
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(2);
  lut->SetTableValue(0, 0.98, 0.86, 0.45, 1.0);
  lut->SetTableValue(1, 0.55, 0.10, 0.18, 1.0);
  lut->SetTableRange(0.0, 1.0);
  lut->Build();
  return lut;
}

// An 8 x 8 checker (white / blue), 32 pixels a square, repeating.
vtkSmartPointer<vtkTexture> CheckerTexture()
{
  constexpr int cells = 8, pixels = 32, n = cells * pixels;
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const bool on = ((i / pixels + j / pixels) % 2) != 0;
      unsigned char* p = rgb + 3 * (j * n + i);
      p[0] = on ? 30 : 245;
      p[1] = on ? 60 : 245;
      p[2] = on ? 150 : 235;
    }
  }
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->RepeatOn();
  texture->InterpolateOff();
  return texture;
}

// A camera looking at the centre of bounds from azimuth (about z, from -y) and elevation.
void PlaceCamera(
  vtkCamera* camera, const double b[6], double azimuth, double elevation, double zoom)
{
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  const double az = vtkMath::RadiansFromDegrees(azimuth),
               el = vtkMath::RadiansFromDegrees(elevation);
  const double d[3] = { std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el) };
  const double dist = radius / std::tan(vtkMath::RadiansFromDegrees(15.0)) / zoom;
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + dist * d[0], c[1] + dist * d[1], c[2] + dist * d[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
}

vtkSmartPointer<vtkRenderer> Panel(vtkPolyData* mesh, const double viewport[4], const char* title,
  const double bounds[6], double azimuth, double elevation, double zoom)
{
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetBackground(Background[0], Background[1], Background[2]);
  renderer->SetViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetAmbient(0.25);
  actor->GetProperty()->SetDiffuse(0.75);
  renderer->AddActor(actor);
  if (title)
  {
    vtkNew<vtkTextActor> text;
    text->SetInput(title);
    text->GetTextProperty()->SetFontSize(13);
    text->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
    text->GetTextProperty()->SetFontFamilyToArial();
    text->SetPosition(6, 205);
    renderer->AddViewProp(text);
  }
  PlaceCamera(renderer->GetActiveCamera(), bounds, azimuth, elevation, zoom);
  renderer->ResetCameraClippingRange();
  return renderer;
}

vtkPolyDataMapper* MapperOf(vtkRenderer* renderer)
{
  auto* actor = vtkActor::SafeDownCast(renderer->GetActors()->GetItemAsObject(0));
  return vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
}

vtkActor* ActorOf(vtkRenderer* renderer)
{
  return vtkActor::SafeDownCast(renderer->GetActors()->GetItemAsObject(0));
}

int Fail(const std::string& message)
{
  std::printf("FAILED  %s\n", message.c_str());
  return 1;
}
}

int main(int argc, char* argv[])
{
  if (argc < 3)
  {
    std::printf(
      "usage: %s rotation|attributes normal|total|curvature|rigid -V baseline -T dir\n", argv[0]);
    return 2;
  }
  const std::string kind = argv[1];
  const int method = vtkSurfaceTracker::GetVelocityMethodFromName(argv[2]);
  if ((kind != "rotation" && kind != "attributes") || method < 0)
  {
    std::printf("unknown kind or method: %s %s\n", argv[1], argv[2]);
    return 2;
  }

  vtkNew<vtkPaperSceneSource> scene;
  scene->SetSceneToRotation();
  scene->SetFramesPerRevolution(FramesPerRevolution);
  scene->SetRevolutions(static_cast<double>(Frames) / FramesPerRevolution);
  double bounds[6];
  scene->GetSuggestedBounds(bounds);
  double longest = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    longest = std::max(longest, bounds[2 * a + 1] - bounds[2 * a]);
  }
  const double h = longest / (Grid - 1);
  int dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<int>(std::lround((bounds[2 * a + 1] - bounds[2 * a]) / h)) + 1;
    bounds[2 * a + 1] = bounds[2 * a] + (dims[a] - 1) * h;
  }
  vtkNew<vtkMetaballField> field;
  field->SetInputConnection(scene->GetOutputPort());
  field->SetModelBounds(bounds);
  field->SetSampleDimensions(dims);
  field->SetThreshold(scene->GetSuggestedThreshold());

  vtkNew<vtkSurfaceTracker> tracker;
  tracker->SetInputConnection(field->GetOutputPort());
  tracker->SetVelocityMethod(method);
  vtkSmartPointer<vtkPolyData> painted;
  if (kind == "attributes")
  {
    painted = PaintedContour(field);
    tracker->SetSurfaceData(painted);
  }
  const double tEnd = static_cast<double>(Frames) / FramesPerRevolution;
  tracker->UpdateTimeStep(0.0);
  vtkNew<vtkPoints> initial;
  initial->DeepCopy(tracker->GetOutput()->GetPoints());
  tracker->UpdateTimeStep(tEnd);
  vtkNew<vtkPolyData> tracked;
  tracked->DeepCopy(tracker->GetOutput());

  // Error against the exact motion, in % of the ball radius.
  vtkNew<vtkPoints> exact;
  scene->TransformPoints(tEnd, initial, exact);
  const vtkIdType n = tracked->GetNumberOfPoints();
  vtkNew<vtkDoubleArray> error;
  error->SetName("Error");
  error->SetNumberOfTuples(n);
  double sum = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3], e[3];
    tracked->GetPoint(i, x);
    exact->GetPoint(i, e);
    const double d =
      100.0 * std::sqrt(vtkMath::Distance2BetweenPoints(x, e)) / scene->GetBallRadius();
    if (!std::isfinite(d))
    {
      return Fail("non-finite output point " + std::to_string(i));
    }
    error->SetValue(i, d);
    sum += d;
  }
  tracked->GetPointData()->AddArray(error);
  const double meanError = n ? sum / n : 0.0;
  std::printf("%s, %s: %lld vertices, mean error at the end %.3f %% of the ball radius\n",
    kind.c_str(), vtkSurfaceTracker::GetVelocityMethodTitle(method), static_cast<long long>(n),
    meanError);
  if (n < 500)
  {
    return Fail("too few vertices tracked");
  }
  // Measured (this grid, a third of a revolution): rigid completion 2.6, curvature invariance
  // 26, total velocity 44, normal velocity 123.
  if (method == vtkSurfaceTracker::RIGID_COMPLETION && !(meanError < 5.0))
  {
    return Fail("rigid completion does not track the rotation");
  }
  if (method == vtkSurfaceTracker::NORMAL_VELOCITY && !(meanError > 10.0))
  {
    return Fail("normal velocity tracks a rotation it cannot see");
  }

  vtkNew<vtkRenderWindow> window;
  window->SetMultiSamples(0);
  window->SetOffScreenRendering(1);
  const double* viewBounds = bounds; // the grid's box, as in the experiments' renderings
  if (kind == "rotation")
  {
    window->SetSize(390, 260);
    const double viewport[4] = { 0.0, 0.0, 300.0 / 390.0, 1.0 };
    auto renderer = Panel(tracked, viewport, vtkSurfaceTracker::GetVelocityMethodTitle(method),
      viewBounds, -30.0, 40.0, 2.0);
    auto lut = ErrorLookupTable();
    vtkPolyDataMapper* mapper = MapperOf(renderer);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("Error");
    mapper->SetLookupTable(lut);
    mapper->SetUseLookupTableScalarRange(true);
    mapper->ScalarVisibilityOn();
    mapper->InterpolateScalarsBeforeMappingOn();
    ActorOf(renderer)->GetProperty()->EdgeVisibilityOn();
    ActorOf(renderer)->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
    window->AddRenderer(renderer);
    vtkNew<vtkRenderer> barRenderer;
    barRenderer->SetBackground(Background[0], Background[1], Background[2]);
    barRenderer->SetViewport(300.0 / 390.0, 0.0, 1.0, 1.0);
    vtkNew<vtkScalarBarActor> bar;
    bar->SetLookupTable(lut);
    bar->SetTitle("error\n% sigma");
    bar->SetNumberOfLabels(5);
    bar->SetLabelFormat("%.0f");
    bar->SetPosition(0.1, 0.08);
    bar->SetWidth(0.55);
    bar->SetHeight(0.84);
    bar->UnconstrainedFontSizeOn();
    bar->GetTitleTextProperty()->SetFontSize(13);
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->GetTitleTextProperty()->ItalicOff();
    bar->GetLabelTextProperty()->ItalicOff();
    barRenderer->AddViewProp(bar);
    window->AddRenderer(barRenderer);
  }
  else
  {
    // Nothing lost: the painted arrays ride along unchanged.
    vtkDataArray* stripes = tracked->GetPointData()->GetArray("Stripes");
    vtkDataArray* tcoords = tracked->GetPointData()->GetTCoords();
    if (!stripes || !tcoords || stripes->GetNumberOfTuples() != n)
    {
      return Fail("the painted point arrays did not pass through the tracker");
    }
    // Share of vertices whose carried stripe is not the stripe of the material now under them:
    // pull each tracked vertex back by the exact rigid motion and paint it again.
    double rotation[9], centre[3];
    scene->GetRigidMotion(tEnd, rotation, centre);
    vtkIdType wrong = 0;
    for (vtkIdType i = 0; i < n; ++i)
    {
      double x[3], p[3];
      tracked->GetPoint(i, x);
      for (int a = 0; a < 3; ++a)
      {
        p[a] = 0.0;
        for (int b = 0; b < 3; ++b)
        {
          p[a] += rotation[3 * b + a] * (x[b] - centre[b]); // R^T (x - c)
        }
      }
      wrong += (Stripe(p) != static_cast<int>(stripes->GetTuple1(i))) ? 1 : 0;
    }
    const double mismatch = 100.0 * wrong / n;
    // Measured: rigid completion 4.6 %, curvature invariance 32 %, normal and total velocity 50 %.
    std::printf("vertices with the wrong stripe: %.1f %%\n", mismatch);
    if (method == vtkSurfaceTracker::RIGID_COMPLETION && !(mismatch < 12.0))
    {
      return Fail("rigid completion does not carry the stripes");
    }
    if (method == vtkSurfaceTracker::NORMAL_VELOCITY && !(mismatch > 20.0))
    {
      return Fail("normal velocity carries the stripes of a rotation it cannot see");
    }
    window->SetSize(520, 230);
    const double left[4] = { 0.0, 0.0, 0.5, 1.0 }, right[4] = { 0.5, 0.0, 1.0, 1.0 };
    vtkNew<vtkPolyData> textured;
    textured->ShallowCopy(tracked);
    tracked->GetPointData()->SetActiveScalars("Stripes");
    auto stripesView = Panel(tracked, left, vtkSurfaceTracker::GetVelocityMethodTitle(method),
      viewBounds, -10.0, 62.0, 2.1);
    vtkPolyDataMapper* mapper = MapperOf(stripesView);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("Stripes");
    mapper->SetLookupTable(StripeLookupTable());
    mapper->SetUseLookupTableScalarRange(true);
    mapper->SetColorModeToMapScalars();
    mapper->ScalarVisibilityOn();
    mapper->InterpolateScalarsBeforeMappingOn();
    auto textureView = Panel(textured, right, nullptr, viewBounds, -10.0, 62.0, 2.1);
    MapperOf(textureView)->ScalarVisibilityOff();
    ActorOf(textureView)->SetTexture(CheckerTexture());
    window->AddRenderer(stripesView);
    window->AddRenderer(textureView);
  }
  window->Render();

  const int result = vtkRegressionTestImageThreshold(window, 0.15);
  if (result == vtkTesting::NOT_RUN)
  {
    return Fail("no baseline given (-V baseline.png)");
  }
  return result == vtkTesting::FAILED ? 1 : 0;
}
