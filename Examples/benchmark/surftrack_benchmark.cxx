/**
 * surftrack_benchmark: the cost of one tracking step, against re-extracting the surface.
 *
 * For each configuration (a scene on a grid, BenchmarkScenes.h) it samples every frame first,
 * contours frame 0 with vtkFlyingEdges3D as the initial mesh, then, for each vtkSMPTools backend
 * (Sequential, STDThread with 1 and with 2 threads):
 *  - times vtkFlyingEdges3D on the timed frames (what users do today, every frame);
 *  - times MeshTracker::Step per velocity method (normal, total, curvature, rigid, band) with
 *    10 fairing iterations, and curvature with 0, as the median over the timed steps after
 *    warm-up;
 *  - splits each step into phases (timed by MeshTracker::Step, BenchmarkMeasures.h);
 *  - compares the final mesh with the first backend's (thread-count identity);
 * and, on the last backend, the same run through vtkSurfaceTracker (the filter's own per-frame
 * cost on top of the step, and a check that the benchmark's core runs are the filter's).
 * Each configuration runs in a child process, so that its peak memory (getrusage ru_maxrss) is
 * its own. Prints tables and the targets of the performance issue; --csv writes every row.
 * Run `surftrack_benchmark --help` for the options.
 */
#include "BenchmarkMeasures.h"
#include "BenchmarkReport.h"
#include "BenchmarkScenes.h"
#include "CommandLine.h"

#include "vtkSMPTools.h"
#include "vtkSurfaceTracker.h"
#include "vtkVersion.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace surftrack_benchmark;
using namespace surftrack_common;
using surftrack::VelocityMethod;

const char* const Usage = R"(usage: surftrack_benchmark [options]

Times one tracking step (surftrack::MeshTracker::Step on precomputed frames) per velocity
method, split into phases, against vtkFlyingEdges3D on the same frames, for vtkSMPTools
backends Sequential, STDThread with 1 and with 2 threads; checks that the tracked meshes are
identical between backends; prints tables and the targets; writes CSV.
)";

const std::vector<std::string> DefaultConfigs = { "rotation-32", "rotation-64", "rotation-128",
  "rotation-256", "rotation-128-wide", "rotation-256-wide", "balls-64", "balls-128", "balls-256",
  "rotation-512" };

struct Settings
{
  std::vector<std::string> configs;
  std::vector<int> methods = { vtkSurfaceTracker::NORMAL_VELOCITY,
    vtkSurfaceTracker::TOTAL_VELOCITY, vtkSurfaceTracker::CURVATURE_INVARIANCE,
    vtkSurfaceTracker::RIGID_COMPLETION, vtkSurfaceTracker::BAND_FLOW }; ///< VelocityMethods
  std::vector<Backend> backends = { { "Sequential", 1 }, { "STDThread", 1 }, { "STDThread", 2 } };
  int steps = -1;
  int warmup = 1;
  int fairing = -1;           ///< -1: 10, and curvature also with 0
  int fairingProjection = -1; ///< vtkSurfaceTracker::FairingProjections; -1: the default
  bool filter = true;
  bool fork = true;
  bool fullMatrix = false;
  bool smoke = false;
  bool quick = false;
  bool help = false;
  std::string csv;
};

std::vector<std::string> SplitList(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
  {
    if (!item.empty())
    {
      out.push_back(item);
    }
  }
  return out;
}

Backend ParseBackend(const std::string& option, const std::string& name)
{
  if (name == "seq")
  {
    return { "Sequential", 1 };
  }
  if (name.size() > 3 && name.compare(0, 3, "std") == 0)
  {
    return { "STDThread", ParseInteger(option, name.substr(3), 1, 4096) };
  }
  throw UsageError("unknown backend '" + name + "' for " + option + " (seq, std1, std2, ...)");
}

