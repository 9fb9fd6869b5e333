// SurfaceTracking core: PartitionTracker::RemeshMesh, remeshing one process's part of a
// distributed mesh with the piece boundary locked (PartitionTracker.h, docs/PARALLEL.md).
#include "PartitionTracker.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace surftrack
{
namespace
{
void PushVec3(std::vector<double>& values, const Vec3& x)
{
  values.insert(values.end(), x.data(), x.data() + 3);
}

Vec3 Vec3At(const std::vector<double>& values, size_t i, size_t stride = 3, size_t offset = 0)
{
  const double* p = values.data() + i * stride + offset;
  return Vec3(p[0], p[1], p[2]);
}

// The processes in rounds: a greedy colouring, in rank order, of the processes whose boxes lie
// within `separation` cells of each other (0: touching, a face, an edge or a corner), so that no
// two of a round do (every process computes the same rounds).
std::vector<std::vector<int>> CentreRounds(const Decomposition& boxes, int separation)
{
  const int p = static_cast<int>(boxes.boxes.size());
  std::vector<int> colour(p, -1);
  std::vector<std::vector<int>> rounds;
  for (int a = 0; a < p; ++a)
  {
    std::vector<char> used(p + 1, 0);
    for (int b : boxes.Neighbours(a, separation))
    {
      if (colour[b] >= 0)
      {
        used[colour[b]] = 1;
      }
    }
    int c = 0;
    while (used[c])
    {
      ++c;
    }
    colour[a] = c;
    if (c >= static_cast<int>(rounds.size()))
    {
      rounds.resize(c + 1);
    }
    rounds[c].push_back(a);
  }
  return rounds;
}
}

void PartitionTracker::RemeshMesh(const GridField& field, int iterations, Relaxation relaxation,
  bool start, bool topology, bool remesh, const ParallelFor& parallelFor)
{
  // Each process's part with its boundary locked; then, round by round, the strips around the
  // round's processes (the centres: no two touch): the neighbours' vertices within a strip width
  // of a centre's box move to it, which remeshes them with its own boundary locked further out,
  // and the migration by position at the end of the pass gives them back (docs/PARALLEL.md).
  // With topology change, the regions no pass could replace (wider than a strip) are then
  // replaced each by one process that holds them in its field's window (RegionRounds).
  this->Change = MeshChanges();
  const Decomposition& boxes = this->P->Boxes();
  const int me = this->P->Comm().Rank();
  std::vector<Box> skipped;
  if (!this->RemeshPass(field, iterations, relaxation, start, topology, remesh, parallelFor,
        nullptr, &boxes.boxes[me], &skipped))
  {
    return; // nothing changed or left anywhere: no strips to do either
  }
  const double cell = boxes.spacing.minCoeff();
  // The strip: 4 L for remeshing; for topology change two blocks (a region's reach across a
  // boundary, within the 16 ghost levels with a stencil to spare).
  const double strip = std::max(4.0 * std::max(this->T.TargetLength(field), cell),
    topology ? 2.0 * TopologyOptions().blockSize * cell : 0.0);
  const int extend = static_cast<int>(std::floor(strip / cell));
  // Centres of a round lie more than two strips apart: their strips do not meet, so no two
  // processes change the same place, and a vertex is within the strip of one centre at most.
  const std::vector<std::vector<int>> rounds = CentreRounds(boxes, 2 * extend + 1);
  for (size_t r = 0; rounds.size() > 1 && r < rounds.size(); ++r)
  {
    const std::vector<int>& centres = rounds[r];
    std::vector<int> destinations(this->P->Ids().size(), -1);
    const std::vector<Vec3>& X = this->T.Points();
    const bool centre = std::find(centres.begin(), centres.end(), me) != centres.end();
    for (size_t i = 0; i < destinations.size() && !centre; ++i)
    {
      for (int c : centres) // in rank order: the lowest centre within reach
      {
        if (this->P->Owned()[i] && X[i].allFinite() && boxes.Distance(c, X[i]) <= strip)
        {
          destinations[i] = c;
          break;
        }
      }
    }
    const Box grown = Grow(boxes.boxes[me], extend);
    this->RemeshPass(field, iterations, relaxation, start, topology, true, parallelFor,
      &destinations, centre ? &grown : nullptr, &skipped);
  }
  if (topology && this->P->Comm().Size() > 1)
  {
    this->RegionRounds(field, iterations, relaxation, start, parallelFor, std::move(skipped));
  }
}

bool PartitionTracker::RemeshPass(const GridField& field, int iterations, Relaxation relaxation,
  bool start, bool topology, bool remesh, const ParallelFor& parallelFor,
  const std::vector<int>* destinations, const Box* scan, std::vector<Box>* skippedRegions)
{
  PartitionedMesh& part = *this->P;
  Communicator& comm = part.Comm();
  TrackerState s;
  this->T.ExportState(s);
  if (destinations) // on every process (collective), also one without vertices
  {
    s.Carried = std::move(this->Carried);
    s.CarriedWidth = this->Width;
    this->Stuck += part.Migrate(s, *destinations);
    part.Sync({ Entries(s.X), Entries(s.V), Entries(s.Res), Entries(s.Det), Entries(s.FairDisp),
      Entries(s.Stat), { s.Carried.data(), static_cast<size_t>(this->Width) * sizeof(double) } });
    this->Carried = std::move(s.Carried);
  }
  else if (this->Width > 0)
  {
    // The ghosts' carried arrays (a step's migration leaves them undefined: only this reads them).
    part.Sync({ { this->Carried.data(), static_cast<size_t>(this->Width) * sizeof(double) } });
  }
  const size_t n = part.Ids().size();
  const size_t width = static_cast<size_t>(this->Width);

  // The local mesh: the local triangles with their input cells.
  SurfaceMesh m;
  std::vector<double> cells;
  for (const GlobalTriangle& t : part.Triangles())
  {
    const std::array<int, 3> l = { part.Local(t.v[0]), part.Local(t.v[1]), part.Local(t.v[2]) };
    if (std::find(l.begin(), l.end(), -1) == l.end())
    {
      m.triangles.push_back(l);
      cells.push_back(static_cast<double>(t.cell));
    }
  }
  // Locked: the ghosts and the owned vertices next to one (docs/PARALLEL.md). An operation then
  // changes only triangles whose corners are all owned: a split or a flip needs both endpoints
  // unlocked (flipLockedEdges off), a collapse removes an unlocked vertex, and relaxation moves
  // unlocked ones; the triangles around an unlocked vertex have no ghost corner.
  // (An owned vertex's ring holds every local triangle's edge from it.)
  const std::vector<char>& owned = part.Owned();
  m.locked.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    bool nextToGhost = false;
    for (int k = s.Ring.offsets[i]; k < s.Ring.offsets[i + 1] && owned[i]; ++k)
    {
      nextToGhost = nextToGhost || !owned[s.Ring.neighbours[k]];
    }
    m.locked[i] =
      !owned[i] || nextToGhost || s.Stat[i] == VertexStatus::OutsideGrid || !s.X[i].allFinite();
  }
  m.points = std::move(s.X);
  m.ids = part.Ids();
  m.idStride = comm.Size();
  m.nextId = this->IdBase + comm.Rank();
  // The carried arrays, then the input positions and the tracker's state, as channels.
  for (size_t c = 0, offset = 0; c < this->Layout.size(); ++c)
  {
    Channel ch = this->Layout[c];
    const size_t k = static_cast<size_t>(ch.components);
    ch.values.resize(n * k);
    for (size_t i = 0; i < n; ++i)
    {
      std::copy_n(this->Carried.begin() + i * width + offset, k, ch.values.begin() + i * k);
    }
    offset += k;
    m.pointChannels.push_back(std::move(ch));
  }
  Channel input{ "input position", 3, ChannelMode::Linear, {} };
  Channel velocity{ "Velocity", 3, ChannelMode::Linear, {} };
  Channel status{ "Status", 1, ChannelMode::Nearest, {} };
  for (size_t i = 0; i < n; ++i)
  {
    PushVec3(input.values, part.InputPoints()[i]);
    PushVec3(velocity.values, s.V[i]);
    status.values.push_back(static_cast<double>(s.Stat[i]));
  }
  m.pointChannels.push_back(std::move(input));
  m.pointChannels.push_back(std::move(velocity));
  m.pointChannels.push_back({ "Residual", 1, ChannelMode::Linear, std::move(s.Res) });
  m.pointChannels.push_back({ "Determinacy", 1, ChannelMode::Linear, std::move(s.Det) });
  m.pointChannels.push_back(
    { "FairingDisplacement", 1, ChannelMode::Linear, std::move(s.FairDisp) });
  m.pointChannels.push_back(std::move(status));
  m.cellChannels.push_back({ "input cell", 1, ChannelMode::Parent, std::move(cells) });

  // Topology change first, as in serial, where this process may (TopologyOptions' part).
  long long events = 0;
  bool skipped = false; // a region some process had to leave (locked, or beyond its box)
  std::vector<char> active;
  if (topology)
  {
    // As in serial: a mesh most of whose vertices stopped is left as it is (over all processes).
    long long moving = 0;
    for (size_t i = 0; i < n; ++i)
    {
      moving += part.Owned()[i] &&
        (s.Stat[i] == VertexStatus::Tracked || s.Stat[i] == VertexStatus::Undetermined);
    }
    const std::vector<long long> counts = comm.SumEach({ moving, this->OwnedCount() });
    if (2 * counts[0] >= counts[1])
    {
      TopologyOptions t;
      t.iso = this->Opt.iso;
      const double h = field.MeanSpacing();
      t.coverage =
        std::max({ 2.0, this->T.TargetLength(field) / h + 1.0, 1.5 * this->StartEdge / h });
      const Box& box = scan ? *scan : part.Boxes().boxes[comm.Rank()];
      const auto& wb = field.WindowBegin();
      const auto& wd = field.WindowDimensions();
      // Scan the given box (this process's, a strip round's centre's with the strip, a
      // region's), and replace only regions whose contour's box lies there too, and in the
      // window 3 points (a stencil) in: so no two processes put a contour in the same place.
      for (int a = 0; a < 3; ++a)
      {
        const int dims = part.Boxes().dims[a];
        t.scan[2 * a] = std::max(wb[a], box[2 * a]);
        t.scan[2 * a + 1] = std::min(wb[a] + wd[a] - 1, box[2 * a + 1]);
        t.allowed[2 * a] = std::max(t.scan[2 * a], wb[a] == 0 ? 0 : wb[a] + 3);
        t.allowed[2 * a + 1] =
          std::min(t.scan[2 * a + 1], wb[a] + wd[a] == dims ? dims - 1 : wb[a] + wd[a] - 1 - 3);
      }
      t.fallback = false;
      const std::int64_t firstNew = m.nextId;
      const TopologyResult r = scan
        ? ChangeTopology(m, field, t, this->Contour, this->Search, parallelFor)
        : TopologyResult();
      if (r.Changed())
      {
        events = r.regions;
        active = r.active;
        Channel& st = m.pointChannels[this->Layout.size() + 5];
        for (size_t i = 0; i < m.ids.size(); ++i)
        {
          if (m.ids[i] >= firstNew)
          {
            st.values[i] = static_cast<double>(VertexStatus::Tracked); // on the field's contour
          }
        }
      }
      if (skippedRegions)
      {
        skippedRegions->insert(
          skippedRegions->end(), r.skippedExtents.begin(), r.skippedExtents.end());
      }
      const std::vector<long long> found =
        comm.SumEach({ r.regions, r.offSurface, r.uncovered, r.skipped });
      this->Change.topologyEvents += static_cast<long>(found[0]);
      this->Change.detections[0] += static_cast<long>(found[1]);
      this->Change.detections[1] += static_cast<long>(found[2]);
      this->Skipped += found[3];
      skipped = found[3] > 0;
    }
  }
  const bool changedTopology = comm.Sum(events) > 0;
  if (!changedTopology && !remesh && !start && !destinations)
  {
    // Nothing to do anywhere: the state back as it was.
    s.X = std::move(m.points);
    const size_t tracker = this->Layout.size();
    s.Res = std::move(m.pointChannels[tracker + 2].values);
    s.Det = std::move(m.pointChannels[tracker + 3].values);
    s.FairDisp = std::move(m.pointChannels[tracker + 4].values);
    this->T.ImportState(
      std::move(s), part.LocalTriangles(), this->Opt, this->Length, part.MakeDistribution());
    return skipped; // the strip rounds may do what this pass had to leave
  }

  RemeshOptions options;
  options.targetEdgeLength = this->T.TargetLength(field);
  options.iterations =
    events > 0 || changedTopology ? this->Opt.remeshing.initialIterations : iterations;
  options.relaxation = relaxation;
  options.flipLockedEdges = false;
  options.maxVertices = this->Cap;
  options.qualityAngle = this->Opt.remeshing.qualityAngle;
  options.maxIterations = this->Opt.remeshing.maxIterations;
  m.active = std::move(active);
  // A projection the window cannot serve (a long edge's midpoint far off, a vertex that moved
  // out during the step) is refused, as one that finds no surface: counted apart, not as the
  // step's misses (which say that vertices stopped).
  const auto& misses = field.MissCounter();
  const long long missesBefore = misses ? misses->load() : 0;
  const RemeshCounts counts = Remesh(m, options,
    LevelSetSurface(field, this->Opt.iso, StepLimits(field, this->Opt.projection.iterations)),
    parallelFor);
  if (misses)
  {
    this->WindowRefusals += misses->load() - missesBefore;
    misses->store(missesBefore);
  }
  const std::vector<long long> sums = comm.SumEach({ counts.splits, counts.collapses, counts.flips,
    counts.cappedSplits, counts.error.empty() ? 0 : 1 });
  this->Change.splits += static_cast<long>(sums[0]);
  this->Change.collapses += static_cast<long>(sums[1]);
  this->Change.flips += static_cast<long>(sums[2]);
  this->Change.cappedSplits += static_cast<long>(sums[3]);
  this->Refused += sums[4];
  this->Changed = true;
  // The next fresh ids lie above every process's.
  long long next = m.nextId;
  for (long long v : comm.AllGather({ m.nextId }))
  {
    next = std::max(next, v);
  }
  this->IdBase = next;

  // The owned vertices after the change: those owned before, and the new ones (each made here,
  // within this box but for relaxation's moves: the migration below moves those that left it).
  const size_t nv = m.points.size();
  std::vector<char> mine(nv, 0);
  for (size_t i = 0; i < nv; ++i)
  {
    const int before = part.Local(m.ids[i]);
    mine[i] = before >= 0 ? part.Owned()[before] : 1;
  }
  std::vector<size_t> order;
  for (size_t i = 0; i < nv; ++i)
  {
    if (mine[i])
    {
      order.push_back(i);
    }
  }
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return m.ids[a] < m.ids[b]; });
  const std::vector<Channel>& pc = m.pointChannels;
  const size_t tracker = this->Layout.size();
  TrackerState next_state;
  TrackerState& o = next_state;
  o.CarriedWidth = this->Width;
  std::vector<GlobalId> ids;
  std::vector<Vec3> inputs;
  const bool motions = !s.Motions.empty();
  for (size_t i : order)
  {
    ids.push_back(m.ids[i]);
    const Vec3 x = m.points[i];
    o.X.push_back(x);
    inputs.push_back(start ? x : Vec3At(pc[tracker].values, i));
    o.V.push_back(Vec3At(pc[tracker + 1].values, i));
    o.Res.push_back(pc[tracker + 2].values[i]);
    o.Det.push_back(pc[tracker + 3].values[i]);
    o.FairDisp.push_back(pc[tracker + 4].values[i]);
    VertexStatus stat = static_cast<VertexStatus>(static_cast<int>(pc[tracker + 5].values[i]));
    if (i < m.unprojected.size() && m.unprojected[i] && stat != VertexStatus::OutsideGrid)
    {
      stat = VertexStatus::Degenerate; // no surface within reach of its new position
    }
    o.Stat.push_back(stat);
    if (motions)
    {
      // Band flow's warm start, kept by id (a new vertex has none), as a serial run's.
      const int before = part.Local(m.ids[i]);
      o.Motions.push_back(before >= 0 ? s.Motions[before] : AffineMotion());
    }
    const size_t first = o.Carried.size();
    for (size_t c = 0; c < this->Layout.size(); ++c)
    {
      const size_t k = static_cast<size_t>(pc[c].components);
      o.Carried.insert(
        o.Carried.end(), pc[c].values.begin() + i * k, pc[c].values.begin() + (i + 1) * k);
    }
    if (start)
    {
      std::copy_n(x.data(), 3, o.Carried.begin() + first); // the remeshed start is the rest shape
    }
  }
  std::vector<GlobalTriangle> tris;
  const std::vector<double>& cell = m.cellChannels[0].values;
  for (size_t t = 0; t < m.triangles.size(); ++t)
  {
    const auto& tri = m.triangles[t];
    if (mine[tri[0]] || mine[tri[1]] || mine[tri[2]])
    {
      tris.push_back(
        { { m.ids[tri[0]], m.ids[tri[1]], m.ids[tri[2]] }, static_cast<GlobalId>(cell[t]) });
    }
  }
  std::sort(tris.begin(), tris.end(), [](const GlobalTriangle& a, const GlobalTriangle& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.v < b.v;
  });
  m = SurfaceMesh();
  s = TrackerState();
  part.SetOwned(ids, std::move(inputs), std::move(tris));

  // The connectivity again, as at the start: the rings (rest lengths from the rest positions
  // where within a factor 2 of the current lengths, as a serial run's after a change), the
  // migration of the vertices relaxation moved out of this box, the fit neighbourhoods.
  this->BuildRings(o);
  part.Sync({ { o.Carried.data(), width * sizeof(double) } });
  PartitionedMesh::Connectivity topo = part.GetConnectivity();
  for (size_t v = 0, q = 0; v < part.Ids().size(); ++v)
  {
    if (!part.Owned()[v])
    {
      continue;
    }
    const Vec3 rest = Vec3At(o.Carried, v, width);
    for (int k = topo.ringOffsets[q]; k < topo.ringOffsets[q + 1]; ++k)
    {
      const int w = part.Local(topo.ringIds[k]);
      const double r = (rest - Vec3At(o.Carried, static_cast<size_t>(w), width)).norm();
      double& length = topo.restLengths[k];
      length = r >= 0.5 * length && r <= 2.0 * length ? r : length;
    }
    ++q;
  }
  part.SetConnectivity(std::move(topo));
  this->Stuck += part.Migrate(o);
  if (this->Radius > 0.0)
  {
    this->BuildNeighbourhoods(o, this->Search, this->Radius);
  }
  if (!part.RebuildGhosts(o))
  {
    ++this->Stuck;
  }
  part.Sync({ Entries(o.X), Entries(o.V), Entries(o.Res), Entries(o.Det), Entries(o.FairDisp),
    Entries(o.Stat), { o.Carried.data(), width * sizeof(double) } });
  this->Carried = std::move(o.Carried);
  this->T.ImportState(
    std::move(o), part.LocalTriangles(), this->Opt, this->Length, part.MakeDistribution());
  return true;
}
}
