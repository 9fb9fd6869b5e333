// MeshTracker's remeshing and topology change (MeshTracker.h): the target length, the band
// test, the mesh packed with the tracker's per-vertex state for Remesh and ChangeTopology, and
// unpacked after; the connectivity derived from the mesh (at the start and after every change);
// and the state handed out and taken back by distributed tracking.
#include "MeshTracker.h"

#include "MeshQuality.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace surftrack
{
double MeshTracker::TargetLength(const GridField& field) const
{
  const double L = this->Opt.remeshing.targetEdgeLength;
  return L > 0.0 ? L : AutomaticEdgeLength(field.MeanSpacing());
}

std::size_t MeshTracker::VertexCap(const GridField& field) const
{
  double area = 0.0;
  for (const std::array<int, 3>& t : this->Tris)
  {
    const Vec3 n = (this->X[t[1]] - this->X[t[0]]).cross(this->X[t[2]] - this->X[t[0]]);
    area += n.allFinite() ? 0.5 * n.norm() : 0.0;
  }
  // An equilateral mesh of edge L has 2 / (sqrt(3) L^2) vertices per unit area.
  const double L = this->TargetLength(field);
  const double ideal = 2.0 * area / (std::sqrt(3.0) * L * L);
  return static_cast<std::size_t>(8.0 * std::max(static_cast<double>(this->X.size()), ideal));
}

bool MeshTracker::OutOfBand(const GridField& field) const
{
  const double L = this->TargetLength(field);
  const double low2 = std::pow(0.8 * L, 2), high2 = std::pow(4.0 / 3.0 * L, 2);
  const MeshRings& r = this->Ring;
  for (size_t i = 0; i + 1 < r.offsets.size(); ++i)
  {
    for (int k = r.offsets[i]; k < r.offsets[i + 1]; ++k)
    {
      const size_t j = static_cast<size_t>(r.neighbours[k]);
      if (j <= i || this->Stat[i] == VertexStatus::OutsideGrid ||
        this->Stat[j] == VertexStatus::OutsideGrid)
      {
        continue;
      }
      const double l2 = (this->X[i] - this->X[j]).squaredNorm();
      if (l2 < low2 || l2 > high2)
      {
        return true;
      }
    }
  }
  return false;
}

SurfaceMesh MeshTracker::Pack()
{
  // The mesh with the caller's attributes, then the tracker's own per-vertex state.
  SurfaceMesh m;
  const size_t n = this->X.size();
  m.points = std::move(this->X);
  m.triangles = std::move(this->Tris);
  m.pointChannels = std::move(this->Attr.point);
  m.cellChannels = std::move(this->Attr.cell);
  m.ids = std::move(this->Attr.ids);
  m.nextId = this->NextId;
  Channel velocity{ "Velocity", 3, ChannelMode::Linear, {} };
  Channel residual{ "Residual", 1, ChannelMode::Linear, std::move(this->Res) };
  Channel determinacy{ "Determinacy", 1, ChannelMode::Linear, std::move(this->Det) };
  Channel fairing{ "FairingDisplacement", 1, ChannelMode::Linear, std::move(this->FairDisp) };
  Channel status{ "Status", 1, ChannelMode::Nearest, {} };
  Channel rest{ "RestPosition", 3, ChannelMode::Linear, {} };
  m.locked.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    velocity.values.insert(velocity.values.end(), this->V[i].data(), this->V[i].data() + 3);
    const Vec3& r = this->Rest.size() == n ? this->Rest[i] : m.points[i];
    rest.values.insert(rest.values.end(), r.data(), r.data() + 3);
    status.values.push_back(static_cast<double>(this->Stat[i]));
    m.locked[i] = this->Stat[i] == VertexStatus::OutsideGrid || !m.points[i].allFinite();
  }
  for (Channel* c : { &velocity, &residual, &determinacy, &fairing, &status, &rest })
  {
    m.pointChannels.push_back(std::move(*c));
  }
  return m;
}

