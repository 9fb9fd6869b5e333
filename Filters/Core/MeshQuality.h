// SurfaceTracking core: figures of a triangle mesh's quality (the remeshing targets).
#ifndef SurfaceTracking_MeshQuality_h
#define SurfaceTracking_MeshQuality_h

#include "GridField.h"

#include <array>
#include <cstddef>
#include <vector>

namespace surftrack
{
/// Triangle quality figures of a mesh (angles in degrees, lengths in length units).
struct MeshQuality
{
  double minAngleMin = 0.0; ///< smallest angle of any triangle
  double minAngleP1 = 0.0;  ///< 1st percentile of the triangles' smallest angles
  double edgeP1 = 0.0;      ///< 1st percentile of the edge lengths
  double edgeMedian = 0.0;
  double edgeP99 = 0.0; ///< 99th percentile of the edge lengths
};

MeshQuality MeasureQuality(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles);

/// The connected component of each of pointCount points through the triangles' edges: a label
/// in [0, pointCount) per point, the same for two points exactly when they are connected (a
/// point of no triangle is alone).
std::vector<int> ComponentLabels(
  std::size_t pointCount, const std::vector<std::array<int, 3>>& triangles);

/// Number of connected components of the triangles (vertices joined by edges; points used by no
/// triangle are not counted).
int CountComponents(std::size_t pointCount, const std::vector<std::array<int, 3>>& triangles);

/// Pairs of triangles (i < j) that intersect and share no vertex: candidates from a uniform grid
/// of cell size `cell` over the triangles' boxes, then a separating-axis test (the two normals,
/// the nine edge cross products, and the six in-plane edge normals for coplanar pairs). At most
/// `limit` pairs are returned.
std::vector<std::array<int, 2>> SelfIntersections(const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& triangles, double cell, std::size_t limit = 1000);
}

#endif
