// Topology change (Filters/Core/Topology.h), then remeshing of the seam, as the tracker does it,
// on meshes whose topology is wrong for the field near the plane x = 0 between two balls and
// right elsewhere (remeshed Flying Edges contours of analytic fields on a 64 x 40 x 40 grid; the
// metaball field is the sum of two balls' terms, the "separate" field their maximum, which has
// the same surface away from the middle):
//  - fuse: each ball's own sphere (two interpenetrating meshes) where the field has one blob;
//  - part: the fused blob where the separate field has two spheres 1.3 cells apart;
//  - agree: the field's own surface: nothing may change.
// After the change: the mesh's components are the field's, it has no self-intersection, every
// vertex is on the surface, the field's contour is covered, the triangles are good (min-angle 1st
// percentile >= 20 degrees, edge p99/p1 <= 4), labels (the ball, a Nearest channel) are never
// blended and stay on their side of the plane between the balls, a linear function (a Linear
// channel) is exact where the mesh was not touched and is the old mesh's value at the closest
// point on the new vertices, and the new vertices have fresh ids.
#include "CoreTestUtilities.h"
#include "MeshQuality.h"
#include "Projection.h"
#include "Remesh.h"
#include "Seams.h"
#include "SurfaceTrackerRemeshing.h"
#include "Topology.h"

#include <cstdio>
#include <numeric>
#include <set>
#include <unordered_map>

using surftrack::GridField;
using surftrack::Vec3;
using surftrack::adapter::ContourRegion; // the VTK adapter's region contour
using surftrack_test::Check;

namespace
{
// Two balls of radius 1 at (-a, 0, 0) and (a, 0, 0), threshold 0.3 (surface f = 0): the
// metaballs' sum (they fuse for a < 0.685), one of them alone (which = 0 or 1), or the maximum of
// the two (the separate spheres of radius 0.575).
enum class Field
{
  Sum,
  Left,
  Right,
  Max
};
double Balls(const Vec3& x, double a, Field which)
{
  double term[2];
  for (int b = 0; b < 2; ++b)
  {
    const double r2 = (x - Vec3(b ? a : -a, 0.0, 0.0)).squaredNorm();
    term[b] = r2 < 1.0 ? std::pow(1.0 - r2, 3) : 0.0;
  }
  switch (which)
  {
    case Field::Sum:
      return term[0] + term[1] - 0.3;
    case Field::Left:
      return term[0] - 0.3;
    case Field::Right:
      return term[1] - 0.3;
    default:
      return std::max(term[0], term[1]) - 0.3;
  }
}

GridField Sample(double a, Field which)
{
  const std::array<int, 3> dims{ { 64, 40, 40 } };
  const double h = 4.4 / 63.0;
  const Vec3 origin(-2.2, -0.5 * 39 * h, -0.5 * 39 * h);
  std::vector<double> values;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i)
        values.push_back(Balls(origin + h * Vec3(i, j, k), a, which));
  return GridField(dims, origin, Vec3::Constant(h), std::move(values));
}

// The remeshed contour of one field, labelled by ball (x > 0 for the Sum) and painted with u.
surftrack::SurfaceMesh Remeshed(double a, Field which)
{
  const GridField field = Sample(a, which);
  surftrack::SurfaceMesh m;
  const auto& d = field.Dimensions();
  ContourRegion(field, 0.0, { { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 } }, m.points, m.triangles);
  surftrack::RemeshOptions o;
  o.targetEdgeLength = field.MeanSpacing();
  surftrack::Remesh(m, o, surftrack_test::LevelSetSurface(field));
  surftrack::Channel ball{ "ball", 1, surftrack::ChannelMode::Nearest, {} };
  surftrack::Channel u{ "u", 1, surftrack::ChannelMode::Linear, {} };
  for (const Vec3& p : m.points)
  {
    ball.values.push_back(which == Field::Sum ? (p[0] > 0.0) : (which == Field::Right));
    u.values.push_back(p[0] + 2.0 * p[1] - p[2]);
  }
  m.pointChannels = { ball, u };
  return m;
}

