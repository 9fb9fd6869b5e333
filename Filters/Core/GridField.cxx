#include "GridField.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace surftrack
{
namespace
{
// Power-basis coefficients of the Lagrange basis on nodes 0..5: L_m(u) = sum_p C(p, m) u^p.
// C is the inverse of the Vandermonde matrix V(m, p) = m^p.
Eigen::Matrix<double, StencilSize, StencilSize> LagrangeCoefficients()
{
  Eigen::Matrix<double, StencilSize, StencilSize> v;
  for (int m = 0; m < StencilSize; ++m)
  {
    for (int p = 0; p < StencilSize; ++p)
    {
      v(m, p) = std::pow(static_cast<double>(m), p);
    }
  }
  return v.inverse();
}

// Local stencil for one axis: first node index and weights scaled to world units.
struct AxisStencil
{
  int base = 0;
  std::array<std::array<double, StencilSize>, 4> w;
};

bool MakeAxisStencil(double x, double origin, double spacing, int n, int maxOrder, AxisStencil& s)
{
  const double u = (x - origin) / spacing;
  const double slack = 1e-9 * n;
  if (!(u >= -slack && u <= (n - 1) + slack)) // also rejects NaN
  {
    return false;
  }
  const int cell = std::clamp(static_cast<int>(std::floor(u)), 0, n - 2);
  s.base = std::clamp(cell - 2, 0, n - StencilSize);
  LagrangeWeights(u - s.base, s.w, maxOrder);
  double scale = 1.0;
  for (int d = 1; d <= maxOrder; ++d)
  {
    scale /= spacing;
    for (double& w : s.w[d])
    {
      w *= scale;
    }
  }
  return true;
}
}

int ThirdIndex(int i, int j, int k)
{
  // Sort the three indices, then look up the multiset.
  if (i > j)
    std::swap(i, j);
  if (j > k)
    std::swap(j, k);
  if (i > j)
    std::swap(i, j);
  static const int table[3][3][3] = {
    { { 0, 1, 2 }, { 1, 3, 4 }, { 2, 4, 5 } },
    { { 1, 3, 4 }, { 3, 6, 7 }, { 4, 7, 8 } },
    { { 2, 4, 5 }, { 4, 7, 8 }, { 5, 8, 9 } },
  };
  return table[i][j][k];
}

void LagrangeWeights(double u, std::array<std::array<double, StencilSize>, 4>& w, int maxOrder)
{
  // c(p, m) * p!/(p-d)!: the coefficients of the d-th derivative of each basis polynomial.
  static const auto derivativeCoefficients = []() {
    const Eigen::Matrix<double, StencilSize, StencilSize> c = LagrangeCoefficients();
    std::array<Eigen::Matrix<double, StencilSize, StencilSize>, 4> dc;
    for (int d = 0; d < 4; ++d)
    {
      dc[d].setZero();
      for (int p = d; p < StencilSize; ++p)
      {
        double falling = 1.0;
        for (int q = 0; q < d; ++q)
        {
          falling *= (p - q);
        }
        dc[d].row(p - d) = falling * c.row(p);
      }
    }
    return dc;
  }();
  std::array<double, StencilSize> up;
  up[0] = 1.0;
  for (int p = 1; p < StencilSize; ++p)
  {
    up[p] = up[p - 1] * u;
  }
  for (int d = 0; d <= maxOrder; ++d)
  {
    for (int m = 0; m < StencilSize; ++m)
    {
      double sum = 0.0;
      for (int p = 0; p < StencilSize - d; ++p)
      {
        sum += derivativeCoefficients[d](p, m) * up[p];
      }
      w[d][m] = sum;
    }
  }
}

GridField::GridField(const std::array<int, 3>& dims, const Vec3& origin, const Vec3& spacing,
  std::vector<double> values)
  : Dims(dims)
  , Org(origin)
  , Spc(spacing)
  , Data(std::move(values))
{
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < StencilSize || !(spacing[a] > 0.0))
    {
      throw std::invalid_argument("GridField: each dimension needs >= 6 samples and spacing > 0");
    }
  }
  if (this->Data.size() != static_cast<size_t>(dims[0]) * dims[1] * dims[2])
  {
    throw std::invalid_argument("GridField: value count does not match the dimensions");
  }
}

bool GridField::Contains(const Vec3& x) const
{
  for (int a = 0; a < 3; ++a)
  {
    const double u = (x[a] - this->Org[a]) / this->Spc[a];
    const double slack = 1e-9 * this->Dims[a];
    if (!(u >= -slack && u <= (this->Dims[a] - 1) + slack))
    {
      return false;
    }
  }
  return !this->Data.empty();
}

