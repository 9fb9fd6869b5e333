#include "Partition.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace surftrack
{
namespace
{
// Raw bytes in and out of a message.
class Writer
{
public:
  explicit Writer(std::vector<char>& buffer)
    : Buffer(buffer)
  {
  }
  void Bytes(const void* data, std::size_t n)
  {
    const char* p = static_cast<const char*>(data);
    this->Buffer.insert(this->Buffer.end(), p, p + n);
  }
  template <typename T>
  void Put(const T& value)
  {
    this->Bytes(&value, sizeof(T)); // plain data (Eigen's fixed-size vectors are plain arrays)
  }
  template <typename T>
  void PutVector(const std::vector<T>& values)
  {
    this->Put(static_cast<long long>(values.size()));
    this->Bytes(values.data(), values.size() * sizeof(T));
  }

private:
  std::vector<char>& Buffer;
};

class Reader
{
public:
  explicit Reader(const std::vector<char>& buffer)
    : Buffer(buffer)
  {
  }
  void Bytes(void* data, std::size_t n)
  {
    if (this->Pos + n > this->Buffer.size())
    {
      throw std::runtime_error("Partition: a message is shorter than its contents");
    }
    if (n == 0)
    {
      return; // an empty vector's data() may be null, which memcpy must not get
    }
    std::memcpy(data, this->Buffer.data() + this->Pos, n);
    this->Pos += n;
  }
  template <typename T>
  T Get()
  {
    T value;
    this->Bytes(&value, sizeof(T));
    return value;
  }
  template <typename T>
  std::vector<T> GetVector()
  {
    std::vector<T> values(static_cast<std::size_t>(this->Get<long long>()));
    this->Bytes(values.data(), values.size() * sizeof(T));
    return values;
  }

private:
  const std::vector<char>& Buffer;
  std::size_t Pos = 0;
};

// Index coordinate of x along axis a, clamped to the grid (NaN stays NaN).
double Coordinate(const Decomposition& d, const Vec3& x, int a)
{
  const double u = (x[a] - d.origin[a]) / d.spacing[a];
  return std::clamp(u, 0.0, static_cast<double>(d.dims[a] - 1));
}

// The ids of the triangles' corners and of the ring/neighbourhood lists, sorted and unique.
void SortUnique(std::vector<GlobalId>& ids)
{
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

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
  std::vector<GlobalId> ring, near;
  std::vector<double> rest, weights;
};
}

//------------------------------------------------------------------------------
bool Decomposition::Owns(int r, const Vec3& x) const
{
  const auto& box = this->boxes[r];
  for (int a = 0; a < 3; ++a)
  {
    const double u = Coordinate(*this, x, a);
    const int lo = box[2 * a], hi = box[2 * a + 1];
    const bool top = hi == this->dims[a] - 1;
    if (!(u >= lo && (u < hi || (top && u <= hi)))) // NaN: false
    {
      return false;
    }
  }
  return true;
}

int Decomposition::OwnerAmong(const Vec3& x, const std::vector<int>& candidates) const
{
  for (int r : candidates)
  {
    if (this->Owns(r, x))
    {
      return r;
    }
  }
  return -1;
}

double Decomposition::Distance(int r, const Vec3& x) const
{
  const auto& box = this->boxes[r];
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double lo = this->origin[a] + box[2 * a] * this->spacing[a];
    const double hi = this->origin[a] + box[2 * a + 1] * this->spacing[a];
    const double d = std::max({ 0.0, lo - x[a], x[a] - hi });
    d2 += d * d;
  }
  return std::sqrt(d2);
}

std::vector<int> Decomposition::Neighbours(int r, int reach) const
{
  std::vector<int> near;
  const auto& a = this->boxes[r];
  for (int q = 0; q < static_cast<int>(this->boxes.size()); ++q)
  {
    const auto& b = this->boxes[q];
    int gap = 0;
    for (int k = 0; k < 3; ++k)
    {
      gap = std::max({ gap, b[2 * k] - a[2 * k + 1], a[2 * k] - b[2 * k + 1] });
    }
    if (q != r && gap <= reach)
    {
      near.push_back(q);
    }
  }
  return near;
}

