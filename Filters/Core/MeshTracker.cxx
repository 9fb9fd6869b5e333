#include "MeshTracker.h"

#include "MeshQuality.h"
#include "Projection.h"
#include "RestLengths.h"
#include "SurfaceRecovery.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numeric>

namespace surftrack
{
namespace
{
// Longest Newton step: a few grid cells, so that a bad gradient cannot throw a vertex far.
double MaxProjectionStep(const GridField& f)
{
  return 4.0 * f.MeanSpacing();
}
}

ProjectionLimits StepLimits(const GridField& f, int iterations)
{
  return { iterations, std::min(1e-9, 1e-9 * f.MeanSpacing()), MaxProjectionStep(f) };
}

namespace
{

// How far a vertex that finds no surface by Newton searches for it along a line: twice the
// longest Newton step.
double SearchDistance(const GridField& f)
{
  return 2.0 * MaxProjectionStep(f);
}

// The limits of the searches for the surface on field f (SurfaceRecovery.h), ending with the
// Newton projection within `limits`.
SearchLimits Searching(const GridField& f, const ProjectionLimits& limits)
{
  return { SearchDistance(f), limits.iterations, limits.tolerance, limits.maxStep };
}

// Newton onto f = iso from x (with `iterations`); where it finds no surface (a flat region of the
// field: beyond a metaball's support there is no gradient), the search along the vertex's mesh
// normal. x is moved only on success.
bool OntoSurface(const GridField& f, double iso, Vec3& x, int iterations, const Vec3& normal,
  const SearchLimits& limits)
{
  Vec3 y = x;
  const ProjectionResult pr =
    ProjectOntoLevelSet(f, iso, y, iterations, limits.tolerance, limits.maxStep);
  if (!ReachedSurface(pr, f, iso, y))
  {
    y = x;
    if (!FindSurfaceAlong(
          f, iso, y, normal, limits.distance, limits.iterations, limits.tolerance, limits.maxStep))
    {
      return false;
    }
  }
  x = y;
  return true;
}

// The highest derivative a method's rows read: third derivatives for the curvature rows
// (curvature invariance, rigid completion), the Hessian otherwise (UsableSample reads it; the
// total-velocity rows too). The lower derivatives do not depend on the order evaluated.
int SampleOrder(VelocityMethod method)
{
  return method == VelocityMethod::CurvatureInvariance || method == VelocityMethod::RigidCompletion
    ? 3
    : 2;
}

// The field's sample at x between two frames: the jet interpolated at a in [0,1], time
// derivatives from the frame difference, up to maxOrder (2 or 3; third derivatives 0 below 3).
// False when x is outside the grid.
bool Sample(const GridField& f0, const GridField& f1, double dt, double a, int maxOrder,
  const Vec3& x, FieldSample& s)
{
  // The third derivatives are interpolated, the lower ones also differenced: a frame whose
  // weight is zero needs no third derivatives (they would enter only multiplied by 0).
  Jet j0, j1;
  const int order0 = a == 1.0 ? 2 : maxOrder;
  const int order1 = a == 0.0 ? 2 : maxOrder;
  if (!GridField::EvaluatePair(f0, f1, x, order0, order1, j0, j1))
  {
    return false;
  }
  const double b = 1.0 - a;
  s.jet.f = b * j0.f + a * j1.f;
  s.jet.g = b * j0.g + a * j1.g;
  s.jet.H = b * j0.H + a * j1.H;
  for (int k = 0; k < 10; ++k)
  {
    s.jet.third[k] = b * j0.third[k] + a * j1.third[k];
  }
  const double rate = 1.0 / dt;
  s.ft = rate * (j1.f - j0.f);
  s.gt = rate * (j1.g - j0.g);
  s.Ht = rate * (j1.H - j0.H);
  return true;
}

// The entries of a vector, for Distribution::Sync.
template <typename T>
std::vector<VertexArray> Arrays(std::vector<T>& a)
{
  return { Entries(a) };
}
}

double MedianCurvatureRadius(const GridField& field, CurvatureFormula formula,
  const std::vector<Vec3>& X, const std::vector<VertexStatus>& status,
  const Distribution& distribution)
{
  std::vector<double> radii;
  radii.reserve(X.size());
  Jet jet;
  for (size_t i = 0; i < X.size(); ++i)
  {
    double K, H;
    if (!distribution.Owns(i) || status[i] != VertexStatus::Tracked ||
      !field.Evaluate(X[i], 2, jet))
    {
      continue;
    }
    Curvatures(jet.g, jet.H, formula, K, H);
    const double kappa = std::sqrt(std::max(2.0 * H * H - K, 0.0));
    if (kappa > 0.0 && std::isfinite(kappa))
    {
      radii.push_back(1.0 / kappa);
    }
  }
  const long long count = distribution.Sum(static_cast<long long>(radii.size()));
  if (count == 0)
  {
    return field.MeanSpacing() * field.Dimensions()[0];
  }
  return KthSmallest(radii, count / 2, distribution);
}

namespace
{
// Adds the wall-clock time since the last lap to one phase of the timings (none: does nothing).
class PhaseClock
{
public:
  explicit PhaseClock(StepTimings* timings)
    : Timings(timings)
  {
    if (timings)
    {
      *timings = StepTimings();
      this->Last = std::chrono::steady_clock::now();
    }
  }
  void Lap(double StepTimings::*phase)
  {
    if (this->Timings)
    {
      const auto now = std::chrono::steady_clock::now();
      this->Timings->*phase += std::chrono::duration<double, std::milli>(now - this->Last).count();
      this->Last = now;
    }
  }

private:
  StepTimings* Timings;
  std::chrono::steady_clock::time_point Last;
};
}

namespace
{
// The start's projection limits: as many capped steps as the grid is wide, plus the options'.
SearchLimits StartLimits(const GridField& field, const TrackerOptions& options)
{
  const double maxStep = MaxProjectionStep(field);
  const double tol = 1e-9 * field.MeanSpacing();
  const auto& d = field.Dimensions();
  const int iterations = std::max(d[0], std::max(d[1], d[2])) + options.projection.iterations;
  SearchLimits limits = Searching(field, { options.projection.iterations, tol, maxStep });
  limits.iterations = iterations;
  return limits;
}
}

std::vector<char> ProjectInitialPoints(const GridField& field, const TrackerOptions& options,
  const std::vector<Vec3>& normals, std::vector<Vec3>& X, std::vector<VertexStatus>& status,
  const ParallelFor& parallelFor, const Distribution& distribution)
{
  const double iso = options.iso;
  const SearchLimits start = StartLimits(field, options);
  SearchLimits searching = start;
  searching.iterations = options.projection.iterations;
  status.assign(X.size(), VertexStatus::Tracked);
  std::vector<char> lost(X.size(), 0);
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!distribution.Owns(i))
      {
        lost[i] = 2;
      }
      else if (!X[i].allFinite())
      {
        status[i] = VertexStatus::Degenerate; // a non-finite input point stays as given
        lost[i] = 2;
      }
      else if (!field.Contains(X[i]))
      {
        status[i] = VertexStatus::OutsideGrid;
        lost[i] = 2;
      }
      else if (OntoSurface(field, iso, X[i], start.iterations, normals[i], searching))
      {
        status[i] = VertexStatus::Tracked;
      }
      else
      {
        status[i] = VertexStatus::Degenerate;
        lost[i] = 1;
      }
    }
  });
  return lost;
}

