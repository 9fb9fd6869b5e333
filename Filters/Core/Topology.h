// SurfaceTracking core: topology change. Where the tracked mesh and the field disagree, the mesh
// is replaced there by the field's own contour, so that it fuses and splits as the field does
// (in the spirit of Wojtan, Thuerey, Gross and Turk, "Deforming meshes that split and merge",
// SIGGRAPH 2009, which replaces the mesh by a local marching-cubes contour in the grid cells
// where the mesh is too complex; here the cells are chosen where the mesh is wrong).
//
// Vertices that find no surface (the tracker's DEGENERATE ones) are not taken as evidence: a
// tracker failure leaves them too where the topology is right (total velocity on the paper's
// rotation stops about 20 vertices each step), and the triangles they stretch off the surface
// are found anyway. A fold of the mesh within the surface (triangles turned over, overlapping
// sheets on the same level set) is not a disagreement with the field: it is not looked for, and
// remeshing is what mends it. One call, on the field f of the current frame, the grid cut into
// blocks of blockSize^3 cells:
//  1. detect, and mark the blocks that hold any of:
//     - a triangle off the surface: its centroid farther than offSurface (first-order distance
//       |f - iso| / |grad f|) and than chordFraction of its longest edge (so that a large
//       triangle on a curved surface is not taken for one across a gap), or where grad f
//       vanishes;
//     - a part of the field's surface no triangle covers: a grid cell the level set crosses
//       (its corner values straddle iso) with no vertex within coverage cells of it;
//     - (serial runs) where the connected components of the mesh and of the field's surface
//       disagree: the surface cells near the mesh, reached from those holding a vertex over
//       the surface as marching cubes connects it, meet with two mesh components' labels (a
//       fuse through a bridge thinner than the coverage, which leaves no cell uncovered), or a
//       mesh component lies on two of their connected pieces (a neck parted by less than a
//       cell: its edges between the pieces are marked);
//  2. the region: the marked blocks and their neighbours (26-connected), in connected groups;
//  3. the field's contour on each group's box of the grid (the caller's RegionContour: VTK's
//     vtkFlyingEdges3D in the adapter), kept where it lies half a cell inside the region, and
//     oriented as the mesh is;
//  4. in each group where the field has a surface (elsewhere the mesh is left as it is: a
//     constant field, an iso value out of range), the old triangles with a vertex in it removed;
//     the boundary loops left on each side (open where they end at the grid's faces) matched by
//     proximity and stitched with a strip of triangles (each step the shorter diagonal, as in
//     lofting between two contours);
//  5. the new vertices' attributes carried over from the old mesh by closest point (Linear
//     channels interpolated on the closest triangle, Nearest ones from its nearest corner), with
//     fresh ids; the new vertices and the seam come back flagged `active` for the remesher.
// When the loops do not match, the region grows by a block (twice at most); after that the
// whole mesh is replaced by the whole contour with the same attribute transfer (the fallback,
// counted). A mesh with a vertex outside the grid or not finite is bad input (the tracker warns
// about both): it is left as it is. The surface cells on the grid's faces are not looked at (the
// grid cuts the field's surface there, and a mesh partly outside ends there).
#ifndef SurfaceTracking_Topology_h
#define SurfaceTracking_Topology_h

#include "Parallel.h"
#include "Remesh.h"
#include "RigidCompletion.h"

#include <array>
#include <functional>
#include <vector>

namespace surftrack
{
/// The field's contour f = iso over the grid points extent[0..1] x extent[2..3] x extent[4..5]
/// of `field` (a block, or the whole grid), as consistently oriented triangles (Flying Edges in
/// the VTK adapter).
using RegionContour =
  std::function<void(const GridField& field, double iso, const std::array<int, 6>& extent,
    std::vector<Vec3>& points, std::vector<std::array<int, 3>>& triangles)>;

struct TopologyOptions
{
  double iso = 0.0;
  int blockSize = 4;       ///< cells per block side
  double offSurface = 1.0; ///< cells: a triangle centroid farther from the surface is wrong,
  /// if also farther than this fraction of the triangle's longest edge (a chord's sagitta)
  double chordFraction = 0.25;
  double coverage = 2.0; ///< cells: a surface cell with no vertex this near is uncovered
  int retries = 2;       ///< region growths before the global fallback
  /// A distributed run's part (docs/PARALLEL.md): when `scan` is set (lo < hi along each axis),
  /// only its cells { i0, i1, j0, j1, k0, k1 } (cells lo <= c < hi) are checked for an uncovered
  /// surface; a region is replaced only when its contour's box of grid points lies in `allowed`
  /// (points lo <= p <= hi: the field's window) and none of its vertices is locked; the global
  /// fallback is not taken (`fallback` false). Unset: the whole grid, as a serial run.
  std::array<int, 6> scan{ { 0, 0, 0, 0, 0, 0 } };
  std::array<int, 6> allowed{ { 0, 0, 0, 0, 0, 0 } };
  bool fallback = true;
  /// Whether a box of `scan`'s or `allowed`'s kind is set (lo < hi along each axis).
  static bool IsSet(const std::array<int, 6>& b)
  {
    return b[0] < b[1] && b[2] < b[3] && b[4] < b[5];
  }
};

struct TopologyResult
{
  long regions = 0;            ///< connected regions replaced by the field's contour
  long globalReplacements = 0; ///< 1 when the whole mesh was replaced (the fallback)
  long removedTriangles = 0;
  long newVertices = 0;
  ///@{ What the detection found: triangles off the surface, uncovered cells of the field's
  /// surface.
  long offSurface = 0, uncovered = 0;
  ///@}
  /// Surface cells where the field's surface joins two connected components of the mesh
  /// (pairs of face neighbours; a serial run's).
  long joined = 0;
  /// Mesh edges where one connected component of the mesh lies on two pieces of the field's
  /// surface (a serial run's).
  long parted = 0;
  /// Regions left as they are because they reach beyond options.allowed or hold a locked
  /// vertex (a distributed run's), and fallbacks not taken (options.fallback false).
  long skipped = 0;
  /// The grid-point boxes { i0, i1, j0, j1, k0, k1 } of the regions left so (of the last
  /// growth tried): where a distributed run hands the vertices to one process to do them.
  std::vector<std::array<int, 6>> skippedExtents;
  /// #V of the new mesh: the contour's vertices and the seams' (to remesh), or empty when
  /// nothing changed.
  std::vector<char> active;
  /// A vertex outside the grid or not finite: bad input (the field cannot tell where that part
  /// of the mesh belongs), left as it is and not taken for a change of topology.
  bool badInput = false;
  bool Changed() const { return this->regions > 0 || this->globalReplacements > 0; }
};

/// Detect where `mesh` and the field disagree and replace the mesh there (see above). Channels,
/// ids and locks are carried; the new vertices get fresh ids.
TopologyResult ChangeTopology(SurfaceMesh& mesh, const GridField& field,
  const TopologyOptions& options, const RegionContour& contour, const NeighbourSearch& search,
  const ParallelFor& parallelFor = SerialFor);
}

#endif
