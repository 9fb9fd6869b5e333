// SurfaceTracking core: the topology regions of a distributed run that no strip round could
// replace (PartitionTracker::RegionRounds; docs/PARALLEL.md).
#include "PartitionTracker.h"

#include "Topology.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace surftrack
{
namespace
{
Box Clamp(const Box& b, const std::array<int, 3>& dims)
{
  Box c;
  for (int a = 0; a < 3; ++a)
  {
    c[2 * a] = std::max(0, b[2 * a]);
    c[2 * a + 1] = std::min(dims[a] - 1, b[2 * a + 1]);
  }
  return c;
}

// The box of lower(p's, q's) to upper(p's, q's) bounds along each axis.
template <typename Lower, typename Upper>
Box Combine(const Box& p, const Box& q, const Lower& lower, const Upper& upper)
{
  Box c;
  for (int a = 0; a < 3; ++a)
  {
    c[2 * a] = lower(p[2 * a], q[2 * a]);
    c[2 * a + 1] = upper(p[2 * a + 1], q[2 * a + 1]);
  }
  return c;
}

const auto Smaller = [](int u, int v) { return std::min(u, v); };
const auto Larger = [](int u, int v) { return std::max(u, v); };

Box Intersection(const Box& p, const Box& q)
{
  return Combine(p, q, Larger, Smaller);
}

Box Hull(const Box& p, const Box& q)
{
  return Combine(p, q, Smaller, Larger);
}

bool Empty(const Box& b)
{
  return b[0] > b[1] || b[2] > b[3] || b[4] > b[5];
}

bool Within(const Box& inner, const Box& outer)
{
  return Intersection(inner, outer) == inner;
}

bool Inside(const Box& b, const Decomposition& grid, const Vec3& x)
{
  for (int a = 0; a < 3; ++a)
  {
    const double u = (x[a] - grid.origin[a]) / grid.spacing[a];
    if (!(u >= b[2 * a] && u <= b[2 * a + 1]))
    {
      return false;
    }
  }
  return true;
}

// The grid points a field holds.
Box WindowOf(const GridField& f)
{
  const auto& b = f.WindowBegin();
  const auto& w = f.WindowDimensions();
  return { { b[0], b[0] + w[0] - 1, b[1], b[1] + w[1] - 1, b[2], b[2] + w[2] - 1 } };
}

// A window a stencil in where it is not the grid's face: where a contour taken on it may lie.
Box Trimmed(const Box& w, const std::array<int, 3>& dims)
{
  Box t;
  for (int a = 0; a < 3; ++a)
  {
    t[2 * a] = w[2 * a] == 0 ? 0 : w[2 * a] + 3;
    t[2 * a + 1] = w[2 * a + 1] == dims[a] - 1 ? w[2 * a + 1] : w[2 * a + 1] - 3;
  }
  return t;
}

// Calls visit(index in `within`'s values, index in `box`'s) for each point of `box` (inside
// `within`), i fastest.
template <typename Visit>
void ForPoints(const Box& box, const Box& within, const Visit& visit)
{
  const long wi = within[1] - within[0] + 1, wj = within[3] - within[2] + 1;
  long n = 0;
  for (int k = box[4]; k <= box[5]; ++k)
    for (int j = box[2]; j <= box[3]; ++j)
      for (int i = box[0]; i <= box[1]; ++i)
      {
        visit((i - within[0]) + wi * ((j - within[2]) + wj * (k - within[4])), n++);
      }
}
}

void PartitionTracker::RegionRounds(const GridField& field, int iterations,
  Relaxation relaxation, bool start, const ParallelFor& parallelFor, std::vector<Box> skipped)
{
  PartitionedMesh& part = *this->P;
  Communicator& comm = part.Comm();
  const Decomposition& boxes = part.Boxes();
  const int me = comm.Rank(), p = comm.Size();
  const double cell = boxes.spacing.minCoeff();
  const TopologyOptions defaults;
  // A region may grow by a block per retry; the vertices within 4 L beyond that move too, so
  // that the locked ones (next to a ghost) lie outside whatever it grows to.
  const int growth = defaults.blockSize * (defaults.retries + 1);
  const int reach =
    growth + static_cast<int>(std::ceil(4.0 * std::max(this->T.TargetLength(field), cell) / cell));
  // Every process's window and box (of grid points; a box's upper face is its neighbour's too).
  const Box window = WindowOf(field);
  const std::vector<long long> all = comm.AllGather({ window.begin(), window.end() });
  std::vector<Box> windows(p), owned(p);
  for (int r = 0; r < p; ++r)
  {
    std::copy_n(all.begin() + 6 * r, 6, windows[r].begin());
    owned[r] = Clamp(boxes.boxes[r], boxes.dims);
  }
  for (int sweep = 0; sweep < 2; ++sweep)
  {
    // Every process's skipped regions (padded to the same count), merged while the boxes of
    // vertices they move meet, so that a vertex moves for one region at most.
    long long count = 0;
    for (long long c : comm.AllGather({ static_cast<long long>(skipped.size()) }))
    {
      count = std::max(count, c);
    }
    if (count == 0)
    {
      return;
    }
    std::vector<long long> mine(static_cast<size_t>(6 * count), -1);
    for (size_t k = 0; k < skipped.size(); ++k)
    {
      std::copy(skipped[k].begin(), skipped[k].end(), mine.begin() + 6 * k);
    }
    std::vector<Box> regions;
    const std::vector<long long> every = comm.AllGather(mine);
    for (size_t k = 0; k + 6 <= every.size(); k += 6)
    {
      if (every[k] >= 0)
      {
        Box e;
        std::copy_n(every.begin() + k, 6, e.begin());
        regions.push_back(e);
      }
    }
    for (bool merged = true; merged;)
    {
      merged = false;
      for (size_t i = 0; i < regions.size() && !merged; ++i)
      {
        for (size_t j = i + 1; j < regions.size() && !merged; ++j)
        {
          if (!Empty(Intersection(Grow(regions[i], reach), Grow(regions[j], reach))))
          {
            regions[i] = Hull(regions[i], regions[j]);
            regions.erase(regions.begin() + static_cast<long>(j));
            merged = true;
          }
        }
      }
    }
    // Each region's process: one whose window holds it with its growths, nearest to its
    // middle; else the nearest (the field around the region then comes to it).
    std::vector<int> centreOf(regions.size(), -1);
    for (size_t k = 0; k < regions.size(); ++k)
    {
      const Box& e = regions[k];
      const Vec3 middle = boxes.origin +
        boxes.spacing.cwiseProduct(
          Vec3(0.5 * (e[0] + e[1]), 0.5 * (e[2] + e[3]), 0.5 * (e[4] + e[5])));
      double best = std::numeric_limits<double>::infinity();
      for (int c = 0; c < p; ++c)
      {
        const bool room =
          Within(Clamp(Grow(e, growth), boxes.dims), Trimmed(windows[c], boxes.dims));
        const double d = boxes.Distance(c, middle) + (room ? 0.0 : 1e300);
        if (d < best)
        {
          best = d;
          centreOf[k] = c;
        }
      }
    }
    // Rounds: each process does one region per round.
    std::vector<Box> next;
    for (int round = 0;; ++round)
    {
      std::vector<int> taken(p, 0);
      std::vector<size_t> these;
      for (size_t k = 0; k < regions.size(); ++k)
      {
        if (taken[centreOf[k]]++ == round)
        {
          these.push_back(k);
        }
      }
      if (these.empty())
      {
        break;
      }
      // The field each centre needs: its window and the region's box with its growths and a
      // stencil; the vertices near the region within it (a stencil in) move to the centre. A
      // region with such vertices on a process that is not the centre's neighbour stays
      // (counted): Migrate moves vertices between neighbours only.
      const std::vector<Vec3>& X = this->T.Points();
      const std::vector<int>& neighbours = part.NeighbourRanks();
      std::vector<Box> needed(these.size()), moving(these.size());
      std::vector<long long> far(these.size(), 0);
      for (size_t q = 0; q < these.size(); ++q)
      {
        const size_t k = these[q];
        const int c = centreOf[k];
        needed[q] = Hull(windows[c], Clamp(Grow(regions[k], growth + 3), boxes.dims));
        moving[q] = Intersection(Grow(regions[k], reach), Trimmed(needed[q], boxes.dims));
        const bool neighbour =
          c == me || std::find(neighbours.begin(), neighbours.end(), c) != neighbours.end();
        for (size_t i = 0; i < X.size() && !neighbour && !far[q]; ++i)
        {
          far[q] = part.Owned()[i] && X[i].allFinite() && Inside(moving[q], boxes, X[i]);
        }
      }
      far = comm.SumEach(far);
      std::vector<int> destinations(part.Ids().size(), -1);
      int centre = -1; // this process's region in the round (an index into these)
      for (size_t q = 0; q < these.size(); ++q)
      {
        const int c = centreOf[these[q]];
        if (far[q])
        {
          ++this->Undone;
          continue;
        }
        centre = c == me ? static_cast<int>(q) : centre;
        for (size_t i = 0; i < destinations.size() && c != me; ++i)
        {
          if (part.Owned()[i] && X[i].allFinite() && Inside(moving[q], boxes, X[i]))
          {
            destinations[i] = c;
          }
        }
      }
      // The field: each process sends the points of its box a centre needs beyond the
      // centre's window (any two processes: the exchange is not limited to neighbours).
      std::vector<int> partners;
      std::vector<std::vector<char>> send, recv;
      for (int r = 0; r < p; ++r)
      {
        std::vector<char> out;
        bool partner = false;
        for (size_t q = 0; q < these.size(); ++q)
        {
          const int c = centreOf[these[q]];
          const Box share = Intersection(owned[me], needed[q]);
          const Box theirs = Intersection(owned[r], needed[q]);
          if (far[q] || r == me)
          {
            continue;
          }
          if (c == r && !Empty(share) && !Within(share, windows[r]))
          {
            partner = true; // this process sends its share to centre r
            const Box w = WindowOf(field);
            std::vector<double> values;
            ForPoints(share, w, [&](long from, long) { values.push_back(field.Values()[from]); });
            out.resize(values.size() * sizeof(double));
            std::memcpy(out.data(), values.data(), out.size());
          }
          if (c == me && !Empty(theirs) && !Within(theirs, windows[me]))
          {
            partner = true; // r sends its share to this process
          }
        }
        if (partner)
        {
          partners.push_back(r);
          send.push_back(std::move(out));
        }
      }
      comm.Exchange(partners, send, recv);
      GridField wider;
      const GridField* mineField = &field;
      if (centre >= 0)
      {
        const Box& w = needed[static_cast<size_t>(centre)];
        const std::array<int, 3> begin{ { w[0], w[2], w[4] } };
        const std::array<int, 3> size{ { w[1] - w[0] + 1, w[3] - w[2] + 1, w[5] - w[4] + 1 } };
        std::vector<double> values(static_cast<size_t>(size[0]) * size[1] * size[2],
          std::numeric_limits<double>::quiet_NaN());
        std::vector<char> filled(values.size(), 0);
        // Its own window first, then the partners' shares.
        const Box own = WindowOf(field), common = Intersection(own, w);
        std::vector<long> to;
        ForPoints(common, w, [&](long index, long) { to.push_back(index); });
        ForPoints(common, own, [&](long from, long n) {
          values[to[n]] = field.Values()[from];
          filled[to[n]] = 1;
        });
        for (size_t x = 0; x < partners.size(); ++x)
        {
          const Box theirs = Intersection(owned[partners[x]], w);
          std::vector<double> got(recv[x].size() / sizeof(double));
          std::memcpy(got.data(), recv[x].data(), got.size() * sizeof(double));
          ForPoints(theirs, w, [&](long index, long n) {
            if (static_cast<size_t>(n) < got.size())
            {
              values[index] = got[n];
              filled[index] = 1;
            }
          });
        }
        if (std::find(filled.begin(), filled.end(), 0) == filled.end())
        {
          wider = GridField(field.Dimensions(), field.Origin(), field.Spacing(), begin, size,
            std::move(values));
          wider.SetMissCounter(field.MissCounter());
          mineField = &wider;
        }
        else
        {
          ++this->Undone; // not expected: the boxes tile the grid
          centre = -1;
        }
      }
      const Box scan = centre >= 0
        ? Clamp(Grow(regions[these[static_cast<size_t>(centre)]], growth), boxes.dims)
        : Box();
      this->RemeshPass(*mineField, iterations, relaxation, start, true, true, parallelFor,
        &destinations, centre >= 0 ? &scan : nullptr, &next);
    }
    skipped = std::move(next);
  }
}
}
