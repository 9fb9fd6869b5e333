#include "Topology.h"

#include "Seams.h"
#include "TopologyRegions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

namespace surftrack
{
namespace
{
using Triangle = std::array<int, 3>;
using namespace topology;

Vec3 Normal(const std::vector<Vec3>& p, const Triangle& t)
{
  return (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
}

// +1 when the triangles' normals mostly point along grad f, -1 against it, 0 when undecided.
int OrientationSign(const std::vector<Vec3>& p, const std::vector<Triangle>& tris,
  const std::vector<int>& which, const GridField& field)
{
  long along = 0;
  Jet jet;
  for (const int f : which)
  {
    const Triangle& t = tris[f];
    if (field.Evaluate((p[t[0]] + p[t[1]] + p[t[2]]) / 3.0, 1, jet))
    {
      const double d = Normal(p, t).dot(jet.g);
      along += (d > 0.0) - (d < 0.0);
    }
  }
  return (along > 0) - (along < 0);
}

// The mesh replaced in the region by the field's contour (steps 3-5), or the whole mesh (global).
class Replacement
{
public:
  Replacement(const SurfaceMesh& mesh, const GridField& field, const TopologyOptions& options,
    const RegionContour& contour, const NeighbourSearch& search)
    : M(mesh)
    , Field(field)
    , Opt(options)
    , Contour(contour)
    , Search(search)
  {
  }
  /// label: the region's group per block (-1 outside). False when the seams do not match (the
  /// result is then untouched).
  bool Apply(const Blocks& blocks, const std::vector<int>& label, int groups, bool global,
    SurfaceMesh& out, TopologyResult& result);

private:
  bool Closest(const Vec3& x, int& triangle, std::array<double, 3>& w);

  const SurfaceMesh& M;
  const GridField& Field;
  const TopologyOptions& Opt;
  const RegionContour& Contour;
  const NeighbourSearch& Search;
  // The old mesh's points (finite ones) for closest-point queries, and each vertex's triangles.
  PointQuery Query;
  std::vector<int> QueryIndex, Offsets, Incident;
  std::vector<char> Marked; // per old vertex: its triangles were looked at in this query
};

bool Replacement::Closest(const Vec3& x, int& triangle, std::array<double, 3>& w)
{
  if (!this->Query)
  {
    std::vector<Vec3> finite;
    for (size_t i = 0; i < this->M.points.size(); ++i)
    {
      if (this->M.points[i].allFinite())
      {
        finite.push_back(this->M.points[i]);
        this->QueryIndex.push_back(static_cast<int>(i));
      }
    }
    this->Query = this->Search(finite);
    this->Offsets.assign(this->M.points.size() + 1, 0);
    for (const Triangle& t : this->M.triangles)
    {
      for (const int v : t)
      {
        ++this->Offsets[v + 1];
      }
    }
    std::partial_sum(this->Offsets.begin(), this->Offsets.end(), this->Offsets.begin());
    this->Marked.assign(this->M.points.size(), 0);
    this->Incident.resize(this->Offsets.back());
    std::vector<int> fill(this->Offsets.begin(), this->Offsets.end() - 1);
    for (size_t f = 0; f < this->M.triangles.size(); ++f)
    {
      for (const int v : this->M.triangles[f])
      {
        this->Incident[fill[v]++] = static_cast<int>(f);
      }
    }
  }
  std::vector<int> ids;
  double best = std::numeric_limits<double>::max();
  triangle = -1;
  const double width = this->Field.MeanSpacing() * this->Field.Dimensions()[0];
  for (double radius = 2.0 * this->Field.MeanSpacing(); triangle < 0 && radius < 4.0 * width;
       radius *= 2.0)
  {
    this->Query(x, radius, ids);
    // Each triangle once (at the first of its corners found): a repeat has the same distance,
    // and only a strictly closer triangle replaces the best, so the answer is the same.
    const auto repeat = [&](int f, int corner) {
      for (const int c : this->M.triangles[f])
      {
        if (c != corner && this->Marked[c])
        {
          return true;
        }
      }
      return false;
    };
    for (const int q : ids)
    {
      const int v = this->QueryIndex[q];
      for (int k = this->Offsets[v]; k < this->Offsets[v + 1]; ++k)
      {
        if (repeat(this->Incident[k], v))
        {
          continue;
        }
        const Triangle& t = this->M.triangles[this->Incident[k]];
        std::array<double, 3> wk;
        const double d = ClosestOnTriangle(
          x, this->M.points[t[0]], this->M.points[t[1]], this->M.points[t[2]], wk);
        if (d < best)
        {
          best = d;
          triangle = this->Incident[k];
          w = wk;
        }
      }
      this->Marked[v] = 1;
    }
    for (const int q : ids)
    {
      this->Marked[this->QueryIndex[q]] = 0;
    }
  }
  return triangle >= 0;
}

bool Replacement::Apply(const Blocks& blocks, const std::vector<int>& label, int groups,
  bool global, SurfaceMesh& out, TopologyResult& result)
{
  const SurfaceMesh& m = this->M;
  const double h = this->Field.MeanSpacing();
  const auto group = [&](const Vec3& x) {
    const long b = x.allFinite() ? blocks.Block(x) : -1;
    return b < 0 ? -1 : label[b];
  };
  // The contour of each group's box, where it lies half a cell inside the group. A group where
  // the field has no surface is left as it is: there is nothing to put in the mesh's place
  // (a constant field, an iso value out of the field's range).
  std::vector<Vec3> patchPoints;
  std::vector<Triangle> patch;
  std::vector<char> replaced(groups, 0);
  // A distributed run's part: a group with a locked vertex (a ghost or next to one), or whose
  // contour's box leaves the field's window, is left as it is.
  const std::array<int, 6>& allowed = this->Opt.allowed;
  const bool part = TopologyOptions::IsSet(allowed);
  std::vector<char> lockedGroup(groups, 0);
  for (size_t v = 0; part && v < m.locked.size(); ++v)
  {
    const int g = m.locked[v] ? group(m.points[v]) : -1;
    if (g >= 0)
    {
      lockedGroup[g] = 1;
    }
  }
  for (int g = 0; g < groups; ++g)
  {
    const size_t before = patch.size();
    std::array<int, 6> extent{ { 0, blocks.Cells[0], 0, blocks.Cells[1], 0, blocks.Cells[2] } };
    if (!global)
    {
      extent = blocks.Extent([&](std::size_t b) { return label[b] == g; });
    }
    bool outside = false;
    for (int a = 0; a < 3 && part; ++a)
    {
      outside = outside || extent[2 * a] < allowed[2 * a] || extent[2 * a + 1] > allowed[2 * a + 1];
    }
    if (part && (outside || lockedGroup[g]))
    {
      ++result.skipped;
      result.skippedExtents.push_back(extent);
      continue;
    }
    std::vector<Vec3> p;
    std::vector<Triangle> t;
    this->Contour(this->Field, this->Opt.iso, extent, p, t);
    for (Vec3& x : p)
    {
      // Onto the grid: a contour point on a face may lie just beyond it (single precision), and
      // a vertex outside the grid would stop there (OUTSIDE_GRID).
      const Vec3 top = blocks.Origin +
        blocks.Spacing.cwiseProduct(Vec3(blocks.Cells[0], blocks.Cells[1], blocks.Cells[2]));
      x = x.cwiseMax(blocks.Origin).cwiseMin(top);
    }
    std::vector<int> index(p.size(), -2); // -2 unknown, -1 outside, else the patch index
    const auto inside = [&](int v) {
      if (index[v] == -2)
      {
        // Half a cell inside the group; beyond the grid's faces is not outside it (there the
        // contour ends on the face, as the mesh does).
        const auto within = [&](const Vec3& x) {
          const long b = blocks.Block(x);
          return b < 0 || label[b] == g;
        };
        bool in = global || group(p[v]) == g;
        for (int a = 0; a < 3 && in && !global; ++a)
        {
          Vec3 e = Vec3::Zero();
          e[a] = 0.5 * h;
          in = within(p[v] + e) && within(p[v] - e);
        }
        index[v] = in ? -3 : -1;
      }
      return index[v] != -1;
    };
    for (const Triangle& tri : t)
    {
      if (!inside(tri[0]) || !inside(tri[1]) || !inside(tri[2]))
      {
        continue;
      }
      Triangle q;
      for (int k = 0; k < 3; ++k)
      {
        if (index[tri[k]] < 0)
        {
          index[tri[k]] = static_cast<int>(patchPoints.size());
          patchPoints.push_back(p[tri[k]]);
        }
        q[k] = index[tri[k]];
      }
      patch.push_back(q);
    }
    replaced[g] = patch.size() > before;
  }
  if (std::find(replaced.begin(), replaced.end(), 1) == replaced.end())
  {
    return true; // no change (out untouched, result counts nothing)
  }
  // Old triangles with a vertex in a replaced group go.
  std::vector<int> kept, all(m.triangles.size());
  std::iota(all.begin(), all.end(), 0);
  const auto replacing = [&](const Vec3& x) {
    const int g = group(x);
    return g >= 0 && replaced[g];
  };
  for (size_t f = 0; f < m.triangles.size() && !global; ++f)
  {
    const Triangle& t = m.triangles[f];
    if (!replacing(m.points[t[0]]) && !replacing(m.points[t[1]]) && !replacing(m.points[t[2]]))
    {
      kept.push_back(static_cast<int>(f));
    }
  }
  // The contour oriented as the old mesh.
  std::vector<int> patchAll(patch.size());
  std::iota(patchAll.begin(), patchAll.end(), 0);
  if (OrientationSign(m.points, m.triangles, all, this->Field) *
      OrientationSign(patchPoints, patch, patchAll, this->Field) <
    0)
  {
    for (Triangle& t : patch)
    {
      std::swap(t[1], t[2]);
    }
  }

  // One numbering: the old vertices still used, then the contour's.
  std::vector<int> oldIndex(m.points.size(), -1), oldOf;
  std::vector<Triangle> tris;
  for (const int f : kept)
  {
    Triangle t = m.triangles[f];
    for (int& v : t)
    {
      if (oldIndex[v] < 0)
      {
        oldIndex[v] = static_cast<int>(oldOf.size());
        oldOf.push_back(v);
      }
      v = oldIndex[v];
    }
    tris.push_back(t);
  }
  const int firstNew = static_cast<int>(oldOf.size());
  std::vector<Vec3> points;
  for (const int v : oldOf)
  {
    points.push_back(m.points[v]);
  }
  points.insert(points.end(), patchPoints.begin(), patchPoints.end());
  for (Triangle t : patch)
  {
    for (int& v : t)
    {
      v += firstNew;
    }
    tris.push_back(t);
  }
  std::vector<char> isOld(points.size(), 0);
  std::fill(isOld.begin(), isOld.begin() + firstNew, 1);

  // Seams: old edges that were interior before, contour edges not on the grid's faces.
  std::unordered_set<std::uint64_t> before;
  for (const Triangle& t : m.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      before.insert(EdgeKey(t[k], t[(k + 1) % 3]));
    }
  }
  const Vec3 lo = blocks.Origin;
  const auto onFace = [&](const Vec3& x, int a, int side) {
    const double face = lo[a] + side * blocks.Cells[a] * blocks.Spacing[a];
    return std::abs(x[a] - face) < 1e-6 * h;
  };
  const auto seam = [&](int u, int v) {
    if (isOld[u] && isOld[v])
    {
      return before.count(EdgeKey(oldOf[u], oldOf[v])) && before.count(EdgeKey(oldOf[v], oldOf[u]));
    }
    for (int a = 0; a < 3; ++a)
    {
      for (int side = 0; side < 2; ++side)
      {
        if (onFace(points[u], a, side) && onFace(points[v], a, side))
        {
          return false;
        }
      }
    }
    return !isOld[u] && !isOld[v];
  };
  std::vector<Chain> chains;
  if (!SeamChains(tris, seam, isOld, chains))
  {
    return false;
  }
  // Each old chain with the nearest contour chain of its kind, nearest pairs first.
  std::vector<std::array<double, 3>> pairs;
  for (size_t a = 0; a < chains.size(); ++a)
  {
    for (size_t b = 0; b < chains.size(); ++b)
    {
      if (chains[a].old && !chains[b].old && chains[a].closed == chains[b].closed)
      {
        pairs.push_back({ { ChainGap(chains[a], chains[b], points), double(a), double(b) } });
      }
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> matched(chains.size(), 0);
  const double maxGap = (blocks.Size + 1.0) * h;
  for (const auto& pr : pairs)
  {
    const size_t a = static_cast<size_t>(pr[1]), b = static_cast<size_t>(pr[2]);
    if (pr[0] > maxGap || matched[a] || matched[b])
    {
      continue;
    }
    const Chain &A = chains[a], &B = chains[b];
    if (!A.closed &&
      (points[A.v.front()] - points[B.v.back()]).norm() +
          (points[A.v.back()] - points[B.v.front()]).norm() >
        maxGap * 2.0)
    {
      continue; // open chains that do not face each other end to end
    }
    matched[a] = matched[b] = 1;
    Zip(A, B, points, tris);
  }
  for (size_t c = 0; c < chains.size(); ++c)
  {
    if (!matched[c] && !(global && !chains[c].old))
    {
      return false; // (the whole contour may have edges of its own, where it leaves the grid)
    }
  }
  // The stitched mesh must be manifold and consistently oriented: no edge taken twice in one
  // direction (a strip between chains that do not correspond can close a small hole with a cone
  // on a vertex of another strip). Otherwise the region grows, as when the chains do not match
  // (the remesher would make the offending triangles separate pieces).
  std::unordered_set<std::uint64_t> fresh;
  for (size_t f = kept.size(); f < tris.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!fresh.insert(EdgeKey(tris[f][k], tris[f][(k + 1) % 3])).second)
      {
        return false;
      }
    }
  }
  for (size_t f = 0; f < kept.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (fresh.count(EdgeKey(tris[f][k], tris[f][(k + 1) % 3])))
      {
        return false;
      }
    }
  }

