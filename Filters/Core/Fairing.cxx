#include "Fairing.h"

#include "Projection.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace surftrack
{
MeshRings BuildRings(
  const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles)
{
  const int nv = static_cast<int>(points.size());
  // Each edge in both directions, bucketed by its first vertex (a counting sort), then each
  // vertex's neighbours sorted and made unique: the directed edges in (a, b) order.
  const auto forEachEdge = [&triangles](auto&& f) {
    for (const auto& t : triangles)
    {
      for (int e = 0; e < 3; ++e)
      {
        if (t[e] != t[(e + 1) % 3])
        {
          f(t[e], t[(e + 1) % 3]);
        }
      }
    }
  };
  std::vector<int> count(nv + 1, 0);
  forEachEdge([&count](int a, int b) {
    ++count[a + 1];
    ++count[b + 1];
  });
  for (int i = 0; i < nv; ++i)
  {
    count[i + 1] += count[i];
  }
  std::vector<int> bucket(count[nv]);
  std::vector<int> fill(count.begin(), count.end() - 1);
  forEachEdge([&](int a, int b) {
    bucket[fill[a]++] = b;
    bucket[fill[b]++] = a;
  });

  MeshRings rings;
  rings.offsets.assign(nv + 1, 0);
  rings.neighbours.reserve(bucket.size() / 2);
  rings.restLengths.reserve(bucket.size() / 2);
  for (int a = 0; a < nv; ++a)
  {
    const auto first = bucket.begin() + count[a];
    auto last = bucket.begin() + count[a + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    for (auto it = first; it != last; ++it)
    {
      rings.neighbours.push_back(*it);
      rings.restLengths.push_back((points[a] - points[*it]).norm());
    }
    rings.offsets[a + 1] = static_cast<int>(rings.neighbours.size());
  }
  return rings;
}

void StrainRestLengths(MeshRings& rings, const std::vector<Vec3>& X,
  const std::vector<Mat3>& linear, const std::vector<char>& valid)
{
  const int nv = static_cast<int>(rings.offsets.size()) - 1;
  for (int i = 0; i < nv; ++i)
  {
    for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
    {
      const int j = rings.neighbours[e];
      const Vec3 u = X[j] - X[i];
      const double len = u.norm();
      if (!valid[i] || !valid[j] || !(len > 0.0))
      {
        continue;
      }
      const double stretch = (u + 0.5 * (linear[i] + linear[j]) * u).norm() / len;
      if (std::isfinite(stretch))
      {
        rings.restLengths[e] *= std::clamp(stretch, 0.5, 2.0);
      }
    }
  }
}

namespace
{
// The unit normal grad f / |grad f| at x; false where the field has none.
bool UnitNormal(const GridField& field, const Vec3& x, Vec3& n)
{
  Jet jet;
  if (!field.Evaluate(x, 1, jet))
  {
    return false;
  }
  const double gnorm = jet.g.norm();
  if (!(gnorm > 0.0) || !std::isfinite(gnorm))
  {
    return false;
  }
  n = jet.g / gnorm;
  return true;
}

// Steps 1 and 3 of one pass at vertex i (Fairing.h) without the projection: x_i moved the
// fraction s of the way to its spring equilibrium among its neighbours in X, all projected onto
// the plane through x_i with unit normal n. False (z untouched) when no neighbour counts.
bool SpringMove(const GridField& field, const MeshRings& rings, const std::vector<Vec3>& X,
  std::size_t i, const Vec3& n, double s, Vec3& z)
{
  const Vec3& x = X[i];
  Vec3 y = Vec3::Zero();
  int count = 0;
  for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
  {
    const Vec3& xj = X[rings.neighbours[e]];
    const Vec3 p = xj - (xj - x).dot(n) * n; // onto the tangent plane at x
    const Vec3 d = x - p;
    const double len = d.norm();
    if (!(len > 0.0))
    {
      continue;
    }
    y += p + (rings.restLengths[e] / len) * d;
    ++count;
  }
  if (count == 0)
  {
    return false;
  }
  // A vertex on a face of the grid's box (the mesh's boundary on a wall) moves within it.
  z = MoveInBox(field, x, s * (y / count - x));
  return true;
}

// True when the projection of a fairing move left z on the surface (or on the way to it).
// converged: whether it stopped within the tolerance; then `gradient` is the field's gradient
// where its last Newton step started, at most the tolerance from z.
bool Projected(const GridField& field, double iso, const ProjectionLimits& limits, Vec3& z,
  bool& converged, Vec3& gradient)
{
  const ProjectionResult pr = ProjectOntoLevelSet(
    field, iso, z, limits.iterations, limits.tolerance, limits.maxStep, &gradient);
  converged = pr == ProjectionResult::Converged;
  return (converged || pr == ProjectionResult::NotConverged) && z.allFinite();
}

bool Projected(const GridField& field, double iso, const ProjectionLimits& limits, Vec3& z)
{
  bool converged = false;
  Vec3 gradient;
  return Projected(field, iso, limits, z, converged, gradient);
}

// The paper's scheme: the tangent plane at each pass's start, a projection at its end. A vertex
// whose last projection converged takes the plane from that projection's last gradient, at most
// the tolerance (ProjectionLimits) from where it left the vertex, instead of evaluating the field
// there again: one evaluation fewer per vertex and pass, and a plane that differs from the one
// at the vertex by the field's curvature times the tolerance.
void FairEachPass(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<double>& strength, int iterations, const ProjectionLimits& projection,
  std::vector<Vec3>& X, const ParallelFor& parallelFor, const Distribution& distribution)
{
  std::vector<Vec3> next(X.size());
  std::vector<Vec3> normals(X.size());    // vertex i's unit normal, where planeKnown[i]
  std::vector<char> planeKnown(X.size()); // each vertex reads and writes only its own entries
  for (int it = 0; it < iterations; ++it)
  {
    parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        next[i] = X[i];
        if (!distribution.Owns(i) || !(strength[i] > 0.0) ||
          rings.offsets[i] == rings.offsets[i + 1])
        {
          continue;
        }
        if (!planeKnown[i] && !UnitNormal(field, X[i], normals[i]))
        {
          continue;
        }
        planeKnown[i] = 1;
        Vec3 z, g;
        bool converged = false;
        if (SpringMove(field, rings, X, i, normals[i], strength[i], z) &&
          Projected(field, iso, projection, z, converged, g))
        {
          next[i] = z;
          const double gnorm = g.norm();
          planeKnown[i] = converged && gnorm > 0.0 && std::isfinite(gnorm);
          if (planeKnown[i])
          {
            normals[i] = g / gnorm;
          }
        }
      }
    });
    std::swap(X, next);
    distribution.Sync({ Entries(X) });
  }
}

