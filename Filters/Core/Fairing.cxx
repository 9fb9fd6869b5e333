#include "Fairing.h"

#include "Projection.h"

#include <algorithm>
#include <utility>

namespace surftrack
{
MeshRings BuildRings(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles)
{
  const int nv = static_cast<int>(points.size());
  std::vector<std::pair<int, int>> directed;
  directed.reserve(triangles.size() * 6);
  for (const auto& t : triangles)
  {
    for (int e = 0; e < 3; ++e)
    {
      const int a = t[e];
      const int b = t[(e + 1) % 3];
      if (a == b)
      {
        continue;
      }
      directed.emplace_back(a, b);
      directed.emplace_back(b, a);
    }
  }
  std::sort(directed.begin(), directed.end());
  directed.erase(std::unique(directed.begin(), directed.end()), directed.end());

  MeshRings rings;
  rings.offsets.assign(nv + 1, 0);
  rings.neighbours.reserve(directed.size());
  rings.restLengths.reserve(directed.size());
  for (const auto& [a, b] : directed)
  {
    ++rings.offsets[a + 1];
    rings.neighbours.push_back(b);
    rings.restLengths.push_back((points[a] - points[b]).norm());
  }
  for (int i = 0; i < nv; ++i)
  {
    rings.offsets[i + 1] += rings.offsets[i];
  }
  return rings;
}

void FairMesh(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<double>& strength, int iterations, const ProjectionLimits& projection,
  std::vector<Vec3>& X, const ParallelFor& parallelFor, const Distribution& distribution)
{
  std::vector<Vec3> next(X.size());
  for (int it = 0; it < iterations; ++it)
  {
    parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
      Jet jet;
      for (std::size_t i = begin; i < end; ++i)
      {
        const Vec3& x = X[i];
        next[i] = x;
        const int first = rings.offsets[i];
        const int last = rings.offsets[i + 1];
        if (!distribution.Owns(i) || !(strength[i] > 0.0) || first == last ||
          !field.Evaluate(x, 1, jet))
        {
          continue;
        }
        const double gnorm = jet.g.norm();
        if (!(gnorm > 0.0) || !std::isfinite(gnorm))
        {
          continue;
        }
        const Vec3 n = jet.g / gnorm;
        Vec3 y = Vec3::Zero();
        int count = 0;
        for (int e = first; e < last; ++e)
        {
          const Vec3& xj = X[rings.neighbours[e]];
          const Vec3 p = xj - (xj - x).dot(n) * n; // onto the tangent plane at x
          const Vec3 d = x - p;
          const double len = d.norm();
          if (!(len > 0.0))
          {
            continue;
          }
          y += p + (rings.restLengths[e] / len) * d;
          ++count;
        }
        if (count == 0)
        {
          continue;
        }
        // A vertex on a face of the grid's box (the mesh's boundary on a wall) moves within it.
        Vec3 z = MoveInBox(field, x, strength[i] * (y / count - x));
        const ProjectionResult pr = ProjectOntoLevelSet(
          field, iso, z, projection.iterations, projection.tolerance, projection.maxStep);
        if ((pr == ProjectionResult::Converged || pr == ProjectionResult::NotConverged) &&
          z.allFinite())
        {
          next[i] = z;
        }
      }
    });
    std::swap(X, next);
    distribution.Sync({ Entries(X) });
  }
}
}
