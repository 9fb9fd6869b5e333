// Rigid completion: the rigid velocity fitted to the level-set and curvature rows of a
// neighbourhood recovers the true motion where per-vertex rows cannot (a translating sphere),
// and the invisible spin is damped away. Rigid motions of partly and fully determined clusters
// through the whole filter (the three-ball rotation, the asymmetric screw, a lone orbiting ball)
// are tested in Testing/Python/TestSurfaceTracker.py.
#include "RigidCompletion.h"
#include "Velocity.h"

#include "CoreTestUtilities.h"

#include <random>

using namespace surftrack;
using surftrack_test::Check;
using surftrack_test::CheckSmall;

namespace
{
// Points spread on a sphere (Fibonacci lattice).
std::vector<Vec3> SpherePoints(int n, const Vec3& centre, double r)
{
  std::vector<Vec3> X;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i)
  {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double rho = std::sqrt(1.0 - z * z);
    X.push_back(centre + r * Vec3(rho * std::cos(golden * i), rho * std::sin(golden * i), z));
  }
  return X;
}

// Every point is its own sample candidate within the radius (brute force, small n).
Neighbourhoods AllWithin(const std::vector<Vec3>& X, double radius)
{
  std::vector<std::vector<int>> cand(X.size());
  for (size_t i = 0; i < X.size(); ++i)
    for (size_t j = 0; j < X.size(); ++j)
      if ((X[i] - X[j]).norm() < radius)
        cand[i].push_back(static_cast<int>(j));
  return MakeNeighbourhoods(X, cand, radius);
}

void TestTranslatingSphere()
{
  // A sphere's rows say only n . v: per vertex the tangential part is undetermined, but a
  // neighbourhood of normals fixes the translation, and damping removes the invisible spin.
  const Vec3 centre(0.2, -0.1, 0.3), u(0.5, -0.2, 0.1);
  const double r = 0.6;
  const std::vector<Vec3> X = SpherePoints(400, centre, r);
  std::vector<RowBlock> rows(X.size());
  for (size_t i = 0; i < X.size(); ++i)
  {
    const Vec3 n = (X[i] - centre) / r;
    rows[i].A.row(0) = n.transpose();
    rows[i].A.row(1) = -1.0 * n.transpose(); // H row of a sphere: grad H parallel to n
    rows[i].A.row(2) = 2.0 * n.transpose();  // K row
    rows[i].b = rows[i].A * u;
    rows[i].valid = true;
  }
  const Neighbourhoods nb = AllWithin(X, 1.5 * r);
  std::vector<Vec3> fitted;
  std::vector<double> trust;
  FitRigidVelocities(X, rows, nb, 1e-3, fitted, trust);
  double worst = 0.0;
  for (const Vec3& f : fitted)
    worst = std::max(worst, (f - u).norm() / u.norm());
  std::printf("translating sphere: fitted rigid velocity error %.2e (relative)\n", worst);
  CheckSmall(worst, 1e-6, "translation of a sphere recovered from its neighbourhood");
}
}

int main()
{
  TestTranslatingSphere();
  return surftrack_test::Finish("TestCoreRigidCompletion");
}
