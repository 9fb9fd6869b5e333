// SurfaceTracking core: a scalar field sampled on a regular grid, and its derivatives at any point.
//
// Plain C++17 + Eigen, no VTK. Derivatives come from tensor-product Lagrange stencils: per axis,
// the degree-5 interpolating polynomial through 6 consecutive samples (2 below the point's cell,
// 4 from it upward; shifted inward at the grid boundary), differentiated analytically. Hence
//  - the value and every derivative up to third order are exact for fields that are polynomials of
//    degree <= 5 in each coordinate separately;
//  - on smooth fields the error is O(h^6) for the value, O(h^5) for first, O(h^4) for second and
//    O(h^3) for third derivatives (the centred stencil is one order better for odd derivatives at
//    nodes; the tests measure the orders).
// Cost: one evaluation reads 6^3 samples; nothing is precomputed over the volume.
#ifndef SurfaceTracking_GridField_h
#define SurfaceTracking_GridField_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace surftrack
{
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Index of the third derivative f_ijk (i <= j <= k) in Jet::third:
/// xxx xxy xxz xyy xyz xzz yyy yyz yzz zzz.
int ThirdIndex(int i, int j, int k);

/// Value and spatial derivatives of a field at one point, up to the order asked for.
struct Jet
{
  double f = 0.0;                 ///< value
  Vec3 g = Vec3::Zero();          ///< gradient
  Mat3 H = Mat3::Zero();          ///< Hessian (symmetric)
  std::array<double, 10> third{}; ///< third derivatives, see ThirdIndex()

  double T(int i, int j, int k) const { return third[ThirdIndex(i, j, k)]; }
};

/// Points per axis of the interpolation stencil (degree 5).
constexpr int StencilSize = 6;

/// A scalar field on a regular grid: x(i,j,k) = origin + (i,j,k) * spacing, i fastest in memory.
class GridField
{
public:
  GridField() = default;
  /// values: dims[0]*dims[1]*dims[2] samples, x fastest. Each dim must be >= StencilSize.
  GridField(const std::array<int, 3>& dims, const Vec3& origin, const Vec3& spacing,
    std::vector<double> values);

  const std::array<int, 3>& Dimensions() const { return this->Dims; }
  const Vec3& Origin() const { return this->Org; }
  const Vec3& Spacing() const { return this->Spc; }
  const std::vector<double>& Values() const { return this->Data; }
  bool Empty() const { return this->Data.empty(); }
  /// Mean of the three spacings: the length unit of the grid.
  double MeanSpacing() const { return this->Spc.mean(); }

  /// True when x lies inside the sampled box (closed bounds).
  bool Contains(const Vec3& x) const;
  /// True when this grid has the same dimensions, origin and spacing (relative tolerance).
  bool SameGeometry(const GridField& other) const;

  /// Value and derivatives up to maxOrder (0..3) at x. Returns false (jet untouched) when x is
  /// outside the grid. A non-finite sample in the stencil gives non-finite results: check them.
  bool Evaluate(const Vec3& x, int maxOrder, Jet& jet) const;

  /// f0.Evaluate(x, maxOrder0, j0) and f1.Evaluate(x, maxOrder1, j1), with bitwise the same
  /// results, but when the two grids have exactly the same geometry the stencil weights are
  /// computed once for both. False (jets undefined) when x is outside either grid.
  static bool EvaluatePair(const GridField& f0, const GridField& f1, const Vec3& x, int maxOrder0,
    int maxOrder1, Jet& j0, Jet& j1);

private:
  std::array<int, 3> Dims{ { 0, 0, 0 } };
  Vec3 Org = Vec3::Zero();
  Vec3 Spc = Vec3::Ones();
  std::vector<double> Data;
};
}

#endif
