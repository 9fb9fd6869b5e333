// SurfaceTracking core: Gaussian and mean curvature of the level sets of a field, with their
// spatial gradients and time derivatives.
//
// Sign convention: n = grad f / |grad f| and H = div(n) / 2, so a sphere whose field increases
// outward (f = |x|^2 - R^2) has H = +1/R, and one whose field decreases outward (metaballs) has
// H = -1/R. K does not depend on the orientation (K = 1/R^2 for both).
//
// Formulas (paper Eq. 9, after Kanatani; paper Appendix A.2, after Belyaev et al.; both in
// Goldman, CAGD 22 (2005) 632-658):
//   Kanatani: K = ((lap f)^2 - tr(Hf^2)) / (2|g|^2) + (g'Hf^2 g - lap f g'Hf g) / |g|^4
//   Belyaev:  K = -det([Hf g; g' 0]) / |g|^4 = g' adj(Hf) g / |g|^4
//   both:     H = (lap f / |g| - g'Hf g / |g|^3) / 2
// The gradients and time derivatives of K and H are the chain rule through (g, Hf), taken by
// forward-mode automatic differentiation (Eigen's AutoDiffScalar) over (x, y, z, t): it needs the
// third spatial derivatives and the time derivatives of g and Hf. This is the paper's Appendix A
// (its "dK/dt" and "dH/dt" expressions) without hand expansion.
#ifndef SurfaceTracking_Curvature_h
#define SurfaceTracking_Curvature_h

#include "GridField.h"
#include "TrackerOptions.h"

namespace surftrack
{
/// The field's local data at one point and time: the spatial jet (value to third derivatives)
/// and the time derivatives of the value, gradient and Hessian.
struct FieldSample
{
  Jet jet;
  double ft = 0.0;
  Vec3 gt = Vec3::Zero();
  Mat3 Ht = Mat3::Zero();
};

/// Curvatures of the level set through the sample point, with gradients and time derivatives.
struct CurvatureJet
{
  double K = 0.0;            ///< Gaussian curvature, 1/L^2
  double H = 0.0;            ///< mean curvature, 1/L (sign: see file comment)
  Vec3 gradK = Vec3::Zero(); ///< 1/L^3
  Vec3 gradH = Vec3::Zero(); ///< 1/L^2
  double Kt = 0.0;           ///< 1/(L^2 T)
  double Ht = 0.0;           ///< 1/(L T)
};

/// K and H from the gradient and Hessian only (no derivatives). Non-finite when g = 0.
void Curvatures(const Vec3& g, const Mat3& hessian, CurvatureFormula formula, double& K, double& H);

/// K, H and their gradients and time derivatives at the sample (needs the order-3 jet).
CurvatureJet CurvatureDerivatives(const FieldSample& sample, CurvatureFormula formula);
}

#endif
