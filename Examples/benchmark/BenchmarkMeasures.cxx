#include "BenchmarkMeasures.h"

#include "SurfaceTrackerAdapter.h"
#include "TemporalImageSource.h"
#include "vtkSurfaceTracker.h"

#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace surftrack_benchmark
{
namespace
{
using surftrack::GridField;
using surftrack::MeshTracker;
using surftrack::TrackerOptions;
using surftrack::Vec3;
using surftrack::VelocityMethod;
using surftrack::adapter::SMPFor;
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// User + system CPU time of the whole process (every thread, finished ones included), ms.
double ProcessCpuMs()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return 1e3 * (usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
    1e-3 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// The already sampled frames as a temporal vtkImageData source (no work per request but a
// shallow view), for the vtkSurfaceTracker runs.
vtkSmartPointer<surftrack_common::TemporalImageSource> ServeFrames(const Frames& frames)
{
  auto server = vtkSmartPointer<surftrack_common::TemporalImageSource>::New();
  server->SetTimeSteps(frames.times);
  server->SetGridFunction([&frames](vtkInformation* info) {
    const GridField& f = frames.fields.front();
    const auto& d = f.Dimensions();
    const int extent[6] = { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 };
    info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
    info->Set(vtkDataObject::ORIGIN(), f.Origin().data(), 3);
    info->Set(vtkDataObject::SPACING(), f.Spacing().data(), 3);
    vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_DOUBLE, 1);
    return std::string();
  });
  server->SetFrameFunction([&frames](std::size_t index, double, vtkImageData* output) {
    output->ShallowCopy(WrapAsImage(frames.fields[index]));
    return std::string();
  });
  return server;
}
}

std::string Backend::Label() const
{
  return this->name == "Sequential" ? this->name : this->name + "-" + std::to_string(this->threads);
}

bool UseBackend(const Backend& backend)
{
  if (!vtkSMPTools::SetBackend(backend.name.c_str()))
  {
    return false;
  }
  vtkSMPTools::Initialize(backend.threads);
  return backend.name == vtkSMPTools::GetBackend();
}

TrackerOptions DefaultOptions(VelocityMethod method, int fairingIterations, int fairingProjection)
{
  vtkNew<vtkSurfaceTracker> filter;
  filter->SetVelocityMethod(static_cast<int>(method));
  filter->SetFairingIterations(fairingIterations);
  if (fairingProjection >= 0)
  {
    filter->SetFairingProjection(fairingProjection);
  }
  return surftrack::adapter::MakeOptions(filter);
}

const char* MethodName(VelocityMethod method)
{
  return vtkSurfaceTracker::GetVelocityMethodName(static_cast<int>(method));
}

VelocityMethod DefaultMethod()
{
  vtkNew<vtkSurfaceTracker> filter;
  return static_cast<VelocityMethod>(filter->GetVelocityMethod());
}

MeshTracker StartTracker(const GridField& frame0, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles, const TrackerOptions& options)
{
  MeshTracker tracker;
  tracker.Start(frame0, points, triangles, options, SMPFor, surftrack::adapter::LocatorSearch);
  return tracker;
}

TrackRun Track(const MeshTracker& start, const Frames& frames, int warmup, int steps, int threads)
{
  TrackRun run;
  MeshTracker tracker = start;
  double cpu = 0.0, wall = 0.0;
  std::vector<double> derivatives, solve, projection, fairing;
  for (int k = 0; k < warmup + steps; ++k)
  {
    const double dt = frames.times[k + 1] - frames.times[k];
    surftrack::StepTimings phases;
    const double c0 = ProcessCpuMs();
    const Clock::time_point t0 = Clock::now();
    tracker.Step(frames.fields[k], frames.fields[k + 1], dt, SMPFor, &phases);
    const Clock::time_point t1 = Clock::now();
    const double c1 = ProcessCpuMs();
    if (k >= warmup)
    {
      run.stepMs.push_back(Ms(t0, t1));
      cpu += c1 - c0;
      wall += Ms(t0, t1);
      derivatives.push_back(phases.derivatives);
      solve.push_back(phases.solve);
      projection.push_back(phases.projection);
      fairing.push_back(phases.fairing);
    }
  }
  run.cpuShare = cpu / (wall * threads);
  run.phases.derivatives = Median(derivatives);
  run.phases.solve = Median(solve);
  run.phases.projection = Median(projection);
  run.phases.fairing = Median(fairing);
  run.points = tracker.Points();
  return run;
}

std::vector<double> TimeFlyingEdges(const Frames& frames, int first, int last)
{
  std::vector<double> ms;
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  for (int k = first; k < last; ++k)
  {
    contour->SetInputData(WrapAsImage(frames.fields[k]));
    const Clock::time_point t0 = Clock::now();
    contour->Update();
    const Clock::time_point t1 = Clock::now();
    ms.push_back(Ms(t0, t1));
  }
  return ms;
}

FilterRun TrackWithFilter(const Frames& frames, VelocityMethod method, int fairingIterations,
  int fairingProjection, int warmup, int steps)
{
  FilterRun run;
  vtkSmartPointer<surftrack_common::TemporalImageSource> server = ServeFrames(frames);
  vtkNew<vtkSurfaceTracker> tracker;
  tracker->SetInputConnection(server->GetOutputPort());
  tracker->SetVelocityMethod(static_cast<int>(method));
  tracker->SetFairingIterations(fairingIterations);
  if (fairingProjection >= 0)
  {
    tracker->SetFairingProjection(fairingProjection);
  }
  tracker->UpdateTimeStep(frames.times[0]); // the initial contour and projection
  for (int k = 1; k <= warmup + steps; ++k)
  {
    const Clock::time_point t0 = Clock::now();
    tracker->UpdateTimeStep(frames.times[k]);
    const Clock::time_point t1 = Clock::now();
    if (k > warmup)
    {
      run.stepMs.push_back(Ms(t0, t1));
    }
  }
  vtkPolyData* output = tracker->GetOutput();
  run.points.resize(output->GetNumberOfPoints());
  for (vtkIdType i = 0; i < output->GetNumberOfPoints(); ++i)
  {
    output->GetPoint(i, run.points[i].data());
  }
  return run;
}

double TimeEvaluateLoop(
  const GridField& field, const std::vector<Vec3>& points, int repeat, int repetitions)
{
  const size_t n = points.size() * repeat;
  std::vector<double> out(n);
  std::vector<double> ms;
  for (int rep = 0; rep < repetitions; ++rep)
  {
    const Clock::time_point t0 = Clock::now();
    SMPFor(n, [&](std::size_t begin, std::size_t end) {
      surftrack::Jet jet;
      for (std::size_t i = begin; i < end; ++i)
      {
        field.Evaluate(points[i % points.size()], 1, jet);
        out[i] = jet.g[0];
      }
    });
    ms.push_back(Ms(t0, Clock::now()));
  }
  return Median(ms);
}

double Median(std::vector<double> values)
{
  if (values.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(values.begin(), values.end());
  const size_t m = values.size() / 2;
  return values.size() % 2 ? values[m] : 0.5 * (values[m - 1] + values[m]);
}

double MaxDifference(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  if (a.size() != b.size())
  {
    return std::numeric_limits<double>::infinity();
  }
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
  }
  return d;
}
}
