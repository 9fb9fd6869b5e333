// SurfaceTracking core: every choice the tracker takes, with its default, in one place.
//
// These defaults are vtkSurfaceTracker's: the filter takes its initial property values from a
// default TrackerOptions, and hands its properties to the core as one (vtkSurfaceTracker.cxx,
// SurfaceTrackerAdapter.cxx). Only choices are stored. What follows from the data is worked out
// where it is used and never written back: the row-scaling length l (the initial surface's median
// radius of curvature, MeshTracker::LengthScale()) and the Newton limits that follow from the
// grid spacing (MeshTracker.cxx).
#ifndef SurfaceTracking_TrackerOptions_h
#define SurfaceTracking_TrackerOptions_h

namespace surftrack
{
/// Which conditions determine the velocity (Velocity.h, RigidCompletion.h).
enum class VelocityMethod
{
  Normal = 0,              ///< v = -f_t g / |g|^2 (paper Eq. 4): no tangential part
  TotalVelocity = 1,       ///< level set + total-velocity rows [Stam and Schmidt 2011]
  CurvatureInvariance = 2, ///< all six rows, weighted (paper Eq. 11)
  RigidCompletion = 3,     ///< level set + curvature rows, completed by a neighbourhood's rigid
                           ///< motion where they say nothing (RigidCompletion.h)
  BandFlow = 4             ///< a neighbourhood's affine motion fitted to the band around the
                           ///< surface between the frames (BandFlow.h)
};

/// Formula for the Gaussian curvature (Curvature.h); the mean curvature is the same in both.
enum class CurvatureFormula
{
  Kanatani = 0, ///< paper Eq. 9
  Belyaev = 1   ///< paper Appendix A.2 (bordered Hessian)
};

/// The per-vertex rows and their solve (Velocity.h).
struct VelocityOptions
{
  /// Band flow: more accurate than rigid completion (the previous default) on every scene of
  /// experiments 1-4, and it follows non-rigid motion (SPH fluids, an affine warp), where rigid
  /// completion does not (Examples/RESULTS.md).
  VelocityMethod method = VelocityMethod::BandFlow;
  CurvatureFormula formula = CurvatureFormula::Kanatani;
  /// Weight of the level-set row (all methods but Normal, which solves it exactly).
  double levelSetWeight = 1.0;
  /// Weight of the three total-velocity rows in CurvatureInvariance (TotalVelocity uses 1).
  double totalVelocityWeight = 0.1;
  /// Weight of the two curvature rows in CurvatureInvariance.
  double curvatureWeight = 1.0;
  /// Relative damping of the weighted system, a Tikhonov damping and not a cut-off: lambda =
  /// singularValueThreshold * sigma_max, filter factors sigma^2 / (sigma^2 + lambda^2), so
  /// directions with sigma well below lambda get no velocity, those well above are solved
  /// exactly, continuously in between (dimensionless).
  double singularValueThreshold = 1e-3;
};

/// Rigid completion (RigidCompletion.h).
struct RigidCompletionOptions
{
  /// Radius R of the material neighbourhoods, in units of the row-scaling length l (1 = the
  /// radius of a sphere of the surface's typical curvature).
  double neighbourhoodRadius = 1.5;
  /// The same damping as VelocityOptions::singularValueThreshold, toward the fitted rigid
  /// velocity instead of zero. Larger, because finite-difference noise in the curvature
  /// gradients gives the rows spurious singular values of order 1e-3 (measured on a 48^3 grid);
  /// the neighbourhood fit, which averages many vertices, is the better source there.
  double completionThreshold = 0.3;
  /// Damping of each neighbourhood's fitted rotation, relative to the largest eigenvalue of its
  /// translation block, so that an invisible spin falls back to none.
  double rigidDamping = 1e-3;
};

/// Band flow (BandFlow.h); its neighbourhoods are rigid completion's (RigidCompletionOptions::
/// neighbourhoodRadius times the length scale), at most maxRadius grid cells across.
struct BandFlowOptions
{
  int bandPoints = 2;          ///< K: band points at k delta, k = -K..K, along the normal
  double bandSpacing = 1.0;    ///< delta, in grid cells (the mean spacing)
  int iterations = 3;          ///< warped Gauss-Newton iterations per step
  double linearDamping = 1e-5; ///< mu relative to the translation block's largest eigenvalue
  double maxRadius = 20.0;     ///< the neighbourhoods' largest radius, grid cells (0: no limit)
  double coarseSigma = 0.0;    ///< > 0: a first pass on the frames smoothed by this (cells)
  int coarseIterations = 1;    ///< iterations of that pass
  /// The fairing springs' rest lengths carried with the fitted strain of each step
  /// (StrainRestLengths in Fairing.h), so that fairing does not pull a deforming surface back
  /// to the initial mesh's spacing.
  bool strainRestLengths = true;
  /// Fairing moves no vertex farther in a step than this fraction of the largest step of its
  /// one-ring (BoundFairing in Fairing.h; 0: no bound). Band flow's steps carry the tangential
  /// motion the field shows, so they bound what the mesh may do in a step.
  double fairingShare = 0.5;
};

/// When fairing puts its vertices back onto the surface (Fairing.h).
enum class FairingProjection
{
  /// The paper's scheme: every pass ends with a Newton projection, and the next pass takes the
  /// tangent plane at the projected point, from the projection's last gradient when it
  /// converged (within its tolerance of the point; about 2 field evaluations per vertex and
  /// pass, the paper's 3 with the plane evaluated afresh).
  EachPass = 0,
  /// Every pass moves the vertices in their tangent planes at the start of fairing; one Newton
  /// projection after the last pass (about 4 field evaluations per vertex for all passes).
  Once = 1,
  /// Every pass ends with one Newton step, whose gradient gives the next pass its tangent plane;
  /// a projection after the last pass (about 1.2 evaluations per vertex and pass).
  NewtonStep = 2,
  /// Every vertex's second-order model of the field at its point (one evaluation with the
  /// Hessian) stands for the field within a quarter of a cell of it: each pass's tangent plane and
  /// projection come from the model, a vertex that moves farther is projected on the field and
  /// its model taken again there; a projection on the field after the last pass (about 3
  /// evaluations per vertex for all passes where the fairing moves are short).
  LocalQuadric = 3
};

/// Mesh fairing after each step (Fairing.h, paper Sec. 3.4).
struct FairingOptions
{
  int iterations = 10; ///< fairing passes per step; 0 disables fairing
  /// Fraction of the way to the spring equilibrium per pass, in [0, 1].
  double stiffness = 0.5;
  /// When true, each vertex's fairing strength is stiffness * (1 - Determinacy): well-determined
  /// vertices are held, poorly determined ones follow their neighbours (paper's future work).
  bool adaptiveStiffness = false;
  /// Newton iterations of each projection of the fairing.
  int projectionIterations = 10;
  /// LocalQuadric: about a fifth of EachPass's (the paper's) evaluations of the field, the
  /// paper's errors on the ball scenes, and the SPH scenes' labels within their spread. NewtonStep
  /// needs 2.5 times fewer evaluations than EachPass and gives the paper's errors on the ball
  /// scenes, but lets the SPH scenes' largest steps grow (docs/METHOD.md "Mesh fairing").
  FairingProjection projection = FairingProjection::LocalQuadric;
};

/// Newton projection of the vertices onto the surface (paper Eq. 12).
struct ProjectionOptions
{
  /// Iterations of the projection onto the next frame after each step, and of stopped vertices
  /// onto the current frame before it (the start allows as many more as the grid is wide).
  int iterations = 10;
};

/// Remeshing and topology change (Remesh.h, Topology.h). With both off, or with topology change
/// alone until the field's topology changes, the tracker keeps the initial mesh's points and
/// cells, as the paper does.
struct RemeshingOptions
{
  /// Remesh the initial mesh, and after each step where an edge left [4/5, 4/3] L.
  bool enabled = false;
  /// L, length units; 0: automatic, one grid cell (AutomaticEdgeLength in Remesh.h).
  double targetEdgeLength = 0.0;
  /// Remeshing iterations of the initial mesh (a contour's slivers need a few).
  int initialIterations = 5;
  /// Remeshing iterations after a step (the mesh is nearly right already).
  int stepIterations = 1;
  /// Remeshing iterations after a topology change, instead of initialIterations, when these
  /// left more self-intersecting triangle pairs than the change made (MeshTracker.h).
  int eventRetryIterations = 2;
  /// A triangle with an angle below this (degrees) is relaxed at each remeshing iteration, and
  /// while one remains, iterations continue up to maxIterations (Remesh.h: qualityAngle). Only
  /// squeezed triangles: one whose edges all lie in [4/5, 4/3] L has no angle below 33.6
  /// degrees, and each relaxation resamples the labels a vertex carries.
  double qualityAngle = 20.0;
  int maxIterations = 2;
  /// Where the mesh and the field disagree (they fuse or split), replace the mesh there by the
  /// field's contour (Topology.h) and remesh it there (also with remeshing off: the rest of the
  /// mesh is then left as it is). Needs a contour callback in MeshTracker::Start.
  bool topologyChange = false;
};

struct TrackerOptions
{
  double iso = 0.0; ///< the tracked surface f = iso
  VelocityOptions velocity;
  RigidCompletionOptions rigid;
  BandFlowOptions band;
  FairingOptions fairing;
  ProjectionOptions projection;
  RemeshingOptions remeshing;
};
}

#endif
