#include "GridField.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

// The evaluation kernels are compiled twice on x86-64 Linux with GCC, for AVX2 and for the
// baseline instruction set, and the first call picks the one the processor runs (GCC's function
// multi-versioning: target_clones on the two entry points below, into which every kernel is
// inlined). AVX2 without FMA: the same operations in the same order, only wider, so the two give
// bitwise the same results (TestCoreDispatch compares them). SURFTRACK_NO_TARGET_CLONES
// builds the baseline alone.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) &&       \
  !defined(SURFTRACK_NO_TARGET_CLONES)
#define SURFTRACK_KERNEL inline __attribute__((always_inline))
#define SURFTRACK_CLONES __attribute__((target_clones("avx2", "default")))
#define SURFTRACK_VECTOR_EXTENSION 1
#else
#define SURFTRACK_KERNEL inline
#define SURFTRACK_CLONES
#endif

namespace surftrack
{
namespace
{
// Power-basis coefficients of the Lagrange basis on nodes 0..5: L_m(u) = sum_p C[p][m] u^p, with
// L_m(u) = prod_{k != m} (u - k) / (m - k). These are the doubles of the inverse Vandermonde
// matrix V(m, p) = m^p as Eigen 3.4's LU computes it in the SSE2 build every result of this
// project so far was made with (at most 77 ulp from the exact rationals -137/60, 5, -5, 10/3,
// ...), written out so that they do not depend on the instruction set: with AVX the LU's blocked
// products round differently, and every stencil with them.
constexpr double LagrangePower[StencilSize][StencilSize] = { { 0x1p+0, 0x0p+0, 0x0p+0, 0x0p+0,
                                                               0x0p+0, 0x0p+0 },
  { -0x1.2444444444445p+1, 0x1.4000000000014p+2, -0x1.400000000000dp+2, 0x1.aaaaaaaaaaacdp+1,
    -0x1.3ffffffffffe7p+0, 0x1.999999999994dp-3 },
  { 0x1.e000000000002p+0, -0x1.9aaaaaaaaaaadp+2, 0x1.1d55555555558p+3, -0x1.a000000000005p+2,
    0x1.455555555555p+1, -0x1.aaaaaaaaaaaaap-2 },
  { -0x1.6aaaaaaaaaaaep-1, 0x1.7aaaaaaaaaaaap+1, -0x1.3aaaaaaaaaaabp+2, 0x1.0555555555556p+2,
    -0x1.b555555555554p+0, 0x1.2aaaaaaaaaaaep-2 },
  { 0x1.0000000000003p-3, -0x1.2aaaaaaaaaaaap-1, 0x1.1555555555555p+0, -0x1p+0,
    0x1.d555555555555p-2, -0x1.555555555555ap-4 },
  { -0x1.1111111111115p-7, 0x1.5555555555555p-5, -0x1.5555555555555p-4, 0x1.5555555555555p-4,
    -0x1.5555555555555p-5, 0x1.1111111111115p-7 } };

// The derivative coefficients of the Lagrange basis: D[d][p][m] = C(p + d, m) (p + d)!/p!, so
// that d^d/du^d L_m(u) = sum_p D[d][p][m] u^p (p < StencilSize - d). Computed once.
using DerivativeTable = std::array<std::array<std::array<double, StencilSize>, StencilSize>, 4>;
const DerivativeTable& DerivativeCoefficients()
{
  static const DerivativeTable table = []() {
    DerivativeTable t{};
    for (int d = 0; d < 4; ++d)
    {
      for (int p = d; p < StencilSize; ++p)
      {
        double falling = 1.0;
        for (int q = 0; q < d; ++q)
        {
          falling *= (p - q);
        }
        for (int m = 0; m < StencilSize; ++m)
        {
          t[d][p - d][m] = falling * LagrangePower[p][m];
        }
      }
    }
    return t;
  }();
  return table;
}

// The 1-D Lagrange weights on the nodes 0..5 at local coordinate u (in node units), orders
// 0..MaxOrder: w[d][m] = d^d/du^d of the m-th basis polynomial at u (a compile-time order, so
// that the loops unroll).
template <int MaxOrder>
SURFTRACK_KERNEL void WeightsUpTo(double u, std::array<std::array<double, StencilSize>, 4>& w)
{
  const DerivativeTable& dc = DerivativeCoefficients();
  double up[StencilSize];
  up[0] = 1.0;
  for (int p = 1; p < StencilSize; ++p)
  {
    up[p] = up[p - 1] * u;
  }
  // Each w[d][m] is summed over p in increasing order from 0.0; m innermost, so that the six
  // independent sums run side by side (vectorised) instead of one long dependency chain each.
  for (int d = 0; d <= MaxOrder; ++d)
  {
    double sum[StencilSize] = {};
    for (int p = 0; p < StencilSize - d; ++p)
    {
      for (int m = 0; m < StencilSize; ++m)
      {
        sum[m] += dc[d][p][m] * up[p];
      }
    }
    for (int m = 0; m < StencilSize; ++m)
    {
      w[d][m] = sum[m];
    }
  }
}

// Local stencil for one axis: first node index and weights scaled to world units.
struct AxisStencil
{
  int base = 0;
  std::array<std::array<double, StencilSize>, 4> w;
};

template <int MaxOrder>
SURFTRACK_KERNEL bool MakeAxisStencil(
  double x, double origin, double spacing, int n, AxisStencil& s)
{
  const double u = (x - origin) / spacing;
  const double slack = 1e-9 * n;
  if (!(u >= -slack && u <= (n - 1) + slack)) // also rejects NaN
  {
    return false;
  }
  const int cell = std::clamp(static_cast<int>(std::floor(u)), 0, n - 2);
  s.base = std::clamp(cell - 2, 0, n - StencilSize);
  WeightsUpTo<MaxOrder>(u - s.base, s.w);
  double scale = 1.0;
  for (int d = 1; d <= MaxOrder; ++d)
  {
    scale /= spacing;
    for (double& w : s.w[d])
    {
      w *= scale;
    }
  }
  return true;
}

// The tensor-product stencil of one point: the three axes' weights.
struct PointStencil
{
  AxisStencil x, y, z;
};

template <int MaxOrder>
SURFTRACK_KERNEL bool MakePointStencil(const Vec3& x, const std::array<int, 3>& dims,
  const Vec3& origin, const Vec3& spacing, PointStencil& s)
{
  return MakeAxisStencil<MaxOrder>(x[0], origin[0], spacing[0], dims[0], s.x) &&
    MakeAxisStencil<MaxOrder>(x[1], origin[1], spacing[1], dims[1], s.y) &&
    MakeAxisStencil<MaxOrder>(x[2], origin[2], spacing[2], dims[2], s.z);
}

// Lanes doubles side by side, with lane-wise arithmetic (scalars broadcast). With the clones,
// GCC's vector extension: Eigen's small vectors can be left out of line in a clone, which makes
// it slower than the baseline. Otherwise Eigen's, as ever.
#if defined(SURFTRACK_VECTOR_EXTENSION)
template <int Lanes>
struct LaneVector
{
  typedef double type __attribute__((vector_size(Lanes * sizeof(double))));
  static void SetZero(type& v) { v = type{}; }
};
#else
template <int Lanes>
struct LaneVector
{
  using type = Eigen::Matrix<double, Lanes, 1>;
  static void SetZero(type& v) { v.setZero(); }
};
#endif

// Contract the 6^3 samples around the stencil axis by axis: a[dz][dy][dx] accumulates
// d^(dx+dy+dz) f / dx^dx dy^dy dz^dz, only for dx + dy + dz <= MaxOrder. Then fill the jet.
// The x-derivative orders dx run side by side in the lanes of a LaneVector: each lane is the scalar
// sum, term by term in the same order from 0.0, so the results are bitwise those of one scalar loop
// per order, for any vector width. Lanes past MaxOrder (padding to an even count) and entries with
// dx + dy + dz > MaxOrder are computed but never read.
template <int MaxOrder>
SURFTRACK_KERNEL void Contract(
  const double* data, const std::array<int, 3>& dims, const PointStencil& s, Jet& jet)
{
  constexpr int Lanes = (MaxOrder + 2) / 2 * 2;
  using Vec = typename LaneVector<Lanes>::type;
  const size_t nx = dims[0];
  const size_t nxy = nx * dims[1];
  const auto& sy = s.y;
  const auto& sz = s.z;
  Vec wx[StencilSize]; // wx[m][dx] = x weight of order dx at node m (0 past MaxOrder)
  for (int m = 0; m < StencilSize; ++m)
  {
    LaneVector<Lanes>::SetZero(wx[m]);
    for (int dx = 0; dx <= MaxOrder; ++dx)
    {
      wx[m][dx] = s.x.w[dx][m];
    }
  }
  Vec acc[MaxOrder + 1][MaxOrder + 1]; // [dz][dy], lanes dx
  for (auto& byZ : acc)
  {
    for (Vec& v : byZ)
    {
      LaneVector<Lanes>::SetZero(v);
    }
  }
  for (int kk = 0; kk < StencilSize; ++kk)
  {
    Vec byY[MaxOrder + 1]; // [dy], lanes dx
    for (Vec& v : byY)
    {
      LaneVector<Lanes>::SetZero(v);
    }
    for (int jj = 0; jj < StencilSize; ++jj)
    {
      const double* row = data + (sz.base + kk) * nxy + (sy.base + jj) * nx + s.x.base;
      Vec byX;
      LaneVector<Lanes>::SetZero(byX);
      for (int m = 0; m < StencilSize; ++m)
      {
        byX = byX + wx[m] * row[m];
      }
      for (int dy = 0; dy <= MaxOrder; ++dy)
      {
        byY[dy] = byY[dy] + sy.w[dy][jj] * byX;
      }
    }
    for (int dz = 0; dz <= MaxOrder; ++dz)
    {
      const double wz = sz.w[dz][kk];
      for (int dy = 0; dy + dz <= MaxOrder; ++dy)
      {
        acc[dz][dy] = acc[dz][dy] + wz * byY[dy];
      }
    }
  }
  const auto a = [&acc](int dz, int dy, int dx) { return acc[dz][dy][dx]; };

  jet.f = a(0, 0, 0);
  if constexpr (MaxOrder >= 1)
  {
    jet.g = Vec3(a(0, 0, 1), a(0, 1, 0), a(1, 0, 0));
  }
  if constexpr (MaxOrder >= 2)
  {
    jet.H << a(0, 0, 2), a(0, 1, 1), a(1, 0, 1), //
      a(0, 1, 1), a(0, 2, 0), a(1, 1, 0),        //
      a(1, 0, 1), a(1, 1, 0), a(2, 0, 0);
  }
  if constexpr (MaxOrder >= 3)
  {
    // Order: xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz, with a[dz][dy][dx].
    jet.third = { a(0, 0, 3), a(0, 1, 2), a(1, 0, 2), a(0, 2, 1), a(1, 1, 1), a(2, 0, 1),
      a(0, 3, 0), a(1, 2, 0), a(2, 1, 0), a(3, 0, 0) };
  }
}

// The stencil's first points relative to the field's window (false: not in it).
SURFTRACK_KERNEL bool Localize(const GridField& field, PointStencil& s)
{
  if (!field.Holds({ s.x.base, s.y.base, s.z.base }))
  {
    return false;
  }
  const auto& begin = field.WindowBegin();
  s.x.base -= begin[0];
  s.y.base -= begin[1];
  s.z.base -= begin[2];
  return true;
}

template <int MaxOrder>
SURFTRACK_KERNEL bool EvaluateOrder(const GridField& field, const Vec3& x, Jet& jet)
{
  PointStencil s;
  if (!MakePointStencil<MaxOrder>(x, field.Dimensions(), field.Origin(), field.Spacing(), s) ||
    !Localize(field, s))
  {
    return false;
  }
  Contract<MaxOrder>(field.Values().data(), field.WindowDimensions(), s, jet);
  return true;
}

SURFTRACK_KERNEL void ContractUpTo(
  int order, const double* data, const std::array<int, 3>& dims, const PointStencil& s, Jet& jet)
{
  switch (order)
  {
    case 0:
      return Contract<0>(data, dims, s, jet);
    case 1:
      return Contract<1>(data, dims, s, jet);
    case 2:
      return Contract<2>(data, dims, s, jet);
    default:
      return Contract<3>(data, dims, s, jet);
  }
}

// Weights up to MaxOrder (the larger of the two orders: the weights of each lower order are the
// same as if computed alone), each field contracted to its own order.
template <int MaxOrder>
SURFTRACK_KERNEL bool EvaluatePairOrder(
  const GridField& f0, const GridField& f1, const Vec3& x, int order0, int order1, Jet& j0, Jet& j1)
{
  PointStencil s;
  if (!MakePointStencil<MaxOrder>(x, f0.Dimensions(), f0.Origin(), f0.Spacing(), s) ||
    !Localize(f0, s))
  {
    return false;
  }
  ContractUpTo(order0, f0.Values().data(), f0.WindowDimensions(), s, j0);
  ContractUpTo(order1, f1.Values().data(), f1.WindowDimensions(), s, j1);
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

GridField::GridField(const std::array<int, 3>& dims, const Vec3& origin, const Vec3& spacing,
  std::vector<double> values)
  : GridField(dims, origin, spacing, { 0, 0, 0 }, dims, std::move(values))
{
}

GridField::GridField(const std::array<int, 3>& dims, const Vec3& origin, const Vec3& spacing,
  const std::array<int, 3>& begin, const std::array<int, 3>& window, std::vector<double> values)
  : Dims(dims)
  , Org(origin)
  , Spc(spacing)
  , Begin(begin)
  , Window(window)
  , Data(std::move(values))
{
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < StencilSize || !(spacing[a] > 0.0))
    {
      throw std::invalid_argument("GridField: each dimension needs >= 6 samples and spacing > 0");
    }
    if (window[a] < StencilSize || begin[a] < 0 || begin[a] + window[a] > dims[a])
    {
      throw std::invalid_argument("GridField: the window needs >= 6 samples inside the grid");
    }
  }
  if (this->Data.size() != static_cast<size_t>(window[0]) * window[1] * window[2])
  {
    throw std::invalid_argument("GridField: value count does not match the dimensions");
  }
}

bool GridField::Holds(const std::array<int, 3>& base) const
{
  for (int a = 0; a < 3; ++a)
  {
    if (base[a] < this->Begin[a] || base[a] + StencilSize > this->Begin[a] + this->Window[a])
    {
      if (this->Misses)
      {
        ++*this->Misses;
      }
      return false;
    }
  }
  return true;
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

// The order a switch, not a generic lambda, so that the kernels are inlined into each clone.
SURFTRACK_CLONES bool GridField::Evaluate(const Vec3& x, int maxOrder, Jet& jet) const
{
  if (this->Data.empty())
  {
    return false;
  }
  switch (std::clamp(maxOrder, 0, 3))
  {
    case 0:
      return EvaluateOrder<0>(*this, x, jet);
    case 1:
      return EvaluateOrder<1>(*this, x, jet);
    case 2:
      return EvaluateOrder<2>(*this, x, jet);
    default:
      return EvaluateOrder<3>(*this, x, jet);
  }
}

SURFTRACK_CLONES bool GridField::EvaluatePair(const GridField& f0, const GridField& f1,
  const Vec3& x, int maxOrder0, int maxOrder1, Jet& j0, Jet& j1)
{
  if (f0.Data.empty() || f1.Data.empty())
  {
    return false;
  }
  maxOrder0 = std::clamp(maxOrder0, 0, 3);
  maxOrder1 = std::clamp(maxOrder1, 0, 3);
  const bool sameStencils = f0.Dims == f1.Dims && f0.Org == f1.Org && f0.Spc == f1.Spc &&
    f0.Begin == f1.Begin && f0.Window == f1.Window;
  if (!sameStencils)
  {
    return f0.Evaluate(x, maxOrder0, j0) && f1.Evaluate(x, maxOrder1, j1);
  }
  switch (std::max(maxOrder0, maxOrder1))
  {
    case 0:
      return EvaluatePairOrder<0>(f0, f1, x, maxOrder0, maxOrder1, j0, j1);
    case 1:
      return EvaluatePairOrder<1>(f0, f1, x, maxOrder0, maxOrder1, j0, j1);
    case 2:
      return EvaluatePairOrder<2>(f0, f1, x, maxOrder0, maxOrder1, j0, j1);
    default:
      return EvaluatePairOrder<3>(f0, f1, x, maxOrder0, maxOrder1, j0, j1);
  }
}
}
