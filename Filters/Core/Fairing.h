// SurfaceTracking core: mesh connectivity rings and the paper's mass-spring fairing (Sec. 3.4).
//
// One fairing iteration, for every vertex at once (Jacobi: all read the positions of the previous
// iteration, so the result does not depend on the order or the thread count):
//  1. project the one-ring neighbours p_j onto the tangent plane of the level set at x_i;
//  2. with the projected neighbours held fixed, take the spring equilibrium of edges with the rest
//     lengths L_ij of the initial mesh, by one fixed-point step
//        y = mean_j ( p_j + L_ij (x_i - p_j) / |x_i - p_j| )
//     (the minimiser of sum_j (|x - p_j| - L_ij)^2 satisfies x = y);
//  3. move x_i a fraction s_i of the way to y (s_i = stiffness, or per-vertex strengths), and
//     pull it back onto the surface with the Newton projection of paper Eq. 12.
// That is the paper's scheme (FairingProjection::EachPass): about two evaluations
// of the field per vertex and pass, those of the projection (its last gradient, within the
// projection's tolerance of the vertex, gives the next pass's tangent plane; only the first pass
// evaluates the field for it). FairingProjection::NewtonStep ends each pass with one Newton step
// instead, takes the next pass's tangent plane from the gradient of that step, and projects after
// the last pass: about 1.2 evaluations per vertex and pass, and the paper's result to far below
// the fairing's own displacement (the relaxed point is within the curvature times the square of
// the pass's move of the surface, and one step takes it there to the square of that).
// FairingProjection::Once takes each vertex's tangent plane once, at the start: every pass moves
// the vertices within their own planes (step 3 without the projection; y lies in the plane), one
// projection after the last pass; about 4 evaluations per vertex in all, and a result that
// differs from the paper's by the curvature times the square of the whole fairing displacement.
// FairingProjection::LocalQuadric gives each vertex the second-order model of the field at its
// point (value, gradient and Hessian, one evaluation): each pass takes the tangent plane from the
// model's gradient and ends with Newton on the model, without evaluating the field, while the
// vertex stays within a quarter of a cell of the model's centre; a vertex that moves farther,
// reaches a face of the box, or whose Newton on the model does not converge is projected on the
// field and its model taken again there; one projection on the field after the last pass (one
// that moves a vertex farther than that quarter cell leaves it unfaired for the step). About
// three evaluations per vertex in all where the moves are short, and the paper's result to the
// field's third derivatives times the cube of the move (exactly, to round-off, on a field of
// degree 2). LocalQuadric is the default.
// docs/METHOD.md "Mesh fairing" has what each does to the experiments' errors.
#ifndef SurfaceTracking_Fairing_h
#define SurfaceTracking_Fairing_h

#include "Parallel.h"
#include "Projection.h"
#include "TrackerOptions.h"

#include <array>
#include <vector>

namespace surftrack
{
/// One-ring adjacency in compressed rows: the neighbours of vertex i are
/// neighbours[offsets[i] .. offsets[i+1]), sorted, with restLengths alongside.
struct MeshRings
{
  std::vector<int> offsets;        ///< #V + 1
  std::vector<int> neighbours;     ///< 2 * #edges
  std::vector<double> restLengths; ///< 2 * #edges, length units
};

/// Rings of a triangle mesh (#F triangles of vertex indices into points, #V points); rest lengths
/// are the edge lengths of these points.
MeshRings BuildRings(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles);

/// Carry the rest lengths with a strain: each edge (i, j), of direction u in X, is stretched by
/// the mean of its ends' linear maps over the step, L_ij <- L_ij |(I + (B_i + B_j) / 2) u|
/// (exact for an affine map, 1 for a rigid motion), by a factor kept within [1/2, 2]. Edges with
/// an end whose map is not valid keep their length. So fairing restores the spacing of the
/// material as the fitted motion deforms it, instead of the initial mesh's.
void StrainRestLengths(MeshRings& rings, const std::vector<Vec3>& X,
  const std::vector<Mat3>& linear, const std::vector<char>& valid);

/// Bound what fairing did (X: the faired points, unfaired: the same before fairing, before: the
/// same before the step): no vertex is moved by fairing farther than share times the largest
/// step (unfaired - before) of its one-ring and itself, so that no vertex moves farther in a step
/// than the motion the field showed there. A vertex over the bound is moved back along its
/// fairing displacement to the bound and projected (within `projection`); if that projection
/// fails, it goes back to its unfaired point. Distributed: the owned vertices, from the ghosts'
/// points before and after the step (synced by the caller).
void BoundFairing(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<Vec3>& before, const std::vector<Vec3>& unfaired, double share,
  const ProjectionLimits& projection, std::vector<Vec3>& X,
  const ParallelFor& parallelFor = SerialFor, const Distribution& distribution = Distribution());

/// Fair the points X (#V) on the level set f = iso by `iterations` passes. strength (#V, each in
/// [0,1]) is the fraction of the way each vertex moves toward its spring equilibrium per pass;
/// vertices with strength 0 do not move. `scheme`: a projection within `projection` after each
/// pass (vertices whose projection fails stay where they were for the pass), or one after the
/// last (vertices whose projection fails stay where they were before fairing). Distributed
/// (Partition.h): the owned vertices are faired, from ghosts synced by the caller before the
/// first pass and here after each.
void FairMesh(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<double>& strength, int iterations, FairingProjection scheme,
  const ProjectionLimits& projection, std::vector<Vec3>& X,
  const ParallelFor& parallelFor = SerialFor, const Distribution& distribution = Distribution());
}

#endif
