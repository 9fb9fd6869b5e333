// SurfaceTracking core: moving points onto the level set f = iso of a grid field, inside the
// grid's box.
//
// The box. A surface can end on the grid's boundary: a fluid against its container, a volume
// cropped through an object. The field is defined up to the closed bounds (GridField shifts its
// stencils inward there), so nothing needs to stop at the boundary; a point only has to stay in
// the box. The rules:
//  - a move that would leave the box stops at the box (each coordinate clamped, ClampToBox);
//  - a point on a face of the box stays on it (FacesAt, AlongFaces): it moves within the face,
//    so that the mesh's boundary, which lies on the face where the surface meets it (the contact
//    line), does not come off the wall;
//  - the Newton projection, from a point on faces, moves within them (the gradient with its
//    components across them removed), and onto every face a step runs into; where the gradient
//    is almost across the faces (the surface does not meet them there: at a box edge or corner
//    the contact line has moved on along one face), the faces the step leaves inward are
//    released.
//
// Flat regions. A field of compact support (metaballs, SPH kernels) is exactly constant beyond
// the support: zero gradient, no direction to the surface. Newton cannot start there.
// FindSurfaceAlong searches the line through a point along a direction (a vertex's mesh normal)
// for the nearest crossing of f = iso, by samples half a cell apart, then bisection, then Newton;
// where the line leaves the box, the path slides along its faces (the line clamped to the box).
#ifndef SurfaceTracking_Projection_h
#define SurfaceTracking_Projection_h

#include "GridField.h"

namespace surftrack
{
/// Faces of the grid's box a point lies on (within 1e-7 cells): bit 2a for the low side of axis
/// a, bit 2a+1 for the high side; 0 inside the box (or outside it).
unsigned FacesAt(const GridField& field, const Vec3& x);

/// x with each coordinate clamped to the grid's closed bounds.
Vec3 ClampToBox(const GridField& field, const Vec3& x);

/// The move d restricted to the faces in `faces` (FacesAt): its component along each axis whose
/// face the point is on is dropped.
Vec3 AlongFaces(unsigned faces, const Vec3& d);

/// From x, the move d made inside the box: within the faces x is on, and cut where it leaves the
/// box (clamped). Equal to x + d when x + d is inside and x on no face.
Vec3 MoveInBox(const GridField& field, const Vec3& x, const Vec3& d);

/// Outcome of moving a point onto a level set.
enum class ProjectionResult
{
  Converged = 0,    ///< |f - iso| / |g| below the tolerance
  NotConverged = 1, ///< iterations exhausted (the point moved, but is not yet on the surface)
  OutsideGrid = 2,  ///< the point is outside the grid (x is left where it was)
  Degenerate = 3    ///< zero or non-finite gradient or value, or, on a face of the box, a
                    ///< gradient across it only (x is left where it was)
};

/// Newton projection onto f = iso (paper Eq. 12): x <- x - (f - iso) g / |g|^2, each step
/// shortened to at most maxStep, until the step is below tolerance (both in length units), or
/// short enough that the next would be far below it (its square below 1e-3 tolerance times the
/// mean grid spacing: Newton's residual after it is about the square times f_nn / 2|grad f|). In
/// the box: on the faces x is on, and each face a step runs into, the step moves within the face
/// (g without its components across the faces; a face is released where |g along the faces| <
/// 0.1 |g| and the step leaves it inward); a step that would leave the box stops on it. Identical
/// to the plain Newton iteration for a point inside the box whose steps stay inside.
/// With `gradient`, the gradient of the last step taken goes there (untouched when none was).
ProjectionResult ProjectOntoLevelSet(const GridField& field, double iso, Vec3& x, int maxIterations,
  double tolerance, double maxStep, Vec3* gradient = nullptr);

/// The arguments of ProjectOntoLevelSet that a caller works out once for many projections.
struct ProjectionLimits
{
  int iterations;   ///< maxIterations
  double tolerance; ///< length units
  double maxStep;   ///< length units
};

/// True when the gradient g (its length gnorm) at a point with value f gives no direction to the
/// surface f = iso: zero or non-finite, f - iso not finite, or the round-off of a constant field
/// (its change over a grid cell below 1e-9 of the values involved, max(|f|, |iso|)).
bool NoDirection(const GridField& field, double f, double iso, double gnorm);

/// True when a projection put x on the surface: converged, or out of iterations within a tenth
/// of a cell (first-order distance |f - iso| / |grad f|). Otherwise there is no surface within
/// reach, as when the iso value is outside the field's range and Newton climbs to an extremum.
bool ReachedSurface(ProjectionResult r, const GridField& field, double iso, const Vec3& x);

/// The nearest crossing of f = iso on the path ClampToBox(x + s d), |s| <= maxDistance (d of any
/// length, both orientations), found by samples half a cell apart, bisection, then the Newton
/// projection from the crossing. On success x is moved onto the surface and true is returned;
/// otherwise x is unchanged.
bool FindSurfaceAlong(const GridField& field, double iso, Vec3& x, const Vec3& d,
  double maxDistance, int projectionIterations, double tolerance, double maxStep);
}

#endif
