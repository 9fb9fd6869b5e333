// SurfaceTracking core: how the numerics run loops in parallel without depending on VTK, and on
// a part of a mesh distributed over processes.
// The VTK adapter passes a ParallelFor that calls vtkSMPTools::For; the default runs serially.
// Every parallel loop in the core writes only its own elements, so results do not depend on the
// thread count.
#ifndef SurfaceTracking_Parallel_h
#define SurfaceTracking_Parallel_h

#include <cstddef>
#include <functional>
#include <vector>

namespace surftrack
{
/// Calls body(begin, end) over sub-ranges that cover [0, n) once.
using ParallelFor =
  std::function<void(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body)>;

inline void SerialFor(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body)
{
  body(0, n);
}

/// One per-vertex array of an exchange between processes: vertex i's entry is the `bytes` bytes
/// at data + i * bytes (a trivially copyable element type), or with `slots` (one per vertex) at
/// data + slots[i] * bytes: a compact array of some vertices only (slots[i] < 0: vertex i has no
/// entry; an owner sends zero bytes for it, a ghost drops what it receives).
struct VertexArray
{
  void* data;
  std::size_t bytes;
  const int* slots = nullptr;
};
template <typename T>
VertexArray Entries(std::vector<T>& values)
{
  return { values.data(), sizeof(T) };
}

/**
 * How the core runs on one process's part of a mesh distributed over several (Partition.h,
 * docs/PARALLEL.md). The default is the whole mesh on this process: every vertex owned, nothing
 * to exchange, sums over this process alone.
 *
 * A distributed process holds its owned vertices and ghosts (copies of other processes' vertices
 * that its own read), sorted by global id. The core computes the owned vertices only, and calls
 * Sync between phases on the arrays the next phase reads from ghosts; every process makes the
 * same calls in the same order.
 */
struct Distribution
{
  /// owned[i] != 0: vertex i is computed here. Empty: every vertex is.
  std::vector<char> owned;
  /// Makes every ghost's entries of the arrays equal to its owner's.
  std::function<void(const std::vector<VertexArray>&)> sync;
  /// The sum of a count over all processes.
  std::function<long long(long long)> sum;
  /// The element-wise sums of counts over all processes (the same count of counts on each;
  /// unset: one Sum per element).
  std::function<std::vector<long long>(const std::vector<long long>&)> sums;

  bool Owns(std::size_t i) const { return this->owned.empty() || this->owned[i]; }
  bool Distributed() const { return static_cast<bool>(this->sync); }
  void Sync(const std::vector<VertexArray>& arrays) const
  {
    if (this->sync)
    {
      this->sync(arrays);
    }
  }
  long long Sum(long long count) const { return this->sum ? this->sum(count) : count; }
  std::vector<long long> Sums(std::vector<long long> counts) const
  {
    if (this->sums)
    {
      return this->sums(counts);
    }
    for (long long& c : counts)
    {
      c = this->Sum(c);
    }
    return counts;
  }
};

/// The k-th smallest (0-based) of the values of all processes (each passes its own, which it
/// may reorder), exactly as std::nth_element on their union would give: k < Sum(values.size()).
/// One process: nth_element; several: a radix selection on the values' 64-bit order keys, a
/// byte at a time (8 rounds of one Sums of 256 counts). Values must not be NaN.
double KthSmallest(std::vector<double>& values, long long k, const Distribution& distribution);
}

#endif
