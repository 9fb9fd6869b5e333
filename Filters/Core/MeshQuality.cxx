#include "MeshQuality.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace surftrack
{
namespace
{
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
}