void RecoverInitialPoints(const GridField& field, const TrackerOptions& options,
  const MeshRings& rings, const std::vector<std::array<int, 3>>& triangles, std::vector<Vec3>& X,
  std::vector<char>& lost, std::vector<VertexStatus>& status, const ParallelFor& parallelFor)
{
  SearchLimits searching = StartLimits(field, options);
  searching.iterations = options.projection.iterations;
  RecoverFromNeighbours(field, options.iso, rings, triangles, searching, X, lost, parallelFor);
  for (size_t i = 0; i < X.size(); ++i)
  {
    if (lost[i] == 0)
    {
      status[i] = VertexStatus::Tracked;
    }
  }
}

void MeshTracker::Start(const GridField& field, std::vector<Vec3> points,
  std::vector<std::array<int, 3>> triangles, const TrackerOptions& options,
  const ParallelFor& parallelFor, const NeighbourSearch& search, MeshAttributes attributes,
  const RegionContour& contour)
{
  this->Opt = options;
  this->Dist = Distribution();
  this->Search = search;
  this->Contour = contour;
  this->Attr = std::move(attributes);
  if (this->Attr.ids.size() != points.size())
  {
    this->Attr.ids.resize(points.size());
    std::iota(this->Attr.ids.begin(), this->Attr.ids.end(), std::int64_t(0));
  }
  this->NextId = 0;
  for (const std::int64_t id : this->Attr.ids)
  {
    this->NextId = std::max(this->NextId, id + 1);
  }
  this->Change = MeshChanges();
  this->X = std::move(points);
  this->Tris = std::move(triangles);
  const size_t n = this->X.size();
  this->V.assign(n, Vec3::Zero());
  this->Res.assign(n, 0.0);
  this->Det.assign(n, 0.0);
  this->FairDisp.assign(n, 0.0);
  this->Stat.assign(n, VertexStatus::Tracked);
  this->Motions.clear();

  // Where Newton finds no surface, the searches of SurfaceRecovery.h: along the vertex's mesh
  // normal, then from its neighbours on the surface.
  std::vector<char> lost = ProjectInitialPoints(
    field, options, MeshNormals(this->X, this->Tris), this->X, this->Stat, parallelFor);
  RecoverInitialPoints(field, options, BuildRings(this->X, this->Tris), this->Tris, this->X, lost,
    this->Stat, parallelFor);
  this->Length =
    MedianCurvatureRadius(field, options.velocity.formula, this->X, this->Stat, this->Dist);
  this->Cell = field.MeanSpacing();
  this->MeshChanged = options.remeshing.enabled;
  this->MaxVertices = this->VertexCap(field);
  this->Rest.clear();
  if (options.remeshing.enabled)
  {
    this->Remesh(field, options.remeshing.initialIterations, Relaxation::All, {}, parallelFor);
  }
  if (options.remeshing.enabled || options.remeshing.topologyChange)
  {
    this->Rest = this->X; // the (remeshed) start is the shape fairing keeps
    const double edge = MeasureQuality(this->X, this->Tris).edgeMedian;
    this->StartEdge = std::isfinite(edge) ? edge : 0.0;
  }
  const int start = this->Attr.startPositions;
  if (options.remeshing.enabled && start >= 0 && start < static_cast<int>(this->Attr.point.size()))
  {
    std::vector<double>& values = this->Attr.point[start].values;
    for (size_t i = 0; i < this->X.size() && values.size() == 3 * this->X.size(); ++i)
    {
      std::copy_n(this->X[i].data(), 3, values.begin() + 3 * i);
    }
  }
  this->DeriveConnectivity();
}

