/**
 * @class   vtkMetaballField
 * @brief   sample the metaball field of a set of particles on a regular grid
 *
 * vtkMetaballField takes a point set of particles and samples, on the points of a
 * vtkImageData spanning ModelBounds with SampleDimensions points, the implicit field
 *
 *   f(x) = sum_i w_i (1 - r_i^2)^3 - T,   r_i = |x - x_i| / sigma_i,
 *
 * where a term with r_i >= 1 is zero (the kernel has compact support, a ball of radius
 * sigma_i). x_i are the input points, sigma_i the effective radius and w_i the weight of
 * particle i, T the Threshold. The surface of the particle blob is the zero level set of f:
 * f is negative outside it, and equals -T far from every particle. The output is a point
 * scalar array named "Metaball" (double), set as the active scalars.
 *
 * Per-particle radii and weights are read from input point arrays named "Radius" and
 * "Weight" (any numeric type, one component) when present; otherwise every particle gets
 * DefaultRadius and DefaultWeight.
 *
 * The work is one pass over the z-slices of the output extent, in parallel with vtkSMPTools.
 * Each slice visits only the particles whose support box meets it, and each of those only
 * over the grid points of its support box, so the cost grows with the number of particles
 * times the grid points each one covers, not times the whole grid.
 *
 * The filter is time-aware in the ordinary way of the pipeline: TIME_STEPS and TIME_RANGE
 * of the input pass through to the output, and a requested UPDATE_TIME_STEP passes upstream,
 * so `UpdateTimeStep(t)` samples the particles of time t (see vtkPaperSceneSource).
 *
 * The grid is the same at every time step, as a tracker needs. By default its box is
 * automatic: the bounds of every particle's support (centre +- radius) over all the input's
 * time steps, plus BoundsMargin grid cells on each side (room for a derivative stencil at the
 * surface). To find it, RequestInformation walks the input through its TIME_STEPS once (one
 * update of the upstream pipeline per time step; an input without TIME_STEPS is updated once)
 * and keeps the result until the upstream pipeline, its time steps or DefaultRadius change.
 * Set ModelBounds to choose the box instead. SampleSpacing > 0 gives the same spacing on all
 * axes, with as many points as the box needs; otherwise SampleDimensions fixes the points.
 *
 * This is the field of Eq. (13) of the 2013 paper on surface velocity by curvature
 * invariance for mesh-based surface tracking (Information Processing Society of Japan),
 * which takes it from J. Stam and R. Schmidt, "On the velocity of an implicit surface",
 * ACM Transactions on Graphics 30(3), 2011.
 *
 * @warning
 * With no input, or an input without points, the output is defined: every sample is -T
 * (with a warning). Particles with a non-finite position, a non-positive or non-finite
 * radius, or a non-finite weight are skipped, with one warning per kind of fault. A
 * "Radius" or "Weight" array with more than one component is ignored with a warning.
 *
 * @warning
 * The result is bitwise identical for any vtkSMPTools backend and thread count: each
 * grid point is written by exactly one thread, which adds its terms in particle order.
 *
 * @warning
 * Automatic bounds are those of the particles this process sees: in a distributed pipeline each
 * rank gets its own box. Set ModelBounds there.
 *
 * @sa
 * vtkPaperSceneSource vtkSampleFunction vtkGaussianSplatter vtkSurfaceTracker
 */

#ifndef vtkMetaballField_h
#define vtkMetaballField_h

#include "SurfaceTrackingFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

#include <memory> // For std::unique_ptr

class SURFACETRACKINGFILTERS_EXPORT vtkMetaballField : public vtkImageAlgorithm
{
public:
  /**
   * Construct with automatic bounds (ModelBounds = 0), BoundsMargin = 4, SampleSpacing = 0,
   * SampleDimensions = (64,64,64), Threshold = 0.3, DefaultRadius = 1 and DefaultWeight = 1.
   */
  static vtkMetaballField* New();
  vtkTypeMacro(vtkMetaballField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The box (xmin, xmax, ymin, ymax, zmin, zmax) sampled by the output grid; its corners are
   * grid points (with SampleSpacing, the grid is centred on it and may reach past it by less
   * than a cell). An axis whose min is not below its max gets automatic bounds (as in
   * vtkGaussianSplatter): the particles' support over all time steps plus BoundsMargin cells.
   * Non-finite values are an error. Default (0, 0, 0, 0, 0, 0): automatic on every axis.
   * vtkPaperSceneSource::GetSuggestedBounds() gives a box that holds a scene's support.
   */
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  ///@}

  ///@{
  /**
   * Automatic bounds: grid cells added on each side of the particles' support. The surface
   * lies inside the support, and vtkSurfaceTracker's derivative stencil is 6 points wide (3
   * cells each side), so 4 keeps it on the grid. Default 4.
   */
  vtkSetClampMacro(BoundsMargin, double, 0.0, 1000.0);
  vtkGetMacro(BoundsMargin, double);
  ///@}

  ///@{
  /**
   * Grid spacing, the same on all three axes. When positive, the number of points per axis is
   * the fewest whose grid covers the box, and SampleDimensions is ignored. Default 0: the grid
   * has SampleDimensions points, spaced (max - min) / (dimension - 1) per axis.
   */
  vtkSetClampMacro(SampleSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SampleSpacing, double);
  ///@}

  ///@{
  /**
   * The number of grid points along x, y and z when SampleSpacing is 0. Each is at least 2; a
   * smaller value is reported as an error and clamped to 2. Default (64, 64, 64).
   */
  void SetSampleDimensions(int i, int j, int k);
  void SetSampleDimensions(const int dims[3]);
  vtkGetVector3Macro(SampleDimensions, int);
  ///@}

  ///@{
  /**
   * The threshold T subtracted from the sum of kernels: the surface is where the sum equals
   * T. Default 0.3 (vtkPaperSceneSource::GetSuggestedThreshold() gives a scene's value).
   */
  vtkSetMacro(Threshold, double);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /**
   * The effective radius sigma of a particle when the input has no "Radius" point array.
   * Must be positive, or every particle is skipped. Default 1.
   */
  vtkSetMacro(DefaultRadius, double);
  vtkGetMacro(DefaultRadius, double);
  ///@}

  ///@{
  /**
   * The weight w of a particle when the input has no "Weight" point array. Default 1.
   */
  vtkSetMacro(DefaultWeight, double);
  vtkGetMacro(DefaultWeight, double);
  ///@}

protected:
  vtkMetaballField();
  ~vtkMetaballField() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double ModelBounds[6];
  double BoundsMargin;
  double SampleSpacing;
  int SampleDimensions[3];
  double Threshold;
  double DefaultRadius;
  double DefaultWeight;

private:
  vtkMetaballField(const vtkMetaballField&) = delete;
  void operator=(const vtkMetaballField&) = delete;

  // The particles' support box over all time steps (automatic bounds); false without particles.
  bool SupportBounds(vtkInformation* inInfo, double support[6]);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
