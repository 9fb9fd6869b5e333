#include "SurftrackOptions.h"

#include "vtkPaperSceneSource.h"

#include <iostream>

namespace surftrack_cli
{
using namespace surftrack_common;

namespace
{
// Scene and method names come from the module (vtkPaperSceneSource::GetSceneName,
// vtkSurfaceTracker::GetVelocityMethodName), so the CLI, the viewer and Python agree.
const Choices Methods =
  ChoicesOf(vtkSurfaceTracker::GetVelocityMethodName, vtkSurfaceTracker::BAND_FLOW + 1);
const Choices Scenes = ChoicesOf(vtkPaperSceneSource::GetSceneName, vtkPaperSceneSource::SCREW + 1);
const Choices Formulas = { { "kanatani", vtkSurfaceTracker::KANATANI },
  { "belyaev", vtkSurfaceTracker::BELYAEV } };
const Choices FairingProjections = { { "each-pass", vtkSurfaceTracker::PROJECT_EACH_PASS },
  { "once", vtkSurfaceTracker::PROJECT_ONCE },
  { "newton-step", vtkSurfaceTracker::PROJECT_NEWTON_STEP },
  { "local-quadric", vtkSurfaceTracker::PROJECT_LOCAL_QUADRIC } };

const char* const Description =
  "\n"
  "Tracks a triangle mesh of the surface f = ISO through a time series of implicit\n"
  "fields f(x, t) with vtkSurfaceTracker (the surface's own velocity, tangential part\n"
  "included) and writes the mesh of each frame. The series is a ParaView collection\n"
  "(.pvd) of image data (.vti), or a built-in scene of the paper, whose exact motion\n"
  "gives the error.\n";

const char* const Epilogue =
  "Writes DIR/tracked.pvd and DIR/tracked_NNNNN.vtp (NNNNN: frame index from the start)\n"
  "with the tracker's point arrays; with several methods, DIR/METHOD/... for each and\n"
  "DIR/summary.csv. In scene mode each mesh also has the point array ExactPositionError\n"
  "(distance from the exact position), and the summary gives its mean and max in % of\n"
  "the ball radius, at the end and averaged over the frames after the first.\n"
  "Input files are never overwritten.\n"
  "Exit status: 0 success, 1 runtime failure, 2 bad usage.\n";

/// The option table, bound to `o`.
void DefineOptions(CommandLine& cl, Options& o)
{
  TrackerParameters& p = o.Tracker;
  using T = vtkSurfaceTracker;
  cl.Section("Input:");
  cl.Positional("FIELD.pvd", "collection of .vti frames (each DataSet's timestep, file)",
    [&o](const std::string& arg) {
      if (!o.Series.empty())
      {
        throw UsageError("more than one input series ('" + o.Series.string() + "', '" + arg + "')");
      }
      o.Series = arg;
    });
  cl.Text("--surface", "INITIAL.vtp", "initial mesh",
      { "", [&o](const std::string& file) { o.Surface = file; } }, true)
    .DefaultText("contour of the first frame");
  cl.Text("--array", "NAME", "point array of the field", Bind(o.ArrayName), true)
    .DefaultText("the active scalars");
  cl.Choice("--scene", "NAME",
    "built-in scene instead of FIELD.pvd: " + JoinNames(Scenes, ", ", " or ") +
      " (vtkPaperSceneSource)",
    Bind(o.Scene), Scenes);
  cl.Real(
    "--revolutions", "R", "scene length in revolutions", Bind(o.Revolutions), Bounds::AtLeast(0.0));
  cl.Integer("--frames-per-revolution", "N", "scene time steps per revolution",
    Bind(o.FramesPerRevolution), 1);
  cl.Integer("--grid", "N", "scene field sampled on N^3 points", Bind(o.Grid), 6, 2048);

  cl.Section("Tracking:");
  cl.ChoiceList("--method", "LIST",
    JoinNames(Methods, ", ", " or ") + ", or a comma list run in turn, each into DIR/METHOD/",
    Bind(o.Methods), Methods);
  cl.Choice("--formula", "NAME", "Gaussian curvature: " + JoinNames(Formulas, ", ", " or "),
    p(&T::SetCurvatureFormula, &T::GetCurvatureFormula), Formulas);
  cl.Real("--iso", "V", "iso value of the tracked surface", p(&T::SetIsoValue, &T::GetIsoValue));
  cl.Real("--level-set-weight", "W", "weight of the level-set row",
    p(&T::SetLevelSetWeight, &T::GetLevelSetWeight), Bounds::AtLeast(0.0));
  cl.Real("--total-velocity-weight", "W", "weight of the total-velocity rows",
    p(&T::SetTotalVelocityWeight, &T::GetTotalVelocityWeight), Bounds::AtLeast(0.0));
  cl.Real("--curvature-weight", "W", "weight of the curvature rows",
    p(&T::SetCurvatureWeight, &T::GetCurvatureWeight), Bounds::AtLeast(0.0));
  cl.Real("--singular-threshold", "S", "relative damping of the per-vertex solve, in [0, 1]",
    p(&T::SetSingularValueThreshold, &T::GetSingularValueThreshold), Bounds::In(0.0, 1.0));
  cl.Real("--neighbourhood-radius", "R",
    "rigid: neighbourhood radius, in median curvature radii of the initial surface",
    p(&T::SetNeighbourhoodRadius, &T::GetNeighbourhoodRadius), Bounds::AtLeast(1e-3));
  cl.Real("--completion-threshold", "S", "rigid: damping toward the neighbourhood's rigid motion",
    p(&T::SetCompletionThreshold, &T::GetCompletionThreshold), Bounds::AtLeast(0.0));
  cl.Real("--rigid-damping", "D", "rigid: damping of the fitted rotation",
    p(&T::SetRigidDamping, &T::GetRigidDamping), Bounds::In(0.0, 1.0));
  cl.Integer("--band-flow-iterations", "N",
    "band: Gauss-Newton iterations of each neighbourhood's fit per step, in [1, 100]",
    p(&T::SetBandFlowIterations, &T::GetBandFlowIterations), 1, 100);
  cl.Integer("--fairing-iterations", "N", "fairing passes per step, 0 for none",
    p(&T::SetFairingIterations, &T::GetFairingIterations), 0);
  cl.Real("--fairing-stiffness", "S", "spring stiffness, in [0, 1]",
    p(&T::SetFairingStiffness, &T::GetFairingStiffness), Bounds::In(0.0, 1.0));
  cl.Choice("--fairing-projection", "NAME",
    "back onto the surface after every fairing pass (each-pass, the paper's), once after the "
    "last (once), one Newton step per pass (newton-step), or on each vertex's second-order "
    "model of the field (local-quadric)",
    p(&T::SetFairingProjection, &T::GetFairingProjection), FairingProjections);
  cl.Flag("--adaptive-stiffness", "per-vertex stiffness S (1 - Determinacy)",
    p(&T::SetAdaptiveStiffness, &T::GetAdaptiveStiffness));
  cl.Flag("--remeshing", "remesh (the point and cell counts change; TrackedPointId)",
    p(&T::SetRemeshing, &T::GetRemeshing));
  cl.Flag("--no-remeshing", "keep the initial mesh's points and cells",
    p(&T::SetRemeshing, &T::GetRemeshing), false);
  cl.Real("--target-edge-length", "L", "remeshing's edge length, 0 for one grid cell",
    p(&T::SetTargetEdgeLength, &T::GetTargetEdgeLength), Bounds::AtLeast(0.0));
  cl.Flag("--topology-change", "fuse and split where the field does (the counts change)",
    p(&T::SetTopologyChange, &T::GetTopologyChange));
  cl.Flag("--no-topology-change", "keep the mesh's topology",
    p(&T::SetTopologyChange, &T::GetTopologyChange), false);
  cl.Real("--start-time", "T", "first time step at or after T", Bind(o.StartTime))
    .DefaultText("the first");
  cl.Real("--end-time", "T", "last time step at or before T", Bind(o.EndTime))
    .DefaultText("the last");
  cl.Integer("--threads", "N",
      "N threads, STDThread backend when N > 1, Sequential for 1 (vtkSMPTools)", Bind(o.Threads), 1,
      4096)
    .DefaultText("every core, STDThread, unless VTK_SMP_BACKEND_IN_USE is set");

  cl.Section("Output:");
  cl.Text("-o, --output", "DIR", "output folder, created if missing", Bind(o.Output));
  cl.Integer("--every", "K", "write every K-th frame, and the last", Bind(o.Every), 1);
  cl.Flag("--quiet", "no progress and no warnings on stderr", Bind(o.Quiet));
  cl.Flag("-h, --help", "print this help and exit", Bind(o.Help));
}
}

Options::Options()
{
  vtkNew<vtkPaperSceneSource> scene;
  this->Revolutions = scene->GetRevolutions();
  this->FramesPerRevolution = scene->GetFramesPerRevolution();
  this->Methods = { this->Tracker.Prototype->GetVelocityMethod() };
}

bool ParseArguments(int argc, char* argv[], Options& o)
{
  CommandLine cl("usage: surftrack FIELD.pvd [--surface INITIAL.vtp] [options]\n"
                 "       surftrack --scene " +
      JoinNames(Scenes, "|") + " [options]\n" + Description,
    Epilogue);
  DefineOptions(cl, o);
  cl.Parse(argc, argv);
  if (o.Help)
  {
    cl.PrintHelp(std::cout);
    return false;
  }
  if (o.Scene >= 0 && !o.Series.empty())
  {
    throw UsageError("give either FIELD.pvd or --scene, not both");
  }
  if (o.Scene < 0 && o.Series.empty())
  {
    throw UsageError("no input: give FIELD.pvd or --scene NAME");
  }
  if (o.Scene < 0 &&
    (cl.Given("--revolutions") || cl.Given("--frames-per-revolution") || cl.Given("--grid")))
  {
    throw UsageError("--revolutions, --frames-per-revolution and --grid need --scene");
  }
  if (o.EndTime < o.StartTime)
  {
    throw UsageError("--end-time is before --start-time");
  }
  return true;
}

std::string MethodName(int method)
{
  return NameOf(Methods, method);
}

std::string FormulaName(int formula)
{
  return NameOf(Formulas, formula);
}
}
