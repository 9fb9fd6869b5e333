/**
 * @class   vtkPaperSceneSource
 * @brief   the moving particle scenes of the curvature-invariance paper, with exact motion
 *
 * vtkPaperSceneSource produces, at the requested time, the particles of one of the test
 * scenes of Section 4 of the 2013 paper on surface velocity by curvature invariance for
 * mesh-based surface tracking: a vtkPolyData of particle centres, one vertex cell per
 * particle, with double point arrays "Radius" (the effective radius sigma_i) and "Weight"
 * (w_i). Fed to vtkMetaballField it gives the paper's implicit field (its Eq. 13). The paper
 * states no sizes, speeds or frame counts; the values chosen here are documented with each
 * scene and parameter, and this class is the one place that holds them.
 *
 * Lengths are in units of BallRadius (sigma, default 1). Time is measured in revolutions
 * (one revolution per unit time), or for TRANSLATION in units of one "period". Every scene
 * moves rigidly: a material point x(0) is at x(t) = R(t) x(0) + c(t), returned by
 * GetRigidMotion(), so true positions of surface points at any time can be computed (see
 * TransformPoint() and TransformPoints()). Rotations are counter-clockwise about +z through
 * the origin.
 *
 * The scenes (radius sigma and weight 1 unless stated):
 * - TRANSLATION (paper Fig. 2): one ball, centre (-0.5 sigma, 0, 0) at t = 0, moving along +x
 *   at TranslationSpeed sigma per unit time. R = I, c = (TranslationSpeed sigma t, 0, 0).
 * - ROTATION (paper Fig. 6, after Stam and Schmidt 2011; the default): three balls on the
 *   circle of radius CircleRadius sigma in the plane z = 0, at angles 90, 210 and 330 degrees,
 *   rotating rigidly about the z axis. R = Rz(2 pi t), c = 0.
 * - ORBIT (paper Fig. 8): one ball, centre p(0) = (CircleRadius sigma, 0, 0), orbiting the z
 *   axis, p(t) = Rz(2 pi t) p(0). A lone ball's spin is invisible in its field, so its material
 *   is taken to translate with the centre (the paper's reference: the ideal result keeps the
 *   mesh on the ball, unturned). R = I, c = p(t) - p(0).
 * - FUSED_ROTATION: as ROTATION, on a circle of radius 0.8 CircleRadius sigma (0.4 sigma by
 *   default), meant with the threshold T = 0.8 at which the three balls fuse into one blob.
 * - SCREW: four unequal balls, radii (1.0, 0.8, 0.9, 0.7) sigma, weights (1, 0.8, 1.2, 0.9),
 *   centres (0.45, 0, 0), (-0.25, 0.4, 0.1), (-0.2, -0.35, -0.1), (0.05, 0.05, 0.45) sigma at
 *   t = 0, moving by a screw motion: R = Rz(2 pi t), c = (0, 0, 0.2 sigma t).
 *
 * The output's TIME_STEPS are k / FramesPerRevolution for k = 0 .. N-1, with
 * N = round(FramesPerRevolution * Revolutions) + 1, and TIME_RANGE is their range. The scene
 * is evaluated at exactly the requested UPDATE_TIME_STEP (no snapping to a time step, and
 * times outside the range are extrapolated), or at t = 0 when no time is requested.
 *
 * @warning
 * The motion is exact and the particles are recomputed from it at each request; the
 * TIME_STEPS only tell a downstream time-stepping filter which frames to visit. With fewer
 * than about 120 frames per revolution, trackers that difference between frames lose a lone
 * orbiting ball (see the project's method notes).
 *
 * @sa
 * vtkMetaballField vtkSurfaceTracker
 */

#ifndef vtkPaperSceneSource_h
#define vtkPaperSceneSource_h

#include "SurfaceTrackingFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkPoints;

