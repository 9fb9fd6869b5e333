#include "PartitionTracker.h"

#include "MeshQuality.h"
#include "SurfaceRecovery.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace surftrack
{
namespace
{
// The neighbourhood radius R of rigid completion and band flow (as MeshTracker's: band flow's at
// most maxRadius cells of the mean spacing `cell`); 0 for the other methods.
double FitRadius(const TrackerOptions& options, double length, double cell)
{
  const VelocityMethod method = options.velocity.method;
  if (method != VelocityMethod::RigidCompletion && method != VelocityMethod::BandFlow)
  {
    return 0.0;
  }
  double radius = options.rigid.neighbourhoodRadius * length;
  if (method == VelocityMethod::BandFlow && options.band.maxRadius > 0.0)
  {
    radius = std::min(radius, options.band.maxRadius * cell);
  }
  return radius;
}

std::vector<GlobalId> OwnedIds(const PartitionedMesh& part)
{
  std::vector<GlobalId> ids;
  for (size_t i = 0; i < part.Ids().size(); ++i)
  {
    if (part.Owned()[i])
    {
      ids.push_back(part.Ids()[i]);
    }
  }
  return ids;
}

// Packs ids and positions for a neighbour; unpacks them.
void PackPoints(
  const std::vector<GlobalId>& ids, const std::vector<Vec3>& points, std::vector<char>& out)
{
  const long long n = static_cast<long long>(ids.size());
  out.resize(sizeof(n) + n * (sizeof(GlobalId) + sizeof(Vec3)));
  char* p = out.data();
  std::memcpy(p, &n, sizeof(n));
  p += sizeof(n);
  if (n == 0)
  {
    return; // an empty vector's data() may be null, which memcpy must not get
  }
  std::memcpy(p, ids.data(), n * sizeof(GlobalId));
  p += n * sizeof(GlobalId);
  std::memcpy(p, points.data(), n * sizeof(Vec3));
}

void UnpackPoints(
  const std::vector<char>& in, std::vector<GlobalId>& ids, std::vector<Vec3>& points)
{
  long long n = 0;
  std::memcpy(&n, in.data(), sizeof(n));
  const char* p = in.data() + sizeof(n);
  const size_t first = ids.size();
  ids.resize(first + n);
  points.resize(first + n);
  if (n == 0)
  {
    return;
  }
  std::memcpy(ids.data() + first, p, n * sizeof(GlobalId));
  p += n * sizeof(GlobalId);
  std::memcpy(points.data() + first, p, n * sizeof(Vec3));
}

// The area-weighted normals of the given mesh (MeshNormals, its triangles in their order) at the
// points `ids` (sorted; each in the mesh).
std::vector<Vec3> InitialNormals(
  const PartitionTracker::Mesh& mesh, const std::vector<GlobalId>& ids)
{
  std::vector<GlobalId> all(mesh.ids);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  auto index = [&](GlobalId id) {
    const auto it = std::lower_bound(all.begin(), all.end(), id);
    return it != all.end() && *it == id ? static_cast<int>(it - all.begin()) : -1;
  };
  std::vector<Vec3> X(all.size(), Vec3::Constant(NAN));
  for (size_t k = 0; k < mesh.ids.size(); ++k)
  {
    Vec3& x = X[index(mesh.ids[k])];
    if (!x.allFinite())
    {
      x = mesh.points[k];
    }
  }
  std::vector<std::array<int, 3>> tris;
  for (const GlobalTriangle& t : mesh.triangles)
  {
    const std::array<int, 3> local = { index(t.v[0]), index(t.v[1]), index(t.v[2]) };
    if (std::find(local.begin(), local.end(), -1) == local.end())
    {
      tris.push_back(local);
    }
  }
  const std::vector<Vec3> normals = MeshNormals(X, tris);
  std::vector<Vec3> out;
  out.reserve(ids.size());
  for (GlobalId id : ids)
  {
    out.push_back(normals[index(id)]);
  }
  return out;
}
}

PartitionTracker::PartitionTracker(Communicator& comm, Decomposition decomposition)
  : Timed(comm, Spent)
  , P(new PartitionedMesh(Timed, std::move(decomposition)))
{
  this->P->SetTimes(&this->Spent);
}

long long PartitionTracker::OwnedCount() const
{
  return std::count(this->P->Owned().begin(), this->P->Owned().end(), 1);
}

bool PartitionTracker::Start(const GridField& field, Mesh mesh, const TrackerOptions& options,
  int ghostCells, const ParallelFor& parallelFor, const NeighbourSearch& search,
  const RegionContour& contour)
{
  this->Opt = options;
  this->Stuck = 0;
  this->T = MeshTracker();
  this->Search = search;
  this->Change = MeshChanges();
  this->Changed = false;
  this->Refused = 0;
  this->Skipped = 0;
  this->Undone = 0;
  // Remeshing carries the rest positions and the given arrays with the vertices.
  const bool remeshing = options.remeshing.enabled;
  const bool changing = remeshing || options.remeshing.topologyChange;
  this->Contour = contour;
  this->Layout.clear();
  this->Width = 0;
  if (changing)
  {
    this->Layout.push_back({ "rest position", 3, ChannelMode::Linear, {} });
    for (const Channel& c : mesh.channels)
    {
      this->Layout.push_back({ c.name, c.components, c.mode, {} });
    }
    for (const Channel& c : this->Layout)
    {
      this->Width += c.components;
    }
  }
  std::vector<double> carried;
  GlobalId largest = -1;
  this->Spent = PartitionTimes();
  PhaseTimer timer(this->Spent, PartitionTimes::Start);
  PartitionedMesh& part = *this->P;
  Communicator& comm = part.Comm();
  const int me = comm.Rank();
  part.SetReach(ghostCells);

  // The points in this box, each once (a non-finite point belongs to process 0).
  std::vector<size_t> order(mesh.ids.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return mesh.ids[a] != mesh.ids[b] ? mesh.ids[a] < mesh.ids[b] : a < b;
  });
  std::vector<GlobalId> ids;
  std::vector<Vec3> points;
  for (size_t k : order)
  {
    const Vec3& x = mesh.points[k];
    const bool mine = x.allFinite() ? part.Boxes().Owns(me, x) : me == 0;
    largest = std::max(largest, mesh.ids[k]);
    if (mine && (ids.empty() || ids.back() != mesh.ids[k]))
    {
      ids.push_back(mesh.ids[k]);
      points.push_back(x);
      if (changing)
      {
        carried.insert(carried.end(), 3, 0.0); // the rest position, set below
        for (const Channel& c : mesh.channels)
        {
          const size_t m = static_cast<size_t>(c.components);
          carried.insert(carried.end(), c.values.begin() + k * m, c.values.begin() + (k + 1) * m);
        }
      }
    }
  }
  std::vector<GlobalTriangle> tris;
  for (const GlobalTriangle& t : mesh.triangles)
  {
    if (std::any_of(t.v.begin(), t.v.end(),
          [&](GlobalId id) { return std::binary_search(ids.begin(), ids.end(), id); }))
    {
      tris.push_back(t);
    }
  }
  const std::vector<Vec3> normals = InitialNormals(mesh, ids);
  mesh = Mesh();
  part.SetOwned(ids, points, std::move(tris));

  // Onto the surface, as the serial start: Newton, the search along the normal, then from the
  // neighbours (which reads the ghosts: the rings and their flags); the vertices that left the
  // box move.
  TrackerState s;
  s.Carried = std::move(carried);
  s.CarriedWidth = this->Width;
  s.X = std::move(points);
  std::vector<char> lost = ProjectInitialPoints(field, options, normals, s.X, s.Stat, parallelFor);
  const size_t n = s.X.size();
  s.V.assign(n, Vec3::Zero());
  s.Res.assign(n, 0.0);
  s.Det.assign(n, 0.0);
  s.FairDisp.assign(n, 0.0);
  this->BuildRings(s);
  std::vector<char> localLost(part.Ids().size(), 2);
  for (size_t i = 0, o = 0; i < localLost.size(); ++i)
  {
    if (part.Owned()[i])
    {
      localLost[i] = lost[o++];
    }
  }
  part.Sync({ Entries(localLost) });
  for (size_t i = 0; i < localLost.size(); ++i)
  {
    if (!part.Owned()[i] && localLost[i] == 1)
    {
      localLost[i] = 3; // found by its owner, if at all; not used before (as in a serial run)
    }
  }
  RecoverInitialPoints(
    field, options, s.Ring, part.LocalTriangles(), s.X, localLost, s.Stat, parallelFor);
  this->Stuck += part.Migrate(s);
  if (comm.Sum(this->OwnedCount()) == 0)
  {
    return false;
  }
  this->Length =
    MedianCurvatureRadius(field, options.velocity.formula, s.X, s.Stat, part.MakeDistribution());

  // Neighbours: within the ghost layer, the fit radius and a margin for stretched edges.
  const double radius = FitRadius(options, this->Length, field.MeanSpacing());
  this->Radius = radius;
  const double cell = part.Boxes().spacing.minCoeff();
  part.SetReach(ghostCells + 2 + static_cast<int>(std::ceil(radius / cell)));
  this->BuildRings(s);
  if (radius > 0.0)
  {
    this->BuildNeighbourhoods(s, search, radius);
  }
  if (!part.RebuildGhosts(s))
  {
    ++this->Stuck;
  }
  part.Sync({ Entries(s.X), Entries(s.Stat) });
  if (changing)
  {
    // The projected start is the shape fairing keeps (the remeshed one with remeshing, below).
    for (size_t i = 0; i < s.X.size(); ++i)
    {
      std::copy_n(s.X[i].data(), 3, s.Carried.begin() + i * this->Width);
    }
  }
  this->Carried = std::move(s.Carried);
  this->T.ImportState(
    std::move(s), part.LocalTriangles(), options, this->Length, part.MakeDistribution());
  this->StartEdge = 0.0;
  if (changing)
  {
    // Fresh ids above every id of the input (on every process: the whole surface, or the
    // contours' edge keys).
    long long top = largest;
    for (long long v : comm.AllGather({ largest }))
    {
      top = std::max(top, v);
    }
    this->IdBase = top + 1;
    // A process's part may grow to the whole mesh's cap (the surface can flow into one box).
    this->Cap = 8 * static_cast<std::size_t>(std::max(1LL, comm.Sum(this->OwnedCount())));
    if (remeshing)
    {
      this->RemeshMesh(field, options.remeshing.initialIterations, Relaxation::All, true, false,
        true, parallelFor);
    }
    // Topology change's coverage reads the start's edge length (this process's median).
    const double edge = MeasureQuality(this->T.Points(), this->P->LocalTriangles()).edgeMedian;
    this->StartEdge = std::isfinite(edge) ? edge : 0.0;
  }
  return true;
}