void MeshTracker::Jets(const GridField& f0, const GridField& f1, double dt, double a,
  const std::vector<Vec3>& P, const ParallelFor& parallelFor, std::vector<FieldSample>& samples,
  std::vector<char>& sampled)
{
  samples.resize(P.size());
  sampled.assign(P.size(), 0);
  const int order = SampleOrder(this->Opt.velocity.method);
  parallelFor(P.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!this->Dist.Owns(i) || this->Stat[i] == VertexStatus::OutsideGrid)
      {
        continue;
      }
      if (!Sample(f0, f1, dt, a, order, P[i], samples[i]))
      {
        // Inside the grid only a window that does not reach P[i] fails (a distributed run).
        this->Stat[i] = P[i].allFinite() && !f0.Contains(P[i]) ? VertexStatus::OutsideGrid
                                                               : VertexStatus::Degenerate;
        continue;
      }
      sampled[i] = 1;
    }
  });
}

void MeshTracker::Velocities(const std::vector<Vec3>& P, const std::vector<FieldSample>& samples,
  const std::vector<char>& sampled, const ParallelFor& parallelFor,
  std::vector<VelocityResult>& results) const
{
  const VelocityOptions& velocity = this->Opt.velocity;
  if (velocity.method == VelocityMethod::RigidCompletion)
  {
    // Every vertex's rows are needed before any vertex is solved.
    std::vector<RowBlock> rows(P.size());
    parallelFor(P.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        if (sampled[i])
        {
          rows[i] = CompletionRows(samples[i], velocity, this->Length);
        }
      }
    });
    this->Dist.Sync(Arrays(rows)); // the fits read the rows of ghost samples
    CompleteVelocities(P, rows, this->Near, this->Opt.rigid, results, parallelFor, this->Dist);
    return;
  }
  results.assign(P.size(), VelocityResult());
  parallelFor(P.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (sampled[i])
      {
        results[i] = SolveVelocity(samples[i], velocity, this->Length);
      }
    }
  });
}

