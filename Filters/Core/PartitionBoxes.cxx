// SurfaceTracking core: the boxes of a distributed run's processes (Decomposition), the default
// SumEach, and the per-phase timing (PartitionTimes, TimedCommunicator). Partition.h.
#include "Partition.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

namespace surftrack
{
namespace
{
// Index coordinate of x along axis a, clamped to the grid (NaN stays NaN).
double Coordinate(const Decomposition& d, const Vec3& x, int a)
{
  const double u = (x[a] - d.origin[a]) / d.spacing[a];
  return std::clamp(u, 0.0, static_cast<double>(d.dims[a] - 1));
}
}

//------------------------------------------------------------------------------
const char* PartitionTimes::Name(int phase)
{
  static const char* const names[Count] = { "start", "numerics", "migration", "ghosts", "import",
    "output", "exchanges" };
  return phase >= 0 && phase < Count ? names[phase] : "";
}

namespace
{
double WallSeconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double CpuSeconds()
{
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}
}

PhaseTimer::PhaseTimer(PartitionTimes& times, PartitionTimes::Phase phase)
  : Times(times)
  , Phase(phase)
  , Wall(WallSeconds())
  , Cpu(CpuSeconds())
{
}

PhaseTimer::~PhaseTimer()
{
  this->Times.wall[this->Phase] += WallSeconds() - this->Wall;
  this->Times.cpu[this->Phase] += CpuSeconds() - this->Cpu;
}

void TimedCommunicator::Exchange(const std::vector<int>& ranks,
  const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv)
{
  PhaseTimer timer(this->Times, PartitionTimes::Exchanges);
  this->Inner.Exchange(ranks, send, recv);
}

long long TimedCommunicator::Sum(long long value)
{
  PhaseTimer timer(this->Times, PartitionTimes::Exchanges);
  return this->Inner.Sum(value);
}

std::vector<long long> TimedCommunicator::AllGather(const std::vector<long long>& values)
{
  PhaseTimer timer(this->Times, PartitionTimes::Exchanges);
  return this->Inner.AllGather(values);
}

std::vector<long long> TimedCommunicator::SumEach(const std::vector<long long>& values)
{
  PhaseTimer timer(this->Times, PartitionTimes::Exchanges);
  return this->Inner.SumEach(values);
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
}
