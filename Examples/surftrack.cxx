/**
 * surftrack: track a surface through a time series of implicit fields, from the command line.
 *
 * The series is either a ParaView collection (.pvd) of image data files (.vti), read frame by
 * frame (Examples/common/PvdSeries.h), or one of the paper's scenes (vtkPaperSceneSource ->
 * vtkMetaballField), whose exact rigid motion gives the tracking error. vtkSurfaceTracker is
 * driven one time step at a time (UpdateTimeStep(t_k) for k = 0, 1, ...), so each step is timed
 * alone and the mesh of every due frame is written as it comes.
 *
 * The command line is Examples/cli/SurftrackOptions.h, the progress and summary
 * Examples/cli/SurftrackReport.h. Only plain VTK is used (no ParaView classes). Every VTK error
 * is caught (the program installs its own vtkOutputWindow, Examples/common/Messages.h) and ends
 * the program with one line "surftrack: error: ..." and exit status 1; bad usage exits 2. Run
 * `surftrack --help` for the options.
 */
#include "Messages.h"
#include "PvdSeries.h"
#include "SceneField.h"
#include "SurftrackOptions.h"
#include "SurftrackReport.h"
#include "Tracking.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkSurfaceTracker.h"
#include "vtkXMLPolyDataReader.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using namespace surftrack_common;
using namespace surftrack_cli;

/// The frames to track (times from the start time to the end time) and which of them to write.
struct Plan
{
  std::vector<double> Times;
  std::vector<bool> Write;
};

Plan MakePlan(const std::vector<double>& steps, const Options& o)
{
  if (o.StartTime > steps.back() + TimeSlack(steps.back()))
  {
    throw std::runtime_error("--start-time " + Number(o.StartTime) +
      " is after the last time step, " + Number(steps.back()));
  }
  Plan plan;
  for (double t : steps)
  {
    if (t <= o.EndTime + TimeSlack(o.EndTime))
    {
      plan.Times.push_back(t);
    }
  }
  if (plan.Times.empty())
  {
    throw std::runtime_error("no time step at or before --end-time " + Number(o.EndTime) +
      " (the first is " + Number(steps.front()) + ")");
  }
  const std::size_t n = plan.Times.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    plan.Write.push_back(k % static_cast<std::size_t>(o.Every) == 0 || k + 1 == n);
  }
  return plan;
}

/// The collection one method's run writes: DIR/tracked.pvd, or DIR/METHOD/tracked.pvd.
fs::path CollectionOf(const Options& o, int method)
{
  const fs::path folder = o.Output;
  return (o.Methods.size() > 1 ? folder / MethodName(method) : folder) / "tracked.pvd";
}

/// Refuses (UsageError) when a file the run would write is one of the input files.
void CheckNoInputOverwritten(
  const Options& o, const Plan& plan, const std::vector<fs::path>& inputs)
{
  std::vector<fs::path> outputs;
  for (int method : o.Methods)
  {
    const PvdSeriesWriter series(CollectionOf(o, method));
    outputs.push_back(series.Collection());
    for (std::size_t k = 0; k < plan.Times.size(); ++k)
    {
      if (plan.Write[k])
      {
        outputs.push_back(series.FileOf(k));
      }
    }
  }
  if (o.Methods.size() > 1)
  {
    outputs.push_back(fs::path(o.Output) / "summary.csv");
  }
  for (const fs::path& out : outputs)
  {
    for (const fs::path& in : inputs)
    {
      std::error_code ec;
      if (fs::equivalent(out, in, ec) && !ec)
      {
        throw UsageError("the output " + Quoted(out) + " would overwrite the input " + Quoted(in) +
          "; choose another output folder (-o)");
      }
    }
  }
}

/// The pipeline upstream of the tracker: the field series and the optional initial mesh.
struct Inputs
{
  vtkSmartPointer<vtkAlgorithm> Field;
  vtkSmartPointer<vtkPolyData> Surface;       // null: contour the first frame
  vtkSmartPointer<vtkPaperSceneSource> Scene; // scene mode only: the exact motion
  std::vector<fs::path> Files;                // every input file, never to be overwritten
};

