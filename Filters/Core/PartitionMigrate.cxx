// SurfaceTracking core: PartitionedMesh::Migrate, the vertices that left a process's box moving
// to their owners with their state (Partition.h).
#include "Partition.h"

#include "PartitionMessages.h"

#include <algorithm>
#include <optional>

namespace surftrack
{
using messages::Reader;
using messages::Writer;

namespace
{
bool SameTriangle(const GlobalTriangle& a, const GlobalTriangle& b)
{
  return a.v == b.v && a.cell == b.cell;
}

bool TriangleLess(const GlobalTriangle& a, const GlobalTriangle& b)
{
  return a.cell != b.cell ? a.cell < b.cell : a.v < b.v;
}

// A vertex on its way to another process: its state and connectivity.
struct Migrant
{
  GlobalId id;
  Vec3 x, input, v;
  double res, det, fair;
  VertexStatus stat;
  AffineMotion motion;         // band flow's warm start
  std::vector<double> carried; // distributed remeshing: the carried arrays
  std::vector<GlobalId> ring, near;
  std::vector<double> rest, weights;
};
}

long long PartitionedMesh::Migrate(TrackerState& state, const std::vector<int>& destinations)
{
  std::optional<PhaseTimer> timer;
  if (this->Times)
  {
    timer.emplace(*this->Times, PartitionTimes::Migration);
  }
  const int me = this->C.Rank();
  const size_t nn = this->Neighbours.size();
  const size_t width = static_cast<size_t>(state.CarriedWidth);
  std::vector<std::vector<int>> leaving(nn);
  std::vector<char> leaves(this->Gid.size(), 0);
  long long stuck = 0, moving = 0;
  for (size_t i = 0; i < this->Gid.size(); ++i)
  {
    const int forced = i < destinations.size() ? destinations[i] : -1;
    if (!this->Own[i] || !state.X[i].allFinite() ||
      (forced < 0 ? this->D.Owns(me, state.X[i]) : forced == me))
    {
      continue;
    }
    const int dest = forced >= 0 ? (std::find(this->Neighbours.begin(), this->Neighbours.end(),
                                      forced) != this->Neighbours.end()
                                       ? forced
                                       : -1)
                                 : this->D.OwnerAmong(state.X[i], this->Neighbours);
    if (dest < 0)
    {
      ++stuck;
      continue;
    }
    const size_t k =
      std::find(this->Neighbours.begin(), this->Neighbours.end(), dest) - this->Neighbours.begin();
    leaving[k].push_back(static_cast<int>(i));
    leaves[i] = 1;
    ++moving;
  }
  stuck = this->C.Sum(stuck);
  if (this->C.Sum(moving) == 0)
  {
    return stuck;
  }

  // Each owned vertex's connectivity, by its local index.
  std::vector<int> ownedIndex(this->Gid.size(), -1);
  for (size_t i = 0, o = 0; i < this->Gid.size(); ++i)
  {
    if (this->Own[i])
    {
      ownedIndex[i] = static_cast<int>(o++);
    }
  }
  auto migrant = [&](size_t i) {
    Migrant m;
    m.id = this->Gid[i];
    m.x = state.X[i];
    m.input = this->Input[i];
    m.v = state.V[i];
    m.res = state.Res[i];
    m.det = state.Det[i];
    m.fair = state.FairDisp[i];
    m.stat = state.Stat[i];
    m.motion = state.Motions.empty() ? AffineMotion() : state.Motions[i];
    m.carried.assign(state.Carried.begin() + i * width, state.Carried.begin() + (i + 1) * width);
    const int r = this->RecordOf(ownedIndex[i]);
    const Connectivity& t = this->Topo;
    m.ring.assign(t.ringIds.begin() + t.ringOffsets[r], t.ringIds.begin() + t.ringOffsets[r + 1]);
    m.rest.assign(
      t.restLengths.begin() + t.ringOffsets[r], t.restLengths.begin() + t.ringOffsets[r + 1]);
    m.near.assign(t.nearIds.begin() + t.nearOffsets[r], t.nearIds.begin() + t.nearOffsets[r + 1]);
    m.weights.assign(
      t.nearWeights.begin() + t.nearOffsets[r], t.nearWeights.begin() + t.nearOffsets[r + 1]);
    return m;
  };
  // The triangles each neighbour gets: those around the vertices that go to it.
  std::vector<int> destination(this->Gid.size(), -1); // by local index: the neighbour
  for (size_t k = 0; k < nn; ++k)
  {
    for (int i : leaving[k])
    {
      destination[i] = static_cast<int>(k);
    }
  }
  std::vector<std::vector<GlobalTriangle>> tris(nn);
  for (const GlobalTriangle& t : this->Tris)
  {
    int sentTo[3] = { -1, -1, -1 };
    for (int c = 0; c < 3; ++c)
    {
      const int j = this->Local(t.v[c]);
      const int k = j >= 0 ? destination[j] : -1;
      if (k >= 0 && std::find(sentTo, sentTo + 3, k) == sentTo + 3)
      {
        sentTo[c] = k;
        tris[k].push_back(t);
      }
    }
  }
  std::vector<std::vector<char>> send(nn), recv;
  for (size_t k = 0; k < nn; ++k)
  {
    Writer out(send[k]);
    out.Put(static_cast<long long>(leaving[k].size()));
    out.Put(static_cast<char>(!state.Motions.empty()));
    for (int i : leaving[k])
    {
      const Migrant m = migrant(i);
      out.Put(m.id);
      out.Put(m.x);
      out.Put(m.input);
      out.Put(m.v);
      out.Put(m.res);
      out.Put(m.det);
      out.Put(m.fair);
      out.Put(m.stat);
      if (!state.Motions.empty())
      {
        out.Put(m.motion);
      }
      if (width > 0)
      {
        out.PutVector(m.carried);
      }
      out.PutVector(m.ring);
      out.PutVector(m.rest);
      out.PutVector(m.near);
      out.PutVector(m.weights);
    }
    out.PutVector(tris[k]);
  }
  this->C.Exchange(this->Neighbours, send, recv);

  // The vertices that arrive, in id order, and their triangles.
  std::vector<Migrant> arrived;
  const size_t trianglesBefore = this->Tris.size();
  bool motions = !state.Motions.empty(); // kept, when here or in an arrival
  for (size_t k = 0; k < nn; ++k)
  {
    Reader in(recv[k]);
    const long long count = in.Get<long long>();
    const bool withMotions = in.Get<char>() != 0;
    motions = motions || (withMotions && count > 0);
    for (long long c = 0; c < count; ++c)
    {
      Migrant m;
      m.id = in.Get<GlobalId>();
      m.x = in.Get<Vec3>();
      m.input = in.Get<Vec3>();
      m.v = in.Get<Vec3>();
      m.res = in.Get<double>();
      m.det = in.Get<double>();
      m.fair = in.Get<double>();
      m.stat = in.Get<VertexStatus>();
      if (withMotions)
      {
        m.motion = in.Get<AffineMotion>();
      }
      if (width > 0)
      {
        m.carried = in.GetVector<double>();
      }
      m.ring = in.GetVector<GlobalId>();
      m.rest = in.GetVector<double>();
      m.near = in.GetVector<GlobalId>();
      m.weights = in.GetVector<double>();
      arrived.push_back(std::move(m));
    }
    const std::vector<GlobalTriangle> tris = in.GetVector<GlobalTriangle>();
    this->Tris.insert(this->Tris.end(), tris.begin(), tris.end());
  }
  std::sort(
    arrived.begin(), arrived.end(), [](const Migrant& a, const Migrant& b) { return a.id < b.id; });

  // The owned-only local set: the vertices that stay and those that arrive, merged in id order;
  // then the ghosts again. The global lists stay where they are: the stayers keep their records,
  // the arrivals' are appended, the leavers' are dead until there are many (then compacted).
  TrackerState next;
  std::vector<GlobalId> ids;
  std::vector<Vec3> input;
  const size_t count = this->Gid.size() + arrived.size();
  for (auto* v : { &input, &next.X, &next.V })
  {
    v->reserve(count);
  }
  for (auto* v : { &next.Res, &next.Det, &next.FairDisp })
  {
    v->reserve(count);
  }
  ids.reserve(count);
  next.Stat.reserve(count);
  next.Motions.reserve(motions ? count : 0);
  next.CarriedWidth = state.CarriedWidth;
  auto append = [&](GlobalId id, const Vec3& x, const Vec3& in, const Vec3& v, double res,
                  double det, double fair, VertexStatus stat, const AffineMotion& motion,
                  const double* carried) {
    ids.push_back(id);
    next.Carried.insert(next.Carried.end(), carried, carried + width);
    if (motions)
    {
      next.Motions.push_back(motion);
    }
    input.push_back(in);
    next.X.push_back(x);
    next.V.push_back(v);
    next.Res.push_back(res);
    next.Det.push_back(det);
    next.FairDisp.push_back(fair);
    next.Stat.push_back(stat);
  };
  Connectivity& t = this->Topo;
  std::vector<int> records;
  records.reserve(count);
  Previous previous;
  previous.index.reserve(count);
  auto arrive = [&](const Migrant& m) {
    previous.index.push_back(-1);
    append(m.id, m.x, m.input, m.v, m.res, m.det, m.fair, m.stat, m.motion, m.carried.data());
    records.push_back(static_cast<int>(t.ringOffsets.size()) - 1);
    t.ringIds.insert(t.ringIds.end(), m.ring.begin(), m.ring.end());
    t.restLengths.insert(t.restLengths.end(), m.rest.begin(), m.rest.end());
    t.ringOffsets.push_back(static_cast<int>(t.ringIds.size()));
    t.nearIds.insert(t.nearIds.end(), m.near.begin(), m.near.end());
    t.nearWeights.insert(t.nearWeights.end(), m.weights.begin(), m.weights.end());
    t.nearOffsets.push_back(static_cast<int>(t.nearIds.size()));
  };
  auto next_arrival = arrived.begin();
  for (size_t i = 0; i < this->Gid.size(); ++i)
  {
    if (!this->Own[i])
    {
      continue;
    }
    const int r = this->RecordOf(ownedIndex[i]);
    if (leaves[i])
    {
      this->DeadEntries += static_cast<size_t>(t.ringOffsets[r + 1] - t.ringOffsets[r]) +
        static_cast<size_t>(t.nearOffsets[r + 1] - t.nearOffsets[r]);
      continue;
    }
    for (; next_arrival != arrived.end() && next_arrival->id < this->Gid[i]; ++next_arrival)
    {
      arrive(*next_arrival);
    }
    records.push_back(r);
    previous.index.push_back(static_cast<int>(i));
    append(this->Gid[i], state.X[i], this->Input[i], state.V[i], state.Res[i], state.Det[i],
      state.FairDisp[i], state.Stat[i], state.Motions.empty() ? AffineMotion() : state.Motions[i],
      state.Carried.data() + i * width);
  }
  for (; next_arrival != arrived.end(); ++next_arrival)
  {
    arrive(*next_arrival);
  }
  this->Record = std::move(records);
  this->Recorded = true;
  if (4 * this->DeadEntries > t.ringIds.size() + t.nearIds.size())
  {
    this->Compacted(this->SpareTopo);
    std::swap(this->Topo, this->SpareTopo);
    this->Record.clear();
    this->Recorded = false;
    this->DeadEntries = 0;
  }
  // The triangles that still have an owned vertex, each once, in order (those kept are sorted:
  // the received ones are merged in).
  if (!std::is_sorted(this->Tris.begin(), this->Tris.begin() + trianglesBefore, TriangleLess))
  {
    std::sort(this->Tris.begin(), this->Tris.begin() + trianglesBefore, TriangleLess);
  }
  std::sort(this->Tris.begin() + trianglesBefore, this->Tris.end(), TriangleLess);
  std::inplace_merge(
    this->Tris.begin(), this->Tris.begin() + trianglesBefore, this->Tris.end(), TriangleLess);
  this->Tris.erase(
    std::unique(this->Tris.begin(), this->Tris.end(), SameTriangle), this->Tris.end());
  previous.ids = std::move(this->Gid);
  previous.ring = std::move(state.Ring);
  previous.near = std::move(state.Near);
  this->Gid = std::move(ids);
  this->IndexIds();
  this->Tris.erase(std::remove_if(this->Tris.begin(), this->Tris.end(),
                     [&](const GlobalTriangle& g) {
                       return std::none_of(
                         g.v.begin(), g.v.end(), [&](GlobalId id) { return this->Local(id) >= 0; });
                     }),
    this->Tris.end());
  this->Own.assign(this->Gid.size(), 1);
  this->Input = std::move(input);
  state = std::move(next);
  timer.reset();
  if (!this->Rebuild(state, {}, &previous))
  {
    stuck += 1; // a ghost no neighbour owns: reported like a vertex that could not move
  }
  this->SpareRing = std::move(previous.ring);
  this->SpareNear = std::move(previous.near);
  return stuck;
}
}