// The option table, bound to the settings.
void DefineOptions(CommandLine& cl, Settings& s)
{
  const Choices methods =
    ChoicesOf(vtkSurfaceTracker::GetVelocityMethodName, vtkSurfaceTracker::BAND_FLOW + 1);
  cl.Section("Options:");
  cl.Flag("--quick",
    "small configurations, 2 steps, curvature only on backends other than the last above "
    "2000 vertices (under a minute)",
    Bind(s.quick));
  cl.Flag("--smoke",
    "a few seconds: rotation-32, curvature and the default method, 2 steps; exit status 1 "
    "unless every "
    "backend gives the same mesh and the filter agrees",
    Bind(s.smoke));
  cl.Custom("--configs", "LIST",
      "comma list of SCENE-N or SCENE-N-wide, SCENE rotation or balls, 16 <= N <= 2048 "
      "(SCENE-N-wide: the spacing of SCENE-N on a 2N^3 grid, the same mesh)",
      [&s](const std::string& option, const std::string& value) {
        s.configs = SplitList(value);
        for (const std::string& c : s.configs)
        {
          SceneConfig parsed;
          if (!ParseConfig(c, parsed))
          {
            throw UsageError("bad configuration '" + c + "' for " + option +
              " (SCENE-N or SCENE-N-wide, SCENE rotation or balls, 16 <= N <= 2048)");
          }
        }
      })
    .DefaultText([] {
      std::string all;
      for (const std::string& c : DefaultConfigs)
      {
        all += (all.empty() ? "" : ", ") + c;
      }
      return all;
    }());
  cl.ChoiceList("--methods", "LIST",
    "of " + JoinNames(methods, ",") + " (curvature also runs without fairing)", Bind(s.methods),
    methods);
  cl.Custom("--backends", "LIST",
      "of seq, std1, std2, stdN; the first is the reference of the identity check, the last "
      "also runs the filter",
      [&s](const std::string& option, const std::string& value) {
        s.backends.clear();
        for (const std::string& b : SplitList(value))
        {
          s.backends.push_back(ParseBackend(option, b));
        }
      })
    .DefaultValue("seq,std1,std2");
  cl.Integer("--steps", "N", "timed steps per run", Bind(s.steps), 1, 100000)
    .DefaultText("5; 3 above 40000 vertices or from 512^3; quick 2");
  cl.Integer("--warmup", "N", "untimed steps before them", Bind(s.warmup), 0, 100000);
  cl.Flag("--full-matrix",
    "every method on every backend (default: above 10000 vertices only curvature on "
    "backends but the last)",
    Bind(s.fullMatrix));
  cl.Integer("--fairing", "N", "fairing iterations of every run, and no unfaired curvature run",
      Bind(s.fairing), 0, 100000)
    .DefaultText("10, and curvature also with 0");
  cl.Integer("--fairing-projection", "N",
      "vtkSurfaceTracker::FairingProjection of every run: 0 each pass (the paper's), 1 once, "
      "2 one Newton step per pass, 3 each vertex's local quadric",
      Bind(s.fairingProjection), 0, vtkSurfaceTracker::PROJECT_LOCAL_QUADRIC)
    .DefaultText("the filter's");
  cl.Flag("--no-filter", "skip the vtkSurfaceTracker runs (e.g. to profile MeshTracker::Step)",
    Bind(s.filter), false);
  cl.Flag("--no-fork",
    "run the configurations in this process (for profilers; the peak memory is then the "
    "largest so far)",
    Bind(s.fork), false);
  cl.Text("--csv", "FILE", "write every row as CSV", Bind(s.csv)).DefaultText("");
  cl.Flag("-h, --help", "print this help and exit", Bind(s.help));
}

