// The distributed core (Partition.h, PartitionTracker.h) against the serial MeshTracker, VTK-free:
// N processes simulated by N threads exchanging messages in memory, each with only its window of
// the grid (its box of cells plus the ghost layers). Two metaball blobs translate across the
// boxes' boundaries while turning, so vertices migrate between processes every few steps. For
// each method (band flow, rigid completion, curvature invariance) and decomposition (slabs across x
// for 2 and 3 processes; one slab and two blocks, cut across x then y, for 3) the union of the
// owned vertices must be the serial mesh: every position and array bitwise equal, every triangle
// output once, the exact distributed median equal to nth_element's.
#include "CoreTestUtilities.h"

#include "MeshTracker.h"
#include "PartitionTracker.h"

#include <condition_variable>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <thread>

using namespace surftrack;
using surftrack_test::Check;

namespace
{
// N processes as threads: mailboxes per (sender, receiver), and sums by generation.
class Hub
{
public:
  explicit Hub(int n)
    : N(n)
  {
  }
  void Post(int from, int to, std::vector<char> message)
  {
    std::lock_guard<std::mutex> lock(this->M);
    this->Mail[{ from, to }].push_back(std::move(message));
    this->CV.notify_all();
  }
  std::vector<char> Take(int from, int to)
  {
    std::unique_lock<std::mutex> lock(this->M);
    auto& box = this->Mail[{ from, to }];
    this->CV.wait(lock, [&]() { return !box.empty(); });
    std::vector<char> message = std::move(box.front());
    box.pop_front();
    return message;
  }
  std::vector<long long> Gather(const std::vector<long long>& values)
  {
    std::unique_lock<std::mutex> lock(this->M);
    const long long generation = this->Generation;
    this->Acc.insert(this->Acc.end(), values.begin(), values.end());
    this->Arrived.push_back(std::this_thread::get_id());
    if (static_cast<int>(this->Arrived.size()) == this->N)
    {
      this->Result = this->Acc; // in arrival order; Sum adds them, AllGather sorts by rank
      this->Acc.clear();
      this->Arrived.clear();
      ++this->Generation;
      this->CV.notify_all();
    }
    else
    {
      this->CV.wait(lock, [&]() { return this->Generation != generation; });
    }
    return this->Result;
  }

private:
  int N;
  std::mutex M;
  std::condition_variable CV;
  std::map<std::pair<int, int>, std::deque<std::vector<char>>> Mail;
  std::vector<long long> Acc, Result;
  std::vector<std::thread::id> Arrived;
  long long Generation = 0;
};

class ThreadCommunicator : public Communicator
{
public:
  ThreadCommunicator(Hub& hub, int rank, int size)
    : H(hub)
    , R(rank)
    , S(size)
  {
  }
  int Rank() const override { return this->R; }
  int Size() const override { return this->S; }
  void Exchange(const std::vector<int>& ranks, const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv) override
  {
    for (size_t k = 0; k < ranks.size(); ++k)
    {
      this->H.Post(this->R, ranks[k], send[k]);
    }
    recv.resize(ranks.size());
    for (size_t k = 0; k < ranks.size(); ++k)
    {
      recv[k] = this->H.Take(ranks[k], this->R);
    }
    this->Messages += 2 * ranks.size();
  }
  long long Sum(long long value) override
  {
    long long total = 0;
    for (long long v : this->H.Gather({ value }))
    {
      total += v;
    }
    return total;
  }
  std::vector<long long> AllGather(const std::vector<long long>& values) override
  {
    std::vector<long long> tagged{ this->R };
    tagged.insert(tagged.end(), values.begin(), values.end());
    const std::vector<long long> all = this->H.Gather(tagged);
    const size_t stride = tagged.size();
    std::vector<long long> out(all.size() - all.size() / stride);
    for (size_t b = 0; b < all.size(); b += stride)
    {
      std::copy(all.begin() + b + 1, all.begin() + b + stride, out.begin() + all[b] * (stride - 1));
    }
    return out;
  }
  long long Messages = 0;

private:
  Hub& H;
  int R, S;
};

// The scene: two unequal metaballs, translating along +x and turning about z.
constexpr int NX = 40, NY = 26, NZ = 24;
const Vec3 Origin(-2.0, -1.3, -1.2);
constexpr double H = 0.1;
constexpr int Frames = 7;
constexpr double Dt = 0.05;

Vec3 Centre(int ball, double t)
{
  const double angle = 2.0 * t + (ball ? M_PI : 0.0);
  const double r = ball ? 0.35 : 0.3;
  return Vec3(-0.55 + 1.6 * t + r * std::cos(angle), r * std::sin(angle), 0.05 * ball);
}

double Field(const Vec3& x, double t)
{
  double f = -0.3;
  for (int b = 0; b < 2; ++b)
  {
    const double R = b ? 0.75 : 0.65;
    const double q = (x - Centre(b, t)).squaredNorm() / (R * R);
    f += q < 1.0 ? (1.0 - q) * (1.0 - q) * (1.0 - q) : 0.0;
  }
  return f;
}

std::vector<double> Samples(double t)
{
  std::vector<double> v(static_cast<size_t>(NX) * NY * NZ);
  size_t idx = 0;
  for (int k = 0; k < NZ; ++k)
    for (int j = 0; j < NY; ++j)
      for (int i = 0; i < NX; ++i)
        v[idx++] = Field(Origin + H * Vec3(i, j, k), t);
  return v;
}

GridField Whole(const std::vector<double>& values)
{
  return GridField({ NX, NY, NZ }, Origin, Vec3::Constant(H), values);
}

// The window of box (cells) grown by g points on each side, clipped to the grid.
GridField Window(const std::vector<double>& values, const std::array<int, 6>& box, int g)
{
  const std::array<int, 3> dims{ { NX, NY, NZ } };
  std::array<int, 3> begin, size;
  for (int a = 0; a < 3; ++a)
  {
    begin[a] = std::max(0, box[2 * a] - g);
    size[a] = std::min(dims[a] - 1, box[2 * a + 1] + g) - begin[a] + 1;
  }
  std::vector<double> w(static_cast<size_t>(size[0]) * size[1] * size[2]);
  size_t idx = 0;
  for (int k = 0; k < size[2]; ++k)
    for (int j = 0; j < size[1]; ++j)
      for (int i = 0; i < size[0]; ++i)
        w[idx++] =
          values[(static_cast<size_t>(begin[2] + k) * NY + begin[1] + j) * NX + begin[0] + i];
  return GridField(dims, Origin, Vec3::Constant(H), begin, size, std::move(w));
}

// A sphere of radius r about c: an icosahedron subdivided `levels` times.
void AddSphere(const Vec3& c, double r, int levels, std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& tris)
{
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = { { -1, p, 0 }, { 1, p, 0 }, { -1, -p, 0 }, { 1, -p, 0 }, { 0, -1, p },
    { 0, 1, p }, { 0, -1, -p }, { 0, 1, -p }, { p, 0, -1 }, { p, 0, 1 }, { -p, 0, -1 },
    { -p, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 },
    { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 },
    { 8, 6, 7 }, { 9, 8, 1 } };
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    auto middle = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      v.push_back((v[a] + v[b]) / 2.0);
      return mid[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (const auto& t : f)
    {
      const int a = middle(t[0], t[1]), b = middle(t[1], t[2]), d = middle(t[2], t[0]);
      g.push_back({ t[0], a, d });
      g.push_back({ t[1], b, a });
      g.push_back({ t[2], d, b });
      g.push_back({ a, b, d });
    }
    f.swap(g);
  }
  const int base = static_cast<int>(points.size());
  for (const Vec3& q : v)
  {
    points.push_back(c + r * q.normalized());
  }
  for (const auto& t : f)
  {
    tris.push_back({ base + t[0], base + t[1], base + t[2] });
  }
}

struct Run
{
  std::vector<Vec3> X, V;
  std::vector<double> res, det, fair, ns, sd;
  std::vector<VertexStatus> stat;
  std::set<std::array<long long, 3>> tris;
  double length = 0.0;
  long long migrated = 0, stranded = 0, messages = 0;
};

std::array<long long, 3> Sorted(long long a, long long b, long long c)
{
  std::array<long long, 3> t{ { a, b, c } };
  std::sort(t.begin(), t.end());
  return t;
}

Run Serial(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris,
  const TrackerOptions& options, const std::vector<std::vector<double>>& frames)
{
  MeshTracker tracker;
  tracker.Start(Whole(frames[0]), points, tris, options);
  for (int f = 1; f < Frames; ++f)
  {
    tracker.Step(Whole(frames[f - 1]), Whole(frames[f]), Dt);
  }
  Run r;
  r.X = tracker.Points();
  r.V = tracker.Velocity();
  r.res = tracker.Residual();
  r.det = tracker.Determinacy();
  r.fair = tracker.FairingDisplacement();
  r.stat = tracker.Status();
  tracker.SurfaceMeasures(Whole(frames.back()), r.ns, r.sd);
  for (const auto& t : tris)
  {
    r.tris.insert(Sorted(t[0], t[1], t[2]));
  }
  r.length = tracker.LengthScale();
  return r;
}

Run Distributed(const std::vector<std::array<int, 6>>& boxes, const std::vector<Vec3>& points,
  const std::vector<std::array<int, 3>>& tris, const TrackerOptions& options,
  const std::vector<std::vector<double>>& frames)
{
  const int n = static_cast<int>(boxes.size());
  const int ghost = 8;
  Hub hub(n);
  Run all;
  all.X.assign(points.size(), Vec3::Constant(std::nan("")));
  all.V = all.X;
  all.res.assign(points.size(), std::nan(""));
  all.det = all.fair = all.ns = all.sd = all.res;
  all.stat.assign(points.size(), VertexStatus::Degenerate);
  std::vector<int> seen(points.size(), 0);
  std::mutex out;
  std::vector<std::thread> threads;
  for (int r = 0; r < n; ++r)
  {
    threads.emplace_back([&, r]() {
      ThreadCommunicator comm(hub, r, n);
      Decomposition d;
      d.dims = { NX, NY, NZ };
      d.origin = Origin;
      d.spacing = Vec3::Constant(H);
      d.boxes = boxes;
      PartitionTracker tracker(comm, d);
      PartitionTracker::Mesh mesh; // every process knows the whole mesh, like a surface input
      for (size_t i = 0; i < points.size(); ++i)
      {
        mesh.ids.push_back(static_cast<GlobalId>(i));
        mesh.points.push_back(points[i]);
      }
      for (const auto& t : tris)
      {
        mesh.triangles.push_back({ { t[0], t[1], t[2] }, -1 });
      }
      tracker.Start(Window(frames[0], boxes[r], ghost), mesh, options, ghost);
      long long owned = tracker.OwnedCount(), moved = 0;
      for (int f = 1; f < Frames; ++f)
      {
        const std::vector<GlobalId> before(tracker.Part().Ids());
        tracker.Step(
          Window(frames[f - 1], boxes[r], ghost), Window(frames[f], boxes[r], ghost), Dt);
        const long long now = tracker.OwnedCount();
        moved += std::abs(now - owned);
        owned = now;
      }
      const PartitionTracker::Output o = tracker.MakeOutput(Window(frames.back(), boxes[r], ghost));
      std::lock_guard<std::mutex> lock(out);
      for (size_t k = 0; k < o.ids.size(); ++k)
      {
        if (!o.owned[k])
          continue;
        const size_t i = static_cast<size_t>(o.ids[k]);
        ++seen[i];
        all.X[i] = o.points[k];
        all.V[i] = o.velocity[k];
        all.res[i] = o.residual[k];
        all.det[i] = o.determinacy[k];
        all.fair[i] = o.fairing[k];
        all.ns[i] = o.normalSpeed[k];
        all.sd[i] = o.surfaceDistance[k];
        all.stat[i] = o.status[k];
        Check((o.input[k] - points[i]).norm() == 0.0, "input position carried");
      }
      for (size_t t = 0; t < o.triangles.size(); ++t)
      {
        const auto& tri = o.triangles[t];
        const auto key = Sorted(o.ids[tri[0]], o.ids[tri[1]], o.ids[tri[2]]);
        Check(all.tris.insert(key).second, "a triangle output by two processes");
      }
      all.length = tracker.LengthScale();
      all.migrated += moved;
      all.stranded = tracker.Stranded();
      all.messages += comm.Messages;
    });
  }
  for (auto& t : threads)
  {
    t.join();
  }
  for (int s : seen)
  {
    Check(s == 1, "every vertex owned by exactly one process", s, 1);
  }
  return all;
}

template <typename T>
size_t Differences(const std::vector<T>& a, const std::vector<T>& b)
{
  size_t d = 0;
  for (size_t i = 0; i < a.size(); ++i)
  {
    d += std::memcmp(&a[i], &b[i], sizeof(T)) != 0 ? 1 : 0;
  }
  return d;
}

void Compare(const char* label, const Run& s, const Run& d)
{
  const size_t dx = Differences(s.X, d.X), dv = Differences(s.V, d.V),
               dr = Differences(s.res, d.res), dd = Differences(s.det, d.det),
               df = Differences(s.fair, d.fair), dn = Differences(s.ns, d.ns),
               ds = Differences(s.sd, d.sd), dst = Differences(s.stat, d.stat);
  double worst = 0.0;
  for (size_t i = 0; i < s.X.size(); ++i)
  {
    worst = std::max(worst, (s.X[i] - d.X[i]).norm());
  }
  std::printf("%s: %zu vertices, length %.17g (serial %.17g), %lld owner changes, %lld messages, "
              "differing: X %zu V %zu Residual %zu Determinacy %zu Fairing %zu NormalSpeed %zu "
              "SurfaceDistance %zu Status %zu, largest distance %.3g\n",
    label, s.X.size(), d.length, s.length, d.migrated, d.messages, dx, dv, dr, dd, df, dn, ds, dst,
    worst);
  Check(d.length == s.length, "the length scale (exact distributed median)");
  Check(dx + dv + dr + dd + df + dn + ds + dst == 0, "bitwise equal to the serial run");
  Check(d.tris == s.tris, "the triangles: each once, all of them");
  Check(d.stranded == 0, "no vertex stranded", static_cast<double>(d.stranded), 0);
  Check(d.migrated > 0, "vertices moved between processes", static_cast<double>(d.migrated), 1);
}

// The exact k-th smallest over simulated processes against nth_element.
void TestKthSmallest()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 5.0);
  const int n = 3;
  std::vector<std::vector<double>> parts(n);
  std::vector<double> all;
  for (int r = 0; r < n; ++r)
  {
    for (int k = 0; k < 50 + 31 * r; ++k)
    {
      const double v = k % 7 == 0 ? 1.25 : u(rng); // with ties
      parts[r].push_back(v);
      all.push_back(v);
    }
  }
  for (long long k :
    { 0LL, 17LL, static_cast<long long>(all.size() / 2), static_cast<long long>(all.size() - 1) })
  {
    std::vector<double> sorted(all);
    std::nth_element(sorted.begin(), sorted.begin() + k, sorted.end());
    Hub hub(n);
    std::vector<double> got(n);
    std::vector<std::thread> threads;
    for (int r = 0; r < n; ++r)
    {
      threads.emplace_back([&, r]() {
        ThreadCommunicator comm(hub, r, n);
        Distribution d;
        d.sync = [](const std::vector<VertexArray>&) {};
        d.sum = [&](long long v) { return comm.Sum(v); };
        std::vector<double> mine(parts[r]);
        got[r] = KthSmallest(mine, k, d);
      });
    }
    for (auto& t : threads)
      t.join();
    for (int r = 0; r < n; ++r)
    {
      Check(got[r] == sorted[k], "KthSmallest equals nth_element", got[r], sorted[k]);
    }
  }
}
}

