// Fairing (Fairing.h): every projection scheme regularises a jittered mesh toward its rest
// lengths and leaves it on the surface; on a plane, which is its own tangent plane, the schemes
// agree to round-off; on a sphere they differ by far less than the fairing moves the vertices
// (the curvature times the square of the displacement), and the local quadric follows the
// paper's scheme to round-off where the field is quadratic, and closely where it is not.
#include "Fairing.h"

#include "CoreTestUtilities.h"

#include <algorithm>
#include <random>

using namespace surftrack;
using surftrack_test::Check;
using surftrack_test::CheckSmall;

namespace
{
// A band of a latitude-longitude mesh (rows x cols, periodic in longitude), each point given by
// place(row, col, jitter): jitter in (-1, 1)^2 moves it within its cell.
struct Band
{
  std::vector<Vec3> regular, jittered;
  std::vector<std::array<int, 3>> triangles;
  std::vector<double> strength; // 0 on the first and last rows (held), 0.5 inside
};

template <typename Place>
Band MakeBand(int rows, int cols, Place place)
{
  Band b;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < cols; ++c)
    {
      b.regular.push_back(place(r, c, 0.0, 0.0));
      const bool held = r == 0 || r == rows - 1;
      b.jittered.push_back(held ? b.regular.back() : place(r, c, u(rng), u(rng)));
      b.strength.push_back(held ? 0.0 : 0.5);
    }
  }
  for (int r = 0; r + 1 < rows; ++r)
  {
    for (int c = 0; c < cols; ++c)
    {
      const int a = r * cols + c, bb = r * cols + (c + 1) % cols;
      const int d = a + cols, e = bb + cols;
      b.triangles.push_back({ a, bb, e });
      b.triangles.push_back({ a, e, d });
    }
  }
  return b;
}

// Mean |edge length - rest length| over the rings.
double SpringError(const MeshRings& rings, const std::vector<Vec3>& X)
{
  double sum = 0.0;
  for (size_t i = 0; i + 1 < rings.offsets.size(); ++i)
  {
    for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
    {
      sum += std::abs((X[rings.neighbours[e]] - X[i]).norm() - rings.restLengths[e]);
    }
  }
  return sum / rings.neighbours.size();
}

// Largest first-order distance |f - iso| / |grad f| to the surface.
double OffSurface(const GridField& field, const std::vector<Vec3>& X)
{
  double worst = 0.0;
  Jet jet;
  for (const Vec3& x : X)
  {
    field.Evaluate(x, 1, jet);
    worst = std::max(worst, std::abs(jet.f) / jet.g.norm());
  }
  return worst;
}

double Largest(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    d = std::max(d, (a[i] - b[i]).norm());
  return d;
}

// quadric: how far LocalQuadric may end from EachPass, relative to the largest fairing move
// (its model is the field where the field is of degree 2 at most).
void TestScheme(const char* name, const GridField& field, const Band& band, double agreement,
  double quadric)
{
  const MeshRings rings = BuildRings(band.regular, band.triangles);
  const ProjectionLimits limits{ 10, 1e-12, 0.5 };
  const double before = SpringError(rings, band.jittered);
  std::vector<Vec3> each = band.jittered;
  FairMesh(field, 0.0, rings, band.strength, 10, FairingProjection::EachPass, limits, each);
  const double moved = Largest(each, band.jittered);
  for (const FairingProjection scheme :
    { FairingProjection::EachPass, FairingProjection::Once, FairingProjection::NewtonStep,
      FairingProjection::LocalQuadric })
  {
    std::vector<Vec3> X = band.jittered;
    FairMesh(field, 0.0, rings, band.strength, 10, scheme, limits, X);
    const double apart = Largest(each, X);
    std::printf("%s, scheme %d: spring error %.3e -> %.3e, off the surface %.1e, moved up to "
                "%.3e, %.2e from each pass\n",
      name, static_cast<int>(scheme), before, SpringError(rings, X), OffSurface(field, X), moved,
      apart);
    Check(SpringError(rings, X) < 0.5 * before, "fairing regularises", before);
    CheckSmall(OffSurface(field, X), 1e-10, "fairing ends on the surface");
    CheckSmall(apart, agreement * moved, "the schemes agree");
    if (scheme == FairingProjection::LocalQuadric)
      CheckSmall(apart, quadric * moved, "the local quadric follows the paper's scheme");
  }
}

