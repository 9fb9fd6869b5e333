// SurfaceTracking core: fairing's rest lengths carried over a change of the mesh (remeshing, a
// topology change). Band flow carries each spring's rest length with the fitted strain
// (StrainRestLengths in Fairing.h); when the mesh changes, the rings are built again, and the
// rest lengths would go back to the distances of the rest positions (the start's shape, which
// the strain has long left) and fairing would pull the flow back toward the initial spacing.
// With topology change alone (no remeshing) only the replaced regions change, so the edges
// that survive (the same two persistent ids at their ends) keep their strained rest lengths, and
// the others (the contour's and the seams') start from their current lengths (the contour's
// rest positions, from the closest old points, may lie on either side of a fuse). Measured on
// the tiny dam break (band flow, TopologyChange on), labels at 0.2 / 0.6 / 1.0 s: 0.81 / 0.66 /
// 0.60 with the rest lengths carried, 0.70 / 0.59 / 0.54 reset at each event, 0.75 / 0.62 / 0.57
// with TopologyChange off. With remeshing, the rest lengths are reset as before at each remesh
// (the rest positions' distances): carried through remeshing, the strain's random walk is never
// reset and the rigid rotation drifts (TestSurfaceTrackerRemeshing's long rotation: max error
// 1.02 % against 0.08 %). Band flow's fits, the next step's first guess, are carried by id too.
#ifndef SurfaceTracking_RestLengths_h
#define SurfaceTracking_RestLengths_h

#include "BandFlow.h"
#include "Fairing.h"
#include "TrackerOptions.h"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace surftrack
{
/// `rings` (built on the changed mesh, with the ids `ids`) takes the rest length of each edge
/// of `old` (with ids `oldIds`) whose two ids it still joins, and its current length (from
/// `points`) elsewhere.
void CarryRestLengths(MeshRings& rings, const std::vector<std::int64_t>& ids,
  const std::vector<Vec3>& points, const MeshRings& old, const std::vector<std::int64_t>& oldIds);

/// With band flow, its state over a change of the mesh (from the mesh with rings `old` and ids
/// `oldIds` to the one with `rings`, `ids` and `points`): the fits (`motions`, the next step's
/// first guess) always, the strained rest lengths with topology change alone (see above).
void CarryBandState(const TrackerOptions& options, const MeshRings& old,
  const std::vector<std::int64_t>& oldIds, const std::vector<std::int64_t>& ids,
  const std::vector<Vec3>& points, MeshRings& rings, std::vector<AffineMotion>& motions);

/// Per-vertex values (band flow's fits, the next step's first guess) over a change of the mesh:
/// each vertex with an id of `oldIds` keeps its value, a new one takes `fresh`.
template <class T>
std::vector<T> CarryByIds(const std::vector<T>& values, const std::vector<std::int64_t>& oldIds,
  const std::vector<std::int64_t>& ids, const T& fresh)
{
  std::vector<std::pair<std::int64_t, size_t>> sorted;
  for (size_t i = 0; i < oldIds.size() && i < values.size(); ++i)
  {
    sorted.emplace_back(oldIds[i], i);
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<T> out(ids.size(), fresh);
  for (size_t i = 0; i < ids.size(); ++i)
  {
    const auto it =
      std::lower_bound(sorted.begin(), sorted.end(), std::pair<std::int64_t, size_t>{ ids[i], 0 });
    if (it != sorted.end() && it->first == ids[i])
    {
      out[i] = values[it->second];
    }
  }
  return out;
}
}

#endif
