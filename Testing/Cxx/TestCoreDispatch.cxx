// The library's field evaluation (on x86-64 Linux with GCC, compiled for AVX2 and for the
// baseline instruction set, the processor's pick at run time) gives bitwise the same jets as the
// baseline build alone (GridFieldBaseline.cxx): results do not depend on the machine. Orders 0 to
// 3, one field and two (GridField::EvaluatePair), points everywhere in the grid (stencils
// shifted at its faces), on a random field.
#include "GridField.h"

#undef SurfaceTracking_GridField_h
#define surftrack surftrack_baseline
#include "GridField.h"
#undef surftrack

#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace
{
template <typename JetA, typename JetB>
bool Same(const JetA& a, const JetB& b, int order)
{
  bool same = std::memcmp(&a.f, &b.f, sizeof(double)) == 0;
  if (order >= 1)
  {
    same = same && std::memcmp(a.g.data(), b.g.data(), 3 * sizeof(double)) == 0;
  }
  if (order >= 2)
  {
    same = same && std::memcmp(a.H.data(), b.H.data(), 9 * sizeof(double)) == 0;
  }
  if (order >= 3)
  {
    same = same && std::memcmp(a.third.data(), b.third.data(), 10 * sizeof(double)) == 0;
  }
  return same;
}
}

int main()
{
  const std::array<int, 3> dims{ { 23, 17, 29 } };
  const Eigen::Vector3d origin(-0.3, 0.1, 2.0), spacing(0.11, 0.07, 0.13);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<double> v0(static_cast<size_t>(dims[0]) * dims[1] * dims[2]), v1(v0.size());
  for (size_t i = 0; i < v0.size(); ++i)
  {
    v0[i] = value(rng);
    v1[i] = value(rng);
  }
  const surftrack::GridField f0(dims, origin, spacing, v0), f1(dims, origin, spacing, v1);
  const surftrack_baseline::GridField b0(dims, origin, spacing, v0), b1(dims, origin, spacing, v1);
  std::uniform_real_distribution<double> unit(-0.02, 1.02); // a few points outside the grid
  long compared = 0, differ = 0;
  for (int t = 0; t < 20000; ++t)
  {
    Eigen::Vector3d x;
    for (int a = 0; a < 3; ++a)
    {
      x[a] = origin[a] + unit(rng) * spacing[a] * (dims[a] - 1);
    }
    for (int order = 0; order <= 3; ++order)
    {
      surftrack::Jet j;
      surftrack_baseline::Jet k;
      const bool in = f0.Evaluate(x, order, j);
      if (in != b0.Evaluate(x, order, k))
      {
        ++differ;
        continue;
      }
      if (in)
      {
        ++compared;
        differ += !Same(j, k, order);
      }
      surftrack::Jet j0, j1;
      surftrack_baseline::Jet k0, k1;
      const int other = (order + t) % 4;
      const bool pair = surftrack::GridField::EvaluatePair(f0, f1, x, order, other, j0, j1);
      if (pair != surftrack_baseline::GridField::EvaluatePair(b0, b1, x, order, other, k0, k1))
      {
        ++differ;
        continue;
      }
      if (pair)
      {
        compared += 2;
        differ += !Same(j0, k0, order) + !Same(j1, k1, other);
      }
    }
  }
#if defined(__GNUC__) && defined(__x86_64__)
  const char* isa = __builtin_cpu_supports("avx2") ? "AVX2 (this processor has it)" : "baseline";
#else
  const char* isa = "baseline";
#endif
  std::printf("TestCoreDispatch: the library's evaluation (%s) against the baseline build: %ld of "
              "%ld jets differ\n",
    isa, differ, compared);
  if (compared < 100000 || differ != 0)
  {
    std::printf("TestCoreDispatch: FAILED\n");
    return 1;
  }
  std::printf("TestCoreDispatch: passed\n");
  return 0;
}
