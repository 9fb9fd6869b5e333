#include "RestLengths.h"

#include <algorithm>
#include <utility>

namespace surftrack
{
void CarryRestLengths(MeshRings& rings, const std::vector<std::int64_t>& ids,
  const std::vector<Vec3>& points, const MeshRings& old, const std::vector<std::int64_t>& oldIds)
{
  // The old directed edges by their ids, sorted, for binary search.
  using Edge = std::pair<std::pair<std::int64_t, std::int64_t>, double>;
  std::vector<Edge> before;
  before.reserve(old.neighbours.size());
  for (size_t i = 0; i + 1 < old.offsets.size() && i < oldIds.size(); ++i)
  {
    for (int e = old.offsets[i]; e < old.offsets[i + 1]; ++e)
    {
      before.push_back({ { oldIds[i], oldIds[old.neighbours[e]] }, old.restLengths[e] });
    }
  }
  std::sort(before.begin(), before.end());
  for (size_t i = 0; i + 1 < rings.offsets.size() && i < ids.size(); ++i)
  {
    for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
    {
      const int j = rings.neighbours[e];
      const std::pair<std::int64_t, std::int64_t> key{ ids[i], ids[j] };
      const auto it = std::lower_bound(before.begin(), before.end(), Edge{ key, -1.0 });
      rings.restLengths[e] =
        it != before.end() && it->first == key ? it->second : (points[i] - points[j]).norm();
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