// The settings, or none when --help printed the help.
bool ParseArguments(int argc, char* argv[], Settings& s)
{
  CommandLine cl(Usage, "");
  DefineOptions(cl, s);
  cl.Parse(argc, argv);
  if (s.help)
  {
    cl.PrintHelp(std::cout);
    return false;
  }
  const bool configsGiven = cl.Given("--configs");
  if (s.smoke)
  {
    if (!configsGiven)
    {
      s.configs = { "rotation-32" };
    }
    s.methods = { vtkSurfaceTracker::CURVATURE_INVARIANCE, static_cast<int>(DefaultMethod()) };
    s.steps = s.steps > 0 ? s.steps : 2;
    s.fullMatrix = true;
  }
  else if (s.quick)
  {
    if (!configsGiven)
    {
      s.configs = { "rotation-32", "rotation-64", "balls-32" };
    }
    s.steps = s.steps > 0 ? s.steps : 2;
  }
  else if (!configsGiven)
  {
    s.configs = DefaultConfigs;
  }
  if (s.methods.empty() || s.backends.empty() || s.configs.empty())
  {
    throw UsageError("empty --methods, --backends or --configs");
  }
  return true;
}

double PeakMegaBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0; // Linux: kilobytes
}

struct Spec
{
  VelocityMethod method;
  int fairing;
  std::string Label() const
  {
    return std::string(MethodName(this->method)) + "+" + std::to_string(this->fairing);
  }
};

// Runs one configuration (in the child process) and returns its rows.
std::vector<Row> RunConfig(const Settings& settings, const std::string& name)
{
  SceneConfig config;
  ParseConfig(name, config);
  std::vector<Spec> specs;
  for (const int value : settings.methods)
  {
    const VelocityMethod m = static_cast<VelocityMethod>(value);
    specs.push_back({ m, settings.fairing >= 0 ? settings.fairing : 10 });
    if (m == VelocityMethod::CurvatureInvariance && settings.fairing < 0)
    {
      specs.push_back({ m, 0 });
    }
  }

  // Frames: sampled with the fastest backend (untimed).
  UseBackend(settings.backends.back());
  const int n = config.Dimension();
  // Frame 0 and its contour (the initial mesh) decide the step count: large meshes and grids
  // get fewer steps.
  Frames frames;
  AppendFrames(config, 0, 1, frames);
  std::vector<surftrack::Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  ContourMesh(frames.fields[0], points, triangles);
  const bool large = points.size() > 40000 || n >= 512;
  const int steps = settings.steps > 0 ? settings.steps : (large ? 3 : 5);
  const int warmup = settings.warmup;
  std::cout << "[" << name << "] " << n << "^3 grid, " << points.size() << " vertices, "
            << triangles.size() << " triangles; sampling " << warmup + steps + 1 << " frames"
            << std::endl;
  AppendFrames(config, 1, warmup + steps, frames);
  const bool everywhere = settings.fullMatrix || points.size() <= (settings.quick ? 2000u : 10000u);

  std::map<std::string, surftrack::MeshTracker> starts;
  std::map<std::string, std::vector<surftrack::Vec3>> reference; // first backend's meshes
  std::vector<Row> rows;
  for (size_t b = 0; b < settings.backends.size(); ++b)
  {
    const Backend& backend = settings.backends[b];
    const bool last = b + 1 == settings.backends.size();
    if (!UseBackend(backend))
    {
      std::cout << "[" << name << "] backend " << backend.Label() << " not available: skipped"
                << std::endl;
      continue;
    }
    const double fe = Median(TimeFlyingEdges(frames, warmup + 1, warmup + steps + 1));
    std::cout << "[" << name << "] " << backend.Label() << ": Flying Edges " << std::fixed
              << std::setprecision(2) << fe << " ms" << std::endl;
    for (const Spec& spec : specs)
    {
      if (!last && !everywhere && spec.method != VelocityMethod::CurvatureInvariance)
      {
        continue;
      }
      const bool isDefault = spec.method == DefaultMethod();
      if (!starts.count(spec.Label()))
      {
        starts[spec.Label()] = StartTracker(frames.fields[0], points, triangles,
          DefaultOptions(spec.method, spec.fairing, settings.fairingProjection));
      }
      const TrackRun run = Track(starts[spec.Label()], frames, warmup, steps, backend.threads);

      Row r;
      r.config = name;
      r.grid = n;
      r.vertices = static_cast<int>(points.size());
      r.triangles = static_cast<int>(triangles.size());
      r.backend = backend.Label();
      r.threads = backend.threads;
      r.method = MethodName(spec.method);
      r.fairing = spec.fairing;
      r.steps = steps;
      r.warmup = warmup;
      r.msMedian = Median(run.stepMs);
      r.msMin = *std::min_element(run.stepMs.begin(), run.stepMs.end());
      r.msMax = *std::max_element(run.stepMs.begin(), run.stepMs.end());
      r.vertexStepsPerSecond = r.vertices / (r.msMedian * 1e-3);
      r.feMs = fe;
      r.trackerOverFe = r.msMedian / fe;
      r.framesMB = frames.MegaBytes();
      r.cpuShare = run.cpuShare;
      r.derivatives = run.phases.derivatives;
      r.solve = run.phases.solve;
      r.projection = run.phases.projection;
      r.fairingMs = run.phases.fairing;
      auto ref = reference.find(spec.Label());
      if (ref == reference.end())
      {
        reference[spec.Label()] = run.points;
      }
      else
      {
        r.diffVsFirst = MaxDifference(ref->second, run.points);
      }
      if (last && settings.filter && spec.fairing == 10 &&
        (spec.method == VelocityMethod::CurvatureInvariance || (isDefault && everywhere)))
      {
        const FilterRun filter = TrackWithFilter(
          frames, spec.method, spec.fairing, settings.fairingProjection, warmup, steps);
        r.filterMs = Median(filter.stepMs);
        r.filterOverFe = r.filterMs / fe;
        r.filterDiff = MaxDifference(filter.points, run.points);
      }
      std::cout << "[" << name << "] " << backend.Label() << " " << spec.Label() << ": "
                << std::setprecision(2) << r.msMedian << " ms/step" << std::endl;
      rows.push_back(r);
    }
  }
  const double peak = PeakMegaBytes();
  for (Row& r : rows)
  {
    r.peakMB = peak;
  }
  return rows;
}

