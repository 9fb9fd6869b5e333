#include "MeshQuality.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace surftrack
{
namespace
{
using Triangle = std::array<int, 3>;

// True when no axis of the separating-axis test separates triangles a and b (closed: touching
// counts as intersecting).
bool TrianglesIntersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b)
{
  const Vec3 na = (a[1] - a[0]).cross(a[2] - a[0]), nb = (b[1] - b[0]).cross(b[2] - b[0]);
  std::array<Vec3, 19> axes;
  int n = 0;
  axes[n++] = na;
  axes[n++] = nb;
  for (int i = 0; i < 3; ++i)
  {
    const Vec3 ea = a[(i + 1) % 3] - a[i];
    axes[n++] = na.cross(ea);
    for (int j = 0; j < 3; ++j)
    {
      axes[n++] = ea.cross(b[(j + 1) % 3] - b[j]);
    }
  }
  for (int j = 0; j < 3; ++j)
  {
    axes[n++] = nb.cross(b[(j + 1) % 3] - b[j]);
  }
  double scale = 0.0;
  for (const Vec3& p : a)
  {
    scale = std::max(scale, (p - b[0]).squaredNorm());
  }
  for (int k = 0; k < n; ++k)
  {
    const double length2 = axes[k].squaredNorm();
    if (!(length2 > 1e-24 * scale * scale))
    {
      continue; // parallel edges or a degenerate triangle: no axis
    }
    double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
    for (int t = 0; t < 2; ++t)
    {
      for (const Vec3& p : t == 0 ? a : b)
      {
        const double x = axes[k].dot(p);
        lo[t] = std::min(lo[t], x);
        hi[t] = std::max(hi[t], x);
      }
    }
    const double eps = 1e-12 * std::sqrt(length2 * scale);
    if (hi[0] < lo[1] - eps || hi[1] < lo[0] - eps)
    {
      return false;
    }
  }
  return true;
}

double Percentile(std::vector<double>& v, double p)
{
  if (v.empty())
  {
    return 0.0;
  }
  const size_t k = static_cast<size_t>(std::floor(p * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}
}

MeshQuality MeasureQuality(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<double> minAngles, lengths;
  std::vector<std::pair<int, int>> edges;
  minAngles.reserve(triangles.size());
  for (const auto& t : triangles)
  {
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 u = points[t[(k + 1) % 3]] - points[t[k]];
      const Vec3 v = points[t[(k + 2) % 3]] - points[t[k]];
      const double angle = (u.norm() > 0.0 && v.norm() > 0.0)
        ? std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI
        : 0.0;
      smallest = std::min(smallest, angle);
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
    }
    minAngles.push_back(smallest);
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& e : edges)
  {
    lengths.push_back((points[e.first] - points[e.second]).norm());
  }
  MeshQuality q;
  q.minAngleMin = minAngles.empty() ? 0.0 : *std::min_element(minAngles.begin(), minAngles.end());
  q.minAngleP1 = Percentile(minAngles, 0.01);
  q.edgeP1 = Percentile(lengths, 0.01);
  q.edgeMedian = Percentile(lengths, 0.5);
  q.edgeP99 = Percentile(lengths, 0.99);
  return q;
}

std::vector<int> ComponentLabels(
  std::size_t pointCount, const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<int> parent(pointCount);
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  for (const Triangle& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      parent[find(t[k])] = find(t[(k + 1) % 3]);
    }
  }
  for (std::size_t i = 0; i < pointCount; ++i)
  {
    parent[i] = find(static_cast<int>(i));
  }
  return parent;
}

int CountComponents(std::size_t pointCount, const std::vector<std::array<int, 3>>& triangles)
{
  const std::vector<int> label = ComponentLabels(pointCount, triangles);
  std::vector<char> used(pointCount, 0);
  for (const Triangle& t : triangles)
  {
    for (const int v : t)
    {
      used[v] = 1;
    }
  }
  int count = 0;
  for (std::size_t i = 0; i < pointCount; ++i)
  {
    count += used[i] && label[i] == static_cast<int>(i);
  }
  return count;
}

std::vector<std::array<int, 2>> SelfIntersections(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles, double cell, std::size_t limit)
{
  // Each triangle in every grid cell its box touches; a pair is tested in the first cell (in
  // the order x, y, z) that both boxes share, so once.
  const auto cellOf = [cell](const Vec3& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor(p[0] / cell)),
      static_cast<int>(std::floor(p[1] / cell)), static_cast<int>(std::floor(p[2] / cell)));
  };
  const auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<std::uint64_t>(c[0] & 0x1fffff) << 42) |
      (static_cast<std::uint64_t>(c[1] & 0x1fffff) << 21) |
      static_cast<std::uint64_t>(c[2] & 0x1fffff);
  };
  std::vector<Eigen::Vector3i> lo(triangles.size()), hi(triangles.size());
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  for (std::size_t f = 0; f < triangles.size(); ++f)
  {
    const Triangle& t = triangles[f];
    if (!(points[t[0]].allFinite() && points[t[1]].allFinite() && points[t[2]].allFinite()))
    {
      continue;
    }
    const Vec3 a = points[t[0]].cwiseMin(points[t[1]]).cwiseMin(points[t[2]]);
    const Vec3 b = points[t[0]].cwiseMax(points[t[1]]).cwiseMax(points[t[2]]);
    lo[f] = cellOf(a);
    hi[f] = cellOf(b);
    for (int z = lo[f][2]; z <= hi[f][2]; ++z)
      for (int y = lo[f][1]; y <= hi[f][1]; ++y)
        for (int x = lo[f][0]; x <= hi[f][0]; ++x)
          grid[key(Eigen::Vector3i(x, y, z))].push_back(static_cast<int>(f));
  }
  std::vector<std::array<int, 2>> found;
  for (const auto& entry : grid)
  {
    const std::vector<int>& in = entry.second;
    for (std::size_t i = 0; i < in.size(); ++i)
    {
      for (std::size_t j = i + 1; j < in.size(); ++j)
      {
        const int f = std::min(in[i], in[j]), g = std::max(in[i], in[j]);
        const Triangle &s = triangles[f], &t = triangles[g];
        if (std::any_of(
              s.begin(), s.end(), [&](int v) { return v == t[0] || v == t[1] || v == t[2]; }))
        {
          continue;
        }
        if (key(lo[f].cwiseMax(lo[g])) != entry.first)
        {
          continue; // tested in another cell
        }
        if (TrianglesIntersect({ { points[s[0]], points[s[1]], points[s[2]] } },
              { { points[t[0]], points[t[1]], points[t[2]] } }))
        {
          found.push_back({ { f, g } });
          if (found.size() >= limit)
          {
            return found;
          }
        }
      }
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}
}