// The mesh: the Sum's contour, or the two balls' own spheres in one mesh.
surftrack::SurfaceMesh Start(double a, bool spheres)
{
  if (!spheres)
  {
    return Remeshed(a, Field::Sum);
  }
  surftrack::SurfaceMesh m = Remeshed(a, Field::Left);
  const surftrack::SurfaceMesh r = Remeshed(a, Field::Right);
  const int offset = static_cast<int>(m.points.size());
  m.points.insert(m.points.end(), r.points.begin(), r.points.end());
  for (std::array<int, 3> t : r.triangles)
  {
    m.triangles.push_back({ { t[0] + offset, t[1] + offset, t[2] + offset } });
  }
  for (int c = 0; c < 2; ++c)
  {
    m.pointChannels[c].values.insert(m.pointChannels[c].values.end(),
      r.pointChannels[c].values.begin(), r.pointChannels[c].values.end());
  }
  // Per-vertex flags are #V or empty: the right sphere's follow the left's.
  m.locked.insert(m.locked.end(), r.locked.begin(), r.locked.end());
  m.unprojected.insert(m.unprojected.end(), r.unprojected.begin(), r.unprojected.end());
  m.ids.clear();
  m.nextId = 0;
  return m;
}

surftrack::PointQuery Exhaustive(const std::vector<Vec3>& p)
{
  return surftrack::ExhaustiveSearch(p);
}

