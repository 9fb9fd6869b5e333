// A long run: the paper's three-ball rotation (vtkPaperSceneSource ROTATION, 120 frames per
// revolution) tracked for many steps on a small grid. Checks (limits in docs/ROBUSTNESS.md):
//  - no NaN or Inf in the output points or arrays, Status in {0..3}, at every checkpoint;
//  - mesh quality: the minimum triangle angle and the edge-length spread (longest / shortest
//    edge, and the coefficient of variation) stay within limits relative to the start;
//  - memory: the resident set (VmRSS) does not grow between the first checkpoint and the end;
//  - determinism across requests: the run made of one request per checkpoint (UpdateTimeStep
//    at each, continuing from the cache) equals, bitwise (points and every point array), one
//    UpdateTimeStep(t_end) of a fresh filter.
//
// Usage: TestRobustnessLongRun [--steps N (5000)] [--grid G (32)] [--method M (3)]
//                              [--checkpoints K (10)] [--rss-limit KiB (2048; < 0: no check,
//                              e.g. under AddressSanitizer, whose quarantine keeps freed memory)]
#include "RobustnessTestUtilities.h"
#include "SceneField.h"

#include "vtkSurfaceTracker.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <utility>
#include <vector>

using namespace robustness;

namespace
{
constexpr int FramesPerRevolution = 120;

struct Pipeline
{
  surftrack_common::SceneField wired; // the programs' scene -> field wiring (Examples/common)
  vtkNew<vtkSurfaceTracker> tracker;

  Pipeline(int steps, int grid, int method)
    : wired(surftrack_common::MakeSceneField(vtkPaperSceneSource::ROTATION,
        static_cast<double>(steps) / FramesPerRevolution, FramesPerRevolution, grid))
  {
    this->tracker->SetInputConnection(this->wired.Field->GetOutputPort());
    this->tracker->SetVelocityMethod(method);
  }
  vtkPolyData* Track(int step)
  {
    this->tracker->UpdateTimeStep(static_cast<double>(step) / FramesPerRevolution);
    return this->tracker->GetOutput();
  }
};

long ResidentKiB()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmRSS:", 0) == 0)
    {
      return std::strtol(line.c_str() + 6, nullptr, 10);
    }
  }
  return -1;
}

// Triangle and edge statistics. A Flying Edges contour has slivers wherever the surface passes
// near a grid node (minimum angles of 0.01 degrees, edges 1e4 times shorter than others), and
// the fairing keeps the initial edge lengths, so extremes say little: the limits are on
// percentiles, relative to the start.
struct Quality
{
  double minAngle = 180.0; // degrees, smallest angle of any triangle
  double angleP1 = 0.0;    // 1st percentile of the triangles' smallest angles, degrees
  double slivers = 0.0;    // fraction of triangles with a smallest angle below 10 degrees
  double edgeSpread = 0.0; // 95th / 5th percentile of the edge lengths
  double edgeCV = 0.0;     // standard deviation / mean of the edge lengths
};

Quality MeshQuality(vtkPolyData* mesh)
{
  Quality q;
  std::map<std::pair<vtkIdType, vtkIdType>, double> edges;
  std::vector<double> angles;
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts != 3)
    {
      continue;
    }
    double p[3][3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids[k], p[k]);
    }
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k)
    {
      const double* a = p[k];
      const double* b = p[(k + 1) % 3];
      const double* c = p[(k + 2) % 3];
      double u[3], v[3];
      for (int d = 0; d < 3; ++d)
      {
        u[d] = b[d] - a[d];
        v[d] = c[d] - a[d];
      }
      const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      const double cosine = (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (nu * nv);
      smallest = std::min(smallest, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI);
      edges[std::minmax(ids[k], ids[(k + 1) % 3])] = nu;
    }
    angles.push_back(smallest);
  }
  std::sort(angles.begin(), angles.end());
  q.minAngle = angles.front();
  q.angleP1 = angles[angles.size() / 100];
  q.slivers =
    static_cast<double>(std::lower_bound(angles.begin(), angles.end(), 10.0) - angles.begin()) /
    angles.size();
  std::vector<double> lengths;
  double sum = 0.0, sum2 = 0.0;
  for (const auto& e : edges)
  {
    lengths.push_back(e.second);
    sum += e.second;
    sum2 += e.second * e.second;
  }
  std::sort(lengths.begin(), lengths.end());
  const double n = static_cast<double>(lengths.size());
  const double mean = sum / n;
  q.edgeSpread = lengths[lengths.size() * 95 / 100] / lengths[lengths.size() * 5 / 100];
  q.edgeCV = std::sqrt(std::max(sum2 / n - mean * mean, 0.0)) / mean;
  return q;
}

void PrintQuality(const Quality& q)
{
  std::printf("min angle %.3f deg, 1st percentile %.2f deg, slivers (< 10 deg) %.2f%%, edge "
              "p95/p5 %.2f, edge CV %.3f",
    q.minAngle, q.angleP1, 100.0 * q.slivers, q.edgeSpread, q.edgeCV);
}

