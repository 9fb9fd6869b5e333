// Finite-difference derivatives of GridField: exact on the polynomials the degree-5 tensor
// stencil reproduces, and the measured convergence order on a smooth field.
#include "CoreTestUtilities.h"

#include <random>

using namespace surftrack;
using surftrack_test::Check;
using surftrack_test::CheckSmall;
using surftrack_test::Smooth;
using surftrack_test::ThirdOrders;

namespace
{
// Max errors of value, gradient, Hessian, third derivatives over random interior points.
std::array<double, 4> Errors(const Smooth& s, int n)
{
  const GridField field =
    surftrack_test::SampleField([&](const Vec3& p) { return s.Value(p); }, n, -1.0, 1.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::array<double, 4> e{};
  for (int t = 0; t < 200; ++t)
  {
    const Vec3 p(u(rng), u(rng), u(rng));
    Jet jet;
    field.Evaluate(p, 3, jet);
    e[0] = std::max(e[0], std::abs(jet.f - s.Value(p)));
    for (int a = 0; a < 3; ++a)
    {
      const int o[3] = { a == 0, a == 1, a == 2 };
      e[1] = std::max(e[1], std::abs(jet.g[a] - s.Derivative(p, o[0], o[1], o[2])));
      for (int b = 0; b < 3; ++b)
      {
        int q[3] = { 0, 0, 0 };
        ++q[a];
        ++q[b];
        e[2] = std::max(e[2], std::abs(jet.H(a, b) - s.Derivative(p, q[0], q[1], q[2])));
      }
    }
    for (int m = 0; m < 10; ++m)
    {
      const int* q = ThirdOrders[m];
      e[3] = std::max(e[3], std::abs(jet.third[m] - s.Derivative(p, q[0], q[1], q[2])));
    }
  }
  return e;
}

void TestPolynomialExactness()
{
  // A random polynomial of degree <= 5 in each coordinate: every derivative is reproduced.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double coef[6][6][6];
  for (auto& a : coef)
    for (auto& b : a)
      for (double& c : b)
        c = u(rng);
  auto term = [](double x, int p, int d) {
    // d-th derivative of x^p
    if (d > p)
      return 0.0;
    double f = 1.0;
    for (int q = 0; q < d; ++q)
      f *= (p - q);
    return f * std::pow(x, p - d);
  };
  auto deriv = [&](const Vec3& x, int di, int dj, int dk) {
    double sum = 0.0;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < 6; ++k)
          sum += coef[i][j][k] * term(x[0], i, di) * term(x[1], j, dj) * term(x[2], k, dk);
    return sum;
  };
  // A coarse, anisotropic grid: exactness must not depend on resolution or on the boundary.
  const int n = 9;
  std::vector<double> values(n * n * n);
  const Vec3 origin(-1.1, -0.9, -1.3), spacing(0.27, 0.22, 0.31);
  size_t idx = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        values[idx++] = deriv(origin + Vec3(i, j, k).cwiseProduct(spacing), 0, 0, 0);
  const GridField field({ n, n, n }, origin, spacing, values);
  double worst = 0.0;
  for (int t = 0; t < 100; ++t)
  {
    // Points anywhere in the grid, boundary cells included.
    const Vec3 p =
      origin + Vec3(u(rng) + 1, u(rng) + 1, u(rng) + 1).cwiseProduct(spacing) * (n - 1) / 2;
    Jet jet;
    Check(field.Evaluate(p, 3, jet), "polynomial point inside grid");
    worst = std::max(worst, std::abs(jet.f - deriv(p, 0, 0, 0)));
    for (int a = 0; a < 3; ++a)
    {
      worst = std::max(worst, std::abs(jet.g[a] - deriv(p, a == 0, a == 1, a == 2)));
      for (int b = 0; b < 3; ++b)
      {
        int q[3] = { 0, 0, 0 };
        ++q[a];
        ++q[b];
        worst = std::max(worst, std::abs(jet.H(a, b) - deriv(p, q[0], q[1], q[2])));
      }
    }
    for (int m = 0; m < 10; ++m)
    {
      const int* q = ThirdOrders[m];
      worst = std::max(worst, std::abs(jet.third[m] - deriv(p, q[0], q[1], q[2])));
    }
  }
  std::printf("polynomial (degree 5 per axis): max derivative error %.3g\n", worst);
  CheckSmall(worst, 1e-7, "degree-5 polynomial reproduced to third derivatives");
}

void TestConvergenceOrder()
{
  const Smooth s;
  const int sizes[3] = { 12, 24, 48 };
  std::array<double, 4> e[3];
  for (int r = 0; r < 3; ++r)
  {
    e[r] = Errors(s, sizes[r]);
  }
  const char* names[4] = { "value", "gradient", "Hessian", "third" };
  // Expected orders of the degree-5 stencil: 6, 5, 4, 3.
  const double expected[4] = { 6, 5, 4, 3 };
  for (int d = 0; d < 4; ++d)
  {
    const double order = std::log2(e[1][d] / e[2][d]);
    std::printf("%-9s errors %.3e %.3e %.3e  order %.2f (expected %.0f)\n", names[d], e[0][d],
      e[1][d], e[2][d], order, expected[d]);
    Check(order > expected[d] - 0.6, "convergence order", order, expected[d] - 0.6);
  }
}

void TestOutside()
{
  const GridField field = surftrack_test::SampleField([](const Vec3&) { return 1.0; }, 8, 0.0, 1.0);
  Jet jet;
  Check(!field.Evaluate(Vec3(1.2, 0.5, 0.5), 3, jet), "point outside the grid is rejected");
  Check(!field.Evaluate(Vec3(NAN, 0.5, 0.5), 3, jet), "NaN point is rejected");
  Check(field.Evaluate(Vec3(1.0, 0.0, 0.5), 3, jet), "point on the boundary is accepted");
  CheckSmall(jet.f - 1.0, 1e-12, "constant reproduced at the boundary");
}
}

int main()
{
  TestPolynomialExactness();
  TestConvergenceOrder();
  TestOutside();
  return surftrack_test::Finish("TestCoreDerivatives");
}
