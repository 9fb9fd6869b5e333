// The core numerics (Filters/Core, compiled into this test without NDEBUG, so that Eigen's
// own assertions are on, as in any Debug build of the project) through one tracking step of a
// translating metaball with every velocity method, and the per-vertex solve alone. A failed
// Eigen assertion aborts; the SIGABRT handler turns it into exit status 2 so that CTest can
// catch an assertion as a failure (docs/ROBUSTNESS.md, bug 1, fixed): when it was written,
// Velocity.cxx's SolveDamped asked JacobiSVD for a thin U of a matrix with a fixed number of
// columns, which Eigen 3.4 forbids (JacobiSVD.h:639 "thin U and V are only available when your
// matrix has a dynamic number of columns").
#include "MeshTracker.h"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>

using namespace surftrack;

namespace
{
extern "C" void OnAbort(int)
{
  std::printf("TestRobustnessCoreAssertions: aborted (an assertion failed)\n");
  std::fflush(stdout);
  std::_Exit(2);
}

// One metaball of radius 1, threshold 0.3, centre (cx, 0, 0), on 32^3 points over [-1, 1]^3.
GridField Ball(double cx)
{
  const int n = 32;
  const double h = 2.0 / (n - 1);
  std::vector<double> values(static_cast<size_t>(n) * n * n);
  size_t i = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int l = 0; l < n; ++l)
      {
        const double x = -1 + l * h - cx, y = -1 + j * h, z = -1 + k * h;
        const double r2 = x * x + y * y + z * z;
        values[i++] = (r2 < 1 ? (1 - r2) * (1 - r2) * (1 - r2) : 0.0) - 0.3;
      }
  return GridField({ n, n, n }, Vec3(-1, -1, -1), Vec3(h, h, h), std::move(values));
}

// A UV sphere: #V points and #F triangles.
void Sphere(const Vec3& c, double r, std::vector<Vec3>& X, std::vector<std::array<int, 3>>& T)
{
  const int rings = 10, segments = 14;
  X.assign(1, c + Vec3(0, 0, r));
  for (int a = 1; a < rings; ++a)
    for (int s = 0; s < segments; ++s)
    {
      const double th = M_PI * a / rings, ph = 2 * M_PI * s / segments;
      X.push_back(
        c + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  X.push_back(c - Vec3(0, 0, r));
  const int south = static_cast<int>(X.size()) - 1;
  auto id = [&](int a, int s) { return 1 + (a - 1) * segments + s % segments; };
  T.clear();
  for (int s = 0; s < segments; ++s)
  {
    T.push_back({ 0, id(1, s), id(1, s + 1) });
    T.push_back({ south, id(rings - 1, s + 1), id(rings - 1, s) });
    for (int a = 1; a < rings - 1; ++a)
    {
      T.push_back({ id(a, s), id(a + 1, s), id(a + 1, s + 1) });
      T.push_back({ id(a, s), id(a + 1, s + 1), id(a, s + 1) });
    }
  }
}
}

int main()
{
  std::signal(SIGABRT, OnAbort);
  const GridField f0 = Ball(-0.2), f1 = Ball(-0.16);
  int failures = 0;
  for (int method = 0; method < 4; ++method)
  {
    std::vector<Vec3> X;
    std::vector<std::array<int, 3>> T;
    Sphere(Vec3(-0.2, 0, 0), 0.6, X, T);
    MeshTracker tracker;
    TrackerOptions options;
    options.velocity.method = static_cast<VelocityMethod>(method);
    tracker.Start(f0, X, T, options);
    tracker.Step(f0, f1, 0.1);
    double dx = 0.0;
    for (size_t i = 0; i < X.size(); ++i)
    {
      dx += (tracker.Points()[i] - X[i]).x() / X.size();
      failures += tracker.Points()[i].allFinite() ? 0 : 1;
    }
    std::printf("method %d: mean x displacement %.4f (the ball moved 0.04)\n", method, dx);
  }
  std::printf("TestRobustnessCoreAssertions: %s\n", failures ? "FAILED" : "passed");
  return failures ? 1 : 0;
}
