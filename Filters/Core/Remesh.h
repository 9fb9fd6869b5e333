// SurfaceTracking core: isotropic remeshing of a triangle mesh that lies on an implicit surface,
// with every attribute carried (Botsch and Kobbelt, "A remeshing approach to multiresolution
// modeling", SGP 2004).
//
// One iteration, L the target edge length:
//  1. split every edge longer than 4/3 L at its midpoint, longest first, until none is, unless
//     the edge does not lie on the surface (its midpoint projects more than a quarter of its
//     length away, or not at all): such an edge spans a gap or a fold, and its halves would be as
//     long as it once projected, so splitting it again at every iteration would multiply the
//     vertices without end;
//  2. collapse every edge shorter than 4/5 L into the endpoint of higher valence (ties: the older,
//     lower id), unless OpenMesh's topological check refuses it, it would make an edge longer than
//     4/3 L, or it would fold a triangle (turn its normal by more than 90 degrees); a boundary
//     vertex is only collapsed along the boundary;
//  3. flip every interior edge whose flip brings the valences of its four vertices closer to 6 (4
//     on the boundary), unless the flip folds a triangle or the edge separates two triangles of
//     different categorical cell values;
//  4. tangential relaxation: each interior vertex moves, in the tangent plane of the surface at
//     it (the caller's normal), to the area-weighted centroid of its triangles' centroids, and no
//     farther than its own one-ring fan (the move is halved until it lands in a fan triangle);
//  5. projection onto the surface (the caller's callback).
// Optionally (RemeshOptions::qualityAngle) the vertices of triangles with a smaller angle are
// relaxed at each iteration, and iterations continue while such triangles remain (up to
// maxIterations): a surface that thins fast (a neck about to pinch) squeezes triangles faster
// than one iteration per step mends them.
// The surface is known only through the two callbacks, so the remesher knows nothing of grids.
//
// Attributes. Point attributes are channels of doubles, each Linear or Nearest:
//  - split: a Linear channel takes the mean of the two endpoints (exact for a function linear in
//    the position); a Nearest channel (integer, categorical) the value of the older endpoint (the
//    lower id: at the midpoint both endpoints are equally near);
//  - collapse: the surviving vertex keeps its position and its values;
//  - relaxation moves a vertex across the material, so its values are resampled at the new
//    position from its fan before the move: Linear by barycentric interpolation (exact for linear
//    functions on a plane), Nearest from the fan corner of largest barycentric weight. So a
//    Nearest channel only ever holds values of the input: labels are never blended;
//  - projection (a move along the normal) changes no value.
// Cell attributes: split triangles' children inherit the parent's values. A flip replaces two
// triangles by two others over the same quad: a Linear cell channel gives both the area-weighted
// mean of the two old values (so the integral is kept), and a Nearest one is never flipped across
// (its region borders stay mesh edges). Collapses delete the two triangles of the edge; the
// others keep their values.
// Persistent ids: every vertex has an id (TrackedPointId downstream). Kept vertices keep it, new
// ones get fresh ids from nextId, which only grows, so an id is never reused.
//
// Dependency: the connectivity operations and their legality checks are OpenMesh's (RWTH Aachen,
// BSD-3; Debian libopenmesh-dev), a well-kept half-edge library with no remesher of its own. CGAL
// has isotropic remeshing but is GPL, which a BSD plugin cannot use; VTK has no edge collapse or
// flip on a half-edge structure with legality checks (vtkQuadricDecimation and
// vtkDecimatePro only coarsen and carry no attribute rules). OpenMesh is linked privately: it
// appears in no public header.
//
// Threads: splits, collapses and flips are serial; relaxation and projection run over the
// vertices with the given ParallelFor (Jacobi: each vertex reads the positions before the pass),
// so the result does not depend on the thread count. The callbacks are called concurrently.
#ifndef SurfaceTracking_Remesh_h
#define SurfaceTracking_Remesh_h

