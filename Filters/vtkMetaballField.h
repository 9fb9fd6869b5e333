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
 * @sa
 * vtkPaperSceneSource vtkSampleFunction vtkGaussianSplatter vtkSurfaceTracker
 */

#ifndef vtkMetaballField_h
#define vtkMetaballField_h

#include "SurfaceTrackingFiltersModule.h" // For export macro
#include "vtkImageAlgorithm.h"

class SURFACETRACKINGFILTERS_EXPORT vtkMetaballField : public vtkImageAlgorithm
{
public:
  /**
   * Construct with ModelBounds = (-1,1,-1,1,-1,1), SampleDimensions = (64,64,64),
   * Threshold = 0.3, DefaultRadius = 1 and DefaultWeight = 1.
   */
  static vtkMetaballField* New();
  vtkTypeMacro(vtkMetaballField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The box (xmin, xmax, ymin, ymax, zmin, zmax) sampled by the output grid; its corners are
   * grid points. Each min must be less than its max. Default (-1, 1, -1, 1, -1, 1).
   * vtkPaperSceneSource::GetSuggestedBounds() gives a box that holds a scene's support.
   */
  vtkSetVector6Macro(ModelBounds, double);
  vtkGetVector6Macro(ModelBounds, double);
  ///@}

  ///@{
  /**
   * The number of grid points along x, y and z. Each is at least 2; a smaller value is
   * reported as an error and clamped to 2. Default (64, 64, 64).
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
  ~vtkMetaballField() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  double ModelBounds[6];
  int SampleDimensions[3];
  double Threshold;
  double DefaultRadius;
  double DefaultWeight;

private:
  vtkMetaballField(const vtkMetaballField&) = delete;
  void operator=(const vtkMetaballField&) = delete;
};

#endif