void PartitionTracker::BuildRings(TrackerState& state)
{
  // The directed edges from each owned vertex, as BuildRings (Fairing.h) finds them.
  PartitionedMesh& part = *this->P;
  const std::vector<GlobalId> owned = OwnedIds(part);
  auto isOwned = [&](GlobalId id) { return std::binary_search(owned.begin(), owned.end(), id); };
  std::vector<std::pair<GlobalId, GlobalId>> directed;
  for (const GlobalTriangle& t : part.Triangles())
  {
    for (int e = 0; e < 3; ++e)
    {
      const GlobalId a = t.v[e], b = t.v[(e + 1) % 3];
      if (a == b)
      {
        continue;
      }
      if (isOwned(a))
      {
        directed.emplace_back(a, b);
      }
      if (isOwned(b))
      {
        directed.emplace_back(b, a);
      }
    }
  }
  std::sort(directed.begin(), directed.end());
  directed.erase(std::unique(directed.begin(), directed.end()), directed.end());
  PartitionedMesh::Connectivity topo;
  topo.ringOffsets.assign(1, 0);
  size_t e = 0;
  for (GlobalId id : owned)
  {
    for (; e < directed.size() && directed[e].first == id; ++e)
    {
      topo.ringIds.push_back(directed[e].second);
    }
    topo.ringOffsets.push_back(static_cast<int>(topo.ringIds.size()));
  }
  topo.nearOffsets.assign(owned.size() + 1, 0);
  topo.restLengths.assign(topo.ringIds.size(), 0.0);
  part.SetConnectivity(topo);
  if (!part.RebuildGhosts(state))
  {
    ++this->Stuck;
  }
  part.Sync({ Entries(state.X) });
  // Rest lengths: the projected edge lengths, as the serial start measures them.
  for (size_t o = 0; o < owned.size(); ++o)
  {
    const Vec3& a = state.X[part.Local(owned[o])];
    for (int k = topo.ringOffsets[o]; k < topo.ringOffsets[o + 1]; ++k)
    {
      topo.restLengths[k] = (a - state.X[part.Local(topo.ringIds[k])]).norm();
    }
  }
  part.SetConnectivity(std::move(topo));
}

