#include "TopologyRegions.h"

#include "MeshQuality.h"

#include <algorithm>
#include <cmath>

namespace surftrack
{
namespace topology
{
using Triangle = std::array<int, 3>;

void ComponentsDisagree(const SurfaceMesh& m, const GridField& field, const TopologyOptions& o,
  const Blocks& blocks, const std::vector<char>& occupied, std::vector<char>& marked,
  TopologyResult& found)
{
  const std::array<int, 3>& nc = blocks.Cells;
  const std::array<int, 3>& d = field.Dimensions();
  const std::vector<double>& v = field.Values();
  const auto cell = [&](const std::array<int, 3>& c) {
    return static_cast<std::size_t>(c[0]) +
      static_cast<std::size_t>(nc[0]) * (c[1] + static_cast<std::size_t>(nc[1]) * c[2]);
  };
  // (A serial run's: the field's window is the whole grid.)
  const auto inside = [&](const std::array<int, 3>& q) {
    return v[static_cast<std::size_t>(q[0]) +
             static_cast<std::size_t>(d[0]) * (q[1] + static_cast<std::size_t>(d[1]) * q[2])] >=
      o.iso;
  };
  // Whether the corners of cell c's face across `axis` (side 0: low, 1: high) straddle iso.
  const auto faceStraddles = [&](const std::array<int, 3>& c, int axis, int side) {
    int in = 0;
    for (int corner = 0; corner < 4; ++corner)
    {
      std::array<int, 3> q = c;
      q[axis] += side;
      q[(axis + 1) % 3] += corner & 1;
      q[(axis + 2) % 3] += corner >> 1;
      in += inside(q);
    }
    return in > 0 && in < 4;
  };
  // Whether an occupied cell's corners straddle iso (a surface cell), found once per cell.
  std::vector<char> kind(occupied.size(), 0); // 0 not looked at, 1 surface cell, 2 not
  const auto surfaceCell = [&](const std::array<int, 3>& c) {
    char& k = kind[cell(c)];
    if (k == 0)
    {
      int in = 0;
      for (int corner = 0; corner < 8; ++corner)
      {
        in += inside({ { c[0] + (corner & 1), c[1] + ((corner >> 1) & 1), c[2] + (corner >> 2) } });
      }
      k = occupied[cell(c)] && in > 0 && in < 8 ? 1 : 2;
    }
    return k == 1;
  };
  // The neighbours of a surface cell on the field's surface as marching cubes connects it:
  // the face neighbours (near the mesh) through a face whose corners straddle iso.
  const auto forEachNeighbour = [&](const std::array<int, 3>& c, auto&& f) {
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int side = 0; side < 2; ++side)
      {
        std::array<int, 3> q = c;
        q[axis] += side ? 1 : -1;
        if (q[axis] >= 0 && q[axis] < nc[axis] && faceStraddles(c, axis, side) && surfaceCell(q))
        {
          f(q);
        }
      }
    }
  };
  const auto markCell = [&](const std::array<int, 3>& c) {
    marked[blocks.Index(c[0] / blocks.Size, c[1] / blocks.Size, c[2] / blocks.Size)] = 1;
  };

