#include "Partition.h"

#include "PartitionMessages.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>

namespace surftrack
{
using messages::Reader;
using messages::Writer;

namespace
{
// The ids of the triangles' corners and of the ring/neighbourhood lists, sorted and unique.
void SortUnique(std::vector<GlobalId>& ids)
{
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}
}

//------------------------------------------------------------------------------
PartitionedMesh::PartitionedMesh(Communicator& comm, Decomposition decomposition)
  : C(comm)
  , D(std::move(decomposition))
{
}

void PartitionedMesh::SetReach(int reach)
{
  // The ghosts' senders change: nothing can be synced until RebuildGhosts.
  this->Neighbours = this->D.Neighbours(this->C.Rank(), reach);
  this->SendTo.assign(this->Neighbours.size(), {});
  this->ReceiveFrom.assign(this->Neighbours.size(), {});
}

void PartitionedMesh::IndexIds()
{
  this->Bucket.clear();
  this->Base = this->Gid.empty() ? 0 : this->Gid.front();
  this->Shift = 0;
  if (this->Gid.empty())
  {
    return;
  }
  const std::uint64_t range = static_cast<std::uint64_t>(this->Gid.back() - this->Base);
  while ((range >> this->Shift) > this->Gid.size())
  {
    ++this->Shift;
  }
  const std::size_t buckets = static_cast<std::size_t>(range >> this->Shift) + 1;
  this->Bucket.assign(buckets + 1, 0);
  std::size_t i = 0;
  for (std::size_t b = 0; b <= buckets; ++b)
  {
    while (i < this->Gid.size() &&
      (static_cast<std::uint64_t>(this->Gid[i] - this->Base) >> this->Shift) < b)
    {
      ++i;
    }
    this->Bucket[b] = static_cast<int>(i);
  }
}

std::vector<std::array<int, 3>> PartitionedMesh::LocalTriangles() const
{
  std::vector<std::array<int, 3>> local;
  for (const GlobalTriangle& t : this->Tris)
  {
    const std::array<int, 3> l = { this->Local(t.v[0]), this->Local(t.v[1]), this->Local(t.v[2]) };
    if (std::find(l.begin(), l.end(), -1) == l.end())
    {
      local.push_back(l);
    }
  }
  return local;
}

void PartitionedMesh::SetOwned(
  std::vector<GlobalId> ids, std::vector<Vec3> input, std::vector<GlobalTriangle> tris)
{
  this->Gid = std::move(ids);
  this->IndexIds();
  this->Own.assign(this->Gid.size(), 1);
  this->Input = std::move(input);
  this->Tris = std::move(tris);
  this->Topo = Connectivity();
  this->Topo.ringOffsets.assign(this->Gid.size() + 1, 0);
  this->Topo.nearOffsets.assign(this->Gid.size() + 1, 0);
  this->Record.clear();
  this->Recorded = false;
  this->DeadEntries = 0;
  this->SendTo.assign(this->Neighbours.size(), {});
  this->ReceiveFrom.assign(this->Neighbours.size(), {});
}

void PartitionedMesh::SetConnectivity(Connectivity connectivity)
{
  this->Topo = std::move(connectivity);
  this->Record.clear();
  this->Recorded = false;
  this->DeadEntries = 0;
}

void PartitionedMesh::Compacted(Connectivity& out) const
{
  const Connectivity& t = this->Topo;
  out.ringOffsets.assign(1, 0);
  out.nearOffsets.assign(1, 0);
  out.ringIds.clear();
  out.restLengths.clear();
  out.nearIds.clear();
  out.nearWeights.clear();
  out.radius = t.radius;
  const int owned = this->OwnedRecords();
  for (int o = 0; o < owned; ++o)
  {
    const int r = this->RecordOf(o);
    const int r0 = t.ringOffsets[r], r1 = t.ringOffsets[r + 1];
    const int n0 = t.nearOffsets[r], n1 = t.nearOffsets[r + 1];
    out.ringIds.insert(out.ringIds.end(), t.ringIds.begin() + r0, t.ringIds.begin() + r1);
    out.restLengths.insert(
      out.restLengths.end(), t.restLengths.begin() + r0, t.restLengths.begin() + r1);
    out.nearIds.insert(out.nearIds.end(), t.nearIds.begin() + n0, t.nearIds.begin() + n1);
    out.nearWeights.insert(
      out.nearWeights.end(), t.nearWeights.begin() + n0, t.nearWeights.begin() + n1);
    out.ringOffsets.push_back(static_cast<int>(out.ringIds.size()));
    out.nearOffsets.push_back(static_cast<int>(out.nearIds.size()));
  }
}

PartitionedMesh::Connectivity PartitionedMesh::GetConnectivity() const
{
  if (!this->Recorded)
  {
    return this->Topo;
  }
  Connectivity out;
  this->Compacted(out);
  return out;
}

namespace
{
// Calls visit(global index e, old local index) for the entries [begin, end) of owned vertex o's
// global list when its old local list (offsets of the previous local set) holds them all, one to
// one in order, and returns true; else returns false.
template <typename Visit>
bool ThroughOldList(const std::vector<int>& index, int o, int begin, int end,
  const std::vector<int>& oldOffsets, const std::vector<int>& oldList, Visit visit)
{
  const int p = index[o];
  if (p < 0 || oldOffsets[p + 1] - oldOffsets[p] != end - begin)
  {
    return false;
  }
  for (int e = begin, q = oldOffsets[p]; e < end; ++e, ++q)
  {
    visit(e, oldList[q]);
  }
  return true;
}
}

std::vector<GlobalId> PartitionedMesh::NeededGhosts(
  const std::vector<GlobalId>& extra, const Previous* previous) const
{
  // Most ids are owned here: only the others are collected (a local one once), then sorted.
  std::vector<GlobalId> needed;
  std::vector<char> taken(this->Own.begin(), this->Own.end()); // owned, or collected already
  auto add = [&](GlobalId id) {
    const int j = this->Local(id);
    if (j < 0)
    {
      needed.push_back(id);
    }
    else if (!taken[j])
    {
      taken[j] = 1;
      needed.push_back(id);
    }
  };
  const Connectivity& t = this->Topo;
  // Through the old local lists: whether each old local vertex is owned now or collected.
  std::vector<char> takenOld;
  if (previous)
  {
    takenOld.resize(previous->ids.size());
    for (size_t j = 0; j < takenOld.size(); ++j)
    {
      const int k = this->Local(previous->ids[j]);
      takenOld[j] = k >= 0 && this->Own[k];
    }
  }
  auto addOld = [&](int, int j) {
    if (!takenOld[j])
    {
      takenOld[j] = 1;
      needed.push_back(previous->ids[j]);
    }
  };
  const int owned = this->OwnedRecords();
  for (int o = 0; o < owned; ++o)
  {
    const int r = this->RecordOf(o);
    const int r0 = t.ringOffsets[r], r1 = t.ringOffsets[r + 1];
    const int n0 = t.nearOffsets[r], n1 = t.nearOffsets[r + 1];
    if (!previous ||
      !ThroughOldList(
        previous->index, o, r0, r1, previous->ring.offsets, previous->ring.neighbours, addOld))
    {
      std::for_each(t.ringIds.begin() + r0, t.ringIds.begin() + r1, add);
    }
    if (!previous ||
      !ThroughOldList(
        previous->index, o, n0, n1, previous->near.offsets, previous->near.samples, addOld))
    {
      std::for_each(t.nearIds.begin() + n0, t.nearIds.begin() + n1, add);
    }
  }
  std::for_each(extra.begin(), extra.end(), add);
  for (const GlobalTriangle& g : this->Tris)
  {
    std::for_each(g.v.begin(), g.v.end(), add);
  }
  SortUnique(needed);
  return needed;
}

void PartitionedMesh::Remap(TrackerState& state, const std::vector<GlobalId>& newIds,
  std::vector<char> newOwned, std::vector<Vec3> newInput)
{
  const size_t n = newIds.size();
  std::vector<int> from(n, -1);
  for (size_t i = 0, j = 0; i < n; ++i)
  {
    while (j < this->Gid.size() && this->Gid[j] < newIds[i])
    {
      ++j;
    }
    if (j < this->Gid.size() && this->Gid[j] == newIds[i])
    {
      from[i] = static_cast<int>(j);
    }
  }
  auto remap = [&](auto& values, auto fill) {
    std::remove_reference_t<decltype(values)> out(n, fill);
    for (size_t i = 0; i < n; ++i)
    {
      if (from[i] >= 0 && static_cast<size_t>(from[i]) < values.size())
      {
        out[i] = values[from[i]];
      }
    }
    values.swap(out);
  };
  const double nan = std::nan("");
  remap(state.X, Vec3(nan, nan, nan));
  remap(state.V, Vec3::Zero());
  remap(state.Res, 0.0);
  remap(state.Det, 0.0);
  remap(state.FairDisp, 0.0);
  remap(state.Stat, VertexStatus::Degenerate);
  if (!state.Motions.empty())
  {
    remap(state.Motions, AffineMotion());
  }
  const size_t w = static_cast<size_t>(state.CarriedWidth);
  if (w > 0)
  {
    std::vector<double> out(n * w, 0.0);
    for (size_t i = 0; i < n; ++i)
    {
      if (from[i] >= 0 && (static_cast<size_t>(from[i]) + 1) * w <= state.Carried.size())
      {
        std::copy_n(state.Carried.begin() + from[i] * w, w, out.begin() + i * w);
      }
    }
    state.Carried.swap(out);
  }
  this->Gid = newIds;
  this->IndexIds();
  this->Own = std::move(newOwned);
  this->Input = std::move(newInput);
}

void PartitionedMesh::LocalConnectivity(TrackerState& state, const Previous* previous)
{
  // Written into the spare buffers (the lists before the last rebuild: their memory reused),
  // which then keep the state's old lists.
  const size_t n = this->Gid.size();
  MeshRings ring = std::move(this->SpareRing);
  ring.offsets.assign(n + 1, 0);
  Neighbourhoods near = std::move(this->SpareNear);
  near.radius = this->Topo.radius;
  near.offsets.assign(n + 1, 0);
  const Connectivity& t = this->Topo;
  // Written through pointers into lists sized for the owned vertices' entries, then cut to what
  // was written. The spare buffers keep their memory from step to step (a reallocation, with a
  // margin, only when the entries outgrow them: fresh memory costs its page faults).
  size_t ringEntries = 0, nearEntries = 0;
  for (int o = 0, owned = this->OwnedRecords(); o < owned; ++o)
  {
    const int r = this->RecordOf(o);
    ringEntries += static_cast<size_t>(t.ringOffsets[r + 1] - t.ringOffsets[r]);
    nearEntries += static_cast<size_t>(t.nearOffsets[r + 1] - t.nearOffsets[r]);
  }
  auto fit = [](auto& values, size_t size) {
    if (values.capacity() < size)
    {
      values.clear(); // nothing to copy: every entry is written below
      values.reserve(size + size / 8);
    }
    values.resize(size);
  };
  fit(ring.neighbours, ringEntries);
  fit(ring.restLengths, ringEntries);
  fit(near.samples, nearEntries);
  fit(near.weights, nearEntries);
  // The new local index of each old local vertex (-1: not local now).
  std::vector<int> now;
  if (previous)
  {
    now.resize(previous->ids.size());
    for (size_t j = 0; j < now.size(); ++j)
    {
      now[j] = this->Local(previous->ids[j]);
    }
  }
  // Each owned vertex's global lists as local indices, the ids not local dropped: through its
  // old local lists when they held every entry (a vertex that stayed), else by id.
  struct Out
  {
    int* list;
    double* values;
    std::size_t count = 0;
    void Put(int j, double value)
    {
      if (j >= 0)
      {
        this->list[this->count] = j;
        this->values[this->count++] = value;
      }
    }
  };
  Out ringOut{ ring.neighbours.data(), ring.restLengths.data() };
  Out nearOut{ near.samples.data(), near.weights.data() };
  int o = 0; // owned vertices in order
  for (size_t i = 0; i < n; ++i)
  {
    if (this->Own[i])
    {
      const int r = this->RecordOf(o);
      const int r0 = t.ringOffsets[r], r1 = t.ringOffsets[r + 1];
      const int n0 = t.nearOffsets[r], n1 = t.nearOffsets[r + 1];
      if (!previous ||
        !ThroughOldList(previous->index, o, r0, r1, previous->ring.offsets,
          previous->ring.neighbours, [&](int e, int j) { ringOut.Put(now[j], t.restLengths[e]); }))
      {
        for (int e = r0; e < r1; ++e)
        {
          ringOut.Put(this->Local(t.ringIds[e]), t.restLengths[e]);
        }
      }
      if (!previous ||
        !ThroughOldList(previous->index, o, n0, n1, previous->near.offsets, previous->near.samples,
          [&](int e, int j) { nearOut.Put(now[j], t.nearWeights[e]); }))
      {
        for (int e = n0; e < n1; ++e)
        {
          nearOut.Put(this->Local(t.nearIds[e]), t.nearWeights[e]);
        }
      }
      ++o;
    }
    ring.offsets[i + 1] = static_cast<int>(ringOut.count);
    near.offsets[i + 1] = static_cast<int>(nearOut.count);
  }
  ring.neighbours.resize(ringOut.count);
  ring.restLengths.resize(ringOut.count);
  near.samples.resize(nearOut.count);
  near.weights.resize(nearOut.count);
  this->SpareRing = std::move(state.Ring);
  this->SpareNear = std::move(state.Near);
  state.Ring = std::move(ring);
  state.Near = std::move(near);
}

void PartitionedMesh::StoreRestLengths(const MeshRings& ring)
{
  // Each owned vertex's local ring is its global list without the ids that are not local, in
  // order.
  if (ring.offsets.size() != this->Gid.size() + 1)
  {
    return;
  }
  Connectivity& t = this->Topo;
  for (size_t i = 0, o = 0; i < this->Gid.size(); ++i)
  {
    if (!this->Own[i])
    {
      continue;
    }
    int e = ring.offsets[i];
    const int r = this->RecordOf(static_cast<int>(o));
    for (int g = t.ringOffsets[r]; g < t.ringOffsets[r + 1] && e < ring.offsets[i + 1]; ++g)
    {
      if (this->Gid[ring.neighbours[e]] == t.ringIds[g])
      {
        t.restLengths[g] = ring.restLengths[e++];
      }
    }
    ++o;
  }
}

bool PartitionedMesh::RebuildGhosts(TrackerState& state, const std::vector<GlobalId>& extra)
{
  return this->Rebuild(state, extra, nullptr);
}

bool PartitionedMesh::Rebuild(
  TrackerState& state, const std::vector<GlobalId>& extra, const Previous* previous)
{
  std::optional<PhaseTimer> timer;
  if (this->Times)
  {
    timer.emplace(*this->Times, PartitionTimes::Ghosts);
  }
  std::vector<GlobalId> owned;
  std::vector<Vec3> ownedInput;
  for (size_t i = 0; i < this->Gid.size(); ++i)
  {
    if (this->Own[i])
    {
      owned.push_back(this->Gid[i]);
      ownedInput.push_back(this->Input[i]);
    }
  }
  const std::vector<GlobalId> needed = this->NeededGhosts(extra, previous);

  // Round 1: what each process needs; round 2: what each neighbour will send of it.
  const size_t nn = this->Neighbours.size();
  std::vector<std::vector<char>> send(nn), recv;
  for (size_t k = 0; k < nn; ++k)
  {
    Writer(send[k]).PutVector(needed);
  }
  this->C.Exchange(this->Neighbours, send, recv);
  std::vector<std::vector<GlobalId>> answer(nn), provided(nn);
  for (size_t k = 0; k < nn; ++k)
  {
    Reader in(recv[k]);
    const std::vector<GlobalId> asked = in.GetVector<GlobalId>();
    std::set_intersection(
      asked.begin(), asked.end(), owned.begin(), owned.end(), std::back_inserter(answer[k]));
    send[k].clear();
    Writer(send[k]).PutVector(answer[k]);
  }
  this->C.Exchange(this->Neighbours, send, recv);
  std::vector<GlobalId> got;
  for (size_t k = 0; k < nn; ++k)
  {
    provided[k] = Reader(recv[k]).GetVector<GlobalId>();
    got.insert(got.end(), provided[k].begin(), provided[k].end());
  }
  std::sort(got.begin(), got.end());
  const bool complete = got == needed; // each needed ghost from exactly one neighbour
  const bool ok = this->C.Sum(complete ? 0 : 1) == 0;

  // The new local set: owned and needed ghosts, sorted.
  std::vector<GlobalId> ids;
  std::merge(owned.begin(), owned.end(), needed.begin(), needed.end(), std::back_inserter(ids));
  std::vector<char> own(ids.size(), 0);
  std::vector<Vec3> input(ids.size(), Vec3::Constant(std::nan("")));
  for (size_t i = 0, o = 0; i < ids.size(); ++i)
  {
    if (o < owned.size() && ids[i] == owned[o])
    {
      own[i] = 1;
      input[i] = ownedInput[o++];
    }
  }
  this->Remap(state, ids, std::move(own), std::move(input));
  this->SendTo.assign(nn, {});
  this->ReceiveFrom.assign(nn, {});
  for (size_t k = 0; k < nn; ++k)
  {
    for (GlobalId id : answer[k])
    {
      this->SendTo[k].push_back(this->Local(id));
    }
    for (GlobalId id : provided[k])
    {
      this->ReceiveFrom[k].push_back(this->Local(id));
    }
  }
  this->LocalConnectivity(state, previous);
  return ok;
}

void PartitionedMesh::Sync(const std::vector<VertexArray>& arrays)
{
  const size_t nn = this->Neighbours.size();
  std::vector<std::vector<char>> send(nn), recv;
  for (size_t k = 0; k < nn; ++k)
  {
    Writer out(send[k]);
    for (const VertexArray& a : arrays)
    {
      const std::vector<char> none(a.slots ? a.bytes : 0, 0);
      for (int i : this->SendTo[k])
      {
        const int e = a.slots ? a.slots[i] : i;
        out.Bytes(e >= 0 ? static_cast<const char*>(a.data) + e * a.bytes : none.data(), a.bytes);
      }
    }
  }
  this->C.Exchange(this->Neighbours, send, recv);
  for (size_t k = 0; k < nn; ++k)
  {
    Reader in(recv[k]);
    for (const VertexArray& a : arrays)
    {
      std::vector<char> dropped(a.slots ? a.bytes : 0);
      for (int i : this->ReceiveFrom[k])
      {
        const int e = a.slots ? a.slots[i] : i;
        in.Bytes(e >= 0 ? static_cast<char*>(a.data) + e * a.bytes : dropped.data(), a.bytes);
      }
    }
  }
}

Distribution PartitionedMesh::MakeDistribution()
{
  Distribution d;
  d.owned = this->Own;
  d.sync = [this](const std::vector<VertexArray>& arrays) { this->Sync(arrays); };
  d.sum = [this](long long value) { return this->C.Sum(value); };
  d.sums = [this](const std::vector<long long>& values) { return this->C.SumEach(values); };
  return d;
}

}
