#include "TrackingView.h"

#include "SceneField.h"
#include "Tracking.h"
#include "ViewerOptions.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFlyingEdges3D.h"
#include "vtkLookupTable.h"
#include "vtkMetaballField.h"
#include "vtkPaperSceneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataNormals.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSurfaceTracker.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace
{
/// Edge of a checker cell, in ball radii: about ten cells across the three-ball blob.
constexpr double CheckerCell = 0.3;

/// The lowest Determinacy with a colour of its own; lower values (and 0) take the lowest colour.
constexpr double DeterminacyFloor = 1e-4;

/// The fairing passes of the F key's "on" state: the paper's setting, the tracker's default.
constexpr int FairingOn = 10;

/// Adds the point array "Checker" (unsigned char, 0 or 1) to `mesh`: the parity of the cell of a
/// 3D checkerboard of cell edge `cell` holding each point.
void PaintChecker(vtkPolyData* mesh, double cell)
{
  vtkNew<vtkUnsignedCharArray> checker;
  checker->SetName("Checker");
  checker->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3];
    mesh->GetPoint(i, x);
    const long parity = static_cast<long>(std::floor(x[0] / cell)) +
      static_cast<long>(std::floor(x[1] / cell)) + static_cast<long>(std::floor(x[2] / cell));
    checker->SetValue(i, static_cast<unsigned char>(parity & 1));
  }
  mesh->GetPointData()->AddArray(checker);
}
} // namespace

TrackingView::TrackingView(const ViewerOptions& o, surftrack_common::MessageLog* log)
  : Log(log)
{
  const surftrack_common::SceneField wired =
    surftrack_common::MakeSceneField(o.Scene, o.Revolutions, o.FramesPerRevolution, o.Grid);
  this->Scene = wired.Scene;
  this->Field = wired.Field;
  double bounds[6];
  this->Field->GetModelBounds(bounds);

  this->Tracker->SetInputConnection(this->Field->GetOutputPort());
  this->Tracker->SetVelocityMethod(o.Method);
  this->Times = surftrack_common::TrackerTimeSteps(this->Tracker, this->Log);

  // The contour of the first frame, painted, as the tracker's initial mesh: the tracker passes
  // input point arrays through, so the checker rides with the material. Normals and scalars are
  // left out: they would be carried along too, and be stale.
  vtkNew<vtkFlyingEdges3D> first;
  first->SetInputConnection(this->Field->GetOutputPort());
  first->SetValue(0, 0.0);
  first->ComputeNormalsOff();
  first->ComputeGradientsOff();
  first->ComputeScalarsOff();
  first->UpdateTimeStep(this->Times.front());
  vtkNew<vtkPolyData> painted;
  painted->ShallowCopy(first->GetOutput());
  if (painted->GetNumberOfPoints() == 0)
  {
    throw std::runtime_error("the first frame of the scene has no surface");
  }
  PaintChecker(painted, CheckerCell * this->Scene->GetBallRadius());
  this->Tracker->SetSurfaceData(painted);

  // The implicit surface: the current frame's contour, translucent. Drawn toward the camera by a
  // polygon offset, so that where it coincides with the tracked mesh it tints the mesh instead of
  // alternating with it in the depth test (their triangles differ).
  this->Contour->SetInputConnection(this->Field->GetOutputPort());
  this->Contour->SetValue(0, 0.0);
  this->Contour->ComputeNormalsOn();
  this->Contour->ComputeScalarsOff();
  this->SurfaceMapper->SetInputConnection(this->Contour->GetOutputPort());
  this->SurfaceMapper->ScalarVisibilityOff();
  // (A global setting of VTK's mappers. The units, in depth-buffer steps, must cover the gap
  // between the two triangulations of the surface where it faces the camera.)
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  this->SurfaceMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-4, -2000);
  this->SurfaceActor->SetMapper(this->SurfaceMapper);
  vtkProperty* glass = this->SurfaceActor->GetProperty();
  glass->SetColor(0.80, 0.88, 1.0);
  glass->SetOpacity(0.4);
  glass->SetSpecular(0.6);
  glass->SetSpecularPower(40);

  // The tracked mesh, smooth-shaded (normals of the current positions; splitting off keeps the
  // points and their arrays as the tracker gives them).
  this->MeshNormals->SetInputConnection(this->Tracker->GetOutputPort());
  this->MeshNormals->SplittingOff();
  this->MeshNormals->ConsistencyOff();
  this->MeshMapper->SetInputConnection(this->MeshNormals->GetOutputPort());
  this->MeshMapper->SetScalarModeToUsePointFieldData();
  this->MeshMapper->SetColorModeToMapScalars(); // the checker's unsigned chars are no colours
  this->MeshMapper->InterpolateScalarsBeforeMappingOn();
  this->MeshActor->SetMapper(this->MeshMapper);
  this->MeshActor->GetProperty()->SetSpecular(0.2);
  this->MeshActor->GetProperty()->SetSpecularPower(20);

  // Determinacy spans decades (rigid completion: a median near 1e-3 on the three-ball scene,
  // exactly 0 for the normal velocity's single row), so its colours are logarithmic.
  this->DeterminacyColours->SetScaleToLog10();
  this->DeterminacyColours->SetHueRange(0.667, 0.0);
  this->DeterminacyColours->SetTableRange(DeterminacyFloor, 1.0);
  this->DeterminacyColours->Build();
  this->CheckerColours->SetNumberOfTableValues(2);
  this->CheckerColours->SetTableValue(0, 0.96, 0.92, 0.80);
  this->CheckerColours->SetTableValue(1, 0.12, 0.42, 0.52);
  this->CheckerColours->SetTableRange(0.0, 1.0);
  this->CheckerColours->Build();
  this->ColourByChecker = o.Checker;
  this->UpdateColouring();

  this->Text->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
  this->Text->GetTextProperty()->SetFontFamilyToArial();
  this->Text->SetPosition(8, 6);

  this->Renderer->AddActor(this->MeshActor);
  this->Renderer->AddActor(this->SurfaceActor);
  this->Renderer->AddActor2D(this->Text);
  this->Renderer->SetBackground(0.09, 0.10, 0.14);

  // An oblique view of the z = 0 plane the scenes turn in, framing the box the scene stays in.
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0], centre[1] - 1.0, centre[2] + 0.8);
  camera->SetViewUp(0, 0, 1);
  this->Renderer->ResetCamera(bounds);
  camera->Zoom(1.4);

  this->Restart();
}

