// Remesh (Filters/Core/Remesh.h) on a tilted plane, where every rule can be checked exactly:
//  - a patch of stretched, jittered triangles needs splits, collapses and flips;
//  - a function linear in the position (and texture coordinates, which are linear too) stays
//    exactly linear through all of them and through relaxation (to round-off);
//  - labels are never blended, and stay on their side of the line that separates them;
//  - cell arrays are carried (categorical ones never blended, their border kept);
//  - persistent ids: kept vertices keep theirs, new ones get fresh ids, none is reused;
//  - locked vertices stay; the boundary keeps its shape; bad and non-manifold input.
#include "CoreTestUtilities.h"
#include "Remesh.h"

#include <algorithm>
#include <cstdio>
#include <set>

using surftrack::Channel;
using surftrack::ChannelMode;
using surftrack::SurfaceMesh;
using surftrack::Vec3;
using surftrack_test::Check;
using surftrack_test::CheckSmall;

namespace
{
// The plane z = 0.3 x + 0.2 y + 0.1, with its exact projection and normal.
const Vec3 PlaneNormal = Vec3(-0.3, -0.2, 1.0).normalized();
double PlaneDistance(const Vec3& x)
{
  return PlaneNormal.dot(x - Vec3(0.0, 0.0, 0.1));
}
surftrack::SurfaceCallbacks Plane()
{
  surftrack::SurfaceCallbacks s;
  s.project = [](Vec3& x) {
    x -= PlaneDistance(x) * PlaneNormal;
    return true;
  };
  s.normal = [](const Vec3&, Vec3& n) {
    n = PlaneNormal;
    return true;
  };
  return s;
}

double Linear(const Vec3& x)
{
  return 2.0 * x[0] - 3.0 * x[1] + 0.5 * x[2] + 1.0;
}

// A 4 x 1 patch on the plane, 9 x 11 points: edges of 0.5 along x and 0.1 along y against a
// target of 0.25 (so both splits and collapses are needed), interior points jittered.
SurfaceMesh Patch()
{
  SurfaceMesh m;
  const int nx = 9, ny = 11;
  unsigned seed = 12345u;
  const auto rnd = [&seed]() {
    seed = seed * 1103515245u + 12345u;
    return ((seed >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      double x = 4.0 * i / (nx - 1), y = 1.0 * j / (ny - 1);
      if (i > 0 && i < nx - 1 && j > 0 && j < ny - 1)
      {
        x += 0.2 * rnd();
        y += 0.04 * rnd();
      }
      m.points.emplace_back(x, y, 0.3 * x + 0.2 * y + 0.1);
    }
  }
  for (int j = 0; j + 1 < ny; ++j)
  {
    for (int i = 0; i + 1 < nx; ++i)
    {
      const int a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      m.triangles.push_back({ { a, b, d } });
      m.triangles.push_back({ { a, d, c } });
    }
  }
  Channel u{ "u", 1, ChannelMode::Linear, {} }, uv{ "uv", 2, ChannelMode::Linear, {} };
  Channel label{ "label", 1, ChannelMode::Nearest, {} };
  for (const Vec3& p : m.points)
  {
    u.values.push_back(Linear(p));
    uv.values.push_back(0.25 * p[0]);
    uv.values.push_back(p[1]);
    label.values.push_back(p[0] < 1.9 ? 3.0 : 7.0);
  }
  m.pointChannels = { u, uv, label };
  Channel region{ "region", 1, ChannelMode::Nearest, {} },
    density{ "density", 1, ChannelMode::Linear, {} };
  for (const auto& t : m.triangles)
  {
    const double cx = (m.points[t[0]][0] + m.points[t[1]][0] + m.points[t[2]][0]) / 3.0;
    region.values.push_back(cx < 2.0 ? 1.0 : 2.0);
    density.values.push_back(1.0 + cx);
  }
  m.cellChannels = { region, density };
  return m;
}

void TestPlane()
{
  SurfaceMesh m = Patch();
  const size_t n0 = m.points.size();
  m.locked.assign(n0, 0);
  const int lockedVertex = 4 * 9 + 4; // an interior vertex in the middle
  m.locked[lockedVertex] = 1;
  const Vec3 lockedAt = m.points[lockedVertex];
  surftrack::RemeshOptions o;
  o.targetEdgeLength = 0.25;
  const surftrack::RemeshCounts c = surftrack::Remesh(m, o, Plane());
  std::printf("plane: %zu -> %zu vertices, %zu triangles; %ld splits, %ld collapses, %ld flips\n",
    n0, m.points.size(), m.triangles.size(), c.splits, c.collapses, c.flips);
  Check(c.error.empty(), "no error");
  Check(c.splits > 0 && c.collapses > 0 && c.flips > 0, "every operation exercised");
  Check(c.projectionFailures == 0, "every projection succeeded");

  double worstLinear = 0.0, worstUV = 0.0, worstPlane = 0.0;
  int wrongLabels = 0, blended = 0;
  double lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
  for (size_t i = 0; i < m.points.size(); ++i)
  {
    const Vec3& p = m.points[i];
    worstLinear = std::max(worstLinear, std::abs(m.pointChannels[0].values[i] - Linear(p)));
    worstUV = std::max(worstUV, std::abs(m.pointChannels[1].values[2 * i] - 0.25 * p[0]));
    worstUV = std::max(worstUV, std::abs(m.pointChannels[1].values[2 * i + 1] - p[1]));
    worstPlane = std::max(worstPlane, std::abs(PlaneDistance(p)));
    const double label = m.pointChannels[2].values[i];
    blended += label != 3.0 && label != 7.0;
    // Away from the border x = 1.9 (farther than one target length) a label is never wrong.
    wrongLabels += std::abs(p[0] - 1.9) > 0.25 && label != (p[0] < 1.9 ? 3.0 : 7.0);
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  CheckSmall(worstLinear, 1e-12, "a linear function stays linear");
  CheckSmall(worstUV, 1e-13, "texture coordinates stay attached");
  CheckSmall(worstPlane, 1e-13, "vertices on the surface");
  Check(blended == 0, "labels never blended", blended, 0);
  Check(wrongLabels == 0, "labels stay on their side", wrongLabels, 0);
  CheckSmall(lo[0], 1e-14, "boundary kept (x min)");
  CheckSmall(hi[0] - 4.0, 1e-14, "boundary kept (x max)");
  CheckSmall(lo[1], 1e-14, "boundary kept (y min)");
  CheckSmall(hi[1] - 1.0, 1e-14, "boundary kept (y max)");

  // Cell arrays: one value per triangle; categorical ones are never blended, and their border
  // x = 2 (an edge line of the input) survives: no triangle straddles it.
  Check(m.cellChannels[0].values.size() == m.triangles.size(), "cell channel sized");
  int badRegion = 0, straddling = 0;
  double dlo = 1e9, dhi = -1e9;
  for (size_t f = 0; f < m.triangles.size(); ++f)
  {
    const double r = m.cellChannels[0].values[f];
    badRegion += r != 1.0 && r != 2.0;
    double xmin = 1e9, xmax = -1e9;
    for (int k = 0; k < 3; ++k)
    {
      xmin = std::min(xmin, m.points[m.triangles[f][k]][0]);
      xmax = std::max(xmax, m.points[m.triangles[f][k]][0]);
    }
    straddling += xmin < 2.0 - 1e-9 && xmax > 2.0 + 1e-9;
    badRegion += (r == 1.0 && xmin > 2.0 - 1e-9 && xmax > 2.0 + 1e-9) ||
      (r == 2.0 && xmax < 2.0 + 1e-9 && xmin < 2.0 - 1e-9);
    dlo = std::min(dlo, m.cellChannels[1].values[f]);
    dhi = std::max(dhi, m.cellChannels[1].values[f]);
  }
  Check(badRegion == 0, "categorical cell values never blended, on their side", badRegion, 0);
  Check(dlo >= 1.0 - 1e-12 && dhi <= 5.0 + 1e-12, "linear cell values within the input's range");

  // Ids: unique; the input's were 0..n0-1, new ones are fresh and below nextId.
  std::set<std::int64_t> ids(m.ids.begin(), m.ids.end());
  Check(ids.size() == m.ids.size(), "ids unique");
  Check(*ids.rbegin() < m.nextId, "nextId above every id");
  Check(m.nextId == static_cast<std::int64_t>(n0) + c.splits, "one fresh id per split");
  const auto at = std::find(m.ids.begin(), m.ids.end(), lockedVertex);
  Check(at != m.ids.end(), "a locked vertex survives");
  if (at != m.ids.end())
  {
    const size_t i = static_cast<size_t>(at - m.ids.begin());
    Check(m.points[i] == lockedAt && m.locked[i], "a locked vertex stays where it was");
  }

  // A second call continues the ids: nothing reused.
  const std::int64_t next = m.nextId;
  for (Vec3& p : m.points)
  {
    p[0] *= 1.5; // stretch: more splits
  }
  m.pointChannels.clear();
  const surftrack::RemeshCounts c2 = surftrack::Remesh(m, o, Plane());
  // Every id is either kept from before the call or fresh (from the old nextId on, one per
  // split, some of them collapsed again); an id that was gone before the call never comes back.
  int fresh = 0, reused = 0;
  for (const std::int64_t id : m.ids)
  {
    fresh += id >= next;
    reused += id < next && !ids.count(id);
  }
  std::set<std::int64_t> ids2(m.ids.begin(), m.ids.end());
  Check(c2.splits > 0 && fresh > 0 && fresh <= c2.splits && m.nextId == next + c2.splits,
    "second call: a fresh id per split", fresh, static_cast<double>(c2.splits));
  Check(reused == 0 && ids2.size() == m.ids.size(), "second call: no id reused", reused, 0);
}

void TestBadInput()
{
  SurfaceMesh m = Patch();
  m.triangles[3][1] = 10000;
  const SurfaceMesh before = m;
  surftrack::RemeshOptions o;
  o.targetEdgeLength = 0.25;
  surftrack::RemeshCounts c = surftrack::Remesh(m, o, Plane());
  Check(!c.error.empty() && m.points == before.points && m.triangles == before.triangles,
    "an index out of range: an error, mesh unchanged");
  m = Patch();
  m.pointChannels[1].values.pop_back();
  c = surftrack::Remesh(m, o, Plane());
  Check(!c.error.empty(), "a channel of the wrong size: an error");
  m = Patch();
  o.targetEdgeLength = 0.0;
  c = surftrack::Remesh(m, o, Plane());
  Check(!c.error.empty(), "target length 0: an error");
  o.targetEdgeLength = 0.25;
  m = Patch();
  m.points[7][2] = NAN;
  c = surftrack::Remesh(m, o, Plane());
  Check(!c.error.empty(), "a non-finite point: an error");

  // Three triangles on one edge (a non-manifold edge) and a degenerate triangle: the mesh is
  // made manifold by copying vertices, and the degenerate triangle dropped.
  SurfaceMesh fin;
  fin.points = { Vec3(0, 0, 0.1), Vec3(1, 0, 0.4), Vec3(0.5, 1, 0.45), Vec3(0.5, -1, 0.05),
    Vec3(0.5, 0.2, 0.29) };
  fin.triangles = { { { 0, 1, 2 } }, { { 1, 0, 3 } }, { { 0, 1, 4 } }, { { 2, 2, 3 } } };
  o.iterations = 2;
  c = surftrack::Remesh(fin, o, Plane());
  Check(c.error.empty() && c.duplicatedVertices == 3 && c.droppedTriangles == 1,
    "non-manifold edge: copies, degenerate triangle: dropped", c.duplicatedVertices, 3);
  std::set<std::int64_t> ids(fin.ids.begin(), fin.ids.end());
  Check(ids.size() == fin.ids.size(), "copies get ids of their own");
}
}

int main()
{
  TestPlane();
  TestBadInput();
  return surftrack_test::Finish("TestCoreRemesh");
}
