#include "Seams.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace surftrack
{
double ClosestOnTriangle(
  const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, std::array<double, 3>& w)
{
  const Vec3 ab = b - a, ac = c - a, ap = q - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  const auto done = [&](double u, double v, double x) {
    w = { { u, v, x } };
    return (u * a + v * b + x * c - q).squaredNorm();
  };
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return done(1, 0, 0);
  }
  const Vec3 bp = q - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return done(0, 1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    return done(1 - v, v, 0);
  }
  const Vec3 cp = q - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return done(0, 0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double x = d2 / (d2 - d6);
    return done(1 - x, 0, x);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double x = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return done(0, 1 - x, x);
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0.0))
  {
    return done(1, 0, 0); // a degenerate triangle: its first corner
  }
  const double v = vb / denom, x = vc / denom;
  return done(1 - v - x, v, x);
}

bool SeamChains(const std::vector<std::array<int, 3>>& tris,
  const std::function<bool(int, int)>& seam, const std::vector<char>& isOld,
  std::vector<Chain>& chains)
{
  std::unordered_set<std::uint64_t> directed;
  for (const std::array<int, 3>& t : tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.insert(EdgeKey(t[k], t[(k + 1) % 3]));
    }
  }
  std::unordered_map<int, int> next, incoming;
  for (const std::array<int, 3>& t : tris)
  {
    for (int k = 0; k < 3; ++k)
    {
      const int u = t[k], v = t[(k + 1) % 3];
      if (directed.count(EdgeKey(v, u)) || !seam(u, v))
      {
        continue;
      }
      // Faceless half-edge v -> u.
      if (!next.emplace(v, u).second)
      {
        return false;
      }
      ++incoming[u];
    }
  }
  std::unordered_set<int> used;
  const auto follow = [&](int start) {
    Chain c;
    c.old = isOld[start] != 0;
    int v = start;
    while (true)
    {
      c.v.push_back(v);
      used.insert(v);
      const auto it = next.find(v);
      if (it == next.end())
      {
        break;
      }
      v = it->second;
      if (v == start)
      {
        c.closed = true;
        break;
      }
      if (used.count(v))
      {
        return false; // a chain running into another
      }
    }
    chains.push_back(std::move(c));
    return true;
  };
  std::vector<int> starts;
  for (const auto& e : next)
  {
    starts.push_back(e.first);
  }
  std::sort(starts.begin(), starts.end()); // a deterministic order
  for (const int s : starts)
  {
    if (!incoming.count(s) && !follow(s))
    {
      return false;
    }
  }
  for (const int s : starts)
  {
    if (!used.count(s) && !follow(s))
    {
      return false;
    }
  }
  return true;
}

void Zip(
  const Chain& a, const Chain& b, const std::vector<Vec3>& p, std::vector<std::array<int, 3>>& out)
{
  const int n = static_cast<int>(a.v.size()), m = static_cast<int>(b.v.size());
  int i = 0, j = m - 1, stepsA = n - 1, stepsB = m - 1;
  if (a.closed)
  {
    double best = std::numeric_limits<double>::max();
    for (int x = 0; x < n; ++x)
    {
      for (int y = 0; y < m; ++y)
      {
        const double d = (p[a.v[x]] - p[b.v[y]]).squaredNorm();
        if (d < best)
        {
          best = d;
          i = x;
          j = y;
        }
      }
    }
    stepsA = n;
    stepsB = m;
  }
  const auto A = [&](int k) { return a.v[((k % n) + n) % n]; };
  const auto B = [&](int k) { return b.v[((k % m) + m) % m]; };
  for (int sa = 0, sb = 0; sa < stepsA || sb < stepsB;)
  {
    const double da =
      sa < stepsA ? (p[A(i + 1)] - p[B(j)]).squaredNorm() : std::numeric_limits<double>::max();
    const double db =
      sb < stepsB ? (p[A(i)] - p[B(j - 1)]).squaredNorm() : std::numeric_limits<double>::max();
    if (da <= db)
    {
      out.push_back({ { A(i), A(i + 1), B(j) } });
      ++i;
      ++sa;
    }
    else
    {
      out.push_back({ { B(j - 1), B(j), A(i) } });
      --j;
      ++sb;
    }
  }
}

double ChainGap(const Chain& a, const Chain& b, const std::vector<Vec3>& p)
{
  double sum = 0.0;
  for (const int x : a.v)
  {
    double best = std::numeric_limits<double>::max();
    for (const int y : b.v)
    {
      best = std::min(best, (p[x] - p[y]).squaredNorm());
    }
    sum += std::sqrt(best);
  }
  return sum / static_cast<double>(a.v.size());
}

}
