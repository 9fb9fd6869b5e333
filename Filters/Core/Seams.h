// SurfaceTracking core: the seams of a topology change (Topology.h): the boundary chains left
// where triangles were removed, the strips that stitch two facing chains, and the closest point
// of a triangle (for carrying attributes across).
#ifndef SurfaceTracking_Seams_h
#define SurfaceTracking_Seams_h

#include "GridField.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace surftrack
{
/// The key of the directed edge a -> b (vertex indices), for sets of a mesh's half-edges.
inline std::uint64_t EdgeKey(int a, int b)
{
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
    static_cast<std::uint32_t>(b);
}

/// A vertex chain along faceless half-edges v[k] -> v[k+1] (cyclic when closed), so that the gap
/// it borders is on its left (triangles are counter-clockwise seen from their normal's side).
struct Chain
{
  std::vector<int> v;
  bool closed = false;
  bool old = false; ///< of the old mesh, else of the new part
};

/// The chains of the mesh's faceless half-edges for which seam(u, v) holds (u -> v being the
/// triangle's edge), each marked old when its first vertex is (isOld). False when a vertex starts
/// two of them or a chain runs into another (a pinched boundary, which a strip cannot stitch).
bool SeamChains(const std::vector<std::array<int, 3>>& triangles,
  const std::function<bool(int, int)>& seam, const std::vector<char>& isOld,
  std::vector<Chain>& chains);

/// The strip of triangles between two facing chains a and b (both with the gap on their left, so
/// b is walked backwards; both closed, or both open and a's start facing b's end): each step
/// takes the shorter diagonal, as in lofting between two contours. Appended to `out`.
void Zip(const Chain& a, const Chain& b, const std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& out);

/// Mean distance from a's vertices to the nearest vertex of b.
double ChainGap(const Chain& a, const Chain& b, const std::vector<Vec3>& points);

/// The closest point to q on triangle (a, b, c), as barycentric weights w; returns the squared
/// distance (Ericson, "Real-Time Collision Detection", 5.1.5).
double ClosestOnTriangle(
  const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, std::array<double, 3>& w);
}

#endif
