#include "BenchmarkReport.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

namespace surftrack_benchmark
{
namespace
{
// "bitwise", "<=1e-12 d" or "DIFFERS d" for a largest difference d; "-" for NaN.
std::string Identity(double diff)
{
  if (std::isnan(diff))
  {
    return "-"; // the reference run, or nothing to compare with
  }
  if (diff == 0.0)
  {
    return "bitwise";
  }
  std::ostringstream s;
  s << (diff <= 1e-12 ? "<=1e-12 " : "DIFFERS ") << std::scientific << std::setprecision(1) << diff;
  return s.str();
}

const Row* Find(const std::vector<Row>& rows, const std::string& config, const std::string& backend,
  const std::string& method, int fairing)
{
  for (const Row& r : rows)
  {
    if (r.config == config && r.backend == backend && r.method == method && r.fairing == fairing)
    {
      return &r;
    }
  }
  return nullptr;
}

}

std::string Row::Csv() const
{
  std::ostringstream s;
  s << std::setprecision(10) << this->config << ',' << this->grid << ',' << this->vertices << ','
    << this->triangles << ',' << this->backend << ',' << this->threads << ',' << this->method << ','
    << this->fairing << ',' << this->steps << ',' << this->warmup;
  for (const double* v : const_cast<Row*>(this)->Numbers())
  {
    s << ',';
    if (!std::isnan(*v))
    {
      s << *v;
    }
  }
  return s.str();
}

Row Row::Parse(const std::string& line)
{
  std::vector<std::string> f;
  std::stringstream in(line);
  std::string item;
  while (std::getline(in, item, ','))
  {
    f.push_back(item);
  }
  f.resize(27);
  auto num = [&](int i) { return f[i].empty() ? NaN : std::stod(f[i]); };
  Row r;
  r.config = f[0];
  r.grid = std::stoi(f[1]);
  r.vertices = std::stoi(f[2]);
  r.triangles = std::stoi(f[3]);
  r.backend = f[4];
  r.threads = std::stoi(f[5]);
  r.method = f[6];
  r.fairing = std::stoi(f[7]);
  r.steps = std::stoi(f[8]);
  r.warmup = std::stoi(f[9]);
  const std::array<double*, 17> values = r.Numbers();
  for (size_t i = 0; i < values.size(); ++i)
  {
    *values[i] = num(10 + static_cast<int>(i));
  }
  return r;
}

std::string Fixed(double v, int digits)
{
  if (std::isnan(v))
  {
    return "-";
  }
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

void PrintTable(const std::vector<Row>& rows)
{
  // One column each: width, heading.
  const std::vector<std::pair<int, const char*>> columns = { { -18, "config" }, { 5, "grid" },
    { 8, "verts" }, { -14, "  backend" }, { -13, "method" }, { 9, "ms/step" }, { 5, "cpu" },
    { 7, "Mvs/s" }, { 8, "deriv" }, { 8, "solve" }, { 8, "project" }, { 8, "fairing" },
    { 8, "FE ms" }, { 7, "trk/FE" }, { 8, "filt/FE" }, { -17, "  vs first" }, { 0, "filter" } };
  auto cell = [](int width, const std::string& text) {
    std::ostringstream s;
    s << (width < 0 ? std::left : std::right) << std::setw(std::abs(width)) << text;
    return s.str();
  };
  std::cout << "\n";
  for (const auto& [width, heading] : columns)
  {
    std::cout << cell(width, heading);
  }
  std::cout << "\n";
  for (const Row& r : rows)
  {
    const std::vector<std::string> values = { r.config, std::to_string(r.grid),
      std::to_string(r.vertices), "  " + r.backend, r.method + "+" + std::to_string(r.fairing),
      Fixed(r.msMedian, 1), Fixed(r.cpuShare, 2), Fixed(r.vertexStepsPerSecond * 1e-6, 3),
      Fixed(r.derivatives, 1), Fixed(r.solve, 1), Fixed(r.projection, 1), Fixed(r.fairingMs, 1),
      Fixed(r.feMs, 1), Fixed(r.trackerOverFe, 1), Fixed(r.filterOverFe, 1),
      "  " + Identity(r.diffVsFirst), std::isnan(r.filterDiff) ? "-" : Identity(r.filterDiff) };
    for (size_t c = 0; c < columns.size(); ++c)
    {
      std::cout << cell(columns[c].first, values[c]);
    }
    std::cout << "\n";
  }
}

// Per configuration: memory, the filter, the phase sum against the step, fairing by difference.
void PrintSummaries(const std::vector<Row>& rows, const std::vector<std::string>& configs,
  const std::string& lastBackend)
{
  std::cout << "\nPer configuration (" << lastBackend << ", curvature):\n";
  for (const std::string& c : configs)
  {
    const Row* ci = Find(rows, c, lastBackend, "curvature", 10);
    const Row* ci0 = Find(rows, c, lastBackend, "curvature", 0);
    if (!ci)
    {
      continue;
    }
    std::cout << "  " << std::left << std::setw(18) << c << std::right << " frames "
              << Fixed(ci->framesMB, 0) << " MB, peak RSS " << Fixed(ci->peakMB, 0)
              << " MB; phases sum "
              << Fixed(ci->derivatives + ci->solve + ci->projection + ci->fairingMs, 1) << " of "
              << Fixed(ci->msMedian, 1) << " ms";
    if (ci0)
    {
      std::cout << "; fairing by difference (10 - 0 iterations) "
                << Fixed(ci->msMedian - ci0->msMedian, 1) << " ms";
    }
    if (!std::isnan(ci->filterMs))
    {
      std::cout << "; vtkSurfaceTracker " << Fixed(ci->filterMs, 1) << " ms/step ("
                << Identity(ci->filterDiff) << " vs core)";
    }
    std::cout << "\n";
  }
}

// The targets of the performance issue, measured (met / missed with the figures).
void PrintTargets(
  const std::vector<Row>& rows, const std::string& firstBackend, const std::string& defaults)
{
  std::cout << "\nTargets (issue 13; the rest as in issue 5, with curvature invariance + 10 "
               "fairing passes):\n";
  auto verdict = [](bool ok) { return ok ? "MET   " : "MISSED"; };

  // 1. Tracker / Flying Edges on a 256^3 field: the defaults <= 2 (aim 1), curvature
  // invariance with 10 passes <= 1 (aim 0.5).
  for (const Row& r : rows)
  {
    const bool isDefault = r.method == defaults;
    if ((isDefault || r.method == "curvature") && r.fairing == 10 && r.grid == 256 &&
      r.config.find("-wide") == std::string::npos)
    {
      const double bound = isDefault ? 2.0 : 1.0;
      std::cout << "  " << verdict(r.trackerOverFe <= bound) << " " << r.method
                << "+10 step / Flying Edges <= " << Fixed(bound, 1) << " (aim "
                << Fixed(bound / 2, 1) << ") on " << r.config << ", " << r.backend << ": "
                << Fixed(r.trackerOverFe, 2) << " (" << Fixed(r.msMedian, 1) << " / "
                << Fixed(r.feMs, 1) << " ms)\n";
    }
  }
  // 2. Throughput of the defaults at 50k+ vertices, 2 threads.
  for (const Row& r : rows)
  {
    if (r.method == defaults && r.fairing == 10 && r.vertices >= 50000 && r.threads == 2)
    {
      std::cout << "  " << verdict(r.vertexStepsPerSecond >= 1.5e6)
                << " >= 1.5 M vertex-steps/s (defaults) at " << r.vertices << " vertices ("
                << r.config << ", " << r.backend << "): " << Fixed(r.vertexStepsPerSecond * 1e-6, 3)
                << " M\n";
    }
  }
  // 3. Linear in vertices: time per vertex-step across grids of one scene (first backend).
  const std::string& firstB = firstBackend;
  std::map<std::string, std::vector<const Row*>> byScene;
  for (const Row& r : rows)
  {
    if (r.method == "curvature" && r.fairing == 10 && r.backend == firstB &&
      r.config.find("-wide") == std::string::npos)
    {
      byScene[r.config.substr(0, r.config.find('-'))].push_back(&r);
    }
  }
  for (const auto& [scene, list] : byScene)
  {
    if (list.size() < 2)
    {
      continue;
    }
    double lo = 1e300, hi = 0.0;
    std::ostringstream detail;
    for (const Row* r : list)
    {
      const double us = 1e3 * r->msMedian / r->vertices;
      lo = std::min(lo, us);
      hi = std::max(hi, us);
      detail << " " << r->vertices << ":" << Fixed(us, 2);
    }
    std::cout << "  " << verdict(hi / lo <= 1.25) << " linear in vertices (" << scene << ", "
              << firstB << "; us per vertex-step, spread <= 1.25x):" << detail.str() << "; spread "
              << Fixed(hi / lo, 2) << "x\n";
  }
  // ... and nearly independent of the grid at a fixed mesh.
  for (const Row& w : rows)
  {
    if (w.method != "curvature" || w.fairing != 10 || w.config.find("-wide") == std::string::npos)
    {
      continue;
    }
    const std::string base = w.config.substr(0, w.config.size() - 5);
    const Row* b = Find(rows, base, w.backend, "curvature", 10);
    if (!b)
    {
      continue;
    }
    const double ratio = w.msMedian / b->msMedian;
    std::cout << "  " << verdict(std::abs(ratio - 1.0) <= 0.15 && w.vertices == b->vertices)
              << " grid-independent at a fixed mesh (" << w.backend << "): " << base << " "
              << b->grid << "^3 " << Fixed(b->msMedian, 1) << " ms vs " << w.config << " " << w.grid
              << "^3 " << Fixed(w.msMedian, 1) << " ms (" << b->vertices << " / " << w.vertices
              << " vertices): x" << Fixed(ratio, 2) << "; Flying Edges x"
              << Fixed(w.feMs / b->feMs, 2) << "\n";
  }
  // 4. Two-thread speedup.
  for (const Row& r : rows)
  {
    if (r.method != "curvature" || r.fairing != 10 || r.threads != 2)
    {
      continue;
    }
    const Row* one = Find(rows, r.config, "STDThread-1", "curvature", 10);
    const Row* seq = Find(rows, r.config, "Sequential", "curvature", 10);
    if (!one && !seq)
    {
      continue;
    }
    const double vsOne = one ? one->msMedian / r.msMedian : NaN;
    const double vsSeq = seq ? seq->msMedian / r.msMedian : NaN;
    std::cout << "  " << verdict((one ? vsOne : vsSeq) >= 1.7) << " 2-thread speedup >= 1.7 ("
              << r.config << ", " << r.vertices << " vertices): x" << Fixed(vsOne, 2)
              << " vs STDThread-1, x" << Fixed(vsSeq, 2) << " vs Sequential\n";
  }
  // 5. Identity between backends, every method.
  int compared = 0, bitwise = 0, close = 0;
  double worst = 0.0;
  for (const Row& r : rows)
  {
    if (!std::isnan(r.diffVsFirst))
    {
      ++compared;
      bitwise += r.diffVsFirst == 0.0;
      close += r.diffVsFirst <= 1e-12;
      worst = std::max(worst, r.diffVsFirst);
    }
  }
  double lowest = 1e300;
  int disturbed = 0;
  for (const Row& r : rows)
  {
    lowest = std::min(lowest, r.cpuShare);
    disturbed += r.cpuShare < 0.9;
  }
  std::cout << "  (CPU share of the timed steps: lowest " << Fixed(lowest, 2) << "; " << disturbed
            << " of " << rows.size() << " runs below 0.9, i.e. sharing their cores)\n";
  std::cout << "  " << verdict(compared > 0 && close == compared)
            << " identical between backends and thread counts: " << bitwise << " of " << compared
            << " runs bitwise, " << close << " within 1e-12 (largest difference " << worst << ")\n";
}

}
