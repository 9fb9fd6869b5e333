// SurfaceTracking core: PartitionTracker::MakeOutput, what one process of a distributed run
// outputs (PartitionTracker.h).
#include "PartitionTracker.h"

#include <algorithm>

namespace surftrack
{
PartitionTracker::Output PartitionTracker::MakeOutput(
  const GridField& field, const ParallelFor& parallelFor)
{
  PhaseTimer timer(this->Spent, PartitionTimes::Output);
  PartitionedMesh& part = *this->P;
  Output all;
  all.ids = part.Ids();
  all.owned = part.Owned();
  all.points = this->T.Points();
  all.input = part.InputPoints();
  all.velocity = this->T.Velocity();
  all.residual = this->T.Residual();
  all.determinacy = this->T.Determinacy();
  all.fairing = this->T.FairingDisplacement();
  all.status = this->T.Status();
  this->T.SurfaceMeasures(field, all.normalSpeed, all.surfaceDistance, parallelFor);
  std::vector<VertexArray> arrays = { Entries(all.points), Entries(all.input),
    Entries(all.velocity), Entries(all.residual), Entries(all.determinacy), Entries(all.fairing),
    Entries(all.status), Entries(all.normalSpeed), Entries(all.surfaceDistance) };
  const size_t width = static_cast<size_t>(this->Width);
  all.carried = this->Carried;
  if (width > 0)
  {
    arrays.push_back({ all.carried.data(), width * sizeof(double) });
  }
  part.Sync(arrays);

  // The triangles this process outputs, and the vertices they and it own.
  const size_t n = all.ids.size();
  std::vector<char> keep(all.owned.begin(), all.owned.end());
  std::vector<std::array<int, 3>> tris;
  for (const GlobalTriangle& t : part.Triangles())
  {
    const int lowest = part.Local(*std::min_element(t.v.begin(), t.v.end()));
    if (lowest < 0 || !all.owned[lowest])
    {
      continue;
    }
    const std::array<int, 3> local = { part.Local(t.v[0]), part.Local(t.v[1]), part.Local(t.v[2]) };
    if (std::find(local.begin(), local.end(), -1) != local.end())
    {
      continue; // a corner no neighbour held (counted in Stranded())
    }
    for (int c : local)
    {
      keep[c] = 1;
    }
    tris.push_back(local);
    all.cells.push_back(t.cell);
  }
  std::vector<int> index(n, -1);
  Output out;
  out.width = this->Width;
  for (size_t i = 0; i < n; ++i)
  {
    if (!keep[i])
    {
      continue;
    }
    index[i] = static_cast<int>(out.ids.size());
    out.ids.push_back(all.ids[i]);
    out.owned.push_back(all.owned[i]);
    out.points.push_back(all.points[i]);
    out.input.push_back(all.input[i]);
    out.velocity.push_back(all.velocity[i]);
    out.residual.push_back(all.residual[i]);
    out.determinacy.push_back(all.determinacy[i]);
    out.fairing.push_back(all.fairing[i]);
    out.normalSpeed.push_back(all.normalSpeed[i]);
    out.surfaceDistance.push_back(all.surfaceDistance[i]);
    out.status.push_back(all.status[i]);
    out.carried.insert(
      out.carried.end(), all.carried.begin() + i * width, all.carried.begin() + (i + 1) * width);
  }
  for (const auto& t : tris)
  {
    out.triangles.push_back({ index[t[0]], index[t[1]], index[t[2]] });
  }
  out.cells = std::move(all.cells);
  return out;
}
}
