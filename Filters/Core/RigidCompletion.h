// SurfaceTracking core: completing the velocity the field cannot determine from the rigid motion
// that best fits a neighbourhood (beyond the paper; docs/METHOD.md "What per-vertex rows cannot
// see").
//
// At a vertex, the level-set and curvature rows A v = b (3x3, scaled to velocity units as in
// Velocity.h) determine v only in the span of their large singular directions: on a one-ball
// part of a blob (a sphere) only the normal, on a two-ball part (a surface of revolution) two
// directions. The rest is invisible in f at that point, but not in a neighbourhood that reaches a
// part where the blob is less symmetric. So:
//  1. for each vertex i, fit one rigid velocity field u(x) = c + w x (x - x_i) to the rows of the
//     fit samples j within radius R of x_i (samples: a subset of the vertices spread at about R/4,
//     MaterialNeighbourhoods), with smoothly decaying weights w_ij = (1 - |x_j - x_i|^2/R^2)^2:
//        minimise  sum_j w_ij |A_j (c + w x (x_j - x_i)) - b_j|^2,
//     a 6x6 symmetric system in (rho w, c), rho the weighted RMS distance of the samples from
//     x_i (so both blocks are velocities, and rotation is measured on the neighbourhood's own
//     scale). The
//     translation is eliminated; the rotation that remains visible (the Schur complement S) is
//     solved with filter factors e^2/(e^2 + mu^2) on the eigenvalues e of S, mu = rigidDamping *
//     (largest eigenvalue of the translation block): where no rotation is visible the solution
//     falls back to a translation, where it is visible it is kept with a bias of (mu/e)^2 only;
//     The fit is iteratively reweighted once (Cauchy weights on each sample's residual against
//     the motion fitted around it), so that rows spoilt where the field is not smooth enough
//     for third derivatives (a metaball's support sphere r = 1, where they jump) do not pull it;
//  2. the vertex's velocity is the damped least-squares solution of its own rows with the fitted
//     rigid velocity u_i = c as prior: argmin t_i |A v - b|^2 + lambda^2 |v - u_i|^2, lambda =
//     completionThreshold * sigma_max (Velocity.h), t_i the robustness weight of its rows: the
//     rows decide where they can and are trusted, the neighbourhood's rigid motion decides the
//     rest, continuously in between.
// Cost per vertex and step: the samples in the neighbourhood (tens) times a 6x6 accumulation.
#ifndef SurfaceTracking_RigidCompletion_h
#define SurfaceTracking_RigidCompletion_h

#include "Parallel.h"
#include "Velocity.h"

#include <functional>
#include <vector>

namespace surftrack
{
/// A radius query over a fixed set of points: ids(x, radius) gives the indices of the points
/// within radius of x (distance <= radius), in any order.
using PointQuery = std::function<void(const Vec3& x, double radius, std::vector<int>& ids)>;
/// Builds a PointQuery over the points (all finite), e.g. a spatial index built once and queried
/// many times: the VTK adapter passes one on vtkStaticPointLocator. The query is called from one
/// thread only.
using NeighbourSearch = std::function<PointQuery(const std::vector<Vec3>& points)>;

/// A NeighbourSearch by brute force, O(#points) per query: for tests and small meshes.
PointQuery ExhaustiveSearch(const std::vector<Vec3>& points);

/// For each vertex i, the fit samples j near it and their weights: samples[offsets[i] ..
/// offsets[i+1]) with weights alongside.
struct Neighbourhoods
{
  std::vector<int> offsets;
  std::vector<int> samples;
  std::vector<double> weights;
  double radius = 0.0; ///< R, length units
  bool Empty() const { return this->samples.empty(); }
};

/// The material neighbourhoods of the points X (#V; non-finite points are neither samples nor
/// fitted, their neighbourhoods are empty): fit samples spread at about radius/4 (greedy, in
/// index order: a point becomes a sample unless one lies within radius/4 of it), then for every
/// point the samples within radius, weighted by MakeNeighbourhoods(). Two searches, one over X
/// and one over the samples, each queried once per sample (a point's candidates are the samples
/// within 5/4 radius of the sample covering it); the result is bitwise that of one query per
/// point, in any order the search returns its ids.
Neighbourhoods MaterialNeighbourhoods(
  const std::vector<Vec3>& X, double radius, const NeighbourSearch& search);

/// Neighbourhoods from candidate lists (for each vertex, the sample ids within radius of it, in
/// any order; computed by the caller, e.g. with a point locator), weighted by distance.
Neighbourhoods MakeNeighbourhoods(
  const std::vector<Vec3>& X, const std::vector<std::vector<int>>& candidates, double radius);

/// The level-set and curvature rows of one vertex (3x3), or invalid.
struct RowBlock
{
  Mat3 A = Mat3::Zero();
  Vec3 b = Vec3::Zero();
  bool valid = false;
};

/// The rows of a sample (VelocityRows of RigidCompletion, lengthScale as there); invalid when
/// the sample cannot be solved (UsableSample) or a row is not finite.
RowBlock CompletionRows(
  const FieldSample& sample, const VelocityOptions& options, double lengthScale);

/// The rigid velocity fitted around each vertex, evaluated at the vertex (#V). Vertices without
/// valid samples nearby get zero.
/// trust (#V, in (0, 1]): the robustness weight each vertex's rows earned in the fit (1: they
/// agree with the rigid motion fitted around them).
/// Distributed (Partition.h): the owned vertices are fitted, from the rows and positions of every
/// local vertex (ghosts synced by the caller); the robust scale is the median over all
/// processes, and the robustness weights are synced before the second fit.
void FitRigidVelocities(const std::vector<Vec3>& X, const std::vector<RowBlock>& rows,
  const Neighbourhoods& neighbourhoods, double rigidDamping, std::vector<Vec3>& fitted,
  std::vector<double>& trust, const ParallelFor& parallelFor = SerialFor,
  const Distribution& distribution = Distribution());

/// Steps 1 and 2 above for every vertex: FitRigidVelocities, then each vertex's own rows solved
/// by damped least squares toward its fitted rigid velocity (SolveDamped, damping
/// completionThreshold / sqrt(trust)). Vertices with invalid rows get an invalid result (#V).
void CompleteVelocities(const std::vector<Vec3>& X, const std::vector<RowBlock>& rows,
  const Neighbourhoods& neighbourhoods, const RigidCompletionOptions& options,
  std::vector<VelocityResult>& results, const ParallelFor& parallelFor = SerialFor,
  const Distribution& distribution = Distribution());
}

#endif