#include "GridField.h"
#include "Parallel.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace surftrack
{
/// How a channel's values are carried when vertices or triangles are created.
enum class ChannelMode
{
  Linear,  ///< interpolated (floating-point arrays, texture coordinates, the tracker's arrays)
  Nearest, ///< copied, never blended (integer and categorical arrays)
  /// Cell channels only: copied from the triangle a new one comes from (on a flip, from the
  /// first of the two), never blended, and not a border that flips keep (e.g. the input cell a
  /// triangle descends from).
  Parent
};

/// A per-vertex or per-triangle attribute: #elements x components doubles, row-major.
struct Channel
{
  std::string name;
  int components = 1;
  ChannelMode mode = ChannelMode::Linear;
  std::vector<double> values;
};

/// A triangle mesh with its attributes. Remesh() rewrites every member consistently.
struct SurfaceMesh
{
  std::vector<Vec3> points;                  ///< #V
  std::vector<std::array<int, 3>> triangles; ///< #F, indices in [0, #V), consistently oriented
  std::vector<Channel> pointChannels;        ///< each #V x components
  std::vector<Channel> cellChannels;         ///< each #F x components
  /// #V persistent ids (empty: Remesh() assigns nextId, nextId + 1, ... to the input vertices).
  std::vector<std::int64_t> ids;
  std::int64_t nextId = 0; ///< the next fresh id: larger than every id ever given
  /// The step between fresh ids (nextId, nextId + idStride, ...): e.g. the number of processes,
  /// each starting from its own residue, so that their fresh ids never meet.
  std::int64_t idStride = 1;
  /// #V or empty: a locked vertex (nonzero) is never moved, projected or collapsed away, and its
  /// edges are not split (e.g. a vertex the tracker stopped). Only a locked point may be
  /// non-finite.
  std::vector<char> locked;
  /// #V or empty: vertices to relax in Relaxation::Touched mode besides those an operation
  /// touches (e.g. a seam just stitched). Cleared by Remesh().
  std::vector<char> active;
  /// Output, #V: nonzero where the last projection failed (the vertex stays off the surface).
  std::vector<char> unprojected;
};

/// The surface, known only through these (both called concurrently from several threads).
struct SurfaceCallbacks
{
  /// Move x onto the surface; return false when there is no surface within reach (x unchanged).
  std::function<bool(Vec3& x)> project;
  /// The surface's unit normal at x (either orientation); false when undefined there.
  std::function<bool(const Vec3& x, Vec3& normal)> normal;
};

/// Which vertices steps 4 and 5 (relaxation, projection) move.
enum class Relaxation
{
  None,    ///< no relaxation; only new vertices are projected
  Touched, ///< the vertices an operation created or changed, the active ones, and their
           ///< neighbours: the rest of the mesh stays bitwise as it was
  All      ///< every vertex (Botsch and Kobbelt)
};

struct RemeshOptions
{
  double targetEdgeLength = 1.0;           ///< L, length units, > 0
  int iterations = 5;                      ///< iterations of steps 1-5
  bool flips = true;                       ///< step 3
  Relaxation relaxation = Relaxation::All; ///< step 4 (and which vertices step 5 projects)
  /// Step 1 stops splitting once the mesh has this many vertices (0: no cap), a guard against
  /// a mesh that grows without bound (RemeshCounts::cappedSplits).
  std::size_t maxVertices = 0;
  /// Whether step 3 flips edges with a locked endpoint (false: a locked vertex's edges and
  /// triangles change only where a neighbour collapses onto it or an edge beside it splits).
  bool flipLockedEdges = true;
  /// Triangles with an angle below this (degrees; 0: none) are bad: at each iteration their
  /// vertices are relaxed as touched ones (Relaxation::Touched), and while some remain after
  /// `iterations`, further iterations run, up to maxIterations in all.
  double qualityAngle = 0.0;
  int maxIterations = 0; ///< 0: `iterations`
};

/// What one Remesh() call did.
struct RemeshCounts
{
  long splits = 0;
  long collapses = 0;
  long flips = 0;
  /// Long edges not split because they do not lie on the surface: their midpoint's projection
  /// moves it by more than a quarter of their length, or fails (an edge across a gap or a fold,
  /// which splitting cannot shorten: its halves would be as long once projected).
  long refusedSplits = 0;
  /// Long edges left unsplit because the mesh reached options.maxVertices.
  long cappedSplits = 0;
  /// Vertices whose last projection failed (they stay where relaxation put them).
  long projectionFailures = 0;
  /// Input triangles with a repeated vertex index, dropped.
  long droppedTriangles = 0;
  /// Vertices copied to keep the mesh manifold, where the input joined sheets at a vertex or an
  /// edge (each copy is a new vertex with a fresh id).
  long duplicatedVertices = 0;
  /// Empty on success; otherwise what is wrong with the input, and the mesh is unchanged.
  std::string error;
};

/// Remesh `mesh` in place towards edge length options.targetEdgeLength on the surface given by
/// the callbacks. The input need not lie on the surface: it is projected at each iteration.
RemeshCounts Remesh(SurfaceMesh& mesh, const RemeshOptions& options,
  const SurfaceCallbacks& surface, const ParallelFor& parallelFor = SerialFor);

/// The automatic target edge length for a field on a grid of the given mean spacing: one cell.
/// Measured (surftrack_remesh_benchmark, Table 1, the rotation scene on 64^3): at one cell the
/// remeshed contour has 0.97 times the Flying Edges contour's vertices (so a tracking step costs
/// what it costs today) and lies closer to the surface between its vertices (largest first-order
/// distance of centroids and edge midpoints 0.017 cells, against the contour's 0.030); half a
/// cell takes 3.9 times the vertices for a field that resolves nothing finer, two cells leave
/// 0.073 cells.
double AutomaticEdgeLength(double meanSpacing);
}

#endif
