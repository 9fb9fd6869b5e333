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
  // The smallest key with more than k values at or below it, over all processes: the same
  // bisection on every process, since each step depends only on the sums.
  std::uint64_t lo = 0, hi = std::numeric_limits<std::uint64_t>::max();
  while (lo < hi)
  {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    const long long below =
      static_cast<long long>(std::upper_bound(keys.begin(), keys.end(), mid) - keys.begin());
    if (distribution.Sum(below) > k)
    {
      hi = mid;
    }
    else
    {
      lo = mid + 1;
    }
  }
  return FromOrderKey(lo);
}
}