// EachPass takes a pass's tangent plane from the previous pass's last projection gradient, at
// most the projection's tolerance from the vertex (Fairing.cxx); ten single-pass calls each
// evaluate the field at the vertices for it. On a sphere (whose normal turns with the position)
// the two agree to the tolerance times the fairing's reach, and are not the same to the bit (so
// that the reuse is what ran).
void TestPlanesFromProjection(const GridField& field, const Band& band)
{
  const MeshRings rings = BuildRings(band.regular, band.triangles);
  const ProjectionLimits limits{ 10, 1e-9, 0.5 };
  std::vector<Vec3> together = band.jittered, apart = band.jittered;
  FairMesh(field, 0.0, rings, band.strength, 10, FairingProjection::EachPass, limits, together);
  for (int pass = 0; pass < 10; ++pass)
  {
    FairMesh(field, 0.0, rings, band.strength, 1, FairingProjection::EachPass, limits, apart);
  }
  const double d = Largest(together, apart);
  std::printf("planes from the projection: ten passes against ten calls of one, %.2e apart\n", d);
  CheckSmall(d, 1e-10, "planes from the last projection agree with planes evaluated afresh");
  Check(d > 0.0, "the planes come from the projection (not evaluated afresh)", d);
}

// StrainRestLengths: an affine map of the mesh carries the rest lengths to its edge lengths
// (exactly where no edge is stretched beyond [1/2, 2]), a rotation leaves them as they were, and
// an end without a valid map keeps its edges' lengths.
void TestStrainRestLengths(const Band& band)
{
  const MeshRings rings = BuildRings(band.regular, band.triangles);
  const size_t n = band.regular.size();
  Mat3 A;
  A << 1.3, 0.2, 0.0, 0.1, 0.9, 0.05, 0.0, -0.1, 1.1;
  const Eigen::AngleAxisd turn(0.4, Vec3(1.0, 2.0, 3.0).normalized());
  for (int kind = 0; kind < 2; ++kind)
  {
    const Mat3 map = kind == 0 ? A : turn.toRotationMatrix();
    std::vector<Vec3> mapped(n);
    for (size_t i = 0; i < n; ++i)
      mapped[i] = map * band.regular[i];
    MeshRings carried = rings;
    StrainRestLengths(
      carried, band.regular, std::vector<Mat3>(n, map - Mat3::Identity()), std::vector<char>(n, 1));
    const MeshRings after = BuildRings(mapped, band.triangles);
    double worst = 0.0, change = 0.0;
    for (size_t e = 0; e < after.restLengths.size(); ++e)
    {
      worst = std::max(worst, std::abs(carried.restLengths[e] - after.restLengths[e]));
      change = std::max(change, std::abs(carried.restLengths[e] - rings.restLengths[e]));
    }
    std::printf("strain rest lengths, %s: largest difference from the mapped mesh's %.1e, "
                "change %.3f\n",
      kind == 0 ? "affine map" : "rotation", worst, change);
    CheckSmall(worst, 1e-12, "the rest lengths follow the map");
    if (kind == 1)
      CheckSmall(change, 1e-12, "a rotation keeps the rest lengths");
  }
  std::vector<char> valid(n, 1);
  valid[0] = 0;
  MeshRings carried = rings;
  StrainRestLengths(carried, band.regular, std::vector<Mat3>(n, A - Mat3::Identity()), valid);
  for (int e = rings.offsets[0]; e < rings.offsets[1]; ++e)
    CheckSmall(carried.restLengths[e] - rings.restLengths[e], 0.0, "no map, no change");
}