bool GridField::SameGeometry(const GridField& other) const
{
  if (this->Dims != other.Dims)
  {
    return false;
  }
  const double tol = 1e-9 * this->Spc.maxCoeff();
  return (this->Org - other.Org).cwiseAbs().maxCoeff() <= tol &&
    (this->Spc - other.Spc).cwiseAbs().maxCoeff() <= tol;
}

bool GridField::Evaluate(const Vec3& x, int maxOrder, Jet& jet) const
{
  if (this->Data.empty())
  {
    return false;
  }
  maxOrder = std::clamp(maxOrder, 0, 3);
  AxisStencil sx, sy, sz;
  if (!MakeAxisStencil(x[0], this->Org[0], this->Spc[0], this->Dims[0], maxOrder, sx) ||
    !MakeAxisStencil(x[1], this->Org[1], this->Spc[1], this->Dims[1], maxOrder, sy) ||
    !MakeAxisStencil(x[2], this->Org[2], this->Spc[2], this->Dims[2], maxOrder, sz))
  {
    return false;
  }

  // Contract axis by axis: a[dz][dy][dx] accumulates d^(dx+dy+dz) f / dx^dx dy^dy dz^dz,
  // only for dx + dy + dz <= maxOrder.
  double a[4][4][4] = {};
  const size_t nx = this->Dims[0];
  const size_t nxy = nx * this->Dims[1];
  for (int kk = 0; kk < StencilSize; ++kk)
  {
    double byY[4][4] = {}; // [dy][dx]
    for (int jj = 0; jj < StencilSize; ++jj)
    {
      const double* row = this->Data.data() + (sz.base + kk) * nxy + (sy.base + jj) * nx + sx.base;
      double byX[4] = {};
      for (int dx = 0; dx <= maxOrder; ++dx)
      {
        double sum = 0.0;
        for (int m = 0; m < StencilSize; ++m)
        {
          sum += sx.w[dx][m] * row[m];
        }
        byX[dx] = sum;
      }
      for (int dy = 0; dy <= maxOrder; ++dy)
      {
        const double wy = sy.w[dy][jj];
        for (int dx = 0; dx + dy <= maxOrder; ++dx)
        {
          byY[dy][dx] += wy * byX[dx];
        }
      }
    }
    for (int dz = 0; dz <= maxOrder; ++dz)
    {
      const double wz = sz.w[dz][kk];
      for (int dy = 0; dy + dz <= maxOrder; ++dy)
      {
        for (int dx = 0; dx + dy + dz <= maxOrder; ++dx)
        {
          a[dz][dy][dx] += wz * byY[dy][dx];
        }
      }
    }
  }

  jet.f = a[0][0][0];
  if (maxOrder >= 1)
  {
    jet.g = Vec3(a[0][0][1], a[0][1][0], a[1][0][0]);
  }
  if (maxOrder >= 2)
  {
    jet.H << a[0][0][2], a[0][1][1], a[1][0][1], //
      a[0][1][1], a[0][2][0], a[1][1][0],        //
      a[1][0][1], a[1][1][0], a[2][0][0];
  }
  if (maxOrder >= 3)
  {
    // Order: xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz, with a[dz][dy][dx].
    jet.third = { a[0][0][3], a[0][1][2], a[1][0][2], a[0][2][1], a[1][1][1], a[2][0][1],
      a[0][3][0], a[1][2][0], a[2][1][0], a[3][0][0] };
  }
  return true;
}
}

namespace surftrack
{
ProjectionResult ProjectOntoLevelSet(const GridField& field, double iso, Vec3& x,
  int maxIterations, double tolerance, double maxStep)
{
  Vec3 y = x;
  Jet jet;
  for (int it = 0; it < maxIterations; ++it)
  {
    if (!field.Evaluate(y, 1, jet))
    {
      return ProjectionResult::OutsideGrid;
    }
    const double gg = jet.g.squaredNorm();
    const double r = jet.f - iso;
    // Round-off of a constant field is not a direction: a gradient whose change over a grid
    // cell is below 1e-9 of the values involved, or one that would send the point more than a
    // million capped steps away.
    const double scale = std::max(std::abs(jet.f), std::abs(iso));
    if (!(gg > 0.0) || !std::isfinite(gg) || !std::isfinite(r) ||
      std::sqrt(gg) * field.MeanSpacing() < 1e-9 * scale ||
      std::abs(r) > 1e6 * maxStep * std::sqrt(gg))
    {
      return ProjectionResult::Degenerate;
    }
    Vec3 step = (r / gg) * jet.g;
    const double len = step.norm();
    if (len > maxStep)
    {
      step *= maxStep / len;
    }
    y -= step;
    if (!field.Contains(y))
    {
      return ProjectionResult::OutsideGrid;
    }
    x = y;
    if (len <= tolerance)
    {
      return ProjectionResult::Converged;
    }
  }
  return ProjectionResult::NotConverged;
}
}
