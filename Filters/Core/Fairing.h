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
#ifndef SurfaceTracking_Fairing_h
#define SurfaceTracking_Fairing_h

#include "Parallel.h"
#include "Projection.h"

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

/// Fair the points X (#V) on the level set f = iso by `iterations` passes. strength (#V, each in
/// [0,1]) is the fraction of the way each vertex moves toward its spring equilibrium per pass;
/// vertices with strength 0 do not move. Each pass ends with a projection within `projection`;
/// vertices whose projection fails stay where they were. Distributed (Partition.h): the owned
/// vertices are faired, from ghosts synced by the caller before the first pass and here after
/// each.
void FairMesh(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<double>& strength, int iterations, const ProjectionLimits& projection,
  std::vector<Vec3>& X, const ParallelFor& parallelFor = SerialFor,
  const Distribution& distribution = Distribution());
}

#endif