// BoundFairing: no vertex is moved by fairing farther than share times the largest step of its
// one-ring, the bounded ones stay on the surface, and with steps larger than the fairing's moves
// nothing changes.
void TestBoundFairing(const GridField& field, const Band& band)
{
  const MeshRings rings = BuildRings(band.regular, band.triangles);
  const ProjectionLimits limits{ 10, 1e-12, 0.5 };
  std::vector<Vec3> faired = band.jittered;
  FairMesh(field, 0.0, rings, band.strength, 10, FairingProjection::EachPass, limits, faired);
  for (const double stepLength : { 1e-3, 1.0 })
  {
    // Steps along the surface normal of the sphere (the points before the step inside it).
    std::vector<Vec3> before(band.jittered.size());
    for (size_t i = 0; i < before.size(); ++i)
      before[i] = band.jittered[i] * (1.0 - stepLength);
    std::vector<Vec3> X = faired;
    BoundFairing(field, 0.0, rings, before, band.jittered, 0.5, limits, X);
    double worst = 0.0;
    for (size_t i = 0; i < X.size(); ++i)
    {
      double largest = (band.jittered[i] - before[i]).norm();
      for (int e = rings.offsets[i]; e < rings.offsets[i + 1]; ++e)
        largest = std::max(
          largest, (band.jittered[rings.neighbours[e]] - before[rings.neighbours[e]]).norm());
      worst = std::max(worst, (X[i] - band.jittered[i]).norm() / largest);
    }
    std::printf("bounded fairing, steps %.0e: fairing move up to %.3f of the one-ring's step, "
                "%.1e from the unbounded, off the surface %.1e\n",
      stepLength, worst, Largest(X, faired), OffSurface(field, X));
    CheckSmall(OffSurface(field, X), 1e-10, "bounded fairing ends on the surface");
    if (stepLength < 0.1)
      Check(worst <= 0.5 + 1e-6, "fairing moves at most half the one-ring's step", worst);
    else
      CheckSmall(Largest(X, faired), 0.0, "steps larger than the fairing: no bound acts");
  }
}
}

int main()
{
  // A plane z = 0.1 + 0.2 x (its own tangent plane), and the unit sphere: both fields are
  // reproduced exactly by the stencils (degree <= 2).
  const Vec3 slope(-0.2, 0.0, 1.0);
  const GridField plane =
    surftrack_test::SampleField([&](const Vec3& p) { return slope.dot(p) - 0.1; }, 24, -1.5, 1.5);
  const Band flat = MakeBand(10, 12, [&](int r, int c, double ju, double jv) {
    const double x = -1.0 + (c + ju) / 6.0, y = -0.9 + (r + jv) / 5.0;
    return Vec3(x, y, 0.1 + 0.2 * x);
  });
  TestScheme("plane", plane, flat, 1e-12, 1e-12);

  const GridField sphere =
    surftrack_test::SampleField([](const Vec3& p) { return p.squaredNorm() - 1.0; }, 24, -1.5, 1.5);
  const Band band = MakeBand(12, 32, [](int r, int c, double ju, double jv) {
    const double lat = (-55.0 + (r + jv) * 10.0) * M_PI / 180.0;
    const double lon = (c + ju) * 2.0 * M_PI / 32;
    return Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  });
  TestScheme("sphere", sphere, band, 0.05, 1e-9);
  // The same sphere as a level set of a quartic, which the stencils also reproduce: the local
  // quadric differs from the field by its third derivatives times the cube of the move.
  const GridField quartic = surftrack_test::SampleField(
    [](const Vec3& p) { return p.squaredNorm() * p.squaredNorm() - 1.0; }, 24, -1.5, 1.5);
  TestScheme("sphere, quartic field", quartic, band, 0.05, 1e-3);
  TestStrainRestLengths(band);
  TestPlanesFromProjection(sphere, band);
  TestBoundFairing(sphere, band);
  return surftrack_test::Finish("TestCoreFairing");
}