int main()
{
  TestKthSmallest();

  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> tris;
  // Near the balls' surfaces (the start projects them onto f = 0).
  AddSphere(Centre(0, 0.0), 0.48, 3, points, tris);
  AddSphere(Centre(1, 0.0), 0.55, 3, points, tris);
  std::vector<std::vector<double>> frames;
  for (int f = 0; f < Frames; ++f)
  {
    frames.push_back(Samples(f * Dt));
  }
  const int cx = NX - 1, cy = NY - 1, cz = NZ - 1; // cells per axis
  const std::vector<std::pair<const char*, std::vector<std::array<int, 6>>>> decompositions = {
    { "2 slabs across x", { { 0, 18, 0, cy, 0, cz }, { 18, cx, 0, cy, 0, cz } } },
    { "3 slabs across x",
      { { 0, 13, 0, cy, 0, cz }, { 13, 22, 0, cy, 0, cz }, { 22, cx, 0, cy, 0, cz } } },
    { "a slab and two blocks (x, then y)",
      { { 0, 16, 0, cy, 0, cz }, { 16, cx, 0, 12, 0, cz }, { 16, cx, 12, cy, 0, cz } } },
  };
  const std::vector<std::pair<VelocityMethod, const char*>> methods = {
    { VelocityMethod::BandFlow, "band flow" },
    { VelocityMethod::RigidCompletion, "rigid completion" },
    { VelocityMethod::CurvatureInvariance, "curvature invariance" },
  };
  for (const auto& [method, methodName] : methods)
  {
    TrackerOptions options;
    options.velocity.method = method;
    const Run serial = Serial(points, tris, options, frames);
    for (const auto& [name, boxes] : decompositions)
    {
      char label[160];
      std::snprintf(label, sizeof label, "%s, %s", methodName, name);
      Compare(label, serial, Distributed(boxes, points, tris, options, frames));
    }
  }
  return surftrack_test::Finish("TestCorePartition");
}
