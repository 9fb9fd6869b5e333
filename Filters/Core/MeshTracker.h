// SurfaceTracking core: a triangle mesh carried through a time series of fields.
//
// One step from frame f0 (time t0) to frame f1 (t1 = t0 + dt), per vertex:
//  - the field between frames is the linear interpolation f(x, t0 + a dt) = (1-a) f0 + a f1, so
//    its time derivatives are the frame differences (f1 - f0)/dt (second-order accurate at the
//    midpoint a = 1/2, METHOD-NOTES "Derivatives from a grid");
//  - explicit midpoint rule: v0 = v(x0, a=0), xh = x0 + dt/2 v0, vh = v(xh, a=1/2),
//    x1 = x0 + dt vh;
//  - Newton projection of x1 onto f1 = iso (paper Eq. 12);
// then fairing of the whole mesh on f1 (paper Sec. 3.4, Fairing.h).
// A vertex whose stencil leaves the grid stops where it was (status OutsideGrid, for good); one
// with a zero or non-finite gradient, a step longer than 4 grid cells, or no surface within reach
// of its projection stops for the step (status Degenerate).
#ifndef SurfaceTracking_MeshTracker_h
#define SurfaceTracking_MeshTracker_h

#include "Fairing.h"
#include "RigidCompletion.h"
#include "TrackerOptions.h"
#include "Velocity.h"

#include <array>
#include <cstdint>
#include <vector>

namespace surftrack
{
enum class VertexStatus : std::uint8_t
{
  Tracked = 0,     ///< moved with a velocity of full rank
  OutsideGrid = 1, ///< left the grid (stopped for good)
  Degenerate = 2,  ///< zero, round-off or non-finite gradient or value, a step over 4 cells, or
                   ///< no surface within reach (stopped for this step)
  Undetermined = 3 ///< moved, but part of the tangential velocity was not determined
};

class MeshTracker
{
public:
  /// Set the mesh: #V points and #F triangles (indices in [0, #V)). Resets all state; the
  /// rest lengths for fairing are taken at the next ProjectOntoSurface().
  void SetMesh(std::vector<Vec3> points, std::vector<std::array<int, 3>> triangles);

  /// Move every vertex onto f = iso (Newton), flag failures, take the edge lengths of the
  /// projected mesh as the fairing rest lengths, and its median radius of curvature (inverse
  /// root mean square of the principal curvatures) as the length that scales the velocity rows.
  void ProjectOntoSurface(const GridField& field, const TrackerOptions& options,
    const ParallelFor& parallelFor = SerialFor);

  /// RigidCompletion: the fit samples around each vertex (built by the caller from the projected
  /// mesh, e.g. with a point locator; material neighbourhoods, kept for the whole run).
  void SetNeighbourhoods(Neighbourhoods neighbourhoods) { this->Near = std::move(neighbourhoods); }
  const Neighbourhoods& GetNeighbourhoods() const { return this->Near; }

  /// Advance from f0 (time t0) to f1 (t0 + dt), dt > 0, the two grids of equal geometry.
  void Step(const GridField& f0, const GridField& f1, double dt, const TrackerOptions& options,
    const ParallelFor& parallelFor = SerialFor);

  /// The field's sample at x between two frames: the jet interpolated at a in [0,1], time
  /// derivatives from the frame difference. False when x is outside the grid.
  static bool Sample(const GridField& f0, const GridField& f1, double dt, double a, const Vec3& x,
    FieldSample& sample);

  ///@{ Per-vertex state (#V each).
  const std::vector<Vec3>& Points() const { return this->X; }
  const std::vector<Vec3>& Velocity() const { return this->V; }
  const std::vector<double>& Residual() const { return this->Res; }
  const std::vector<double>& Determinacy() const { return this->Det; }
  const std::vector<double>& FairingDisplacement() const { return this->FairDisp; }
  const std::vector<VertexStatus>& Status() const { return this->Stat; }
  ///@}
  const std::vector<std::array<int, 3>>& Triangles() const { return this->Tris; }
  const MeshRings& Rings() const { return this->Ring; }
  /// The row-scaling length (see Velocity.h), set by ProjectOntoSurface().
  double LengthScale() const { return this->Length; }

private:
  /// Velocities of all vertices at positions P, with the field interpolated at a in [0, 1];
  /// flags vertices outside the grid or degenerate (those get an invalid result).
  void Velocities(const GridField& f0, const GridField& f1, double dt, double a,
    const std::vector<Vec3>& P, const TrackerOptions& options, const ParallelFor& parallelFor,
    std::vector<VelocityResult>& results);

  std::vector<Vec3> X;
  Neighbourhoods Near;
  std::vector<std::array<int, 3>> Tris;
  MeshRings Ring;
  double Length = 1.0;
  std::vector<Vec3> V;
  std::vector<double> Res, Det, FairDisp;
  std::vector<VertexStatus> Stat;
};
}

#endif
