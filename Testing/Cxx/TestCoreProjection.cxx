// Core test: moving points onto the level set inside the grid's box (Projection.h).
//  - Newton from a point on a face of the box stays on the face and ends on the surface's trace
//    there; a step that runs into the box stops on it and goes on within the face; from a box
//    edge whose contact line has moved along one face, the other face is released.
//  - From the flat region of a metaball (f = -T exactly, zero gradient), Newton cannot start
//    (Degenerate), and FindSurfaceAlong finds the nearest crossing along a direction, either way;
//    along a direction that misses the surface it fails and leaves the point as it was.
//  - Convergence: a Newton step below the tolerance, or one whose square is below 1e-3 times the
//    tolerance times the spacing (the next step would be far below the tolerance), ends the
//    projection after one evaluation; a longer step does not; and every converged point is
//    within the tolerance of the surface (first-order distance |f - iso| / |grad f|).
#include "CoreTestUtilities.h"
#include "Projection.h"

#include <cmath>

using namespace surftrack;
using namespace surftrack_test;

namespace
{
const double Threshold = 0.3;
// The metaball of radius 1 at c (paper Eq. 13): f = (1 - r^2)^3 - T inside r < 1, -T beyond.
double Ball(const Vec3& x, const Vec3& c)
{
  const double r2 = (x - c).squaredNorm();
  return r2 < 1.0 ? std::pow(1.0 - r2, 3) - Threshold : -Threshold;
}
// Radius of its surface f = 0.
const double R0 = std::sqrt(1.0 - std::cbrt(Threshold));

bool OnFace(const GridField& field, const Vec3& x, int axis, bool high)
{
  return (FacesAt(field, x) >> (2 * axis + (high ? 1 : 0))) & 1u;
}

void TestBox()
{
  // A ball centred on the grid's low x face: the grid [0, 1.5]^... holds half of it.
  const Vec3 c(-0.0, 0.7, 0.7);
  const GridField field = SampleField([&](const Vec3& x) { return Ball(x, c); }, 41, 0.0, 1.5);
  const double h = field.Spacing()[0];
  Check(FacesAt(field, Vec3(0.0, 0.7, 0.7)) == 1u, "a point on the low x face is on it");
  Check(FacesAt(field, Vec3(1.5, 1.5, 0.7)) == (2u | 8u), "a point on an edge is on two faces");
  Check(FacesAt(field, Vec3(0.5, 0.7, 0.7)) == 0u, "an inside point is on no face");
  const Vec3 clamped = ClampToBox(field, Vec3(-0.3, 0.2, 1.8));
  CheckSmall((clamped - Vec3(0.0, 0.2, 1.5)).norm(), 0.0, "clamping to the box");
  const Vec3 moved = MoveInBox(field, Vec3(0.0, 0.7, 0.7), Vec3(0.2, 0.1, 0.0));
  CheckSmall((moved - Vec3(0.0, 0.8, 0.7)).norm(), 1e-15, "a move from a face stays on it");

  // From points on the face, inside and outside the ball's trace (a circle of radius R0).
  for (double r : { 0.3 * R0, 0.8 * R0, 1.3 * R0 })
  {
    for (double a : { 0.2, 1.9, 4.0 })
    {
      Vec3 x = c + r * Vec3(0.0, std::cos(a), std::sin(a));
      const ProjectionResult pr = ProjectOntoLevelSet(field, 0.0, x, 40, 1e-12, 4.0 * h);
      Check(ReachedSurface(pr, field, 0.0, x), "Newton from the face reaches the surface");
      Check(OnFace(field, x, 0, false) && x[0] == 0.0, "and stays on the face", x[0]);
      CheckSmall((x - c).norm() - R0, 1e-4, "on the circle the surface leaves on the face");
    }
  }
  // From inside the box, a point whose Newton step runs into the face: it stops there and goes
  // on within the face, onto the same circle.
  {
    Vec3 x = c + Vec3(0.05, 0.0, 0.9 * R0);
    ProjectionResult pr = ProjectOntoLevelSet(field, 0.0, x, 40, 1e-12, 4.0 * h);
    Check(ReachedSurface(pr, field, 0.0, x), "Newton near the face reaches the surface");
    CheckSmall((x - c).norm() - R0, 1e-4, "onto the sphere");
  }
  // A contact point on the edge x = 0, z = 0 whose surface has moved along the z = 0 face only:
  // the ball sits on the floor at x = 0.8 (its trace on the x face is gone). Newton releases
  // the x face and finds the trace on the floor.
  {
    const Vec3 cf(0.8, 0.7, 0.0);
    const GridField floor = SampleField([&](const Vec3& x) { return Ball(x, cf); }, 41, 0.0, 1.5);
    Vec3 x(0.0, 0.7, 0.0);
    const ProjectionResult pr = ProjectOntoLevelSet(floor, 0.0, x, 40, 1e-12, 4.0 * h);
    Check(ReachedSurface(pr, floor, 0.0, x), "from a box edge, Newton reaches the surface");
    Check(OnFace(floor, x, 2, false) && x[2] == 0.0, "on the floor", x[2]);
    CheckSmall((x - cf).norm() - R0, 1e-4, "on the trace of the ball on the floor");
  }
}

void TestFlatRegion()
{
  const Vec3 c(0.0, 0.0, 0.0);
  const GridField field = SampleField([&](const Vec3& x) { return Ball(x, c); }, 41, -2.0, 2.0);
  const double h = field.Spacing()[0];
  const double maxStep = 4.0 * h;
  // 1.4: beyond the support (r = 1), where f = -T with zero gradient.
  for (const Vec3& dir : { Vec3(1, 0, 0), Vec3(0.3, -0.5, 0.8).normalized() })
  {
    Vec3 x = 1.4 * dir;
    const Vec3 start = x;
    const ProjectionResult pr = ProjectOntoLevelSet(field, 0.0, x, 10, 1e-12, maxStep);
    Check(pr == ProjectionResult::Degenerate, "Newton cannot start in the flat region");
    Check(x == start, "and leaves the point where it was");
    // The search along the direction, either orientation, finds the nearest crossing, r = R0
    // on the same side.
    for (double sign : { 1.0, -1.0 })
    {
      Vec3 y = start;
      Check(FindSurfaceAlong(field, 0.0, y, sign * dir, 12 * h, 10, 1e-12, maxStep),
        "the search along the line finds the surface");
      CheckSmall((y - R0 * dir).norm(), 1e-4, "at the nearest crossing");
    }
    // Too short a search, or a line that misses the ball: no surface, the point is unchanged.
    Vec3 y = start;
    Check(!FindSurfaceAlong(field, 0.0, y, dir, 0.5 * (1.4 - R0), 10, 1e-12, maxStep),
      "a search shorter than the distance fails");
    Check(y == start, "and leaves the point where it was");
    const Vec3 across = dir.unitOrthogonal();
    Check(!FindSurfaceAlong(field, 0.0, y, across, 12 * h, 10, 1e-12, maxStep),
      "a search along a line that misses the surface fails");
    Check(y == start, "and leaves the point where it was");
  }
}

void TestConvergence()
{
  const Vec3 c(0.1, -0.05, 0.02);
  const GridField field = SampleField([&](const Vec3& x) { return Ball(x, c); }, 41, -1.0, 1.0);
  const double h = field.MeanSpacing();
  const double tol = 1e-9 * h;
  const double shortStep = std::sqrt(1e-3 * tol * h); // 1e-6 h
  const auto distance = [&field](const Vec3& x) {
    Jet jet;
    field.Evaluate(x, 1, jet);
    return std::abs(jet.f) / jet.g.norm();
  };
  int checked = 0;
  for (double a : { 0.3, 1.1, 2.0, 2.9, 4.4, 5.5 })
  {
    const Vec3 dir(std::cos(a) * std::sin(0.7 * a + 0.4), std::sin(a) * std::sin(0.7 * a + 0.4),
      std::cos(0.7 * a + 0.4));
    Vec3 onSurface = c + R0 * dir;
    Check(ProjectOntoLevelSet(field, 0.0, onSurface, 20, tol, 4.0 * h) ==
        ProjectionResult::Converged,
      "a point near the sphere converges");
    Check(distance(onSurface) <= tol, "within the tolerance", distance(onSurface) / h);
    Jet jet;
    field.Evaluate(onSurface, 1, jet);
    const Vec3 n = jet.g.normalized();
    // Off the surface along the normal by d: Newton's first step is d to first order.
    for (double d : { 3 * tol, 0.5 * shortStep, 0.9 * shortStep })
    {
      for (double sign : { 1.0, -1.0 })
      {
        Vec3 x = onSurface + sign * d * n;
        Check(ProjectOntoLevelSet(field, 0.0, x, 1, tol, 4.0 * h) == ProjectionResult::Converged,
          "a step shorter than sqrt(1e-3 tolerance h) converges at once", d / h);
        Check(distance(x) <= 1e-3 * tol, "a thousandth of the tolerance from the surface",
          distance(x) / tol);
        ++checked;
      }
    }
    for (double d : { 2.0 * shortStep, 1e-3 * h, 0.2 * h })
    {
      Vec3 x = onSurface + d * n;
      Check(ProjectOntoLevelSet(field, 0.0, x, 1, tol, 4.0 * h) == ProjectionResult::NotConverged,
        "a longer step does not end the projection", d / h);
      Check(ProjectOntoLevelSet(field, 0.0, x, 20, tol, 4.0 * h) == ProjectionResult::Converged,
        "and more steps converge", d / h);
      Check(distance(x) <= tol, "within the tolerance", distance(x) / tol);
      ++checked;
    }
  }
  Check(checked == 54, "every case ran", checked);
}
}

int main()
{
  TestBox();
  TestFlatRegion();
  TestConvergence();
  return Finish("TestCoreProjection");
}
