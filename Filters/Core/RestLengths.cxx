#include "RestLengths.h"

#include <algorithm>
#include <utility>

namespace surftrack
{
void CarryRestLengths(MeshRings& rings, const std::vector<std::int64_t>& ids,
  const std::vector<Vec3>& points, const MeshRings& old, const std::vector<std::int64_t>& oldIds)
{
  // The old vertices by id (ids are unique), for binary search; an edge's old rest length is
  // then found in its first vertex's old ring.
  const size_t nOld = std::min(oldIds.size(), old.offsets.empty() ? 0 : old.offsets.size() - 1);
  std::vector<std::pair<std::int64_t, int>> byId;
  byId.reserve(nOld);
  for (size_t i = 0; i < nOld; ++i)
  {
    byId.emplace_back(oldIds[i], static_cast<int>(i));
  }
  std::sort(byId.begin(), byId.end());
  const auto oldIndex = [&byId](std::int64_t id) {
    const auto it = std::lower_bound(byId.begin(), byId.end(), std::make_pair(id, -1));
    return it != byId.end() && it->first == id ? it->second : -1;
  };
  for (size_t i = 0; i + 1 < rings.offsets.size() && i < ids.size(); ++i)
  {
    const int oi = oldIndex(ids[i]);
    for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
    {
      const int j = rings.neighbours[e];
      double length = (points[i] - points[j]).norm();
      if (oi >= 0)
      {
        for (int k = old.offsets[oi]; k < old.offsets[oi + 1]; ++k)
        {
          if (oldIds[old.neighbours[k]] == ids[j])
          {
            length = old.restLengths[k];
            break;
          }
        }
      }
      rings.restLengths[e] = length;
    }
  }
}

void CarryBandState(const TrackerOptions& options, const MeshRings& old,
  const std::vector<std::int64_t>& oldIds, const std::vector<std::int64_t>& ids,
  const std::vector<Vec3>& points, MeshRings& rings, std::vector<AffineMotion>& motions)
{
  if (options.velocity.method != VelocityMethod::BandFlow)
  {
    return;
  }
  if (options.band.strainRestLengths && !options.remeshing.enabled)
  {
    CarryRestLengths(rings, ids, points, old, oldIds);
  }
  motions = CarryByIds(motions, oldIds, ids, AffineMotion());
}
}