Inputs MakeInputs(const Options& o)
{
  Inputs inputs;
  if (o.Scene >= 0)
  {
    const SceneField wired = MakeSceneField(o.Scene, o.Revolutions, o.FramesPerRevolution, o.Grid);
    inputs.Scene = wired.Scene;
    inputs.Field = wired.Field;
  }
  else
  {
    std::vector<PvdFrame> frames = ReadPvdCollection(o.Series);
    inputs.Files.push_back(o.Series);
    for (const PvdFrame& frame : frames)
    {
      inputs.Files.push_back(frame.File);
    }
    inputs.Field = MakePvdSeriesSource(std::move(frames), o.ArrayName);
  }
  if (!o.Surface.empty())
  {
    std::error_code ec;
    if (!fs::is_regular_file(o.Surface, ec))
    {
      throw std::runtime_error("cannot read the surface " + Quoted(o.Surface) + ": no such file");
    }
    vtkNew<vtkXMLPolyDataReader> reader;
    const std::string error = ReadXMLFile(reader.Get(), o.Surface);
    if (!error.empty())
    {
      throw std::runtime_error(error);
    }
    inputs.Surface = reader->GetOutput();
    inputs.Files.push_back(o.Surface);
  }
  return inputs;
}

vtkSmartPointer<vtkSurfaceTracker> MakeTracker(const Options& o, int method, const Inputs& inputs)
{
  auto tracker = vtkSmartPointer<vtkSurfaceTracker>::New();
  tracker->SetInputConnection(0, inputs.Field->GetOutputPort());
  if (inputs.Surface)
  {
    tracker->SetSurfaceData(inputs.Surface);
  }
  if (!o.ArrayName.empty())
  {
    tracker->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, o.ArrayName.c_str());
  }
  o.Tracker.CopyTo(tracker);
  tracker->SetVelocityMethod(method);
  if (std::isfinite(o.StartTime))
  {
    tracker->SetStartTime(o.StartTime);
  }
  return tracker;
}

/// Tracks through the plan's frames with one method, writing the due frames and measuring the
/// error in scene mode.
Result Track(const Options& o, int method, const Inputs& inputs, const Plan& plan, MessageLog* log)
{
  Result result;
  result.Method = method;
  PvdSeriesWriter series(CollectionOf(o, method));
  CreateFolder(series.Collection().parent_path());
  vtkSmartPointer<vtkSurfaceTracker> tracker = MakeTracker(o, method, inputs);
  std::unique_ptr<ExactError> exact;
  double sumOfMeans = 0.0;
  Progress progress(o.Quiet, MethodName(method), plan.Times.size());

  for (std::size_t k = 0; k < plan.Times.size(); ++k)
  {
    const double t = plan.Times[k];
    const auto start = std::chrono::steady_clock::now();
    vtkPolyData* output = TrackTo(tracker, t, log);
    const std::chrono::duration<double, std::milli> elapsed =
      std::chrono::steady_clock::now() - start;
    if (k == 0)
    {
      result.Vertices = output->GetNumberOfPoints();
      if (inputs.Scene)
      {
        exact = std::make_unique<ExactError>(inputs.Scene, t, output);
      }
    }
    else
    {
      result.StepMilliseconds += elapsed.count();
    }
    result.Frames = k + 1;

    vtkNew<vtkPolyData> mesh;
    mesh->ShallowCopy(output);
    if (exact)
    {
      const ExactError::Distances error = exact->Measure(t, mesh, true);
      result.HasError = true;
      result.FinalMeanError = exact->Percent(error.Mean);
      result.FinalMaxError = exact->Percent(error.Max);
      sumOfMeans += k > 0 ? result.FinalMeanError : 0.0;
    }
    if (plan.Write[k])
    {
      series.Write(mesh, k, t);
    }
    progress.Update(k + 1);
  }
  result.MeanOverFrames = result.Steps() ? sumOfMeans / result.Steps() : 0.0;
  result.Written = series.Written();
  result.Collection = series.Collection();
  series.WriteCollection();
  return result;
}

int Run(int argc, char* argv[], MessageLog* log)
{
  Options o;
  if (!ParseArguments(argc, argv, o))
  {
    return 0; // --help
  }
  log->Quiet = o.Quiet;
  if (o.Threads > 1)
  {
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(o.Threads);
  }
  else if (o.Threads == 1)
  {
    vtkSMPTools::SetBackend("Sequential");
  }
  else
  {
    surftrack_common::UseEveryCore();
  }

  const Inputs inputs = MakeInputs(o);
  const Plan plan = MakePlan(TrackerTimeSteps(MakeTracker(o, o.Methods.front(), inputs), log), o);
  CheckNoInputOverwritten(o, plan, inputs.Files);
  CreateFolder(o.Output);

  std::vector<Result> results;
  for (int method : o.Methods)
  {
    results.push_back(Track(o, method, inputs, plan, log));
  }
  if (results.size() > 1)
  {
    WriteSummaryTable(fs::path(o.Output) / "summary.csv", results);
  }
  PrintSummary(o, plan.Times, results);
  return 0;
}
}

int main(int argc, char* argv[])
{
  // Every VTK message goes through the log: errors end the program with one line of our own.
  MessageLog* log = MessageLog::Install("surftrack");
  return RunProgram("surftrack", [&]() { return Run(argc, argv, log); });
}
