// SurfaceTracking core: the surface's motion between two frames from the band around it (beyond
// the paper).
//
// The level-set condition holds for every iso-value near the surface, not only f = iso: where
// the field is carried with the material, f1(x + d(x)) = f0(x) in a band around the surface
// (brightness constancy, as in optical flow). A neighbourhood of the band constrains the motion
// with first derivatives only: a sphere's band is concentric spheres and shows no spin (right:
// the spin is invisible), but blends of blobs, and the bumps of a particle field, which move with
// their particles, show it. So, per fit sample s (a subset of the vertices spread through the
// mesh, with the material neighbourhoods of RigidCompletion.h):
//  1. band points p = x_s + k delta n_s, k = -K..K, along its normal n_s = grad f0 / |grad f0|;
//  2. an affine displacement d_s(x) = t_s + B_s (x - x_s) (12 unknowns: translation, rotation
//     and strain; exact for any affine map between the frames, rigid motions included) fitted to
//     the band points of the samples j within radius R of x_s, weighted w_sj as in
//     RigidCompletion.h, by warped Gauss-Newton iterations (as Lucas-Kanade): linearised at the
//     current warp q = p + d_j(p) of each band point (d_j: the fit of the point's own sample),
//        grad f1(q)' d_s(p) = grad f1(q)' d_j(p) - (f1(q) - f0(p)),
//     each row divided by |grad f0(x_j)| (length units, and the same fit for f times a constant);
//     the linear part B (scaled by the neighbourhood's extent rho, so that it is a displacement)
//     is solved on its Schur complement with filter factors e^2 / (e^2 + mu^2) on its eigenvalues
//     e, mu = damping * (the largest eigenvalue of the translation block), as RigidCompletion's
//     rotation: a motion the band does not show falls back to a translation;
//  3. the displacement of each vertex is the weighted mean of its samples' fits evaluated at the
//     vertex, sum_j w_ij d_j(x_i) / sum_j w_ij (a partition of unity of local affine fits).
// The fits of the last step start the next one (a motion changes little from frame to frame),
// so that a displacement of a particle spacing per frame, the scale of the bumps, is within the
// reach of the linearisation. Optionally (coarseSigma > 0) a first pass runs on both frames
// smoothed by a Gaussian (coarse to fine: a displacement of several cells per frame; off by
// default, it did not help on the SPH scenes, Examples/RESULTS.md section 9). The neighbourhoods
// are at most maxRadius cells across: a fluid's motion is affine only locally.
// Measured (Examples/RESULTS.md): rigid motions of blended balls 0.04-0.6 % sigma (rigid
// completion 1.2-7 %), an affine motion 0.04 % without fairing; on SPH fluids labels carried
// far better than by normal velocity up to 0.6 s.
// Cost per step: the samples' band points (2K + 1 evaluations of f1 per sample and iteration)
// and one 12 x 12 accumulation per sample pair and band point; no pass over the grid.
#ifndef SurfaceTracking_BandFlow_h
#define SurfaceTracking_BandFlow_h

#include "RigidCompletion.h"
#include "TrackerOptions.h"

#include <vector>

namespace surftrack
{
/// One sample's affine displacement over a frame: d(x) = t + B (x - origin).
struct AffineMotion
{
  Vec3 t = Vec3::Zero();
  Mat3 B = Mat3::Zero();
  bool valid = false;
  Vec3 At(const Vec3& x, const Vec3& origin) const { return this->t + this->B * (x - origin); }
};

/// What BandDisplacements returns per vertex.
struct BandResult
{
  Vec3 d = Vec3::Zero();    ///< displacement over the frame, length units
  double residual = 0.0;    ///< RMS of the rows at the solution (length units), weighted mean
  double determinacy = 0.0; ///< sigma_min / sigma_max of the translation block, weighted mean
  bool valid = false;       ///< false when no sample of the vertex has a fit
};

/// The displacements from frame f0 to frame f1 (equal geometry) of the vertices X (#V), with the
/// neighbourhoods of RigidCompletion.h (their samples are the fit samples). motions (#V): the
/// motion at each vertex, the weighted mean of its samples' fits (d_i = the displacement, B the
/// mean of the linear parts), of the last step on input (the samples' start; any size: reset
/// when it is not #V), of this step on output. results: #V. usable (#V, or empty: all): the
/// vertices whose band may enter the fits (a point no triangle uses, or one off the surface, has
/// no band of the surface: it takes its neighbourhood's motion and gives none).
/// Distributed (Partition.h, docs/PARALLEL.md): the owned samples are fitted and the owned
/// vertices given their means, from the ghosts' positions synced by the caller; the ghost
/// samples' bands and rows are synced here before each iteration's fits, and their fits after the
/// last (the bitwise serial result: every sum has the serial terms in the serial order); the
/// ghosts' motions are not (the caller syncs them where it reads them). Not with the coarse pass
/// (options.coarseSigma > 0): it smooths whole frames, which a window of the grid does not hold.
void BandDisplacements(const GridField& f0, const GridField& f1, const std::vector<Vec3>& X,
  const Neighbourhoods& neighbourhoods, const BandFlowOptions& options,
  std::vector<AffineMotion>& motions, std::vector<BandResult>& results,
  const std::vector<char>& usable = {}, const ParallelFor& parallelFor = SerialFor,
  const Distribution& distribution = Distribution());
}

#endif
