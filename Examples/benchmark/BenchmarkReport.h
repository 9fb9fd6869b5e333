// surftrack_benchmark: the measured rows, their CSV form, and the printed tables and targets.
#ifndef SurfaceTracking_BenchmarkReport_h
#define SurfaceTracking_BenchmarkReport_h

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace surftrack_benchmark
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

// One measured run: a configuration, a backend, a method and a fairing setting.
struct Row
{
  std::string config, backend, method;
  int grid = 0, vertices = 0, triangles = 0, threads = 1, fairing = 0, steps = 0, warmup = 0;
  double msMedian = NaN, msMin = NaN, msMax = NaN, vertexStepsPerSecond = NaN;
  double feMs = NaN, trackerOverFe = NaN;
  double derivatives = NaN, solve = NaN, projection = NaN, fairingMs = NaN;
  double filterMs = NaN, filterOverFe = NaN, filterDiff = NaN;
  double diffVsFirst = NaN;
  double cpuShare = NaN;
  double framesMB = NaN, peakMB = NaN;

  // The numeric columns after the first ten, in CSV order (one list for writing and reading).
  std::array<double*, 17> Numbers()
  {
    return { &this->msMedian, &this->msMin, &this->msMax, &this->vertexStepsPerSecond, &this->feMs,
      &this->trackerOverFe, &this->derivatives, &this->solve, &this->projection, &this->fairingMs,
      &this->filterMs, &this->filterOverFe, &this->filterDiff, &this->diffVsFirst, &this->cpuShare,
      &this->framesMB, &this->peakMB };
  }

  static const char* Header()
  {
    return "config,grid_points_per_axis,vertices,triangles,backend,threads,method,"
           "fairing_iterations,timed_steps,warmup_steps,ms_per_step_median,ms_per_step_min,"
           "ms_per_step_max,vertex_steps_per_s,flying_edges_ms_median,tracker_over_flying_edges,"
           "phase_derivatives_ms,phase_solve_ms,phase_projection_ms,phase_fairing_ms,"
           "filter_ms_per_step_median,filter_over_flying_edges,filter_vs_core_max_diff,"
           "max_diff_vs_first_backend,cpu_share,frames_mb,peak_rss_mb";
  }
  std::string Csv() const;
  static Row Parse(const std::string& line);
};

/// v with `digits` decimals, or "-" for NaN.
std::string Fixed(double v, int digits);

/// The rows as a table (one line each).
void PrintTable(const std::vector<Row>& rows);
/// Per configuration (on the last backend, curvature): memory, the phase sum against the step,
/// fairing by difference, the filter.
void PrintSummaries(const std::vector<Row>& rows, const std::vector<std::string>& configs,
  const std::string& lastBackend);
/// The targets of the performance issue, measured (met / missed with the figures);
/// firstBackend is the reference of the identity and linearity checks; defaults is the short
/// name of vtkSurfaceTracker's default velocity method (the targets' "defaults").
void PrintTargets(
  const std::vector<Row>& rows, const std::string& firstBackend, const std::string& defaults);
}

#endif