TrackingView::~TrackingView() = default;

void TrackingView::Show(int step)
{
  const double t = this->Times[step];
  vtkPolyData* mesh = surftrack_common::TrackTo(this->Tracker, t, this->Log);
  this->Step = step;
  if (step == 0)
  {
    // The tracker's first output is the painted mesh projected onto the surface: the material
    // whose exact motion the scene gives.
    this->Exact = std::make_unique<surftrack_common::ExactError>(this->Scene, t, mesh);
  }
  this->MeanError = this->Exact->Percent(this->Exact->Measure(t, mesh, false).Mean);
  this->Contour->UpdateTimeStep(t);
  this->UpdateText();
}

void TrackingView::Advance()
{
  if (!this->AtEnd())
  {
    this->Show(this->Step + 1);
  }
}

void TrackingView::Restart()
{
  this->Tracker->ResetCache();
  this->Show(0);
}

void TrackingView::SetMethod(int method)
{
  this->Tracker->SetVelocityMethod(method);
  this->Restart();
}

void TrackingView::ToggleFairing()
{
  this->Tracker->SetFairingIterations(this->Tracker->GetFairingIterations() > 0 ? 0 : FairingOn);
  this->Restart();
}

void TrackingView::ToggleColouring()
{
  this->ColourByChecker = !this->ColourByChecker;
  this->UpdateColouring();
  this->UpdateText();
}

void TrackingView::SetNote(const std::string& note)
{
  this->Note = note;
  this->UpdateText();
}

void TrackingView::UpdateColouring()
{
  this->MeshMapper->SelectColorArray(this->ColourByChecker ? "Checker" : "Determinacy");
  this->MeshMapper->SetLookupTable(
    this->ColourByChecker ? this->CheckerColours.Get() : this->DeterminacyColours.Get());
  this->MeshMapper->SetScalarRange(this->ColourByChecker ? 0.0 : DeterminacyFloor, 1.0);
  this->MeshMapper->UseLookupTableScalarRangeOff();
  this->MeshMapper->ScalarVisibilityOn();
}

std::string TrackingView::StatusLine() const
{
  return this->ProgressText() + " | " + this->SettingsText();
}

std::string TrackingView::ProgressText() const
{
  std::ostringstream line;
  line << MethodTitle(this->Tracker->GetVelocityMethod()) << " | step " << this->Step << "/"
       << this->GetNumberOfSteps() << ", t = " << std::fixed << std::setprecision(3)
       << this->Times[this->Step] << " | error " << std::setprecision(2) << this->MeanError
       << " % of radius";
  return line.str();
}

std::string TrackingView::SettingsText() const
{
  std::ostringstream line;
  line << "fairing " << this->Tracker->GetFairingIterations() << " | colour: "
       << (this->ColourByChecker ? "checker" : "Determinacy (log, blue 1e-4 .. red 1)");
  return line.str();
}

void TrackingView::UpdateText()
{
  // Two lines: what the run shows, then the settings and the note.
  const std::string text = this->ProgressText() + "\n" + this->SettingsText() +
    (this->Note.empty() ? "" : " | " + this->Note);
  this->Text->SetInput(text.c_str());
  // About 70 characters across the window, within readable sizes.
  const int width = this->Renderer->GetRenderWindow() ? this->Renderer->GetSize()[0] : 960;
  this->Text->GetTextProperty()->SetFontSize(std::max(9, std::min(18, width / 36)));
}