  // The new mesh: old vertices and triangles with their values, the contour's and the strips'
  // with values carried from the closest point of the old mesh.
  out = SurfaceMesh();
  out.points = std::move(points);
  out.triangles = std::move(tris);
  const size_t nv = out.points.size(), nf = out.triangles.size();
  std::vector<int> closest(nv, -1);
  std::vector<std::array<double, 3>> weights(nv);
  for (size_t i = firstNew; i < nv; ++i)
  {
    this->Closest(out.points[i], closest[i], weights[i]);
  }
  for (const Channel& c : m.pointChannels)
  {
    Channel n{ c.name, c.components, c.mode, std::vector<double>(nv * c.components, 0.0) };
    const int k = c.components;
    for (size_t i = 0; i < nv; ++i)
    {
      if (i < static_cast<size_t>(firstNew))
      {
        std::copy_n(c.values.begin() + oldOf[i] * k, k, n.values.begin() + i * k);
        continue;
      }
      if (closest[i] < 0)
      {
        continue;
      }
      const Triangle& t = m.triangles[closest[i]];
      const std::array<double, 3>& w = weights[i];
      const int corner = static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin());
      for (int q = 0; q < k; ++q)
      {
        n.values[i * k + q] = c.mode == ChannelMode::Linear ? w[0] * c.values[t[0] * k + q] +
            w[1] * c.values[t[1] * k + q] + w[2] * c.values[t[2] * k + q]
                                                            : c.values[t[corner] * k + q];
      }
    }
    out.pointChannels.push_back(std::move(n));
  }
  std::vector<int> cellFrom(nf, -1);
  for (size_t f = 0; f < kept.size(); ++f)
  {
    cellFrom[f] = kept[f];
  }
  for (size_t f = kept.size(); f < nf && !m.cellChannels.empty(); ++f)
  {
    const Triangle& t = out.triangles[f];
    std::array<double, 3> w;
    this->Closest((out.points[t[0]] + out.points[t[1]] + out.points[t[2]]) / 3.0, cellFrom[f], w);
  }
  for (const Channel& c : m.cellChannels)
  {
    Channel n{ c.name, c.components, c.mode, std::vector<double>(nf * c.components, 0.0) };
    for (size_t f = 0; f < nf; ++f)
    {
      if (cellFrom[f] >= 0)
      {
        std::copy_n(c.values.begin() + cellFrom[f] * c.components, c.components,
          n.values.begin() + f * c.components);
      }
    }
    out.cellChannels.push_back(std::move(n));
  }
  out.nextId = m.nextId;
  out.idStride = m.idStride;
  out.ids.resize(nv);
  out.locked.assign(nv, 0);
  result.active.assign(nv, 0);
  for (size_t i = 0; i < nv; ++i)
  {
    const bool old = i < static_cast<size_t>(firstNew);
    out.ids[i] = old ? m.ids[oldOf[i]] : out.nextId;
    out.nextId += old ? 0 : out.idStride;
    out.locked[i] = old && !m.locked.empty() ? m.locked[oldOf[i]] : 0;
    result.active[i] = !old;
  }
  for (const Chain& c : chains)
  {
    for (const int v : c.v)
    {
      result.active[v] = 1;
    }
  }
  result.regions += global ? 0 : std::count(replaced.begin(), replaced.end(), 1);
  result.globalReplacements += global ? 1 : 0;
  result.removedTriangles += static_cast<long>(m.triangles.size() - kept.size());
  result.newVertices += static_cast<long>(nv) - firstNew;
  return true;
}
}