// Runs the configuration in a child process (its own peak memory); the rows come back as CSV
// lines through a pipe. Empty when the child fails.
std::vector<Row> RunConfigInChild(const Settings& settings, const std::string& name)
{
  int fds[2];
  if (pipe(fds) != 0)
  {
    throw std::runtime_error("pipe() failed");
  }
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0)
  {
    throw std::runtime_error("fork() failed");
  }
  if (pid == 0)
  {
    close(fds[0]);
    int status = 0;
    try
    {
      std::string out;
      for (const Row& r : RunConfig(settings, name))
      {
        out += r.Csv() + "\n";
      }
      for (size_t done = 0; done < out.size();)
      {
        const ssize_t w = write(fds[1], out.data() + done, out.size() - done);
        if (w <= 0)
        {
          status = 1;
          break;
        }
        done += static_cast<size_t>(w);
      }
    }
    catch (const std::exception& e)
    {
      std::cerr << "surftrack_benchmark: " << name << ": " << e.what() << std::endl;
      status = 1;
    }
    std::cout.flush();
    close(fds[1]);
    _exit(status);
  }
  close(fds[1]);
  std::string text;
  char buffer[4096];
  ssize_t got;
  while ((got = read(fds[0], buffer, sizeof(buffer))) > 0)
  {
    text.append(buffer, static_cast<size_t>(got));
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  std::vector<Row> rows;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    std::cerr << "surftrack_benchmark: configuration " << name << " failed" << std::endl;
    return rows;
  }
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line))
  {
    if (!line.empty())
    {
      rows.push_back(Row::Parse(line));
    }
  }
  return rows;
}

