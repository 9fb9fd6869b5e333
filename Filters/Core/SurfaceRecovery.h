// SurfaceTracking core: finding the surface again for vertices that Newton cannot bring back.
//
// A vertex that falls behind a moving surface, or is pushed off it, into a flat region of the
// field (beyond a metaball's or SPH kernel's support f is constant, with zero gradient) has no
// direction to the surface. Two searches, in this order:
//  1. along the vertex's own mesh normal (the area-weighted normal of its triangles), the
//     nearest crossing of f = iso (FindSurfaceAlong, Projection.h);
//  2. from its neighbours: from the centroid of its one-ring neighbours that are on the surface,
//     along the normal of that ring (the normal of the polygon the neighbours form, which does
//     not depend on where the lost vertex is: a vertex pushed far out makes a spike whose own
//     normal is meaningless, the ring's is not).
#ifndef SurfaceTracking_SurfaceRecovery_h
#define SurfaceTracking_SurfaceRecovery_h

#include "Fairing.h"
#include "Parallel.h"

#include <array>
#include <vector>

namespace surftrack
{
/// Area-weighted vertex normals of a triangle mesh (#V, not normalised; zero where undefined).
std::vector<Vec3> MeshNormals(
  const std::vector<Vec3>& X, const std::vector<std::array<int, 3>>& triangles);

/// The limits of the searches: how far along a line (length units), and the Newton projection's
/// iterations, tolerance and step cap that end them.
struct SearchLimits
{
  double distance;
  int iterations;
  double tolerance;
  double maxStep;
};

/// Search 2 above (Newton from the centroid, then the search along the ring's normal) for every
/// vertex with lost[i] == 1, from its neighbours with lost[j] == 0 (on the surface), at their
/// positions X; vertices with any other flag are neither searched for nor used. A vertex found
/// is moved onto the surface in X and its flag set to 0; the others are left as they are. Each
/// vertex uses the positions before the call (the result does not depend on the order or the thread
/// count).
void RecoverFromNeighbours(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<std::array<int, 3>>& triangles, const SearchLimits& limits,
  std::vector<Vec3>& X, std::vector<char>& lost, const ParallelFor& parallelFor = SerialFor);
}

#endif
