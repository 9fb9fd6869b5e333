/**
 * surftrack_remesh_benchmark: what remeshing (Filters/Core/Remesh.h) costs against a tracking
 * step, and what the target edge length does, on the paper's rotation scene.
 *
 * Table 1, the target edge length L in grid cells: the Flying Edges contour of frame 0 remeshed
 * with 5 iterations at each L; its vertex count against the contour's, quality, how far the
 * triangles are from the field's surface (first-order distance |f - iso| / |grad f| at the
 * triangles' centroids and edge midpoints, in cells), the remeshing time and the time of one
 * tracking step (rigid completion, vtkSurfaceTracker's defaults) on the remeshed mesh.
 *
 * Table 2, the cost per step: the mesh tracked for a few steps, then remeshed with 1 iteration
 * (what a remesh after every step costs) with 12 doubles of point attributes (as many as the
 * tracker's output arrays), against the step; median of the repetitions.
 *
 * Times are wall-clock on the current vtkSMPTools backend (--threads N selects STDThread).
 */
#include "BenchmarkMeasures.h"
#include "BenchmarkScenes.h"
#include "MeshQuality.h"
#include "Remesh.h"
#include "SurfaceTrackerAdapter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace
{
using surftrack::GridField;
using surftrack::Vec3;
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

double Median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The surface f = 0 of one frame, as the remesher sees it.
surftrack::SurfaceCallbacks Surface(const GridField& field)
{
  const double h = field.MeanSpacing();
  surftrack::SurfaceCallbacks s;
  s.project = [&field, h](Vec3& x) {
    Vec3 y = x;
    const auto r = surftrack::ProjectOntoLevelSet(field, 0.0, y, 10, 1e-9 * h, 4.0 * h);
    if (r != surftrack::ProjectionResult::Converged)
    {
      return false;
    }
    x = y;
    return true;
  };
  s.normal = [&field](const Vec3& x, Vec3& n) {
    surftrack::Jet jet;
    if (!field.Evaluate(x, 1, jet) || !(jet.g.squaredNorm() > 0.0))
    {
      return false;
    }
    n = jet.g.normalized();
    return true;
  };
  return s;
}

// Largest and mean first-order distance (cells) of the triangles' centroids and edge midpoints
// from the surface: how well the piecewise-linear mesh approximates it.
void Deviation(const GridField& field, const surftrack::SurfaceMesh& m, double& worst, double& mean)
{
  const double h = field.MeanSpacing();
  worst = mean = 0.0;
  size_t n = 0;
  const auto sample = [&](const Vec3& x) {
    surftrack::Jet jet;
    if (field.Evaluate(x, 1, jet) && jet.g.norm() > 0.0)
    {
      const double d = std::abs(jet.f) / jet.g.norm() / h;
      worst = std::max(worst, d);
      mean += d;
      ++n;
    }
  };
  for (const auto& t : m.triangles)
  {
    const Vec3 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    sample((a + b + c) / 3.0);
    sample(0.5 * (a + b));
    sample(0.5 * (b + c));
    sample(0.5 * (c + a));
  }
  mean /= std::max<size_t>(n, 1);
}

double StepMs(const GridField& f0, const surftrack_benchmark::Frames& frames,
  const surftrack::SurfaceMesh& m, int threads, int steps, std::vector<Vec3>* after = nullptr)
{
  const surftrack::TrackerOptions options =
    surftrack_benchmark::DefaultOptions(surftrack::VelocityMethod::RigidCompletion, 10);
  const surftrack::MeshTracker start =
    surftrack_benchmark::StartTracker(f0, m.points, m.triangles, options);
  const surftrack_benchmark::TrackRun run =
    surftrack_benchmark::Track(start, frames, 1, steps, threads);
  if (after)
  {
    *after = run.points;
  }
  return Median(run.stepMs);
}
}

