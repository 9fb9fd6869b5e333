/**
 * @class   vtkSurfaceTracker
 * @brief   carry a triangle mesh through a time series of implicit fields by the surface's own
 *          motion, tangential part included
 *
 * vtkSurfaceTracker takes a time series of implicit fields f(x, t) (input port 0: vtkImageData
 * with point scalars, normally temporal, i.e. with TIME_STEPS) and a triangle mesh of the surface
 * f = IsoValue at the start time (input port 1, optional: when nothing is connected, the first
 * frame is contoured with vtkFlyingEdges3D). It computes each vertex's surface velocity from the
 * field alone (no velocity field is needed), advects the mesh from frame to frame, fairs it, and
 * outputs the mesh at the requested time with the same points (ids and order) and cells, so that
 * every point and cell array of the input mesh (colours, texture coordinates, labels) rides along
 * with the material. With Remeshing on, the mesh is remeshed instead (and with TopologyChange,
 * follows the field where it fuses or splits): the point and cell counts then change, the arrays
 * are interpolated or carried, and TrackedPointId identifies the material vertices.
 *
 * Each step between frames n and n+1, for every vertex (vtkSMPTools threads):
 *  1. Derivatives: value, gradient, Hessian and third derivatives of f by tensor-product
 *     degree-5 Lagrange stencils on the grid, evaluated at the vertex only (cost grows with the
 *     mesh, not the grid); time derivatives of f, grad f and the Hessian from the two frames.
 *  2. Velocity: the paper's 6 conditions (level set, total velocity, curvature invariance of K
 *     and H), each linear in v, scaled to velocity units and weighted, solved as a 6x3 linear
 *     least-squares problem by damped SVD (rank-deficiency safe). VelocityMethod picks the rows.
 *  3. Rigid completion (RIGID_COMPLETION; beyond the paper): where the level-set and
 *     curvature rows say nothing (a sphere turning, a surface of revolution), the velocity is
 *     completed by the rigid motion fitted to the rows of a material neighbourhood of radius
 *     NeighbourhoodRadius (found once, at the start, with vtkStaticPointLocator).
 *     Band flow (BAND_FLOW, the default; beyond the paper) replaces steps 1-3: the affine
 *     motion of each material neighbourhood (at most 20 cells across) is fitted to the field's
 *     band around the surface between the two frames (the level-set condition for every
 *     iso-value near the surface, first derivatives only), and each vertex takes the mean of its
 *     neighbourhoods' motions.
 *  4. Time stepping: explicit midpoint rule (band flow: the fitted displacement), then Newton
 *     projection onto the surface of frame n+1 (paper Eq. 12).
 *  5. Fairing (paper Sec. 3.4): FairingIterations passes of one-ring springs with the initial edge
 *     lengths in the tangent plane, put back onto the surface as FairingProjection says (on each
 *     vertex's second-order model of the field near it, then once on the field, the default;
 *     after each pass, the paper's; one Newton step per pass; or once after the last pass).
 *     With band flow the rest lengths follow the fitted strain of each step, and fairing moves
 *     no vertex farther than half the largest step of its one-ring.
 *
 * Time: UpdateTimeStep(t) gives the mesh advected from StartTime through every frame up to the
 * last time step <= t (the filter asks its input for each frame in turn with CONTINUE_EXECUTING).
 * The state is kept: a later request continues from the cached step; an earlier one, a change of
 * an input or of a parameter, or ResetCache() starts again from StartTime. It holds the mesh and
 * two frames of the field as doubles (the cached step's, and the one before, whose memory the next
 * frame's copy reuses); ResetCache() frees them.
 *
 * Pieces (MPI, streaming): asked for one piece per MPI process, the filter tracks distributed,
 * each process its piece of the mesh, with the serial result (with Remeshing or TopologyChange
 * on, each process changes its part with the piece boundary locked, then the boundary strips
 * round by round: nothing duplicated or lost, not the serial mesh to the bit). Otherwise
 * (pieces that are not one per process) it gathers: piece 0 reads the whole field and
 * tracks the whole mesh, exactly as one piece would, and warns that it does; the other pieces are
 * empty, with every array (docs/PARALLEL.md).
 *
 * Output point arrays (added to every array of the input mesh): Velocity (3), NormalSpeed (along
 * the outward normal -grad f/|grad f|, i.e. fields larger inside, as metaballs and densities),
 * Residual (least-squares residual, velocity units), Determinacy (sigma_min/sigma_max of the
 * weighted system, in [0,1]), SurfaceDistance ((f - iso)/|grad f| at the output position; NaN
 * where it cannot be computed: outside the grid, or where the gradient vanishes),
 * FairingDisplacement (length moved by fairing in the last step), Displacement (3, from the input
 * position), Status (unsigned char, see VertexStatus). Field data: TrackedTime.
 *
 * Reference: "Surface velocity by curvature invariance for mesh-based surface tracking" (2013),
 * extending J. Stam and R. Schmidt, "On the velocity of an implicit surface", ACM TOG 30(3), 2011.
 *
 * Surfaces that meet the grid's boundary (a fluid against its container, a cropped volume) are
 * tracked there: no vertex leaves the grid, and a vertex on a face of the grid (the mesh's
 * boundary, where the surface meets the face) moves within that face. Where the field is flat
 * (beyond a metaball's support there is no gradient), a vertex's surface is searched for along
 * its mesh normal, then from its neighbours.
 *
 * @warning Vertices of the input mesh outside the grid stay where they are (Status
 * OUTSIDE_GRID); vertices with a zero, round-off or non-finite gradient, a step that leaves the
 * grid and is longer than 4 grid cells (a wild velocity rather than the surface leaving the grid),
 * or no surface found stop for the step (DEGENERATE). The
 * tangential motion of a sphere turning about its centre, or of a plane sliding in itself, is
 * invisible in f: there only fairing moves the vertices (Determinacy shows where). Topology
 * changes are handled only with TopologyChange on. Oriented images (non-identity
 * direction matrix) are rejected.
 *
 * @sa vtkMetaballField vtkPaperSceneSource vtkFlyingEdges3D
 */