bool BitwiseEqual(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfTuples() != b->GetNumberOfTuples() ||
    a->GetNumberOfComponents() != b->GetNumberOfComponents() ||
    a->GetDataType() != b->GetDataType())
  {
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < a->GetNumberOfComponents(); ++c)
    {
      const double x = a->GetComponent(i, c), y = b->GetComponent(i, c);
      if (std::memcmp(&x, &y, sizeof(double)) != 0)
      {
        return false;
      }
    }
  }
  return true;
}
}

int main(int argc, char* argv[])
{
  std::setvbuf(stdout, nullptr, _IOLBF, 0); // progress lines as they come, also into a file
  int steps = 5000, grid = 32, method = vtkSurfaceTracker::RIGID_COMPLETION, checkpoints = 10;
  long rssLimit = 2048;
  for (int i = 1; i + 1 < argc; i += 2)
  {
    const int value = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--steps"))
      steps = value;
    else if (!std::strcmp(argv[i], "--grid"))
      grid = value;
    else if (!std::strcmp(argv[i], "--method"))
      method = value;
    else if (!std::strcmp(argv[i], "--checkpoints"))
      checkpoints = value;
    else if (!std::strcmp(argv[i], "--rss-limit"))
      rssLimit = value;
  }
  checkpoints = std::max(1, std::min(checkpoints, steps));
  std::printf("long run: three-ball rotation, %d steps (%.2f revolutions), %d^3 grid, method %d, "
              "%d checkpoints\n",
    steps, static_cast<double>(steps) / FramesPerRevolution, grid, method, checkpoints);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  Pipeline a(steps, grid, method);
  vtkPolyData* out = a.Track(0);
  const Quality q0 = MeshQuality(out);
  const long rss0 = ResidentKiB();
  std::printf("step 0: %lld vertices, %lld triangles, ",
    static_cast<long long>(out->GetNumberOfPoints()),
    static_cast<long long>(out->GetNumberOfPolys()));
  PrintQuality(q0);
  std::printf(", VmRSS %ld KiB\n", rss0);
  CheckOutput("step 0", out, nullptr, false);

  long rssFirst = -1, rssLast = -1;
  Quality qEnd;
  for (int c = 1; c <= checkpoints; ++c)
  {
    const int step = static_cast<int>(static_cast<long long>(steps) * c / checkpoints);
    out = a.Track(step);
    const auto counts = CheckOutput("step " + std::to_string(step), out, nullptr, false);
    qEnd = MeshQuality(out);
    const long rss = ResidentKiB();
    rssFirst = rssFirst < 0 ? rss : rssFirst;
    rssLast = rss;
    Check(a.tracker->GetCachedTimeIndex() == step, "cached time index");
    std::printf(
      "step %d: %.1f s, ", step, std::chrono::duration<double>(Clock::now() - start).count());
    PrintQuality(qEnd);
    std::printf(", VmRSS %ld KiB, Status 0/1/2/3 = %lld/%lld/%lld/%lld\n", rss,
      static_cast<long long>(counts[0]), static_cast<long long>(counts[1]),
      static_cast<long long>(counts[2]), static_cast<long long>(counts[3]));
  }
  const double secondsA = std::chrono::duration<double>(Clock::now() - start).count();

  // Limits (docs/ROBUSTNESS.md): the fairing holds the initial edge lengths, so the quality may
  // drift but not collapse.
  Check(std::isfinite(qEnd.minAngle) && qEnd.minAngle > 0.0, "a collapsed triangle");
  Check(qEnd.angleP1 >= 0.5 * q0.angleP1, "1st-percentile angle fell below half its start");
  Check(qEnd.slivers <= 1.5 * q0.slivers + 0.01, "sliver fraction grew by more than half");
  Check(qEnd.edgeSpread <= 1.5 * q0.edgeSpread, "edge p95/p5 grew by more than half");
  Check(qEnd.edgeCV <= 1.5 * q0.edgeCV, "edge-length CV grew by more than half");
  // The state is a fixed-size mesh: no growth beyond allocator noise.
  const long growth = rssLast - rssFirst;
  std::printf("VmRSS growth from step %d to %d: %ld KiB\n", steps / checkpoints, steps, growth);
  Check(rssLimit < 0 || growth <= rssLimit, "resident memory grew by more than the limit");

  const auto startB = Clock::now();
  Pipeline b(steps, grid, method);
  vtkPolyData* single = b.Track(steps);
  const double secondsB = std::chrono::duration<double>(Clock::now() - startB).count();
  bool same = BitwiseEqual(out->GetPoints()->GetData(), single->GetPoints()->GetData());
  for (int k = 0; k < out->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkDataArray* x = out->GetPointData()->GetArray(k);
    same = BitwiseEqual(x, single->GetPointData()->GetArray(x->GetName())) && same;
  }
  Check(same, "checkpointed run and one request of a fresh filter differ");
  std::printf("%d requests: %.1f s (%.1f ms per step); one request, fresh filter: %.1f s; "
              "bitwise equal: %s\n",
    checkpoints + 1, secondsA, 1000.0 * secondsA / steps, secondsB, same ? "yes" : "NO");
  std::printf(
    "TestRobustnessLongRun: %s (%d failures)\n", Failures() ? "FAILED" : "passed", Failures());
  return Failures() ? 1 : 0;
}
