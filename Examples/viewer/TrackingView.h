/**
 * TrackingView: the viewer's pipeline and scene, stepped one time step at a time.
 *
 * Pipeline: vtkPaperSceneSource -> vtkMetaballField (the scene's suggested bounds and threshold,
 * Grid^3 samples) -> vtkSurfaceTracker. The tracker's Surface input is the contour of the first
 * frame with a painted point array "Checker" (a 3D checkerboard of the initial positions): the
 * tracker passes it through, so the checker shows where the material went.
 *
 * The renderer shows the implicit surface (a vtkFlyingEdges3D contour of the current frame's
 * field, translucent, drawn slightly toward the camera so that it glazes the mesh it coincides
 * with instead of fighting it for depth) and the tracked mesh (smooth-shaded, coloured by
 * Determinacy or by the checker), and the status text: method, step and time, and the mean
 * distance of the vertices from their exact positions (the scene's rigid motion applied to the
 * first frame's tracked points), in % of the ball radius; below it the fairing and colouring.
 *
 * The tracker restarts from the first frame whenever one of its parameters changes, so SetMethod
 * and ToggleFairing restart the run here too.
 */
#ifndef TrackingView_h
#define TrackingView_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

namespace surftrack_common
{
class ExactError;
class MessageLog;
}

struct ViewerOptions;
class vtkActor;
class vtkFlyingEdges3D;
class vtkLookupTable;
class vtkMetaballField;
class vtkPaperSceneSource;
class vtkPolyDataMapper;
class vtkPolyDataNormals;
class vtkRenderer;
class vtkSurfaceTracker;
class vtkTextActor;

class TrackingView
{
public:
  /// Builds the pipeline and tracks the first frame. Throws std::runtime_error when the scene
  /// has no surface or the tracker fails (with the first VTK error kept by `log`, may be null).
  TrackingView(const ViewerOptions& options, surftrack_common::MessageLog* log);
  ~TrackingView();
  TrackingView(const TrackingView&) = delete;
  TrackingView& operator=(const TrackingView&) = delete;

  vtkRenderer* GetRenderer() const { return this->Renderer; }

  /// Number of steps in the series (time steps after the first).
  int GetNumberOfSteps() const { return static_cast<int>(this->Times.size()) - 1; }
  int GetStep() const { return this->Step; }
  bool AtEnd() const { return this->Step >= this->GetNumberOfSteps(); }

  /// Tracks one more time step (nothing at the end). Throws std::runtime_error on failure.
  void Advance();
  /// Back to the first frame.
  void Restart();
  /// A vtkSurfaceTracker::VelocityMethods value; restarts.
  void SetMethod(int method);
  /// Fairing 10 <-> 0 passes per step; restarts.
  void ToggleFairing();
  /// Colour by Determinacy <-> by the painted checker.
  void ToggleColouring();

  /// Shows `note` (e.g. "paused") after the settings in the status text.
  void SetNote(const std::string& note);
  /// The on-screen text in one line, without the note.
  std::string StatusLine() const;

private:
  std::string ProgressText() const; // method, step, time, error
  std::string SettingsText() const; // fairing, colouring
  void Show(int step);
  void UpdateColouring();
  void UpdateText();

  surftrack_common::MessageLog* Log;
  vtkSmartPointer<vtkPaperSceneSource> Scene;
  vtkSmartPointer<vtkMetaballField> Field;
  vtkNew<vtkSurfaceTracker> Tracker;
  vtkNew<vtkFlyingEdges3D> Contour;
  vtkNew<vtkPolyDataNormals> MeshNormals;
  vtkNew<vtkPolyDataMapper> SurfaceMapper;
  vtkNew<vtkPolyDataMapper> MeshMapper;
  vtkNew<vtkActor> SurfaceActor;
  vtkNew<vtkActor> MeshActor;
  vtkNew<vtkLookupTable> DeterminacyColours;
  vtkNew<vtkLookupTable> CheckerColours;
  vtkNew<vtkTextActor> Text;
  vtkNew<vtkRenderer> Renderer;

  std::vector<double> Times;                           // the tracker's time steps
  std::unique_ptr<surftrack_common::ExactError> Exact; // from the first frame's tracked mesh
  int Step = 0;                                        // index into Times of the mesh shown
  double MeanError = 0;                                // % of the ball radius
  bool ColourByChecker = false;
  std::string Note;
};

#endif