#ifndef vtkSurfaceTracker_h
#define vtkSurfaceTracker_h

#include "SurfaceTrackingFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr

class vtkDataArray;
class vtkImageData;
namespace surftrack
{
namespace adapter
{
class DistributedRun;
}
}

class SURFACETRACKINGFILTERS_EXPORT vtkSurfaceTracker : public vtkPolyDataAlgorithm
{
public:
  static vtkSurfaceTracker* New();
  vtkTypeMacro(vtkSurfaceTracker, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum VelocityMethods
  {
    NORMAL_VELOCITY = 0,      ///< v = -f_t grad f/|grad f|^2 (paper Eq. 4): no tangential part
    TOTAL_VELOCITY = 1,       ///< level set + unit-normal invariance [Stam and Schmidt 2011]
    CURVATURE_INVARIANCE = 2, ///< all six rows, weighted (paper Eq. 11)
    RIGID_COMPLETION = 3,     ///< level set + curvature rows; where they say nothing, the rigid
                              ///< motion that best fits the rows of a neighbourhood
    BAND_FLOW = 4             ///< the affine motion of a neighbourhood fitted to the field's band
                              ///< around the surface between the frames
  };
  enum CurvatureFormulas
  {
    KANATANI = 0, ///< paper Eq. 9
    BELYAEV = 1   ///< paper Appendix A.2
  };
  enum FairingProjections
  {
    PROJECT_EACH_PASS = 0,  ///< the paper's: a Newton projection after every fairing pass
    PROJECT_ONCE = 1,       ///< the passes in the tangent planes, one projection after the last
    PROJECT_NEWTON_STEP = 2, ///< one Newton step per pass, its gradient the next tangent plane
    PROJECT_LOCAL_QUADRIC = 3 ///< each vertex's second-order model of the field, near its point
  };
  /// Values of the Status point array.
  enum VertexStatus
  {
    TRACKED = 0,      ///< moved with a fully determined velocity
    OUTSIDE_GRID = 1, ///< outside the grid from the start: stopped for good
    DEGENERATE = 2,   ///< zero/non-finite gradient or value, a step out of the grid over 4
                      ///< cells, no surface found: stopped for the step
    UNDETERMINED = 3  ///< moved, but part of the tangential velocity was not determined
  };

  ///@{
  /// The initial surface (input port 1, optional): a vtkPolyData of triangles at StartTime.
  /// Polygons and strips are triangulated (with a warning); vertices and lines are dropped. A mesh
  /// off the surface is first projected onto it. When nothing is connected, the first frame is
  /// contoured at IsoValue.
  void SetSurfaceConnection(vtkAlgorithmOutput* output);
  void SetSurfaceData(vtkDataObject* surface);
  ///@}

  ///@{
  /// The iso value of the tracked surface f = IsoValue. Default 0.
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

  ///@{
  /// Which conditions determine the velocity. Default BAND_FLOW: more accurate than rigid
  /// completion (the previous default) and curvature invariance (the paper's method) on every
  /// scene of experiments 1-4, and it follows non-rigid motion (Examples/RESULTS.md). Every
  /// method is distributed under MPI (docs/PARALLEL.md).
  vtkSetClampMacro(VelocityMethod, int, NORMAL_VELOCITY, BAND_FLOW);
  vtkGetMacro(VelocityMethod, int);
  void SetVelocityMethodToNormal() { this->SetVelocityMethod(NORMAL_VELOCITY); }
  void SetVelocityMethodToTotalVelocity() { this->SetVelocityMethod(TOTAL_VELOCITY); }
  void SetVelocityMethodToCurvatureInvariance() { this->SetVelocityMethod(CURVATURE_INVARIANCE); }
  void SetVelocityMethodToRigidCompletion() { this->SetVelocityMethod(RIGID_COMPLETION); }
  void SetVelocityMethodToBandFlow() { this->SetVelocityMethod(BAND_FLOW); }
  ///@}

  ///@{
  /**
   * Names of the velocity methods, for command lines and labels: GetVelocityMethodName gives the
   * short name ("normal", "total", "curvature", "rigid"), GetVelocityMethodTitle the title
   * ("normal velocity", "total velocity", "curvature invariance", "rigid completion"); both
   * return nullptr for a value that is not a method. GetVelocityMethodFromName is the inverse of
   * GetVelocityMethodName (-1 for an unknown name).
   */
  static const char* GetVelocityMethodName(int method);
  static const char* GetVelocityMethodTitle(int method);
  static int GetVelocityMethodFromName(const char* name);
  ///@}

  ///@{
  /// RIGID_COMPLETION: radius of the neighbourhood whose rigid motion completes each vertex's
  /// velocity, in units of the initial surface's median radius of curvature (1 = the radius of
  /// a sphere of the blob's typical curvature). Larger follows rigid motion better and true
  /// deformation worse. Default 1.5.
  vtkSetClampMacro(NeighbourhoodRadius, double, 1e-3, 1e3);
  vtkGetMacro(NeighbourhoodRadius, double);
  ///@}

  ///@{
  /// RIGID_COMPLETION: relative damping of each vertex's own rows toward the neighbourhood's
  /// rigid velocity: directions whose singular value is well below this fraction of the largest
  /// take the rigid velocity, directions well above it the rows' solution. Default 0.3.
  vtkSetClampMacro(CompletionThreshold, double, 0.0, 1e3);
  vtkGetMacro(CompletionThreshold, double);
  ///@}

  ///@{
  /// RIGID_COMPLETION: damping of each neighbourhood's fitted rotation, relative to the largest
  /// eigenvalue of its translation block, so that an invisible spin falls back to none. Default
  /// 1e-3.
  vtkSetClampMacro(RigidDamping, double, 0.0, 1.0);
  vtkGetMacro(RigidDamping, double);
  ///@}

  ///@{
  /// BAND_FLOW: warped Gauss-Newton iterations of each neighbourhood's fit per step. Default 3.
  /// More carry a fluid surface's attributes farther at first, at a larger velocity error later
  /// on (Examples/RESULTS.md, over nine runs each: on an SPH dam break 4 iterations carry 75 %
  /// of the labels at 0.6 s against 64 % with 3, and the velocity error at 1.0 s is 0.97 against
  /// 0.80); each costs one more sampling of the band per fit sample. In [1, 100].
  vtkSetClampMacro(BandFlowIterations, int, 1, 100);
  vtkGetMacro(BandFlowIterations, int);
  ///@}

  ///@{
  /// Formula for the Gaussian curvature (the mean curvature is the same in both). Default KANATANI.
  vtkSetClampMacro(CurvatureFormula, int, KANATANI, BELYAEV);
  vtkGetMacro(CurvatureFormula, int);
  void SetCurvatureFormulaToKanatani() { this->SetCurvatureFormula(KANATANI); }
  void SetCurvatureFormulaToBelyaev() { this->SetCurvatureFormula(BELYAEV); }
  ///@}

  ///@{
  /// Row weights of the least-squares system. Every row is first scaled to velocity units (the
  /// level-set row by 1/|grad f|, the total-velocity rows by l/|grad f|, the H row by l^2, the K
  /// row by l^3, with l the median radius of curvature of the initial surface, GetLengthScale()),
  /// so weights compare like with like: TotalVelocityWeight = CurvatureWeight = LevelSetWeight = 1
  /// is the paper's equal weighting of Eq. 11. Defaults: LevelSetWeight 1, TotalVelocityWeight 0.1
  /// (the total-velocity rows assume translation and are wrong under rotation, so they act as a
  /// weak prior where the curvature rows say nothing), CurvatureWeight 1. TOTAL_VELOCITY uses its
  /// rows at weight 1. Negative values are clamped to 0.
  vtkSetClampMacro(LevelSetWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LevelSetWeight, double);
  vtkSetClampMacro(TotalVelocityWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TotalVelocityWeight, double);
  vtkSetClampMacro(CurvatureWeight, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CurvatureWeight, double);
  ///@}

  ///@{
  /// Relative damping of the weighted system (Tikhonov, not a cut-off): lambda =
  /// SingularValueThreshold * sigma_max, filter factors sigma^2 / (sigma^2 + lambda^2), so
  /// directions whose singular value is well below lambda get no velocity, those well above are
  /// solved exactly, continuously in between. Default 1e-3.
  vtkSetClampMacro(SingularValueThreshold, double, 0.0, 1.0);
  vtkGetMacro(SingularValueThreshold, double);
  ///@}

  ///@{
  /// Fairing passes per time step (paper Sec. 3.4). Default 10; 0 disables fairing.
  vtkSetClampMacro(FairingIterations, int, 0, VTK_INT_MAX);
  vtkGetMacro(FairingIterations, int);
  ///@}

  ///@{
  /// Spring stiffness of the fairing: the fraction of the way to the springs' equilibrium a vertex
  /// moves per pass, in [0, 1]. Default 0.5.
  vtkSetClampMacro(FairingStiffness, double, 0.0, 1.0);
  vtkGetMacro(FairingStiffness, double);
  ///@}

  ///@{
  /// When on, each vertex's stiffness is FairingStiffness * (1 - Determinacy): well-determined
  /// vertices are held, poorly determined ones follow their neighbours (the paper's "variable
  /// spring constants", its future work). Default off.
  vtkSetMacro(AdaptiveStiffness, bool);
  vtkGetMacro(AdaptiveStiffness, bool);
  vtkBooleanMacro(AdaptiveStiffness, bool);
  ///@}

  ///@{
  /// When fairing puts its vertices back onto the surface: after every pass (PROJECT_EACH_PASS,
  /// the paper's scheme, about two field evaluations per vertex and pass); by one Newton step
  /// per pass, whose gradient gives the next pass its tangent plane, and a projection after the
  /// last (PROJECT_NEWTON_STEP, about 1.2 evaluations per vertex and pass, the paper's errors on
  /// its scenes but worse labels on an SPH fluid); or once after the last pass, every pass moving
  /// the vertices in their tangent planes at the start of fairing (PROJECT_ONCE, about four
  /// evaluations per vertex in all, slightly different results); or on each vertex's
  /// second-order model of the field (its value, gradient and Hessian at the vertex), which
  /// stands for the field within a quarter of a cell of the vertex and is taken again where the
  /// vertex moves farther, and a projection on the field after the last pass
  /// (PROJECT_LOCAL_QUADRIC, about three evaluations per vertex in all where fairing's moves are
  /// short, the paper's scheme to the field's third derivatives times the cube of the move).
  /// Default PROJECT_LOCAL_QUADRIC.
  vtkSetClampMacro(FairingProjection, int, PROJECT_EACH_PASS, PROJECT_LOCAL_QUADRIC);
  vtkGetMacro(FairingProjection, int);
  void SetFairingProjectionToEachPass() { this->SetFairingProjection(PROJECT_EACH_PASS); }
  void SetFairingProjectionToOnce() { this->SetFairingProjection(PROJECT_ONCE); }
  void SetFairingProjectionToNewtonStep() { this->SetFairingProjection(PROJECT_NEWTON_STEP); }
  void SetFairingProjectionToLocalQuadric()
  {
    this->SetFairingProjection(PROJECT_LOCAL_QUADRIC);
  }
  ///@}

  ///@{
  /// Newton iterations of each projection onto the surface (paper Eq. 12). Default 10.
  vtkSetClampMacro(ProjectionIterations, int, 1, 1000);
  vtkGetMacro(ProjectionIterations, int);
  ///@}

  ///@{
  /**
   * Remeshing (Botsch and Kobbelt's isotropic remeshing on OpenMesh's half-edge operations,
   * Filters/Core/Remesh.h): the initial mesh is remeshed to edge length TargetEdgeLength (its
   * slivers become good triangles), and after each step where an edge left [4/5, 4/3] of it the
   * mesh is split, collapsed, flipped and relaxed there (a triangle squeezed below 20 degrees is
   * relaxed too, with a second iteration while one remains). When on, **the output's point and cell
   * counts change** and its points are not in the input's order: every point array of the input
   * and of the tracker is interpolated (integer arrays are copied from the nearest vertex,
   * never blended), cell arrays are carried, and the point array TrackedPointId follows the
   * material (kept vertices keep their id, new ones get fresh ids, never reused; an integer
   * TrackedPointId array on the Surface input gives the initial ids). Fairing's rest lengths and
   * rigid completion's neighbourhoods are re-derived after every change. Field data
   * RemeshSplits, RemeshCollapses, RemeshFlips, TopologyEvents and TopologyFallbacks give one
   * count per tracked frame (tuple 0: the start). Default off.
   */
  vtkSetMacro(Remeshing, bool);
  vtkGetMacro(Remeshing, bool);
  vtkBooleanMacro(Remeshing, bool);
  ///@}

  ///@{
  /// The target edge length of remeshing, in length units; 0 is automatic: one grid cell (the
  /// mean spacing of the field's grid). Default 0.
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Topology change: where the mesh and the field disagree (triangles off the surface, parts
   * of the field's surface no triangle covers), the mesh is replaced there by the field's
   * contour (vtkFlyingEdges3D on that block of the grid), its arrays carried over from the old
   * mesh by closest point, and the replaced region and its seam stitched and remeshed: two blobs
   * that fuse become one surface, a neck that pinches becomes two. Works with Remeshing off too
   * (the rest of the mesh then keeps its points and cells until a change happens). The point
   * and cell counts change, and TrackedPointId and the per-frame counts are output whenever it
   * is on. Default off: on the rigid scenes its detectors still fire where the topology is
   * right (see Examples/RESULTS.md).
   */
  vtkSetMacro(TopologyChange, bool);
  vtkGetMacro(TopologyChange, bool);
  vtkBooleanMacro(TopologyChange, bool);
  ///@}

  ///@{
  /// Time at which tracking starts: the first time step at or after it. Default: the first time
  /// step (any value at or below it, e.g. the default -1e300).
  vtkSetMacro(StartTime, double);
  vtkGetMacro(StartTime, double);
  ///@}

  /// Drop the cached state and free its frames: the next request starts again from StartTime.
  void ResetCache();

  /// The length that scales the velocity rows: the median radius of curvature of the initial
  /// surface (0 before the first update).
  double GetLengthScale() const;

  /// Whether the last tracking run was distributed (one piece per MPI process, each tracking the
  /// vertices in its piece: docs/PARALLEL.md), and the bytes this process has sent to its
  /// neighbouring processes since it started (0 when not distributed).
  bool GetDistributed() const;
  long long GetSentBytes() const;

  ///@{
  /// Where this process's time went in the distributed run since its start (the per-phase table
  /// of docs/PARALLEL.md): the phases' names and their wall-clock or CPU seconds (0 when not
  /// distributed). "exchanges" (the messages and sums, with the waits for the partners) is part
  /// of the other phases' times.
  static int GetNumberOfDistributedPhases();
  static const char* GetDistributedPhaseName(int phase);
  double GetDistributedPhaseSeconds(int phase, bool cpu) const;
  ///@}

  /// Frame the mesh is at now (index into the input's TIME_STEPS), or -1 before the first update.
  int GetCachedTimeIndex() const { return this->CachedIndex; }

protected:
  vtkSurfaceTracker();
  ~vtkSurfaceTracker() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  // The tracking parameters start at the core's defaults (the constructor reads them from
  // surftrack::TrackerOptions, Filters/Core/TrackerOptions.h).
  double IsoValue;
  int VelocityMethod;
  int CurvatureFormula;
  double LevelSetWeight;
  double TotalVelocityWeight;
  double CurvatureWeight;
  double SingularValueThreshold;
  int FairingIterations;
  double FairingStiffness;
  bool AdaptiveStiffness;
  int FairingProjection;
  int ProjectionIterations;
  double NeighbourhoodRadius;
  double CompletionThreshold;
  double RigidDamping;
  int BandFlowIterations;
  bool Remeshing;
  double TargetEdgeLength;
  bool TopologyChange;
  double StartTime = -1e300;

private:
  vtkSurfaceTracker(const vtkSurfaceTracker&) = delete;
  void operator=(const vtkSurfaceTracker&) = delete;

  // The parts of RequestData, on the frame of this pass: start tracking on it (false: nothing to
  // track), step to it, and write the output.
  bool StartTracking(vtkImageData* image, vtkDataArray* scalars, vtkPolyData* surface);
  bool StartDistributed(vtkImageData* image, vtkDataArray* scalars, vtkPolyData* surface);
  void Started();
  void AdvanceTracking();
  // The distributed run's state (null: not distributed).
  const surftrack::adapter::DistributedRun* Distributed() const;
  void FillOutput(vtkPolyData* output, vtkInformation* outInfo);

  struct Internals;
  std::unique_ptr<Internals> Internal;
  int CachedIndex = -1;
};

#endif