void PartitionTracker::BuildNeighbourhoods(
  TrackerState& state, const NeighbourSearch& search, double radius)
{
  PartitionedMesh& part = *this->P;
  Communicator& comm = part.Comm();
  const Decomposition& boxes = part.Boxes();
  const std::vector<int>& neighbours = part.NeighbourRanks();
  const double reach = radius * (1.0 + 1e-6) + 1e-9 * boxes.spacing.mean();

  // Every finite point within R of this box: the owned ones, and those the neighbours send.
  std::vector<GlobalId> ids;
  std::vector<Vec3> points;
  for (size_t i = 0; i < part.Ids().size(); ++i)
  {
    if (part.Owned()[i] && state.X[i].allFinite())
    {
      ids.push_back(part.Ids()[i]);
      points.push_back(state.X[i]);
    }
  }
  const size_t ownedCount = ids.size();
  std::vector<std::vector<int>> sent(neighbours.size()); // indices into ids
  std::vector<std::vector<char>> send(neighbours.size()), recv;
  for (size_t k = 0; k < neighbours.size(); ++k)
  {
    std::vector<GlobalId> kids;
    std::vector<Vec3> kpoints;
    for (size_t i = 0; i < ownedCount; ++i)
    {
      if (boxes.Distance(neighbours[k], points[i]) <= reach)
      {
        sent[k].push_back(static_cast<int>(i));
        kids.push_back(ids[i]);
        kpoints.push_back(points[i]);
      }
    }
    PackPoints(kids, kpoints, send[k]);
  }
  comm.Exchange(neighbours, send, recv);
  std::vector<std::pair<size_t, size_t>> received(neighbours.size()); // [first, last) in ids
  for (size_t k = 0; k < neighbours.size(); ++k)
  {
    received[k].first = ids.size();
    UnpackPoints(recv[k], ids, points);
    received[k].second = ids.size();
  }

  // The greedy choice of fit samples in id order (MaterialNeighbourhoods): a point becomes a
  // sample unless an earlier sample lies within R/4. Each process decides its own points in id
  // order as far as the earlier points near them are decided, then tells its neighbours, until
  // all are. As in the serial walk, a new sample marks the later points within R/4 as covered
  // (one search per sample). A point waits while an undecided earlier point may lie within R/4:
  // one in a neighbouring cell of a grid of cells R/4 wide (a superset of those within R/4:
  // waiting longer than needed only takes another round; every decision is the serial one).
  std::vector<int> byId(ids.size());
  std::iota(byId.begin(), byId.end(), 0);
  std::sort(byId.begin(), byId.end(), [&](int a, int b) { return ids[a] < ids[b]; });
  const PointQuery nearPoints = search(points);
  const double cover = 0.25 * radius;
  const double width = cover * (1.0 + 1e-6); // a rounding margin
  auto cellOf = [&](const Vec3& x) {
    std::array<long long, 3> c;
    for (int a = 0; a < 3; ++a)
    {
      c[a] = static_cast<long long>(std::floor((x[a] - boxes.origin[a]) / width));
    }
    return c;
  };
  auto key = [](long long x, long long y, long long z) {
    const long long m = (1LL << 20) - 1; // cells within 2^20 of the origin: distinct keys
    return ((x & m) << 40) | ((y & m) << 20) | (z & m);
  };
  enum : char
  {
    Undecided = 0,
    Sample = 1,
    NotSample = 2
  };
  std::vector<char> decision(ids.size(), Undecided), covered(ids.size(), 0), known(ids.size(), 0);
  std::vector<int> found;
  auto coverFrom = [&](int j) {
    nearPoints(points[j], cover, found);
    for (int q : found)
    {
      covered[q] = covered[q] || ids[q] > ids[j];
    }
  };
  std::unordered_map<long long, GlobalId> waiting; // cell: the smallest undecided id in it
  auto wait = [&](int j) {
    const auto c = cellOf(points[j]);
    const auto it = waiting.emplace(key(c[0], c[1], c[2]), ids[j]).first;
    it->second = std::min(it->second, ids[j]);
  };
  auto mustWait = [&](int i) {
    const auto c = cellOf(points[i]);
    for (long long x = c[0] - 1; x <= c[0] + 1; ++x)
    {
      for (long long y = c[1] - 1; y <= c[1] + 1; ++y)
      {
        for (long long z = c[2] - 1; z <= c[2] + 1; ++z)
        {
          const auto it = waiting.find(key(x, y, z));
          if (it != waiting.end() && it->second < ids[i])
          {
            return true;
          }
        }
      }
    }
    return false;
  };
  for (;;)
  {
    // The neighbours' points: new samples cover, undecided ones make later points wait.
    waiting.clear();
    for (size_t j = ownedCount; j < ids.size(); ++j)
    {
      if (decision[j] == Sample && !known[j])
      {
        known[j] = 1;
        coverFrom(static_cast<int>(j));
      }
      else if (decision[j] == Undecided)
      {
        wait(static_cast<int>(j));
      }
    }
    long long undecided = 0;
    for (int i : byId)
    {
      if (static_cast<size_t>(i) >= ownedCount || decision[i] != Undecided)
      {
        continue;
      }
      if (covered[i])
      {
        decision[i] = NotSample;
      }
      else if (mustWait(i))
      {
        wait(i);
        ++undecided;
      }
      else
      {
        decision[i] = Sample;
        coverFrom(i);
      }
    }
    for (size_t k = 0; k < neighbours.size(); ++k)
    {
      send[k].resize(sent[k].size());
      for (size_t m = 0; m < sent[k].size(); ++m)
      {
        send[k][m] = decision[sent[k][m]];
      }
    }
    comm.Exchange(neighbours, send, recv);
    for (size_t k = 0; k < neighbours.size(); ++k)
    {
      for (size_t m = 0; m < recv[k].size(); ++m)
      {
        decision[received[k].first + m] = recv[k][m];
      }
    }
    if (comm.Sum(undecided) == 0)
    {
      break;
    }
  }

  // Each owned point's samples within R, in id order, weighted as MakeNeighbourhoods does.
  std::vector<int> sampleIndex;
  std::vector<Vec3> samplePoints;
  for (size_t j = 0; j < ids.size(); ++j)
  {
    if (decision[j] == Sample)
    {
      sampleIndex.push_back(static_cast<int>(j));
      samplePoints.push_back(points[j]);
    }
  }
  PartitionedMesh::Connectivity topo = part.GetConnectivity();
  topo.radius = radius;
  topo.nearOffsets.assign(1, 0);
  topo.nearIds.clear();
  topo.nearWeights.clear();
  const PointQuery nearSamples = samplePoints.empty() ? PointQuery() : search(samplePoints);
  std::vector<std::pair<GlobalId, int>> candidates;
  size_t next = 0; // the owned finite points, in id order as the owned vertices
  for (size_t i = 0; i < part.Ids().size(); ++i)
  {
    if (!part.Owned()[i])
    {
      continue;
    }
    if (next < ownedCount && ids[next] == part.Ids()[i] && nearSamples)
    {
      nearSamples(points[next], radius, found);
      candidates.clear();
      for (int s : found)
      {
        candidates.emplace_back(ids[sampleIndex[s]], sampleIndex[s]);
      }
      std::sort(candidates.begin(), candidates.end());
      for (const auto& [id, j] : candidates)
      {
        const double q = (points[j] - points[next]).squaredNorm() / (radius * radius);
        if (q < 1.0)
        {
          topo.nearIds.push_back(id);
          topo.nearWeights.push_back((1.0 - q) * (1.0 - q));
        }
      }
    }
    if (next < ownedCount && ids[next] == part.Ids()[i])
    {
      ++next;
    }
    topo.nearOffsets.push_back(static_cast<int>(topo.nearIds.size()));
  }
  part.SetConnectivity(std::move(topo));
}