std::string Decomposition::Check() const
{
  long long cells = 0;
  for (size_t r = 0; r < this->boxes.size(); ++r)
  {
    const auto& b = this->boxes[r];
    long long v = 1;
    for (int a = 0; a < 3; ++a)
    {
      if (b[2 * a] < 0 || b[2 * a + 1] > this->dims[a] - 1 || b[2 * a] >= b[2 * a + 1])
      {
        return "piece " + std::to_string(r) + " is not a box of cells inside the grid";
      }
      v *= b[2 * a + 1] - b[2 * a];
    }
    cells += v;
    for (size_t q = 0; q < r; ++q)
    {
      const auto& c = this->boxes[q];
      bool overlap = true;
      for (int a = 0; a < 3; ++a)
      {
        overlap = overlap && b[2 * a] < c[2 * a + 1] && c[2 * a] < b[2 * a + 1];
      }
      if (overlap)
      {
        return "pieces " + std::to_string(q) + " and " + std::to_string(r) + " overlap";
      }
    }
  }
  const long long whole =
    static_cast<long long>(this->dims[0] - 1) * (this->dims[1] - 1) * (this->dims[2] - 1);
  return cells == whole ? std::string() : std::string("the pieces do not cover the grid");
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

int PartitionedMesh::Local(GlobalId id) const
{
  const auto it = std::lower_bound(this->Gid.begin(), this->Gid.end(), id);
  return it != this->Gid.end() && *it == id ? static_cast<int>(it - this->Gid.begin()) : -1;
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
  this->Own.assign(this->Gid.size(), 1);
  this->Input = std::move(input);
  this->Tris = std::move(tris);
  this->Topo = Connectivity();
  this->Topo.ringOffsets.assign(this->Gid.size() + 1, 0);
  this->Topo.nearOffsets.assign(this->Gid.size() + 1, 0);
  this->SendTo.assign(this->Neighbours.size(), {});
  this->ReceiveFrom.assign(this->Neighbours.size(), {});
}

std::vector<GlobalId> PartitionedMesh::NeededGhosts() const
{
  std::vector<GlobalId> needed(this->Topo.ringIds);
  needed.insert(needed.end(), this->Topo.nearIds.begin(), this->Topo.nearIds.end());
  for (const GlobalTriangle& t : this->Tris)
  {
    needed.insert(needed.end(), t.v.begin(), t.v.end());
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
  this->Gid = newIds;
  this->Own = std::move(newOwned);
  this->Input = std::move(newInput);
}

void PartitionedMesh::LocalConnectivity(TrackerState& state) const
{
  const size_t n = this->Gid.size();
  MeshRings& ring = state.Ring;
  ring = MeshRings();
  ring.offsets.assign(n + 1, 0);
  Neighbourhoods& near = state.Near;
  near = Neighbourhoods();
  near.radius = this->Topo.radius;
  near.offsets.assign(n + 1, 0);
  int o = 0; // owned vertices in order
  for (size_t i = 0; i < n; ++i)
  {
    if (this->Own[i])
    {
      for (int e = this->Topo.ringOffsets[o]; e < this->Topo.ringOffsets[o + 1]; ++e)
      {
        const int j = this->Local(this->Topo.ringIds[e]);
        if (j >= 0)
        {
          ring.neighbours.push_back(j);
          ring.restLengths.push_back(this->Topo.restLengths[e]);
        }
      }
      for (int e = this->Topo.nearOffsets[o]; e < this->Topo.nearOffsets[o + 1]; ++e)
      {
        const int j = this->Local(this->Topo.nearIds[e]);
        if (j >= 0)
        {
          near.samples.push_back(j);
          near.weights.push_back(this->Topo.nearWeights[e]);
        }
      }
      ++o;
    }
    ring.offsets[i + 1] = static_cast<int>(ring.neighbours.size());
    near.offsets[i + 1] = static_cast<int>(near.samples.size());
  }
}

bool PartitionedMesh::RebuildGhosts(TrackerState& state, const std::vector<GlobalId>& extra)
{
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
  std::vector<GlobalId> wanted = this->NeededGhosts();
  wanted.insert(wanted.end(), extra.begin(), extra.end());
  SortUnique(wanted);
  std::vector<GlobalId> needed;
  std::set_difference(
    wanted.begin(), wanted.end(), owned.begin(), owned.end(), std::back_inserter(needed));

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
  this->LocalConnectivity(state);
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
      for (int i : this->SendTo[k])
      {
        out.Bytes(static_cast<const char*>(a.data) + i * a.bytes, a.bytes);
      }
    }
  }
  this->C.Exchange(this->Neighbours, send, recv);
  for (size_t k = 0; k < nn; ++k)
  {
    Reader in(recv[k]);
    for (const VertexArray& a : arrays)
    {
      for (int i : this->ReceiveFrom[k])
      {
        in.Bytes(static_cast<char*>(a.data) + i * a.bytes, a.bytes);
      }
    }
  }
}

