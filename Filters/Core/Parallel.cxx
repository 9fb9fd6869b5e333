#include "Parallel.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>

namespace surftrack
{
namespace
{
// A 64-bit key that orders doubles (not NaN) as < does, but for -0 < +0.
std::uint64_t OrderKey(double x)
{
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return (bits >> 63) ? ~bits : (bits | (std::uint64_t(1) << 63));
}

double FromOrderKey(std::uint64_t key)
{
  const std::uint64_t bits = (key >> 63) ? (key & ~(std::uint64_t(1) << 63)) : ~key;
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}
}

double KthSmallest(std::vector<double>& values, long long k, const Distribution& distribution)
{
  if (!distribution.Distributed())
  {
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
  }
  std::vector<std::uint64_t> keys(values.size());
  std::transform(values.begin(), values.end(), keys.begin(), OrderKey);
  std::sort(keys.begin(), keys.end());
  // The smallest key with more than k values at or below it, over all processes, a byte at a
  // time from the top: the same choices on every process, since each depends only on the sums.
  // Invariant: at most k values lie below `lo`.
  std::uint64_t lo = 0;
  std::vector<long long> atOrBelow(256);
  for (int shift = 56; shift >= 0; shift -= 8)
  {
    for (std::uint64_t d = 0; d < 256; ++d)
    {
      const std::uint64_t last = lo + ((d + 1) << shift) - 1; // wraps to the top for the last
      atOrBelow[d] =
        static_cast<long long>(std::upper_bound(keys.begin(), keys.end(), last) - keys.begin());
    }
    const std::vector<long long> total = distribution.Sums(atOrBelow);
    std::uint64_t d = 0;
    while (d < 255 && !(total[d] > k))
    {
      ++d;
    }
    lo += d << shift;
  }
  return FromOrderKey(lo);
}
}
