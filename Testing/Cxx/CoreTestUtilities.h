// Small helpers shared by the core (VTK-free) tests: checks that count failures, and fields
// sampled from analytic functions.
#ifndef SurfaceTracking_CoreTestUtilities_h
#define SurfaceTracking_CoreTestUtilities_h

#include "GridField.h"
#include "Projection.h"
#include "Remesh.h"

#include <cmath>
#include <cstdio>
#include <functional>

namespace surftrack_test
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

/// Records a failure (and prints it) when cond is false.
inline bool Check(bool cond, const char* what, double value = NAN, double bound = NAN)
{
  if (!cond)
  {
    ++Failures();
    std::printf("FAIL: %s (value %.6g, bound %.6g)\n", what, value, bound);
  }
  return cond;
}

/// |value| <= bound.
inline bool CheckSmall(double value, double bound, const char* what)
{
  return Check(std::abs(value) <= bound, what, value, bound);
}

inline int Finish(const char* name)
{
  std::printf("%s: %s (%d failures)\n", name, Failures() ? "FAILED" : "passed", Failures());
  return Failures() ? 1 : 0;
}

/// Multi-index (i, j, k) of each slot of Jet::third.
const int ThirdOrders[10][3] = { { 3, 0, 0 }, { 2, 1, 0 }, { 2, 0, 1 }, { 1, 2, 0 }, { 1, 1, 1 },
  { 1, 0, 2 }, { 0, 3, 0 }, { 0, 2, 1 }, { 0, 1, 2 }, { 0, 0, 3 } };

/// A smooth, asymmetric analytic field f = exp(a x) sin(b y + c) cos(d z) with every derivative.
struct Smooth
{
  double a = 0.7, b = 1.3, c = 0.4, d = 0.9;
  double Value(const surftrack::Vec3& p) const { return Derivative(p, 0, 0, 0); }
  /// d^(i+j+k) f / dx^i dy^j dz^k
  double Derivative(const surftrack::Vec3& p, int i, int j, int k) const
  {
    const double fx = std::pow(a, i) * std::exp(a * p[0]);
    const double fy = std::pow(b, j) * std::sin(b * p[1] + c + j * M_PI / 2);
    const double fz = std::pow(d, k) * std::cos(d * p[2] + k * M_PI / 2);
    return fx * fy * fz;
  }
  /// The exact jet to third order.
  surftrack::Jet ExactJet(const surftrack::Vec3& p) const
  {
    surftrack::Jet jet;
    jet.f = Value(p);
    for (int u = 0; u < 3; ++u)
    {
      int o[3] = { 0, 0, 0 };
      ++o[u];
      jet.g[u] = Derivative(p, o[0], o[1], o[2]);
      for (int v = 0; v < 3; ++v)
      {
        int q[3] = { o[0], o[1], o[2] };
        ++q[v];
        jet.H(u, v) = Derivative(p, q[0], q[1], q[2]);
      }
    }
    for (int m = 0; m < 10; ++m)
    {
      jet.third[m] = Derivative(p, ThirdOrders[m][0], ThirdOrders[m][1], ThirdOrders[m][2]);
    }
    return jet;
  }
};

/// Samples f on an n^3 grid over [lo, hi]^3.
inline surftrack::GridField SampleField(
  const std::function<double(const surftrack::Vec3&)>& f, int n, double lo, double hi)
{
  const double h = (hi - lo) / (n - 1);
  std::vector<double> values(static_cast<size_t>(n) * n * n);
  size_t idx = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        values[idx++] = f(surftrack::Vec3(lo + i * h, lo + j * h, lo + k * h));
  return surftrack::GridField(
    { n, n, n }, surftrack::Vec3::Constant(lo), surftrack::Vec3::Constant(h), std::move(values));
}

/// The level set f = 0 of `field` (which must outlive the callbacks) for Remesh and
/// ChangeTopology: Newton projection (20 iterations, tolerance 1e-10 cells, steps of at most 2
/// cells) and the gradient's direction as the normal.
inline surftrack::SurfaceCallbacks LevelSetSurface(const surftrack::GridField& field)
{
  surftrack::SurfaceCallbacks s;
  const double h = field.MeanSpacing();
  s.project = [&field, h](surftrack::Vec3& x) {
    surftrack::Vec3 y = x;
    if (surftrack::ProjectOntoLevelSet(field, 0.0, y, 20, 1e-10 * h, 2.0 * h) !=
      surftrack::ProjectionResult::Converged)
    {
      return false;
    }
    x = y;
    return true;
  };
  s.normal = [&field](const surftrack::Vec3& x, surftrack::Vec3& n) {
    surftrack::Jet jet;
    if (!field.Evaluate(x, 1, jet) || !(jet.g.norm() > 0.0))
    {
      return false;
    }
    n = jet.g.normalized();
    return true;
  };
  return s;
}
}

#endif