std::vector<long long> Communicator::SumEach(const std::vector<long long>& values)
{
  const std::vector<long long> all = this->AllGather(values);
  std::vector<long long> sums(values.size(), 0);
  for (size_t i = 0; i < all.size(); ++i)
  {
    sums[i % values.size()] += all[i];
  }
  return sums;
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

long long PartitionedMesh::Migrate(TrackerState& state)
{
  const int me = this->C.Rank();
  const size_t nn = this->Neighbours.size();
  std::vector<std::vector<int>> leaving(nn);
  std::vector<char> leaves(this->Gid.size(), 0);
  long long stuck = 0, moving = 0;
  for (size_t i = 0; i < this->Gid.size(); ++i)
  {
    if (!this->Own[i] || !state.X[i].allFinite() || this->D.Owns(me, state.X[i]))
    {
      continue;
    }
    const int dest = this->D.OwnerAmong(state.X[i], this->Neighbours);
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
    const int o = ownedIndex[i];
    const Connectivity& t = this->Topo;
    m.ring.assign(t.ringIds.begin() + t.ringOffsets[o], t.ringIds.begin() + t.ringOffsets[o + 1]);
    m.rest.assign(
      t.restLengths.begin() + t.ringOffsets[o], t.restLengths.begin() + t.ringOffsets[o + 1]);
    m.near.assign(t.nearIds.begin() + t.nearOffsets[o], t.nearIds.begin() + t.nearOffsets[o + 1]);
    m.weights.assign(
      t.nearWeights.begin() + t.nearOffsets[o], t.nearWeights.begin() + t.nearOffsets[o + 1]);
    return m;
  };
  // The triangles each neighbour gets: those around the vertices that go to it.
  std::vector<std::pair<GlobalId, int>> destination; // (id, neighbour), sorted
  for (size_t k = 0; k < nn; ++k)
  {
    for (int i : leaving[k])
    {
      destination.emplace_back(this->Gid[i], static_cast<int>(k));
    }
  }
  std::sort(destination.begin(), destination.end());
  std::vector<std::vector<GlobalTriangle>> tris(nn);
  for (const GlobalTriangle& t : this->Tris)
  {
    int sentTo[3] = { -1, -1, -1 };
    for (int c = 0; c < 3; ++c)
    {
      const auto it = std::lower_bound(destination.begin(), destination.end(),
        std::make_pair(t.v[c], std::numeric_limits<int>::min()));
      if (it != destination.end() && it->first == t.v[c] &&
        std::find(sentTo, sentTo + 3, it->second) == sentTo + 3)
      {
        sentTo[c] = it->second;
        tris[it->second].push_back(t);
      }
    }
  }
  std::vector<std::vector<char>> send(nn), recv;
  for (size_t k = 0; k < nn; ++k)
  {
    Writer out(send[k]);
    out.Put(static_cast<long long>(leaving[k].size()));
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
      out.PutVector(m.ring);
      out.PutVector(m.rest);
      out.PutVector(m.near);
      out.PutVector(m.weights);
    }
    out.PutVector(tris[k]);
  }
  this->C.Exchange(this->Neighbours, send, recv);

  // The owned vertices that stay, and those that arrive, in id order.
  std::vector<Migrant> owned;
  for (size_t i = 0; i < this->Gid.size(); ++i)
  {
    if (this->Own[i] && !leaves[i])
    {
      owned.push_back(migrant(i));
    }
  }
  for (size_t k = 0; k < nn; ++k)
  {
    Reader in(recv[k]);
    const long long count = in.Get<long long>();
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
      m.ring = in.GetVector<GlobalId>();
      m.rest = in.GetVector<double>();
      m.near = in.GetVector<GlobalId>();
      m.weights = in.GetVector<double>();
      owned.push_back(std::move(m));
    }
    const std::vector<GlobalTriangle> tris = in.GetVector<GlobalTriangle>();
    this->Tris.insert(this->Tris.end(), tris.begin(), tris.end());
  }
  std::sort(
    owned.begin(), owned.end(), [](const Migrant& a, const Migrant& b) { return a.id < b.id; });

  // The owned-only local set, then the ghosts again.
  TrackerState next;
  Connectivity topo;
  topo.radius = this->Topo.radius;
  std::vector<GlobalId> ids;
  std::vector<Vec3> input;
  for (const Migrant& m : owned)
  {
    ids.push_back(m.id);
    input.push_back(m.input);
    next.X.push_back(m.x);
    next.V.push_back(m.v);
    next.Res.push_back(m.res);
    next.Det.push_back(m.det);
    next.FairDisp.push_back(m.fair);
    next.Stat.push_back(m.stat);
    topo.ringIds.insert(topo.ringIds.end(), m.ring.begin(), m.ring.end());
    topo.restLengths.insert(topo.restLengths.end(), m.rest.begin(), m.rest.end());
    topo.ringOffsets.push_back(static_cast<int>(topo.ringIds.size()));
    topo.nearIds.insert(topo.nearIds.end(), m.near.begin(), m.near.end());
    topo.nearWeights.insert(topo.nearWeights.end(), m.weights.begin(), m.weights.end());
    topo.nearOffsets.push_back(static_cast<int>(topo.nearIds.size()));
  }
  // The triangles that still have an owned vertex, each once.
  std::sort(this->Tris.begin(), this->Tris.end(), TriangleLess);
  this->Tris.erase(
    std::unique(this->Tris.begin(), this->Tris.end(), SameTriangle), this->Tris.end());
  this->Tris.erase(std::remove_if(this->Tris.begin(), this->Tris.end(),
                     [&](const GlobalTriangle& t) {
                       return std::none_of(t.v.begin(), t.v.end(), [&](GlobalId id) {
                         return std::binary_search(ids.begin(), ids.end(), id);
                       });
                     }),
    this->Tris.end());
  this->Gid = std::move(ids);
  this->Own.assign(this->Gid.size(), 1);
  this->Input = std::move(input);
  this->Topo = std::move(topo);
  state = std::move(next);
  if (!this->RebuildGhosts(state))
  {
    stuck += 1; // a ghost no neighbour owns: reported like a vertex that could not move
  }
  return stuck;
}
}
