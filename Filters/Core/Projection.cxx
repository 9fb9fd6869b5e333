#include "Projection.h"

#include <algorithm>
#include <cmath>

namespace surftrack
{
namespace
{
// Lower and upper bound of the box along axis a.
double Low(const GridField& field, int a)
{
  return field.Origin()[a];
}

double High(const GridField& field, int a)
{
  return field.Origin()[a] + (field.Dimensions()[a] - 1) * field.Spacing()[a];
}
}

unsigned FacesAt(const GridField& field, const Vec3& x)
{
  unsigned faces = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double slack = 1e-7 * field.Spacing()[a];
    if (std::abs(x[a] - Low(field, a)) <= slack)
    {
      faces |= 1u << (2 * a);
    }
    else if (std::abs(x[a] - High(field, a)) <= slack)
    {
      faces |= 1u << (2 * a + 1);
    }
  }
  return faces;
}

Vec3 ClampToBox(const GridField& field, const Vec3& x)
{
  Vec3 y = x;
  for (int a = 0; a < 3; ++a)
  {
    y[a] = std::clamp(x[a], Low(field, a), High(field, a));
  }
  return y;
}

Vec3 AlongFaces(unsigned faces, const Vec3& d)
{
  Vec3 e = d;
  for (int a = 0; a < 3; ++a)
  {
    if (faces & (3u << (2 * a)))
    {
      e[a] = 0.0;
    }
  }
  return e;
}

Vec3 MoveInBox(const GridField& field, const Vec3& x, const Vec3& d)
{
  const unsigned faces = FacesAt(field, x);
  const Vec3 y = x + (faces ? AlongFaces(faces, d) : d);
  return field.Contains(y) ? y : ClampToBox(field, y);
}

bool NoDirection(const GridField& field, double f, double iso, double gnorm)
{
  const double scale = std::max(std::abs(f), std::abs(iso));
  return !(gnorm > 0.0) || !std::isfinite(gnorm) || !std::isfinite(f - iso) ||
    gnorm * field.MeanSpacing() < 1e-9 * scale;
}

ProjectionResult ProjectOntoLevelSet(const GridField& field, double iso, Vec3& x, int maxIterations,
  double tolerance, double maxStep, Vec3* gradient)
{
  Vec3 y = x;
  Jet jet;
  unsigned faces = field.Contains(y) ? FacesAt(field, y) : 0;
  for (int it = 0; it < maxIterations; ++it)
  {
    if (!field.Evaluate(y, 1, jet))
    {
      // Inside the grid, only a window that does not reach y fails (a distributed run).
      return field.Contains(y) ? ProjectionResult::Degenerate : ProjectionResult::OutsideGrid;
    }
    const double gg = jet.g.squaredNorm();
    const double r = jet.f - iso;
    // Round-off of a constant field is not a direction: a gradient whose change over a grid
    // cell is below 1e-9 of the values involved, or one that would send the point more than a
    // million capped steps away.
    if (NoDirection(field, jet.f, iso, std::sqrt(gg)) ||
      std::abs(r) > 1e6 * maxStep * std::sqrt(gg))
    {
      return ProjectionResult::Degenerate;
    }
    Vec3 step = (r / gg) * jet.g;
    if (faces)
    {
      // On faces of the box: Newton within them. Where the gradient is (almost) across them,
      // the surface is not reached along them: the faces the full step points away from (into
      // the box) are released, as at a box edge or corner whose contact line has moved on
      // along one of the faces.
      Vec3 g = AlongFaces(faces, jet.g);
      if (!(g.squaredNorm() >= 0.01 * gg))
      {
        // The move is -step; a face is released when the move leaves it inward by more than
        // round-off (a hundredth of the move).
        const double inward = 0.01 * step.norm();
        for (int a = 0; a < 3; ++a)
        {
          if (((faces >> (2 * a)) & 1u) && -step[a] > inward)
          {
            faces &= ~(1u << (2 * a));
          }
          if (((faces >> (2 * a + 1)) & 1u) && step[a] > inward)
          {
            faces &= ~(1u << (2 * a + 1));
          }
        }
        g = AlongFaces(faces, jet.g);
      }
      const double ggFaces = g.squaredNorm();
      if (!(ggFaces > 1e-12 * gg))
      {
        return ProjectionResult::Degenerate;
      }
      step = (r / ggFaces) * g;
    }
    const double len = step.norm();
    if (len > maxStep)
    {
      step *= maxStep / len;
    }
    y -= step;
    if (!field.Contains(y))
    {
      // The step runs into the box: it stops there, and goes on within the faces it reached.
      y = ClampToBox(field, y);
      faces |= FacesAt(field, y);
    }
    x = y;
    if (gradient)
    {
      *gradient = jet.g;
    }
    // Converged: a step below the tolerance, or one so short that the next step would be: Newton
    // converges quadratically, the residual after a step of length L being about
    // |f_nn| / (2 |grad f|) L^2 (f_nn the second derivative along the step), which is below a
    // thousandth of the tolerance when L^2 <= 1e-3 tolerance h and |f_nn| / |grad f| <= 2 / h
    // (any field the grid resolves), and below the tolerance up to 2000 / h. It saves the
    // evaluation that would only confirm the point (a third of fairing's on fine grids).
    if (len <= tolerance || len * len <= 1e-3 * tolerance * field.MeanSpacing())
    {
      return ProjectionResult::Converged;
    }
  }
  return ProjectionResult::NotConverged;
}