// The 2-thread speedup the machine gives a perfectly parallel loop of the step's main kernel
// (GridField::Evaluate of order 1 at the rotation-64 mesh's vertices): the ceiling for the
// tracker's own speedup, measured now (other work on the machine lowers it).
void PrintParallelCeiling(const Settings& settings, const char* when)
{
  SceneConfig config;
  ParseConfig("rotation-64", config);
  Frames frames;
  AppendFrames(config, 0, 1, frames);
  std::vector<surftrack::Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  ContourMesh(frames.fields[0], points, triangles);
  std::map<int, double> byThreads; // STDThread only: the same pool mechanics as the tracker
  std::cout << "parallel ceiling (" << when << "; " << 16 * points.size()
            << " GridField::Evaluate of order 1 in one vtkSMPTools::For):";
  for (const Backend& b : settings.backends)
  {
    if (UseBackend(b))
    {
      const double ms = TimeEvaluateLoop(frames.fields[0], points, 16, 5);
      std::cout << " " << b.Label() << " " << Fixed(ms, 1) << " ms;";
      if (b.name == "STDThread")
      {
        byThreads[b.threads] = ms;
      }
    }
  }
  if (byThreads.count(1) && byThreads.count(2))
  {
    std::cout << " 2-thread speedup x" << Fixed(byThreads[1] / byThreads[2], 2);
  }
  std::cout << std::endl;
}

std::string CpuModel()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
  {
    if (line.compare(0, 10, "model name") == 0)
    {
      return line.substr(line.find(':') + 2);
    }
  }
  return "unknown";
}

std::string LoadAverage()
{
  double load[3] = { NaN, NaN, NaN };
  getloadavg(load, 3);
  return Fixed(load[0], 2) + " " + Fixed(load[1], 2) + " " + Fixed(load[2], 2);
}
}

int main(int argc, char* argv[])
{
  Settings settings;
  try
  {
    if (!ParseArguments(argc, argv, settings))
    {
      return 0;
    }
  }
  catch (const UsageError& e)
  {
    std::cerr << "surftrack_benchmark: error: " << e.what() << " (see --help)\n";
    return 2;
  }
  std::cout << "surftrack_benchmark: " << CpuModel() << ", " << sysconf(_SC_NPROCESSORS_ONLN)
            << " CPUs online; VTK " << vtkVersion::GetVTKVersion() << "; load average "
            << LoadAverage() << "\n";

  std::vector<Row> rows;
  try
  {
    PrintParallelCeiling(settings, "start");
    for (const std::string& c : settings.configs)
    {
      const std::vector<Row> got =
        settings.fork ? RunConfigInChild(settings, c) : RunConfig(settings, c);
      rows.insert(rows.end(), got.begin(), got.end());
      if (got.empty())
      {
        return 1;
      }
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "surftrack_benchmark: " << e.what() << "\n";
    return 1;
  }

  PrintParallelCeiling(settings, "end");
  PrintTable(rows);
  PrintSummaries(rows, settings.configs, settings.backends.back().Label());
  PrintTargets(rows, settings.backends.front().Label(), MethodName(DefaultMethod()));
  std::cout << "load average at the end: " << LoadAverage() << "\n";

  if (!settings.csv.empty())
  {
    std::ofstream out(settings.csv);
    out << Row::Header() << "\n";
    for (const Row& r : rows)
    {
      out << r.Csv() << "\n";
    }
    if (!out)
    {
      std::cerr << "surftrack_benchmark: cannot write " << settings.csv << "\n";
      return 1;
    }
  }

  if (settings.smoke)
  {
    for (const Row& r : rows)
    {
      const bool sameAcross = std::isnan(r.diffVsFirst) || r.diffVsFirst <= 1e-12;
      const bool sameFilter = std::isnan(r.filterDiff) || r.filterDiff <= 1e-12;
      if (!sameAcross || !sameFilter)
      {
        std::cout << "smoke: FAILED (" << r.config << " " << r.backend << " " << r.method
                  << ": backends or filter differ)\n";
        return 1;
      }
    }
    std::cout << "smoke: passed (the same mesh on every backend, and through the filter)\n";
  }
  return 0;
}
