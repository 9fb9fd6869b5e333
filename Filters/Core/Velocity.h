// SurfaceTracking core: the surface velocity at one point from the field's local data.
//
// Every condition is linear in the velocity v (see ../shared/METHOD-NOTES.md):
//   level set      (paper Eq. 2/3)              g'v = -f_t                        1 row
//   total velocity (Stam & Schmidt; paper Eq. 5) P (Hf v + g_t) = 0, P = I - nn'   3 rows (rank 2)
//   curvature      (paper Eq. 8/10)              gradK'v = -K_t, gradH'v = -H_t    2 rows
// so the paper's 6-equation error (Eq. 11) is a 6x3 linear least-squares problem, solved here
// directly by SVD instead of the paper's Powell minimisation.
//
// Row scaling (so that the solution does not change when f is multiplied by a positive constant,
// and scales with space): every row is divided so that its right-hand side is a velocity,
//   level set / |g|,  total velocity * l / |g|,  H row * l^2,  K row * l^3,
// with l the local radius of curvature l = 1 / sqrt(max(2H^2 - K, 0)) (the inverse root mean
// square of the principal curvatures, which are 1/l for a sphere of radius l), capped at
// VelocityOptions::maxLengthScale where the surface is flat. With this l, every row's coefficients
// are of order one on a sphere, so the weights compare like with like; weights 1, 1, 1 are the
// paper's equal weighting of Eq. 11.
//
// The solve is rank-deficiency safe: singular values below singularValueThreshold * sigma_max
// are dropped (minimum-norm solution: no motion along directions the rows do not determine).
#ifndef SurfaceTracking_Velocity_h
#define SurfaceTracking_Velocity_h

#include "Curvature.h"

#include <limits>

namespace surftrack
{
enum class VelocityMethod
{
  Normal = 0,             ///< v = -f_t g / |g|^2 (paper Eq. 4): no tangential part
  TotalVelocity = 1,      ///< level set + total-velocity rows [Stam and Schmidt 2011]
  CurvatureInvariance = 2 ///< all six rows, weighted (paper Eq. 11)
};

struct VelocityOptions
{
  VelocityMethod method = VelocityMethod::CurvatureInvariance;
  CurvatureFormula formula = CurvatureFormula::Kanatani;
  /// Weight of the level-set row (all methods but Normal, which solves it exactly).
  double levelSetWeight = 1.0;
  /// Weight of the three total-velocity rows in CurvatureInvariance (TotalVelocity uses 1).
  double totalVelocityWeight = 0.1;
  /// Weight of the two curvature rows in CurvatureInvariance.
  double curvatureWeight = 1.0;
  /// Relative singular-value cut-off of the weighted system (dimensionless).
  double singularValueThreshold = 1e-3;
  /// Largest length l used to scale rows (in length units; flat regions). Set by the caller to
  /// a length of the scene, e.g. the mesh's bounding-box diagonal.
  double maxLengthScale = std::numeric_limits<double>::infinity();
};

struct VelocityResult
{
  Vec3 v = Vec3::Zero();    ///< surface velocity, L/T
  double residual = 0.0;    ///< |A v - b| of the weighted, scaled system, L/T
  double determinacy = 0.0; ///< sigma_min / sigma_max of the weighted system, in [0, 1]
  int rank = 0;             ///< singular values kept
  bool valid = false;       ///< false when the gradient vanishes or a value is not finite
};

/// The weighted, scaled linear system A v = b for the method at a sample (rows as above).
/// Returns the number of rows used (1, 4 or 6). A and b are filled in their first rows.
int VelocityRows(const FieldSample& sample, const VelocityOptions& options,
  Eigen::Matrix<double, 6, 3>& A, Eigen::Matrix<double, 6, 1>& b);

/// Solve for the velocity at a sample.
VelocityResult SolveVelocity(const FieldSample& sample, const VelocityOptions& options);
}

#endif