int main(int argc, char** argv)
{
  int grid = 64, threads = 1, steps = 3, repetitions = 5;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const auto value = [&]() {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "%s needs a value\n", a.c_str());
        std::exit(2);
      }
      return std::atoi(argv[++i]);
    };
    if (a == "--grid")
    {
      grid = std::max(16, value());
    }
    else if (a == "--threads")
    {
      threads = std::max(1, value());
    }
    else if (a == "--steps")
    {
      steps = std::max(1, value());
    }
    else
    {
      std::printf("usage: surftrack_remesh_benchmark [--grid N (64)] [--threads N (1)] "
                  "[--steps N (3)]\n");
      return a == "--help" ? 0 : 2;
    }
  }
  if (!surftrack_benchmark::UseBackend(threads > 1
          ? surftrack_benchmark::Backend{ "STDThread", threads }
          : surftrack_benchmark::Backend{ "Sequential", 1 }))
  {
    std::fprintf(stderr, "backend not available\n");
    return 1;
  }
  surftrack_benchmark::SceneConfig config;
  surftrack_benchmark::ParseConfig("rotation-" + std::to_string(grid), config);
  surftrack_benchmark::Frames frames;
  surftrack_benchmark::AppendFrames(config, 0, steps + 2, frames);
  const GridField& f0 = frames.fields.front();
  const double h = f0.MeanSpacing();
  surftrack::SurfaceMesh contour;
  surftrack_benchmark::ContourMesh(f0, contour.points, contour.triangles);
  const surftrack::SurfaceCallbacks surface0 = Surface(f0);
  std::printf("rotation scene, %d^3 grid, %d thread(s); Flying Edges contour of frame 0: %zu "
              "vertices\n\n",
    grid, threads, contour.points.size());

  std::printf("Table 1: target edge length (5 iterations from the contour)\n");
  std::printf("| L (cells) | vertices | / contour | min-angle p1 | edge p99/p1 | deviation max "
              "| mean (cells) | remesh ms | step ms |\n|---|---|---|---|---|---|---|---|---|\n");
  {
    double worst, mean;
    Deviation(f0, contour, worst, mean);
    const surftrack::MeshQuality q = surftrack::MeasureQuality(contour.points, contour.triangles);
    std::printf("| contour | %zu | 1.00 | %.1f | %.1f | %.4f | %.4f | - | %.1f |\n",
      contour.points.size(), q.minAngleP1, q.edgeP99 / q.edgeP1, worst, mean,
      StepMs(f0, frames, contour, threads, steps));
  }
  for (const double cells : { 0.5, 0.75, 1.0, 1.5, 2.0 })
  {
    surftrack::SurfaceMesh m = contour;
    surftrack::RemeshOptions options;
    options.targetEdgeLength = cells * h;
    const Clock::time_point t0 = Clock::now();
    surftrack::Remesh(m, options, surface0, surftrack::adapter::SMPFor);
    const double ms = Ms(t0, Clock::now());
    double worst, mean;
    Deviation(f0, m, worst, mean);
    const surftrack::MeshQuality q = surftrack::MeasureQuality(m.points, m.triangles);
    std::printf("| %.2f | %zu | %.2f | %.1f | %.2f | %.4f | %.4f | %.1f | %.1f |\n", cells,
      m.points.size(), static_cast<double>(m.points.size()) / contour.points.size(), q.minAngleP1,
      q.edgeP99 / q.edgeP1, worst, mean, ms, StepMs(f0, frames, m, threads, steps));
  }

  std::printf("\nTable 2: remeshing after a step against the step (L = 1 cell)\n");
  surftrack::SurfaceMesh m = contour;
  surftrack::RemeshOptions initial;
  initial.targetEdgeLength = surftrack::AutomaticEdgeLength(h);
  surftrack::Remesh(m, initial, surface0, surftrack::adapter::SMPFor);
  std::vector<Vec3> tracked;
  const double stepMs = StepMs(f0, frames, m, threads, steps, &tracked);
  m.points = tracked;
  for (int c = 0; c < 4; ++c)
  {
    m.pointChannels.push_back({ "a" + std::to_string(c), 3, surftrack::ChannelMode::Linear,
      std::vector<double>(3 * m.points.size(), 1.0) });
  }
  const surftrack::SurfaceCallbacks surface1 = Surface(frames.fields[steps + 1]);
  std::printf("| remesh | vertices | ms | / step (%.1f ms) | splits | collapses | flips |\n"
              "|---|---|---|---|---|---|---|\n",
    stepMs);
  for (const int iterations : { 1, 5 })
  {
    std::vector<double> ms;
    surftrack::RemeshCounts counts;
    for (int r = 0; r < repetitions; ++r)
    {
      surftrack::SurfaceMesh copy = m;
      surftrack::RemeshOptions options = initial;
      options.iterations = iterations;
      const Clock::time_point t0 = Clock::now();
      counts = surftrack::Remesh(copy, options, surface1, surftrack::adapter::SMPFor);
      ms.push_back(Ms(t0, Clock::now()));
    }
    std::printf("| %d iteration%s | %zu | %.1f | %.0f %% | %ld | %ld | %ld |\n", iterations,
      iterations > 1 ? "s" : "", m.points.size(), Median(ms), 100.0 * Median(ms) / stepMs,
      counts.splits, counts.collapses, counts.flips);
  }
  return 0;
}