void MeshTracker::SurfaceMeasures(const GridField& field, std::vector<double>& normalSpeed,
  std::vector<double>& surfaceDistance, const ParallelFor& parallelFor) const
{
  normalSpeed.assign(this->X.size(), 0.0);
  surfaceDistance.assign(this->X.size(), std::numeric_limits<double>::quiet_NaN());
  // No surface of the grid is farther than its diagonal: a first-order distance beyond it is
  // that of a gradient that vanishes (the flat region of a field of compact support), not a
  // distance.
  const auto& dims = field.Dimensions();
  const double diagonal = Vec3((dims[0] - 1) * field.Spacing()[0],
    (dims[1] - 1) * field.Spacing()[1], (dims[2] - 1) * field.Spacing()[2])
                            .norm();
  parallelFor(this->X.size(), [&](std::size_t begin, std::size_t end) {
    Jet jet;
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!this->Dist.Owns(i) || !field.Evaluate(this->X[i], 1, jet))
      {
        continue;
      }
      const double gnorm = jet.g.norm();
      if (gnorm > 0.0 && std::isfinite(gnorm) && std::isfinite(jet.f))
      {
        normalSpeed[i] = -this->V[i].dot(jet.g) / gnorm; // outward = -grad f / |grad f|
      }
      const double distance = (jet.f - this->Opt.iso) / gnorm;
      if (!NoDirection(field, jet.f, this->Opt.iso, gnorm) && std::abs(distance) <= diagonal)
      {
        surfaceDistance[i] = distance;
      }
    }
  });
}

