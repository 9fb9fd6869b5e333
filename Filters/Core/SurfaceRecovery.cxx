#include "SurfaceRecovery.h"

#include "Projection.h"

namespace surftrack
{
std::vector<Vec3> MeshNormals(
  const std::vector<Vec3>& X, const std::vector<std::array<int, 3>>& triangles)
{
  std::vector<Vec3> normals(X.size(), Vec3::Zero());
  for (const auto& t : triangles)
  {
    const Vec3 n = (X[t[1]] - X[t[0]]).cross(X[t[2]] - X[t[0]]);
    if (!n.allFinite())
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      normals[t[k]] += n;
    }
  }
  return normals;
}

void RecoverFromNeighbours(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<std::array<int, 3>>& triangles, const SearchLimits& limits,
  std::vector<Vec3>& X, std::vector<char>& lost, const ParallelFor& parallelFor)
{
  const size_t n = X.size();
  // The centroid of each lost vertex's neighbours on the surface.
  std::vector<Vec3> centre(n, Vec3::Zero());
  std::vector<char> usable(n, 0);
  bool any = false;
  for (size_t i = 0; i < n; ++i)
  {
    if (lost[i] != 1)
    {
      continue;
    }
    int count = 0;
    for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
    {
      const int j = rings.neighbours[e];
      if (lost[j] == 0 && X[j].allFinite())
      {
        centre[i] += X[j];
        ++count;
      }
    }
    if (count > 0)
    {
      centre[i] /= count;
      usable[i] = 1;
      any = true;
    }
  }
  if (!any)
  {
    return;
  }
  // The normal of the ring around each lost vertex: its triangles with the vertex replaced by the
  // centroid, sum_t (x_b - c) x (x_c - c) over the triangles (a = the vertex, b, c).
  std::vector<Vec3> normal(n, Vec3::Zero());
  for (const auto& t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k];
      if (!usable[a])
      {
        continue;
      }
      const Vec3 m = (X[t[(k + 1) % 3]] - centre[a]).cross(X[t[(k + 2) % 3]] - centre[a]);
      if (m.allFinite())
      {
        normal[a] += m;
      }
    }
  }
  std::vector<Vec3> found(n);
  std::vector<char> ok(n, 0);
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!usable[i] || !field.Contains(centre[i]))
      {
        continue;
      }
      Vec3 x = centre[i];
      const ProjectionResult pr =
        ProjectOntoLevelSet(field, iso, x, limits.iterations, limits.tolerance, limits.maxStep);
      if (!ReachedSurface(pr, field, iso, x))
      {
        x = centre[i];
        if (!FindSurfaceAlong(field, iso, x, normal[i], limits.distance, limits.iterations,
              limits.tolerance, limits.maxStep))
        {
          continue;
        }
      }
      ok[i] = 1;
      found[i] = x;
    }
  });
  for (size_t i = 0; i < n; ++i)
  {
    if (ok[i])
    {
      X[i] = found[i];
      lost[i] = 0;
    }
  }
}
}