bool ReachedSurface(ProjectionResult r, const GridField& field, double iso, const Vec3& x)
{
  if (r == ProjectionResult::Converged)
  {
    return true;
  }
  Jet jet;
  if (r != ProjectionResult::NotConverged || !field.Evaluate(x, 1, jet))
  {
    return false;
  }
  const double g = jet.g.norm();
  return g > 0.0 && std::isfinite(g) && std::abs(jet.f - iso) < 0.1 * field.MeanSpacing() * g;
}

bool FindSurfaceAlong(const GridField& field, double iso, Vec3& x, const Vec3& d,
  double maxDistance, int projectionIterations, double tolerance, double maxStep)
{
  if (!field.Contains(x))
  {
    return false;
  }
  const double length = d.norm();
  if (!(length > 0.0) || !std::isfinite(length) || !(maxDistance > 0.0))
  {
    return false;
  }
  // The path x + s u clamped to the box: where the line leaves the box it slides along the
  // faces, so a vertex on a wall searches along the wall too.
  const Vec3 u = d / length;
  const double delta = 0.5 * field.Spacing().minCoeff();
  Jet jet;
  auto at = [&](double s) { return ClampToBox(field, x + s * u); };
  auto phi = [&](double s) { return field.Evaluate(at(s), 0, jet) ? jet.f - iso : NAN; };
  const double phi0 = phi(0.0);
  if (!std::isfinite(phi0))
  {
    return false;
  }
  // Walk both ways, nearest samples first; the first sign change brackets the crossing.
  double previous[2] = { phi0, phi0 };
  double previousS[2] = { 0.0, 0.0 };
  bool open[2] = { true, true };
  const int samples = static_cast<int>(std::ceil(maxDistance / delta));
  for (int k = 1; k <= samples && (open[0] || open[1]); ++k)
  {
    for (int side = 0; side < 2; ++side)
    {
      if (!open[side])
      {
        continue;
      }
      const double sign = side == 0 ? 1.0 : -1.0;
      const double s = sign * std::min(k * delta, maxDistance);
      const double value = phi(s);
      if (!std::isfinite(value))
      {
        open[side] = false;
        continue;
      }
      if ((value > 0.0) != (previous[side] > 0.0))
      {
        // Bisection of [a, b] (phi(a), phi(b) of opposite signs) to a hundredth of a cell, then
        // Newton from there.
        double a = previousS[side], b = s, fa = previous[side];
        for (int it = 0; it < 8; ++it)
        {
          const double m = 0.5 * (a + b);
          const double fm = phi(m);
          if ((fm > 0.0) == (fa > 0.0))
          {
            a = m;
            fa = fm;
          }
          else
          {
            b = m;
          }
        }
        Vec3 y = at(0.5 * (a + b));
        const ProjectionResult pr =
          ProjectOntoLevelSet(field, iso, y, projectionIterations, tolerance, maxStep);
        if (ReachedSurface(pr, field, iso, y))
        {
          x = y;
          return true;
        }
        open[side] = false;
        continue;
      }
      previous[side] = value;
      previousS[side] = s;
    }
  }
  return false;
}
}