class SURFACETRACKINGFILTERS_EXPORT vtkPaperSceneSource : public vtkPolyDataAlgorithm
{
public:
  /**
   * Construct with Scene = ROTATION, BallRadius = 1, CircleRadius = 0.5,
   * TranslationSpeed = 0.5, FramesPerRevolution = 120 and Revolutions = 3.
   */
  static vtkPaperSceneSource* New();
  vtkTypeMacro(vtkPaperSceneSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The scenes; see the class description for each one's particles and motion.
   */
  enum SceneType
  {
    TRANSLATION = 0,
    ROTATION = 1,
    ORBIT = 2,
    FUSED_ROTATION = 3,
    SCREW = 4
  };

  ///@{
  /**
   * Which scene to produce. Default ROTATION.
   */
  vtkSetClampMacro(Scene, int, TRANSLATION, SCREW);
  vtkGetMacro(Scene, int);
  void SetSceneToTranslation() { this->SetScene(TRANSLATION); }
  void SetSceneToRotation() { this->SetScene(ROTATION); }
  void SetSceneToOrbit() { this->SetScene(ORBIT); }
  void SetSceneToFusedRotation() { this->SetScene(FUSED_ROTATION); }
  void SetSceneToScrew() { this->SetScene(SCREW); }
  const char* GetSceneAsString();
  ///@}

  ///@{
  /**
   * Names of the scenes, for command lines and labels: GetSceneName gives the short name
   * ("translation", "rotation", "orbit", "fused", "screw"), GetSceneTitle the title
   * ("translation", "three-ball rotation", "orbit", "fused rotation", "screw"); both return
   * nullptr for a value that is not a scene. GetSceneFromName is the inverse of GetSceneName (-1
   * for an unknown name).
   */
  static const char* GetSceneName(int scene);
  static const char* GetSceneTitle(int scene);
  static int GetSceneFromName(const char* name);
  ///@}

  ///@{
  /**
   * The ball radius sigma, the unit of length of every scene: all particle radii, positions,
   * CircleRadius and speeds scale with it. Positive. Default 1.
   */
  vtkSetClampMacro(BallRadius, double, VTK_DBL_MIN, VTK_DOUBLE_MAX);
  vtkGetMacro(BallRadius, double);
  ///@}

  ///@{
  /**
   * Radius of the circle of ROTATION and ORBIT, in units of sigma; FUSED_ROTATION uses
   * 0.8 times it. Default 0.5.
   */
  vtkSetClampMacro(CircleRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CircleRadius, double);
  ///@}

  ///@{
  /**
   * Speed of the TRANSLATION ball along +x, in sigma per unit time (negative: along -x).
   * Default 0.5, so the ball moves by half its radius per unit time.
   */
  vtkSetMacro(TranslationSpeed, double);
  vtkGetMacro(TranslationSpeed, double);
  ///@}

  ///@{
  /**
   * Number of time steps per unit time (per revolution). At least 1. Default 120.
   */
  vtkSetClampMacro(FramesPerRevolution, int, 1, VTK_INT_MAX);
  vtkGetMacro(FramesPerRevolution, int);
  ///@}

  ///@{
  /**
   * Length of the time range, in revolutions (unit times). Not negative. Default 3, the
   * paper's Fig. 6 experiment.
   */
  vtkSetClampMacro(Revolutions, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Revolutions, double);
  ///@}

  /**
   * Number of time steps, round(FramesPerRevolution * Revolutions) + 1.
   */
  int GetNumberOfTimeSteps();

  /**
   * The rigid motion of the current scene at time t: every material point x(0) of the scene
   * is at x(t) = R x(0) + c. `rotation` is R, 3x3 row-major (a proper rotation); `translation`
   * is c.
   */
  void GetRigidMotion(double t, double rotation[9], double translation[3]);

  /**
   * Where the material point at x0 at time 0 is at time t: x = R(t) x0 + c(t).
   */
  void TransformPoint(double t, const double x0[3], double x[3]);

  /**
   * TransformPoint() applied to every point of `initial` (positions at time 0); `moved` is
   * resized to the same number of points. `moved` may be `initial`.
   */
  void TransformPoints(double t, vtkPoints* initial, vtkPoints* moved);

  /**
   * A box (xmin, xmax, ymin, ymax, zmin, zmax) holding the support of every particle (its
   * centre +- its radius) at every time of the time range, padded by 0.1 sigma: a ModelBounds
   * for vtkMetaballField.
   */
  void GetSuggestedBounds(double bounds[6]);

  /**
   * The metaball threshold T the current scene is meant for: 0.8 for FUSED_ROTATION, 0.3
   * for every other scene.
   */
  double GetSuggestedThreshold();

protected:
  vtkPaperSceneSource();
  ~vtkPaperSceneSource() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int Scene;
  double BallRadius;
  double CircleRadius;
  double TranslationSpeed;
  int FramesPerRevolution;
  double Revolutions;

private:
  vtkPaperSceneSource(const vtkPaperSceneSource&) = delete;
  void operator=(const vtkPaperSceneSource&) = delete;
};

#endif
