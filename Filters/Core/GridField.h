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
#include <atomic>
#include <memory>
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
/// It may hold the values of a window of the grid only (a piece with its ghost layers, in a
/// distributed run): stencils are placed on the whole grid, as if all values were there, so a
/// jet is bitwise the one the whole grid gives; a stencil that needs a point outside the window
/// makes the evaluation fail (and is counted, see SetMissCounter).
class GridField
{
public:
  GridField() = default;
  /// values: dims[0]*dims[1]*dims[2] samples, x fastest. Each dim must be >= StencilSize.
  GridField(const std::array<int, 3>& dims, const Vec3& origin, const Vec3& spacing,
    std::vector<double> values);
  /// The window of the grid `dims` (origin, spacing: the whole grid's) that starts at point
  /// `begin` and has `window` points per axis (each >= StencilSize, inside dims); values:
  /// the window's samples, x fastest.
  GridField(const std::array<int, 3>& dims, const Vec3& origin, const Vec3& spacing,
    const std::array<int, 3>& begin, const std::array<int, 3>& window, std::vector<double> values);

  /// The whole grid's points per axis.
  const std::array<int, 3>& Dimensions() const { return this->Dims; }
  /// The window held: its first point and its points per axis (the whole grid by default).
  const std::array<int, 3>& WindowBegin() const { return this->Begin; }
  const std::array<int, 3>& WindowDimensions() const { return this->Window; }
  /// Counts the evaluations a window could not serve (the stencil inside the grid, not inside the
  /// window) into `counter`, shared by the copies of this field (null: not counted).
  void SetMissCounter(std::shared_ptr<std::atomic<long long>> counter)
  {
    this->Misses = std::move(counter);
  }
  const std::shared_ptr<std::atomic<long long>>& MissCounter() const { return this->Misses; }
  const Vec3& Origin() const { return this->Org; }
  const Vec3& Spacing() const { return this->Spc; }
  const std::vector<double>& Values() const { return this->Data; }
  bool Empty() const { return this->Data.empty(); }
  /// Gives up the samples (their memory, for another frame's copy): the field becomes empty.
  std::vector<double> ReleaseValues()
  {
    std::vector<double> values;
    values.swap(this->Data);
    return values;
  }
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

  /// True when the 6^3 stencil whose first point is `base` (whole-grid indices) is inside the
  /// window; otherwise counts a miss.
  bool Holds(const std::array<int, 3>& base) const;

private:
  std::array<int, 3> Dims{ { 0, 0, 0 } };
  Vec3 Org = Vec3::Zero();
  Vec3 Spc = Vec3::Ones();
  std::array<int, 3> Begin{ { 0, 0, 0 } };
  std::array<int, 3> Window{ { 0, 0, 0 } };
  std::vector<double> Data;
  std::shared_ptr<std::atomic<long long>> Misses;
};
}

#endif