// Once and NewtonStep: the tangent planes at the start; each pass moves the vertices in them
// (Once), or ends with one Newton step whose gradient gives the next plane (NewtonStep); one
// projection after the last pass (vertices whose projection fails go back to the start).
void FairThenProject(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<double>& strength, int iterations, bool newtonSteps,
  const ProjectionLimits& projection, std::vector<Vec3>& X, const ParallelFor& parallelFor,
  const Distribution& distribution)
{
  const std::vector<Vec3> start = X;
  std::vector<Vec3> normal(X.size(), Vec3::Zero());
  std::vector<char> moving(X.size(), 0);
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      moving[i] = distribution.Owns(i) && strength[i] > 0.0 &&
        rings.offsets[i] != rings.offsets[i + 1] && UnitNormal(field, X[i], normal[i]);
    }
  });
  std::vector<Vec3> next(X.size());
  for (int it = 0; it < iterations; ++it)
  {
    parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        next[i] = X[i];
        Vec3 z, g;
        if (!moving[i] || !SpringMove(field, rings, X, i, normal[i], strength[i], z))
        {
          continue;
        }
        if (!newtonSteps)
        {
          next[i] = z;
          continue;
        }
        const ProjectionResult pr =
          ProjectOntoLevelSet(field, iso, z, 1, projection.tolerance, projection.maxStep, &g);
        if ((pr == ProjectionResult::Converged || pr == ProjectionResult::NotConverged) &&
          z.allFinite())
        {
          next[i] = z;
          normal[i] = g.normalized();
        }
      }
    });
    std::swap(X, next);
    distribution.Sync({ Entries(X) });
  }
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (moving[i] && !Projected(field, iso, projection, X[i]))
      {
        X[i] = start[i];
      }
    }
  });
  distribution.Sync({ Entries(X) });
}
// LocalQuadric: each vertex's second-order model of the field at its point on the surface,
// q(y) = f + g.(y - c) + (y - c)' H (y - c) / 2, stands for the field while the vertex stays
// within `Reach` cells of c (a quarter: the model's error, the third derivatives times the cube
// of the distance, is an eighth of that at half a cell; on the SPH scenes half a cell let the
// largest steps grow a little, docs/METHOD.md): each pass takes its tangent plane from grad q
// and ends with Newton on q (no evaluation of the field). A vertex that leaves the reach,
// reaches a face of the box, or whose Newton on q does not converge, is projected on the field
// itself, as EachPass, and its model is centred again there. One projection on the field after the last pass; where it moves
// the vertex farther than the reach, the vertex keeps its point before fairing.
constexpr double Reach = 0.25;

struct Quadric
{
  Vec3 c = Vec3::Zero();
  double f = 0.0;
  Vec3 g = Vec3::Zero();
  Mat3 H = Mat3::Zero();
  bool valid = false;
};

bool Centred(const GridField& field, const Vec3& x, Quadric& q)
{
  Jet jet;
  q.valid = field.Evaluate(x, 2, jet) && std::isfinite(jet.f) && jet.g.allFinite() &&
    jet.H.allFinite() && jet.g.squaredNorm() > 0.0;
  if (q.valid)
  {
    q.c = x;
    q.f = jet.f;
    q.g = jet.g;
    q.H = jet.H;
  }
  return q.valid;
}