void Run(const char* name, double a, bool spheres, Field fieldKind, bool expectChange)
{
  surftrack::SurfaceMesh m = Start(a, spheres);
  if (m.ids.empty())
  {
    m.ids.resize(m.points.size());
    std::iota(m.ids.begin(), m.ids.end(), std::int64_t(0));
    m.nextId = static_cast<std::int64_t>(m.points.size());
  }
  const surftrack::SurfaceMesh old = m;
  const std::vector<Vec3>& given = old.points;
  std::unordered_map<std::int64_t, size_t> givenOf;
  for (size_t i = 0; i < old.ids.size(); ++i)
  {
    givenOf[old.ids[i]] = i;
  }
  const GridField field = Sample(a, fieldKind);
  const double h = field.MeanSpacing();
  const size_t before = m.points.size();
  const std::int64_t firstNew = m.nextId;
  surftrack::TopologyOptions options;
  const surftrack::TopologyResult r =
    surftrack::ChangeTopology(m, field, options, ContourRegion, Exhaustive);
  // A new vertex's Linear value is the old mesh's at the closest point: exact for u linear.
  double worstTransfer = 0.0;
  for (size_t i = 0; i < m.points.size(); ++i)
  {
    if (m.ids[i] < firstNew)
    {
      continue;
    }
    double best = 1e300, value = 0.0;
    for (const auto& t : old.triangles)
    {
      std::array<double, 3> w;
      const double d = surftrack::ClosestOnTriangle(
        m.points[i], old.points[t[0]], old.points[t[1]], old.points[t[2]], w);
      if (d < best)
      {
        best = d;
        value = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          value += w[k] * old.pointChannels[1].values[t[k]];
        }
      }
    }
    worstTransfer = std::max(worstTransfer, std::abs(m.pointChannels[1].values[i] - value));
  }
  surftrack::RemeshOptions ro;
  ro.targetEdgeLength = h;
  ro.relaxation = surftrack::Relaxation::Touched;
  m.active = r.active;
  const surftrack::RemeshCounts rc =
    surftrack::Remesh(m, ro, surftrack_test::LevelSetSurface(field));

  std::vector<Vec3> cp;
  std::vector<std::array<int, 3>> ct;
  const auto& d = field.Dimensions();
  ContourRegion(field, 0.0, { { 0, d[0] - 1, 0, d[1] - 1, 0, d[2] - 1 } }, cp, ct);
  const int components = surftrack::CountComponents(m.points.size(), m.triangles);
  const int fieldComponents = surftrack::CountComponents(cp.size(), ct);
  const auto crossings = surftrack::SelfIntersections(m.points, m.triangles, 2.0 * h);
  const surftrack::MeshQuality q = surftrack::MeasureQuality(m.points, m.triangles);
  double worstLevel = 0.0, worstLinear = 0.0, worstKept = 0.0;
  int blended = 0, wrongSide = 0, fresh = 0;
  for (size_t i = 0; i < m.points.size(); ++i)
  {
    const Vec3& p = m.points[i];
    surftrack::Jet jet;
    field.Evaluate(p, 1, jet);
    worstLevel = std::max(worstLevel, std::abs(jet.f) / jet.g.norm());
    const double ball = m.pointChannels[0].values[i];
    blended += ball != 0.0 && ball != 1.0;
    wrongSide += std::abs(p[0]) > 2.0 * h && ball != (p[0] > 0.0 ? 1.0 : 0.0);
    const double e = std::abs(m.pointChannels[1].values[i] - (p[0] + 2.0 * p[1] - p[2]));
    worstLinear = std::max(worstLinear, e);
    fresh += m.ids[i] >= firstNew;
    const auto kept = givenOf.find(m.ids[i]); // ids are persistent, not indices
    if (m.ids[i] < firstNew && kept != givenOf.end() && m.points[i] == given[kept->second])
    {
      worstKept = std::max(worstKept, e); // a vertex the change did not touch
    }
  }
  // Coverage: every contour vertex within a cell of a mesh vertex (a lower bound on coverage).
  size_t covered = 0;
  const surftrack::PointQuery near = surftrack::ExhaustiveSearch(m.points);
  std::vector<int> ids;
  for (const Vec3& p : cp)
  {
    near(p, h, ids);
    covered += !ids.empty();
  }
  std::set<std::int64_t> unique(m.ids.begin(), m.ids.end());
  std::printf(
    "%s: %zu -> %zu vertices; %ld regions, %ld global, %ld removed triangles, %ld new "
    "vertices; remesh %ld/%ld/%ld; components %d (field %d), %zu self-intersections, "
    "min-angle p1 %.1f, edge p99/p1 %.2f, off the surface %.2e cells, coverage %.2f %%, "
    "labels: %d blended, %d on the wrong side; linear function off by %.2f cells where carried "
    "across (%.1e from the closest old point), %.1e where untouched\n",
    name, before, m.points.size(), r.regions, r.globalReplacements, r.removedTriangles,
    r.newVertices, rc.splits, rc.collapses, rc.flips, components, fieldComponents, crossings.size(),
    q.minAngleP1, q.edgeP99 / q.edgeP1, worstLevel / h, 100.0 * covered / cp.size(), blended,
    wrongSide, worstLinear / h, worstTransfer, worstKept);
  Check(r.Changed() == expectChange, "a change exactly where the topology is wrong");
  Check(r.globalReplacements == 0, "no global fallback");
  Check(components == fieldComponents, "the field's components", components, fieldComponents);
  Check(crossings.empty(), "no self-intersections", static_cast<double>(crossings.size()), 0);
  Check(worstLevel <= 1e-6 * h, "every vertex on the surface", worstLevel / h, 1e-6);
  Check(covered >= 0.995 * cp.size(), "the contour covered", covered, 0.995 * cp.size());
  Check(q.minAngleP1 >= 20.0, "min-angle p1 >= 20 degrees", q.minAngleP1, 20.0);
  Check(q.edgeP99 / q.edgeP1 <= 4.0, "edge p99/p1 <= 4", q.edgeP99 / q.edgeP1, 4.0);
  Check(blended == 0, "labels never blended", blended, 0);
  Check(wrongSide == 0, "labels on their ball's side", wrongSide, 0);
  Check(
    worstKept <= 1e-13, "a linear function exact where the mesh was not touched", worstKept, 1e-13);
  Check(worstTransfer <= 1e-12, "a new vertex's value: the old mesh's at the closest point",
    worstTransfer, 1e-12);
  Check(unique.size() == m.ids.size(), "ids unique");
  Check(!expectChange || fresh > 0, "new vertices have fresh ids");
}
}

int main()
{
  Run("fuse", 0.5, true, Field::Sum, true);
  Run("part", 0.62, false, Field::Max, true);
  Run("agree", 0.5, false, Field::Sum, false);
  return surftrack_test::Finish("TestCoreTopology");
}