  // Merges: each surface cell holding a vertex starts with the vertex's mesh component, and the
  // labels grow over the surface breadth first; where two meet, the field's surface joins two
  // pieces of the mesh (two balls fused through a bridge thinner than the coverage, which
  // leaves no cell uncovered). In the same pass, for splits, the reached cells are joined into
  // the connected pieces of the field's surface (union-find over the same neighbours).
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  const std::vector<int> component = ComponentLabels(m.points.size(), m.triangles);
  std::vector<int> label(occupied.size(), -1);
  std::vector<std::size_t> parent(occupied.size(), none); // a reached cell's piece, union-find
  const auto piece = [&parent](std::size_t x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  std::vector<std::array<int, 3>> queue; // the surface cells reached, in order
  std::vector<std::array<int, 3>> vertexCell(m.points.size(), { { -1, -1, -1 } });
  for (std::size_t p = 0; p < m.points.size(); ++p)
  {
    std::array<int, 3> c;
    if (blocks.Cell(m.points[p], c) && surfaceCell(c))
    {
      vertexCell[p] = c;
      if (label[cell(c)] < 0)
      {
        label[cell(c)] = component[p];
        parent[cell(c)] = cell(c);
        queue.push_back(c);
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head)
  {
    const std::array<int, 3> c = queue[head];
    const int own = label[cell(c)];
    forEachNeighbour(c, [&](const std::array<int, 3>& q) {
      int& other = label[cell(q)];
      if (other < 0)
      {
        other = own;
        parent[cell(q)] = cell(q);
        queue.push_back(q);
      }
      else if (other != own)
      {
        ++found.joined;
        markCell(c);
        markCell(q);
      }
      parent[piece(cell(q))] = piece(cell(c));
    });
  }

  // A mesh component with vertices on two pieces is joined where the field is not: its edges
  // between cells of two pieces, or to a cell on none, are marked.
  std::vector<std::size_t> vertexPiece(m.points.size(), none);
  std::vector<std::size_t> firstPiece(m.points.size(), none); // by component label
  std::vector<char> spans(m.points.size(), 0);                // by component: on two pieces or more
  for (std::size_t p = 0; p < m.points.size(); ++p)
  {
    if (vertexCell[p][0] < 0)
    {
      continue;
    }
    vertexPiece[p] = piece(cell(vertexCell[p]));
    std::size_t& first = firstPiece[component[p]];
    first = first == none ? vertexPiece[p] : first;
    spans[component[p]] = spans[component[p]] || first != vertexPiece[p];
  }
  for (const Triangle& t : m.triangles)
  {
    if (!spans[component[t[0]]])
    {
      continue;
    }
    for (int e = 0; e < 3; ++e)
    {
      const int a = t[e], b = t[(e + 1) % 3];
      if (vertexPiece[a] != vertexPiece[b] || vertexPiece[a] == none)
      {
        ++found.parted;
        for (const int w : { a, b })
        {
          const long block = blocks.Block(m.points[w]);
          if (block >= 0)
          {
            marked[block] = 1;
          }
        }
      }
    }
  }
}

void Detect(const SurfaceMesh& m, const GridField& field, const TopologyOptions& o,
  const Blocks& blocks, const ParallelFor& parallelFor, std::vector<char>& marked,
  TopologyResult& found)
{
  const double h = field.MeanSpacing();
  const auto mark = [&](const Vec3& x) {
    const long b = blocks.Block(x);
    if (b >= 0)
    {
      marked[b] = 1;
    }
  };
  // Triangles off the surface (a distributed run's part: those in its scan's cells, whose
  // stencils its window holds).
  const bool part = TopologyOptions::IsSet(o.scan);
  const auto& wb = field.WindowBegin();
  const auto& wd = field.WindowDimensions();
  const auto scanned = [&](const Vec3& x) {
    std::array<int, 3> c;
    if (!part)
    {
      return true;
    }
    if (!blocks.Cell(x, c))
    {
      return false;
    }
    for (int a = 0; a < 3; ++a)
    {
      if (c[a] < o.scan[2 * a] || c[a] >= o.scan[2 * a + 1] || c[a] < wb[a] + 3 ||
        c[a] > wb[a] + wd[a] - 4)
      {
        return false;
      }
    }
    return true;
  };
  const size_t nf = m.triangles.size();
  std::vector<char> off(nf, 0);
  parallelFor(nf, [&](std::size_t begin, std::size_t end) {
    Jet jet;
    for (std::size_t f = begin; f < end; ++f)
    {
      const Triangle& t = m.triangles[f];
      const Vec3 c = (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.0;
      if (!c.allFinite() || !scanned(c) || !field.Evaluate(c, 1, jet))
      {
        continue; // outside the grid: the grid's edge is not a disagreement
      }
      const double g = jet.g.norm();
      // Farther than offSurface cells, and than a chord of the triangle's size can be (a large
      // triangle on a curved surface is not a disagreement; one across a gap has its centroid
      // a third of the gap or more away, about a third of its longest edge).
      double longest = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        longest = std::max(longest, (m.points[t[k]] - m.points[t[(k + 1) % 3]]).norm());
      }
      const double distance = std::abs(jet.f - o.iso) / g;
      off[f] = !(g > 0.0) || !std::isfinite(jet.f) ||
        (distance > o.offSurface * h && distance > o.chordFraction * longest);
    }
  });
  for (size_t f = 0; f < nf; ++f)
  {
    if (off[f])
    {
      ++found.offSurface;
      const Triangle& t = m.triangles[f];
      mark((m.points[t[0]] + m.points[t[1]] + m.points[t[2]]) / 3.0);
    }
  }
  // Cells the level set crosses with no vertex within `coverage` cells.
  const std::array<int, 3>& nc = blocks.Cells;
  const auto cell = [&](int i, int j, int k) {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(nc[0]) * (j + nc[1] * k);
  };
  std::vector<char> occupied(static_cast<std::size_t>(nc[0]) * nc[1] * nc[2], 0);
  const int r = static_cast<int>(std::ceil(o.coverage));
  for (const Vec3& x : m.points)
  {
    std::array<int, 3> c;
    if (!x.allFinite() || !blocks.Cell(x, c))
    {
      continue;
    }
    for (int k = std::max(0, c[2] - r); k <= std::min(nc[2] - 1, c[2] + r); ++k)
      for (int j = std::max(0, c[1] - r); j <= std::min(nc[1] - 1, c[1] + r); ++j)
        for (int i = std::max(0, c[0] - r); i <= std::min(nc[0] - 1, c[0] + r); ++i)
          occupied[cell(i, j, k)] = 1;
  }
  // The cells to scan (a distributed run's box, else all), and the values of the field's window
  // (the whole grid in a serial run).
  std::array<int, 6> scan = { { 0, nc[0], 0, nc[1], 0, nc[2] } };
  if (part)
  {
    for (int a = 0; a < 3; ++a)
    {
      scan[2 * a] = std::max(scan[2 * a], o.scan[2 * a]);
      scan[2 * a + 1] = std::min(scan[2 * a + 1], o.scan[2 * a + 1]);
    }
  }
  const std::vector<double>& v = field.Values();
  const auto& d = wd;
  const auto& w = wb;
  for (int a = 0; a < 3; ++a)
  {
    // Only cells whose corners the window holds.
    scan[2 * a] = std::max(scan[2 * a], w[a]);
    scan[2 * a + 1] = std::min(scan[2 * a + 1], w[a] + d[a] - 1);
  }
  if (!part)
  {
    ComponentsDisagree(m, field, o, blocks, occupied, marked, found);
  }
  std::vector<char> uncovered(occupied.size(), 0);
  const int k0 = scan[4], kn = std::max(0, scan[5] - scan[4]);
  parallelFor(static_cast<std::size_t>(kn), [&](std::size_t begin, std::size_t end) {
    for (int k = k0 + static_cast<int>(begin); k < k0 + static_cast<int>(end); ++k)
      for (int j = scan[2]; j < scan[3]; ++j)
        for (int i = scan[0]; i < scan[1]; ++i)
        {
          if (occupied[cell(i, j, k)] || blocks.BoundaryCell({ { i, j, k } }))
          {
            continue; // (where the field's surface meets the grid's faces, the mesh may end)
          }
          int below = 0, above = 0;
          for (int corner = 0; corner < 8; ++corner)
          {
            const double value = v[static_cast<std::size_t>(i - w[0] + (corner & 1)) +
              static_cast<std::size_t>(d[0]) *
                ((j - w[1] + ((corner >> 1) & 1)) +
                  static_cast<std::size_t>(d[1]) * (k - w[2] + (corner >> 2)))];
            below += value < o.iso;
            above += value >= o.iso;
          }
          uncovered[cell(i, j, k)] = below > 0 && above > 0 && below + above == 8;
        }
  });
  for (int k = 0; k < nc[2]; ++k)
    for (int j = 0; j < nc[1]; ++j)
      for (int i = 0; i < nc[0]; ++i)
        if (uncovered[cell(i, j, k)])
        {
          ++found.uncovered;
          marked[blocks.Index(i / blocks.Size, j / blocks.Size, k / blocks.Size)] = 1;
        }
}

std::vector<char> Dilate(const std::vector<char>& marked, const Blocks& b)
{
  std::vector<char> out(marked.size(), 0);
  for (int k = 0; k < b.N[2]; ++k)
    for (int j = 0; j < b.N[1]; ++j)
      for (int i = 0; i < b.N[0]; ++i)
      {
        if (!marked[b.Index(i, j, k)])
        {
          continue;
        }
        for (int z = std::max(0, k - 1); z <= std::min(b.N[2] - 1, k + 1); ++z)
          for (int y = std::max(0, j - 1); y <= std::min(b.N[1] - 1, j + 1); ++y)
            for (int x = std::max(0, i - 1); x <= std::min(b.N[0] - 1, i + 1); ++x)
              out[b.Index(x, y, z)] = 1;
      }
  return out;
}

int Label(const std::vector<char>& region, const Blocks& b, std::vector<int>& label)
{
  label.assign(region.size(), -1);
  int groups = 0;
  std::vector<std::array<int, 3>> stack;
  for (int k = 0; k < b.N[2]; ++k)
    for (int j = 0; j < b.N[1]; ++j)
      for (int i = 0; i < b.N[0]; ++i)
      {
        if (!region[b.Index(i, j, k)] || label[b.Index(i, j, k)] >= 0)
        {
          continue;
        }
        label[b.Index(i, j, k)] = groups;
        stack.push_back({ { i, j, k } });
        while (!stack.empty())
        {
          const std::array<int, 3> c = stack.back();
          stack.pop_back();
          for (int z = std::max(0, c[2] - 1); z <= std::min(b.N[2] - 1, c[2] + 1); ++z)
            for (int y = std::max(0, c[1] - 1); y <= std::min(b.N[1] - 1, c[1] + 1); ++y)
              for (int x = std::max(0, c[0] - 1); x <= std::min(b.N[0] - 1, c[0] + 1); ++x)
              {
                const std::size_t q = b.Index(x, y, z);
                if (region[q] && label[q] < 0)
                {
                  label[q] = groups;
                  stack.push_back({ { x, y, z } });
                }
              }
        }
        ++groups;
      }
  return groups;
}
}
}