void MeshTracker::Step(const GridField& f0, const GridField& f1, double dt,
  const ParallelFor& parallelFor, StepTimings* timings)
{
  PhaseClock clock(timings);
  const TrackerOptions& options = this->Opt;
  const double iso = options.iso;
  const ProjectionLimits limits = StepLimits(f1, options.projection.iterations);
  const double maxStep = limits.maxStep;
  const size_t n = this->X.size();
  std::fill(this->V.begin(), this->V.end(), Vec3::Zero());
  std::fill(this->Res.begin(), this->Res.end(), 0.0);
  std::fill(this->Det.begin(), this->Det.end(), 0.0);
  std::fill(this->FairDisp.begin(), this->FairDisp.end(), 0.0);

  // Explicit midpoint rule: v0 at the start, vh at the half step from xh = x0 + dt/2 v0.
  // Every move stays in the grid's box (MoveInBox: within the faces a vertex is on, stopped where
  // it would leave). A step longer than the projection's cap (4 cells) that would leave the grid
  // is a wild velocity (a gradient that is tiny but not round-off, at the edge of a metaball's
  // support, or undamped noise directions of the rows): the vertex stays put for the step,
  // DEGENERATE. Inside the grid, the projection judges the step.
  const auto wild = [&](const Vec3& x, const Vec3& step) {
    return !f1.Contains(x + step) && !(step.norm() <= maxStep);
  };
  // Where Newton finds no surface, the searches of SurfaceRecovery.h.
  const std::vector<Vec3> normals = MeshNormals(this->X, this->Tris);
  const auto onto = [&](const GridField& f, Vec3& x, const Vec3& normal) {
    return OntoSurface(f, iso, x, limits.iterations, normal, Searching(f, limits));
  };
  // A vertex stopped earlier (DEGENERATE) may lie off the current surface: it is projected onto
  // f0 first. One with no surface within reach has no surface velocity: it stays as given for
  // this step, rather than jump onto the surface somewhere else.
  std::vector<char> offSurface(n, 0);
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!this->Dist.Owns(i) || this->Stat[i] != VertexStatus::Degenerate ||
        !this->X[i].allFinite())
      {
        continue;
      }
      offSurface[i] = onto(f0, this->X[i], normals[i]) ? 0 : 1;
    }
  });
  // The fits read the ghosts' positions (band flow's strain also their flags).
  this->Dist.Sync({ Entries(this->X), Entries(offSurface) });
  clock.Lap(&StepTimings::projection);

  // The step of each vertex over the frame (steps), with the velocity it stands for (rh; r0 at
  // the start of the step, for the midpoint rule).
  std::vector<VelocityResult> r0, rh;
  std::vector<Vec3> steps(n, Vec3::Zero());
  if (options.velocity.method == VelocityMethod::BandFlow)
  {
    std::vector<BandResult> band;
    // A point no triangle uses, or one that found no surface, gives no band to the fits.
    std::vector<char> usable(n);
    for (size_t i = 0; i < n; ++i)
    {
      usable[i] = !offSurface[i] && this->Ring.offsets[i] != this->Ring.offsets[i + 1];
    }
    BandDisplacements(f0, f1, this->X, this->Near, options.band, this->Motions, band, usable,
      parallelFor, this->Dist);
    clock.Lap(&StepTimings::solve);
    r0.assign(n, VelocityResult());
    rh.assign(n, VelocityResult());
    for (size_t i = 0; i < n; ++i)
    {
      if (!this->Dist.Owns(i))
      {
        continue; // a ghost's state comes from its owner
      }
      if (band[i].valid && !offSurface[i] && this->Stat[i] != VertexStatus::OutsideGrid)
      {
        steps[i] = band[i].d;
        rh[i].v = band[i].d / dt;
        rh[i].residual = band[i].residual / dt;
        rh[i].determinacy = band[i].determinacy;
        rh[i].rank = band[i].determinacy > options.velocity.singularValueThreshold ? 3 : 2;
        rh[i].valid = r0[i].valid = true;
      }
      else if (this->Stat[i] != VertexStatus::OutsideGrid)
      {
        this->Stat[i] = VertexStatus::Degenerate;
      }
    }
  }
  else
  {
    std::vector<FieldSample> samples;
    std::vector<char> sampled;
    this->Jets(f0, f1, dt, 0.0, this->X, parallelFor, samples, sampled);
    clock.Lap(&StepTimings::derivatives);
    this->Velocities(this->X, samples, sampled, parallelFor, r0);
    clock.Lap(&StepTimings::solve);
    std::vector<Vec3> xh(this->X);
    for (size_t i = 0; i < n; ++i)
    {
      if (!this->Dist.Owns(i))
      {
        continue;
      }
      if (r0[i].valid && (offSurface[i] || wild(this->X[i], 0.5 * dt * r0[i].v)))
      {
        r0[i].valid = false;
      }
      if (r0[i].valid)
      {
        xh[i] = MoveInBox(f1, this->X[i], 0.5 * dt * r0[i].v);
      }
      else if (this->Stat[i] != VertexStatus::OutsideGrid)
      {
        this->Stat[i] = VertexStatus::Degenerate;
      }
    }
    this->Dist.Sync(Arrays(xh));
    clock.Lap(&StepTimings::projection);
    this->Jets(f0, f1, dt, 0.5, xh, parallelFor, samples, sampled);
    clock.Lap(&StepTimings::derivatives);
    this->Velocities(xh, samples, sampled, parallelFor, rh);
    clock.Lap(&StepTimings::solve);
    for (size_t i = 0; i < n; ++i)
    {
      steps[i] = dt * rh[i].v;
    }
  }

  // The step, then the projection onto f1; a vertex that finds no surface is searched for from
  // its neighbours that did (lost: 0 on the surface, 1 to be found, 2 outside the grid or
  // non-finite: stays as given).
  const std::vector<Vec3> x0 = this->X;
  std::vector<char> lost(n, 0);
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      lost[i] = 1;
      if (!this->Dist.Owns(i) || this->Stat[i] == VertexStatus::OutsideGrid ||
        !this->X[i].allFinite())
      {
        lost[i] = 2;
        continue;
      }
      if (!r0[i].valid || !rh[i].valid || wild(this->X[i], steps[i]))
      {
        this->Stat[i] = VertexStatus::Degenerate;
        continue;
      }
      Vec3 x1 = MoveInBox(f1, this->X[i], steps[i]);
      if (!onto(f1, x1, normals[i]))
      {
        this->Stat[i] = VertexStatus::Degenerate;
        continue;
      }
      lost[i] = 0;
      this->X[i] = x1;
      this->V[i] = rh[i].v;
      this->Res[i] = rh[i].residual;
      this->Det[i] = rh[i].determinacy;
      this->Stat[i] = (rh[i].rank == 3) ? VertexStatus::Tracked : VertexStatus::Undetermined;
    }
  });
  if (this->Dist.Distributed())
  {
    // The search from the neighbours reads the ghosts' positions and flags; a ghost still to be
    // found is neither searched for here (its owner does) nor used, as in a serial run.
    this->Dist.Sync({ Entries(this->X), Entries(lost) });
    for (size_t i = 0; i < n; ++i)
    {
      if (!this->Dist.Owns(i) && lost[i] == 1)
      {
        lost[i] = 3;
      }
    }
  }
  const std::vector<char> before = lost;
  RecoverFromNeighbours(
    f1, iso, this->Ring, this->Tris, Searching(f1, limits), this->X, lost, parallelFor);
  for (size_t i = 0; i < n; ++i)
  {
    if (before[i] == 1 && lost[i] == 0)
    {
      // Found from its neighbours: it moved, with no velocity of its own.
      this->V[i] = (this->X[i] - x0[i]) / dt;
      this->Stat[i] = VertexStatus::Undetermined;
    }
  }
  // The fairing reads the ghosts' positions; band flow's strain of the rest lengths (over the
  // step, from the points before it) their motions.
  const bool strain =
    options.velocity.method == VelocityMethod::BandFlow && options.band.strainRestLengths;
  std::vector<VertexArray> ghosts{ Entries(this->X) };
  if (strain)
  {
    ghosts.push_back(Entries(this->Motions));
  }
  this->Dist.Sync(ghosts);
  clock.Lap(&StepTimings::projection);
  if (strain)
  {
    std::vector<Mat3> linear(n);
    std::vector<char> valid(n);
    for (size_t i = 0; i < n; ++i)
    {
      linear[i] = this->Motions[i].B;
      valid[i] = this->Motions[i].valid && !offSurface[i];
    }
    StrainRestLengths(this->Ring, x0, linear, valid);
    clock.Lap(&StepTimings::solve);
  }

  this->Fair(f1, x0, parallelFor);
  clock.Lap(&StepTimings::fairing);

  this->Change = MeshChanges();
  const RemeshingOptions& remeshing = options.remeshing;
  // Where the topology changed, the contour's slivers and the seams need a few iterations (with
  // or without remeshing elsewhere).
  // Not in a distributed run (ImportState): the mesh's changes are not distributed yet.
  const bool local = !this->Dist.Distributed();
  // The ids before a change (band flow's state goes by them), kept only where one can happen.
  const bool mayChange = local && (remeshing.topologyChange || remeshing.enabled);
  const std::vector<std::int64_t> ids = mayChange ? this->Attr.ids : std::vector<std::int64_t>();
  std::vector<char> active;
  bool changed = local && remeshing.topologyChange && this->Contour &&
    this->ChangeTopology(f1, parallelFor, active);
  if (changed || (local && remeshing.enabled && this->OutOfBand(f1)))
  {
    changed = changed
      ? this->RemeshAfterChange(f1, remeshing.initialIterations, std::move(active), parallelFor)
      : this->Remesh(
          f1, remeshing.stepIterations, Relaxation::Touched, std::move(active), parallelFor);
  }
  if (changed)
  {
    this->MeshChanged = true;
    const MeshRings old = std::move(this->Ring);
    this->DeriveConnectivity();
    CarryBandState(options, old, ids, this->Attr.ids, this->X, this->Ring, this->Motions);
  }
  clock.Lap(&StepTimings::remeshing);
}