void MeshTracker::Unpack(SurfaceMesh&& m)
{
  const size_t nv = m.points.size();
  const size_t user = m.pointChannels.size() - 6;
  const std::vector<double>& v = m.pointChannels[user].values;
  this->V.resize(nv);
  for (size_t i = 0; i < nv; ++i)
  {
    this->V[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  }
  this->Res = std::move(m.pointChannels[user + 1].values);
  this->Det = std::move(m.pointChannels[user + 2].values);
  this->FairDisp = std::move(m.pointChannels[user + 3].values);
  const std::vector<double>& st = m.pointChannels[user + 4].values;
  const std::vector<double>& rest = m.pointChannels[user + 5].values;
  this->Rest.resize(nv);
  for (size_t i = 0; i < nv; ++i)
  {
    this->Rest[i] = Vec3(rest[3 * i], rest[3 * i + 1], rest[3 * i + 2]);
  }
  this->Stat.resize(nv);
  for (size_t i = 0; i < nv; ++i)
  {
    this->Stat[i] = static_cast<VertexStatus>(static_cast<int>(st[i]));
    if (i < m.unprojected.size() && m.unprojected[i] && this->Stat[i] != VertexStatus::OutsideGrid)
    {
      this->Stat[i] = VertexStatus::Degenerate; // no surface within reach of its new position
    }
  }
  m.pointChannels.resize(user);
  this->X = std::move(m.points);
  this->Tris = std::move(m.triangles);
  this->Attr.point = std::move(m.pointChannels);
  this->Attr.cell = std::move(m.cellChannels);
  this->Attr.ids = std::move(m.ids);
  this->NextId = m.nextId;
}

SurfaceCallbacks LevelSetSurface(const GridField& field, double iso, ProjectionLimits limits)
{
  SurfaceCallbacks surface;
  surface.project = [&field, iso, limits](Vec3& x) {
    Vec3 y = x;
    const ProjectionResult r =
      ProjectOntoLevelSet(field, iso, y, limits.iterations, limits.tolerance, limits.maxStep);
    if (!ReachedSurface(r, field, iso, y))
    {
      return false;
    }
    x = y;
    return true;
  };
  surface.normal = [&field](const Vec3& x, Vec3& normal) {
    Jet jet;
    if (!field.Evaluate(x, 1, jet) || !(jet.g.squaredNorm() > 0.0) || !jet.g.allFinite())
    {
      return false;
    }
    normal = jet.g.normalized();
    return true;
  };
  return surface;
}

bool MeshTracker::Remesh(const GridField& field, int iterations, Relaxation relaxation,
  std::vector<char> active, const ParallelFor& parallelFor)
{
  SurfaceMesh m = this->Pack();
  m.active = std::move(active);
  const SurfaceCallbacks surface =
    LevelSetSurface(field, this->Opt.iso, StepLimits(field, this->Opt.projection.iterations));
  RemeshOptions options;
  options.targetEdgeLength = this->TargetLength(field);
  options.iterations = iterations;
  options.relaxation = relaxation;
  options.maxVertices = this->MaxVertices;
  options.qualityAngle = this->Opt.remeshing.qualityAngle;
  options.maxIterations = this->Opt.remeshing.maxIterations;
  const RemeshCounts counts = surftrack::Remesh(m, options, surface, parallelFor);
  this->Unpack(std::move(m)); // unchanged when the remesher refused the input
  this->Change.splits += counts.splits;
  this->Change.collapses += counts.collapses;
  this->Change.flips += counts.flips;
  this->Change.cappedSplits += counts.cappedSplits;
  return counts.splits + counts.collapses + counts.flips > 0;
}

bool MeshTracker::RemeshAfterChange(
  const GridField& field, int iterations, std::vector<char> active, const ParallelFor& parallelFor)
{
  // The changed mesh, kept (a copy of the tracker's state as Remesh() packs it).
  SurfaceMesh changed = this->Pack();
  SurfaceMesh kept = changed;
  this->Unpack(std::move(changed));
  const MeshChanges counts = this->Change;
  const double cell = 2.0 * field.MeanSpacing();
  // The changed mesh's own pairs, counted only when a remeshed one has any (most events).
  std::size_t before = static_cast<std::size_t>(-1);
  const auto noWorse = [&]() {
    if (SelfIntersections(this->X, this->Tris, cell, 1).empty())
    {
      return true;
    }
    if (before == static_cast<std::size_t>(-1))
    {
      before = SelfIntersections(kept.points, kept.triangles, cell).size();
    }
    return SelfIntersections(this->X, this->Tris, cell, before + 1).size() <= before;
  };
  // initialIterations, else eventRetryIterations, else as many without relaxation (splits,
  // collapses and flips only: the relaxation is what twists a thin neck), else the changed mesh
  // as it is (its slivers are remeshed in the steps that follow).
  const int retry = std::clamp(this->Opt.remeshing.eventRetryIterations, 0, iterations);
  const std::pair<int, Relaxation> attempts[] = { { iterations, Relaxation::Touched },
    { retry, Relaxation::Touched }, { iterations, Relaxation::None } };
  for (const auto& attempt : attempts)
  {
    if (&attempt != attempts)
    {
      this->Unpack(SurfaceMesh(kept));
      this->Change = counts;
      ++this->Change.remeshRetries;
    }
    this->Remesh(field, attempt.first, attempt.second, active, parallelFor);
    if (noWorse())
    {
      return true; // the topology changed
    }
  }
  this->Unpack(std::move(kept));
  this->Change = counts;
  ++this->Change.remeshRetries;
  return true;
}

bool MeshTracker::ChangeTopology(
  const GridField& field, const ParallelFor& parallelFor, std::vector<char>& active)
{
  const std::int64_t firstNew = this->NextId;
  const size_t moving = static_cast<size_t>(std::count_if(this->Stat.begin(), this->Stat.end(),
    [](VertexStatus s) { return s == VertexStatus::Tracked || s == VertexStatus::Undetermined; }));
  if (2 * moving < this->Stat.size())
  {
    return false; // most vertices stopped: a mesh that is not being tracked is left as it is
  }
  TopologyOptions options;
  options.iso = this->Opt.iso;
  // A surface cell is uncovered only beyond the mesh's own spacing (a coarse input mesh covers
  // the surface between its vertices).
  const double h = field.MeanSpacing();
  options.coverage =
    std::max({ 2.0, this->TargetLength(field) / h + 1.0, 1.5 * this->StartEdge / h });
  SurfaceMesh m = this->Pack();
  const TopologyResult result =
    surftrack::ChangeTopology(m, field, options, this->Contour, this->Search, parallelFor);
  this->Unpack(std::move(m));
  for (size_t i = 0; i < this->X.size(); ++i)
  {
    if (this->Attr.ids[i] >= firstNew)
    {
      this->Stat[i] = VertexStatus::Tracked; // on the field's contour
    }
  }
  this->Change.topologyEvents += result.regions;
  this->Change.detections = { { result.offSurface, result.uncovered } };
  this->Change.globalReplacements += result.globalReplacements;
  active = result.active;
  return result.Changed();
}

void MeshTracker::DeriveConnectivity()
{
  this->Ring = BuildRings(this->X, this->Tris);
  if (this->Rest.size() == this->X.size())
  {
    // Where the rest positions are far from the current lengths (a contour patch of a topology
    // change, whose closest old points may lie on either side of a fuse), the current length.
    for (size_t i = 0; i + 1 < this->Ring.offsets.size(); ++i)
    {
      for (int k = this->Ring.offsets[i]; k < this->Ring.offsets[i + 1]; ++k)
      {
        const double rest = (this->Rest[i] - this->Rest[this->Ring.neighbours[k]]).norm();
        double& length = this->Ring.restLengths[k];
        length = rest >= 0.5 * length && rest <= 2.0 * length ? rest : length;
      }
    }
  }
  this->Near = Neighbourhoods();
  if (this->Opt.velocity.method == VelocityMethod::RigidCompletion ||
    this->Opt.velocity.method == VelocityMethod::BandFlow)
  {
    double radius = this->Opt.rigid.neighbourhoodRadius * this->Length;
    if (this->Opt.velocity.method == VelocityMethod::BandFlow && this->Opt.band.maxRadius > 0.0)
    {
      radius = std::min(radius, this->Opt.band.maxRadius * this->Cell);
    }
    this->Near = MaterialNeighbourhoods(this->X, radius, this->Search);
  }
}

void MeshTracker::ExportState(TrackerState& state)
{
  state.X = std::move(this->X);
  state.V = std::move(this->V);
  state.Res = std::move(this->Res);
  state.Det = std::move(this->Det);
  state.FairDisp = std::move(this->FairDisp);
  state.Stat = std::move(this->Stat);
  state.Ring = std::move(this->Ring);
  state.Near = std::move(this->Near);
  state.Motions = std::move(this->Motions);
  *this = MeshTracker();
}

void MeshTracker::ImportState(TrackerState state, std::vector<std::array<int, 3>> triangles,
  const TrackerOptions& options, double length, Distribution distribution)
{
  this->Opt = options;
  this->Length = length;
  this->Dist = std::move(distribution);
  this->X = std::move(state.X);
  this->V = std::move(state.V);
  this->Res = std::move(state.Res);
  this->Det = std::move(state.Det);
  this->FairDisp = std::move(state.FairDisp);
  this->Stat = std::move(state.Stat);
  this->Ring = std::move(state.Ring);
  this->Near = std::move(state.Near);
  this->Motions = std::move(state.Motions);
  this->Tris = std::move(triangles);
}
}