void PartitionTracker::Step(const GridField& f0, const GridField& f1, double dt,
  const ParallelFor& parallelFor, StepTimings* timings)
{
  {
    PhaseTimer timer(this->Spent, PartitionTimes::Numerics);
    this->T.Step(f0, f1, dt, parallelFor, timings);
  }
  this->Change = MeshChanges();
  const RemeshingOptions& changing = this->Opt.remeshing;
  const bool outOfBand =
    changing.enabled && this->P->Comm().Sum(this->T.OutOfBand(f1) ? 1 : 0) > 0;
  {
    TrackerState s;
    this->T.ExportState(s);
    s.Carried = std::move(this->Carried);
    s.CarriedWidth = this->Width;
    this->P->StoreRestLengths(s.Ring); // band flow carries them with the strain
    this->Stuck += this->P->Migrate(s);
    PhaseTimer timer(this->Spent, PartitionTimes::Import);
    // The new ghosts' entries: the next step reads ghost positions before its first exchange (the
    // mesh normals of the searches); the carried arrays' only when the mesh changes (RemeshPass).
    this->P->Sync({ Entries(s.X), Entries(s.V), Entries(s.Res), Entries(s.Det),
      Entries(s.FairDisp), Entries(s.Stat) });
    this->Carried = std::move(s.Carried);
    this->T.ImportState(std::move(s), this->P->LocalTriangles(), this->Opt, this->Length,
      this->P->MakeDistribution());
  }
  // Then the mesh changes, on the owners by position (a change must see every vertex in its
  // box: one that moved in during the step is this process's only after the migration).
  if (outOfBand || (changing.topologyChange && this->Contour))
  {
    PhaseTimer timer(this->Spent, PartitionTimes::Numerics);
    this->RemeshMesh(f1, changing.stepIterations, Relaxation::Touched, false,
      changing.topologyChange && this->Contour, outOfBand, parallelFor);
  }
}
}
