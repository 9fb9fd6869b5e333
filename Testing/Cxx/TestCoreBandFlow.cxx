// Band flow (BandFlow.h): the displacement between two frames fitted to the band around the
// surface. An affine map between the frames is represented exactly by the neighbourhoods' affine
// fits, so on three blended balls moved by a rotation + strain + translation the displacement is
// recovered to about 1 % of a cell; the same with the field times a constant; a
// displacement of three cells per frame, beyond the linearisation, is recovered with the
// coarse-to-fine pass and not without it.
#include "BandFlow.h"
#include "Projection.h"

#include "CoreTestUtilities.h"

#include <algorithm>
#include <cmath>

using namespace surftrack;
using surftrack_test::Check;
using surftrack_test::CheckSmall;

namespace
{
// Three Gaussian balls of unequal sizes (no symmetry: every affine motion shows in the band).
double Balls(const Vec3& x)
{
  const Vec3 c[3] = { Vec3(-0.35, -0.1, 0.0), Vec3(0.3, -0.2, 0.1), Vec3(0.0, 0.35, -0.1) };
  const double r[3] = { 0.42, 0.33, 0.37 };
  double f = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    f += std::exp(-(x - c[k]).squaredNorm() / (r[k] * r[k]));
  }
  return f;
}

struct Affine
{
  Mat3 M = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  Vec3 Apply(const Vec3& x) const { return this->M * x + this->t; }
  Vec3 Inverse(const Vec3& y) const { return this->M.inverse() * (y - this->t); }
};

struct Result
{
  double median = 0.0, max = 0.0; // |d - d_exact| / cell
};

// The frames f0 = scale * Balls, f1 = f0 after the map; points on f0 = iso; band displacements
// against the exact ones, in cells.
Result Measure(const Affine& map, double scale, const BandFlowOptions& options)
{
  const int n = 41;
  const double lo = -1.2, hi = 1.2, h = (hi - lo) / (n - 1), iso = 0.5 * scale;
  const GridField f0 =
    surftrack_test::SampleField([&](const Vec3& x) { return scale * Balls(x); }, n, lo, hi);
  const GridField f1 = surftrack_test::SampleField(
    [&](const Vec3& x) { return scale * Balls(map.Inverse(x)); }, n, lo, hi);
  // Points on the surface: a Fibonacci sphere projected onto f0 = iso.
  std::vector<Vec3> X;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < 600; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / 600;
    const double rho = std::sqrt(1.0 - z * z);
    Vec3 x = 0.6 * Vec3(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
    if (ProjectOntoLevelSet(f0, iso, x, 50, 1e-10, 4 * h) == ProjectionResult::Converged)
    {
      X.push_back(x);
    }
  }
  const Neighbourhoods nb = MaterialNeighbourhoods(X, 0.35, ExhaustiveSearch);
  std::vector<AffineMotion> motions;
  std::vector<BandResult> results;
  BandDisplacements(f0, f1, X, nb, options, motions, results);
  std::vector<double> err;
  for (size_t i = 0; i < X.size(); ++i)
  {
    err.push_back(results[i].valid ? (results[i].d - (map.Apply(X[i]) - X[i])).norm() / h : 1e9);
  }
  std::sort(err.begin(), err.end());
  std::printf(
    "  %zu points: error median %.2e, max %.2e cells\n", X.size(), err[err.size() / 2], err.back());
  return { err[err.size() / 2], err.back() };
}
}

int main()
{
  // Rotation by 0.04 rad about a tilted axis, 3 % stretch along x, shear, and a translation: about
  // half a cell at the surface.
  Affine map;
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  map.M = Eigen::AngleAxisd(0.04, axis).toRotationMatrix() *
    (Mat3() << 1.03, 0.02, 0.0, 0.0, 1.0, -0.015, 0.0, 0.0, 0.985).finished();
  map.t = Vec3(0.012, -0.008, 0.006);
  // The defaults (measured: median 0.0085, max 0.056 cells; the linear part's damping 1e-5
  // leaves about 1 % of a cell, 1e-6 0.0003).
  const BandFlowOptions options;
  std::printf("affine map, half a cell:\n");
  const Result affine = Measure(map, 1.0, options);
  CheckSmall(affine.median, 0.02, "affine map: median displacement error (cells)");
  CheckSmall(affine.max, 0.1, "affine map: largest displacement error (cells)");

  std::printf("the same, field times 1000:\n");
  const Result scaled = Measure(map, 1000.0, options);
  CheckSmall(scaled.median - affine.median, 1e-6, "field times a constant: the same median");

  // Three cells per frame: the fine linearisation alone does not reach it; a coarse pass on the
  // frames smoothed by 2 cells does (measured with 10 fine iterations: 2e-5 cells).
  Affine far;
  far.t = Vec3(3 * 0.06, 0.0, 0.0);
  BandFlowOptions fine = options;
  fine.iterations = 10;
  std::printf("translation by three cells, fine passes only:\n");
  const Result fineOnly = Measure(far, 1.0, fine);
  BandFlowOptions coarse = fine;
  coarse.coarseSigma = 2.0;
  coarse.coarseIterations = 6;
  std::printf("the same with a coarse pass:\n");
  const Result withCoarse = Measure(far, 1.0, coarse);
  // (measured: fine only median 0.033, max 0.91 cells; with the coarse pass 2e-5 and 0.0027)
  Check(fineOnly.max > 0.5, "three cells: the fine passes alone miss some", fineOnly.max, 0.5);
  CheckSmall(withCoarse.median, 0.001, "three cells: with the coarse pass (median, cells)");
  CheckSmall(withCoarse.max, 0.01, "three cells: with the coarse pass (largest, cells)");
  return surftrack_test::Finish("TestCoreBandFlow");
}
