// SurfaceTracking core: the surface velocity at one point from the field's local data.
//
// Every condition is linear in the velocity v (docs/METHOD.md):
//   level set      (paper Eq. 2/3)              g'v = -f_t                        1 row
//   total velocity (Stam & Schmidt; paper Eq. 5) P (Hf v + g_t) = 0, P = I - nn'   3 rows (rank 2)
//   curvature      (paper Eq. 8/10)              gradK'v = -K_t, gradH'v = -H_t    2 rows
// so the paper's 6-equation error (Eq. 11) is a 6x3 linear least-squares problem, solved here
// directly by SVD instead of the paper's Powell minimisation.
//
// Row scaling (so that the solution does not change when f is multiplied by a positive constant,
// and scales with space): every row is divided so that its right-hand side is a velocity,
//   level set / |g|,  total velocity * l / |g|,  H row * l^2,  K row * l^3,
// with l one length for the whole surface, the lengthScale argument: the caller passes the
// median radius of curvature of the initial surface (MeshTracker does). On features of that
// size every row's coefficients are of order one (on a sphere of radius l: |n| = 1,
// |l P Hf / |g|| = 1, |l^2 grad H| = 1, |l^3 grad K| = 2), so the weights compare like with like;
// weights 1, 1, 1 are the paper's equal weighting of Eq. 11. (A local l = 1/curvature would
// blow the curvature rows up on flat parts, where they carry only noise.)
//
// The solve is rank-deficiency safe: it is damped least squares (Tikhonov), with damping
// lambda = singularValueThreshold * sigma_max, i.e. filter factors sigma^2 / (sigma^2 + lambda^2)
// on the SVD: directions with sigma >> lambda are solved exactly, directions with sigma << lambda
// get no velocity (as the minimum-norm solution), and the result is continuous in between.
#ifndef SurfaceTracking_Velocity_h
#define SurfaceTracking_Velocity_h

#include "Curvature.h"

namespace surftrack
{
struct VelocityResult
{
  Vec3 v = Vec3::Zero();    ///< surface velocity, L/T
  double residual = 0.0;    ///< |A v - b| of the weighted, scaled system, L/T
  double determinacy = 0.0; ///< sigma_min / sigma_max of the weighted system, in [0, 1]
  int rank = 0;             ///< singular values above the damping
  bool valid = false;       ///< false when the gradient vanishes or a value is not finite
};

/// The weighted, scaled linear system A v = b for the method at a sample (rows as above):
/// level set; then for TotalVelocity and CurvatureInvariance the three total-velocity rows; then
/// for CurvatureInvariance and RigidCompletion the H and K rows. Returns the number of rows used
/// (1, 4, 6 or 3). A and b are filled in their first rows.
/// lengthScale is the row-scaling length l above.
int VelocityRows(const FieldSample& sample, const VelocityOptions& options, double lengthScale,
  Eigen::Matrix<double, 6, 3>& A, Eigen::Matrix<double, 6, 1>& b);

/// True when a sample can be solved: finite values and a gradient that stands out of the
/// round-off of the field's own scale (lengthScale: l above). SolveVelocity returns an invalid
/// result for any other sample.
bool UsableSample(const FieldSample& sample, double lengthScale);

/// Solve for the velocity at a sample from its own rows, damped toward zero where they say
/// nothing (singularValueThreshold). For RigidCompletion these are its rows alone; the tracker
/// completes them from the neighbourhood instead (CompleteVelocities, RigidCompletion.h).
VelocityResult SolveVelocity(
  const FieldSample& sample, const VelocityOptions& options, double lengthScale);

/// Damped least squares argmin |A v - b|^2 + lambda^2 |v - prior|^2 over the first `rows` rows,
/// lambda = threshold * sigma_max; fills v, residual, determinacy and rank of the result.
void SolveDamped(const Eigen::Matrix<double, 6, 3>& A, const Eigen::Matrix<double, 6, 1>& b,
  int rows, double threshold, const Vec3& prior, VelocityResult& result);
}

#endif