TopologyResult ChangeTopology(SurfaceMesh& mesh, const GridField& field,
  const TopologyOptions& options, const RegionContour& contour, const NeighbourSearch& search,
  const ParallelFor& parallelFor)
{
  TopologyResult result;
  if (!contour || field.Empty())
  {
    return result;
  }
  const Blocks blocks(field, options.blockSize);
  for (const Vec3& x : mesh.points)
  {
    if (!x.allFinite() || blocks.Block(x) < 0)
    {
      result.badInput = true;
      return result;
    }
  }
  std::vector<char> marked(blocks.Count(), 0);
  Detect(mesh, field, options, blocks, parallelFor, marked, result);
  if (std::find(marked.begin(), marked.end(), 1) == marked.end())
  {
    return result;
  }
  std::vector<char> region = Dilate(marked, blocks);
  Replacement replacement(mesh, field, options, contour, search);
  SurfaceMesh out;
  std::vector<int> label;
  for (int attempt = 0; attempt <= options.retries; ++attempt)
  {
    result.skippedExtents.clear(); // those of this growth
    const int groups = Label(region, blocks, label);
    if (replacement.Apply(blocks, label, groups, false, out, result))
    {
      if (result.Changed())
      {
        mesh = std::move(out);
      }
      return result;
    }
    region = Dilate(region, blocks);
  }
  if (!options.fallback)
  {
    // The last growth's box (its contour's).
    const std::array<int, 6> box = blocks.Extent([&](std::size_t b) { return region[b] != 0; });
    result.skippedExtents.assign(1, box);
    ++result.skipped;
    return result;
  }
  label.assign(blocks.Count(), 0);
  replacement.Apply(blocks, label, 1, true, out, result);
  if (result.Changed())
  {
    mesh = std::move(out);
  }
  return result;
}
}