void MeshTracker::Fair(
  const GridField& f1, const std::vector<Vec3>& before, const ParallelFor& parallelFor)
{
  const FairingOptions& fairing = this->Opt.fairing;
  if (fairing.iterations <= 0 || !(fairing.stiffness > 0.0))
  {
    return;
  }
  std::vector<double> strength(this->X.size());
  for (size_t i = 0; i < strength.size(); ++i)
  {
    const bool moving =
      this->Stat[i] != VertexStatus::OutsideGrid && this->Stat[i] != VertexStatus::Degenerate;
    const double s = fairing.adaptiveStiffness
      ? fairing.stiffness * (1.0 - std::clamp(this->Det[i], 0.0, 1.0))
      : fairing.stiffness;
    strength[i] = moving ? s : 0.0;
  }
  const std::vector<Vec3> unfaired = this->X;
  const ProjectionLimits fairingLimits = StepLimits(f1, fairing.projectionIterations);
  FairMesh(f1, this->Opt.iso, this->Ring, strength, fairing.iterations, fairing.projection,
    fairingLimits, this->X, parallelFor, this->Dist);
  if (this->Opt.velocity.method == VelocityMethod::BandFlow && this->Opt.band.fairingShare > 0.0)
  {
    BoundFairing(f1, this->Opt.iso, this->Ring, before, unfaired, this->Opt.band.fairingShare,
      fairingLimits, this->X, parallelFor, this->Dist);
  }
  for (size_t i = 0; i < this->X.size(); ++i)
  {
    this->FairDisp[i] =
      this->Dist.Owns(i) && this->X[i].allFinite() ? (this->X[i] - unfaired[i]).norm() : 0.0;
  }
}

}