// Newton on q from z: true (z on q's level set within the tolerance, within the reach and the
// box, on no face) or false (z untouched).
bool OntoQuadric(const GridField& field, const Quadric& q, double iso,
  const ProjectionLimits& projection, double reach, Vec3& z)
{
  const double cell = field.MeanSpacing();
  Vec3 y = z;
  for (int it = 0; it < 8; ++it)
  {
    const Vec3 d = y - q.c;
    const Vec3 g = q.g + q.H * d;
    const double gg = g.squaredNorm();
    if (!(gg > 0.0) || !std::isfinite(gg))
    {
      return false;
    }
    const Vec3 step = ((q.f + q.g.dot(d) + 0.5 * d.dot(q.H * d) - iso) / gg) * g;
    y -= step;
    if (!y.allFinite() || (y - q.c).norm() > reach)
    {
      return false;
    }
    // Converged as ProjectOntoLevelSet (Projection.h): a step below the tolerance, or one so
    // short that the next would be far below it.
    const double len = step.norm();
    if (len <= projection.tolerance || len * len <= 1e-3 * projection.tolerance * cell)
    {
      if (!field.Contains(y) || FacesAt(field, y) != 0)
      {
        return false;
      }
      z = y;
      return true;
    }
  }
  return false;
}

void FairLocalQuadric(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<double>& strength, int iterations, const ProjectionLimits& projection,
  std::vector<Vec3>& X, const ParallelFor& parallelFor, const Distribution& distribution)
{
  const std::vector<Vec3> start = X;
  const double reach = Reach * field.MeanSpacing();
  std::vector<Quadric> model(X.size());
  std::vector<char> moving(X.size(), 0);
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      moving[i] = distribution.Owns(i) && strength[i] > 0.0 &&
        rings.offsets[i] != rings.offsets[i + 1] && Centred(field, X[i], model[i]);
    }
  });
  std::vector<Vec3> next(X.size());
  for (int it = 0; it < iterations; ++it)
  {
    parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        next[i] = X[i];
        if (!moving[i])
        {
          continue;
        }
        Quadric& q = model[i];
        const Vec3 g = q.g + q.H * (X[i] - q.c);
        const double gnorm = g.norm();
        Vec3 z;
        if (!(gnorm > 0.0) || !std::isfinite(gnorm) ||
          !SpringMove(field, rings, X, i, g / gnorm, strength[i], z))
        {
          continue;
        }
        if (OntoQuadric(field, q, iso, projection, reach, z))
        {
          next[i] = z;
        }
        else if (Projected(field, iso, projection, z))
        {
          next[i] = z;
          moving[i] = Centred(field, z, q);
        }
      }
    });
    std::swap(X, next);
    distribution.Sync({ Entries(X) });
  }
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!distribution.Owns(i) || !(strength[i] > 0.0) ||
        rings.offsets[i] == rings.offsets[i + 1] || X[i] == start[i])
      {
        continue;
      }
      // The models put the vertex within their error of the surface: a projection that moves
      // it farther than the reach found a model that did not stand for the field (a gradient
      // that fades, a fold of the surface), and the vertex keeps its point before fairing.
      Vec3 z = X[i];
      X[i] = Projected(field, iso, projection, z) && (z - X[i]).norm() <= reach ? z : start[i];
    }
  });
  distribution.Sync({ Entries(X) });
}
}

void BoundFairing(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<Vec3>& before, const std::vector<Vec3>& unfaired, double share,
  const ProjectionLimits& projection, std::vector<Vec3>& X, const ParallelFor& parallelFor,
  const Distribution& distribution)
{
  std::vector<double> step(X.size());
  for (std::size_t i = 0; i < X.size(); ++i)
  {
    const double len = (unfaired[i] - before[i]).norm();
    step[i] = std::isfinite(len) ? len : 0.0;
  }
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!distribution.Owns(i))
      {
        continue;
      }
      double largest = step[i];
      for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
      {
        largest = std::max(largest, step[rings.neighbours[e]]);
      }
      const Vec3 move = X[i] - unfaired[i];
      const double bound = share * largest;
      const double len = move.norm();
      if (!(len > bound) || !std::isfinite(len))
      {
        continue;
      }
      Vec3 z = unfaired[i] + (bound / len) * move;
      X[i] = Projected(field, iso, projection, z) ? z : unfaired[i];
    }
  });
}

void FairMesh(const GridField& field, double iso, const MeshRings& rings,
  const std::vector<double>& strength, int iterations, FairingProjection scheme,
  const ProjectionLimits& projection, std::vector<Vec3>& X, const ParallelFor& parallelFor,
  const Distribution& distribution)
{
  if (scheme == FairingProjection::EachPass)
  {
    FairEachPass(field, iso, rings, strength, iterations, projection, X, parallelFor, distribution);
  }
  else if (scheme == FairingProjection::LocalQuadric)
  {
    FairLocalQuadric(
      field, iso, rings, strength, iterations, projection, X, parallelFor, distribution);
  }
  else
  {
    FairThenProject(field, iso, rings, strength, iterations,
      scheme == FairingProjection::NewtonStep, projection, X, parallelFor, distribution);
  }
}
}
