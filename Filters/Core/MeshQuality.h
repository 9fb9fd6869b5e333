// SurfaceTracking core: figures of a triangle mesh's quality (the remeshing targets).
#ifndef SurfaceTracking_MeshQuality_h
#define SurfaceTracking_MeshQuality_h

#include "GridField.h"

#include <array>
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
}

#endif
