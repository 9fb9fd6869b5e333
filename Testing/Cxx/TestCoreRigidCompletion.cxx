// Rigid completion: the rigid velocity fitted to the level-set and curvature rows of a
// neighbourhood recovers the true motion where per-vertex rows cannot (a translating sphere),
// and the invisible spin is damped away. Rigid motions of partly and fully determined clusters
// through the whole filter (the three-ball rotation, the asymmetric screw, a lone orbiting ball)
// are tested in Testing/Python/TestSurfaceTracker.py.
#include "RigidCompletion.h"
#include "Velocity.h"

#include "CoreTestUtilities.h"

#include <algorithm>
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

// Every point is a sample of the neighbourhoods of the points within the radius.
Neighbourhoods AllWithin(const std::vector<Vec3>& X, double radius)
{
  const PointQuery near = ExhaustiveSearch(X);
  std::vector<std::vector<int>> cand(X.size());
  for (size_t i = 0; i < X.size(); ++i)
    near(X[i], radius, cand[i]);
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

void TestMaterialNeighbourhoods()
{
  // The fit samples cover every point within R/4 and lie more than R/4 apart (greedy in index
  // order); each neighbourhood holds exactly the samples within R, weighted (1 - d^2/R^2)^2; a
  // non-finite point is neither a sample nor fitted.
  std::vector<Vec3> X = SpherePoints(600, Vec3(0.1, 0.2, -0.3), 0.8);
  X[17] = Vec3(NAN, 0.0, 0.0);
  const double R = 0.5;
  const Neighbourhoods nb = MaterialNeighbourhoods(X, R, ExhaustiveSearch);
  std::vector<char> isSample(X.size(), 0);
  for (int j : nb.samples)
    isSample[j] = 1;
  int uncovered = 0, crowded = 0, wrong = 0;
  double weightError = 0.0;
  for (size_t i = 0; i < X.size(); ++i)
  {
    if (!X[i].allFinite())
    {
      wrong += nb.offsets[i + 1] != nb.offsets[i] || isSample[i];
      continue;
    }
    bool covered = false;
    int within = 0;
    for (size_t j = 0; j < X.size(); ++j)
    {
      const double d = (X[j] - X[i]).norm();
      if (isSample[j] && d <= 0.25 * R)
        covered = true;
      if (isSample[i] && isSample[j] && j != i && d <= 0.25 * R)
        ++crowded;
      within += isSample[j] && d * d < R * R;
    }
    uncovered += !covered;
    wrong += nb.offsets[i + 1] - nb.offsets[i] != within;
    for (int e = nb.offsets[i]; e < nb.offsets[i + 1]; ++e)
    {
      const double q = (X[nb.samples[e]] - X[i]).squaredNorm() / (R * R);
      weightError = std::max(weightError, std::abs(nb.weights[e] - (1 - q) * (1 - q)));
    }
  }
  const int samples = static_cast<int>(std::count(isSample.begin(), isSample.end(), 1));
  std::printf("material neighbourhoods: %d samples of %zu points, %d uncovered, %d too close, "
              "%d wrong neighbourhoods, weight error %.1e\n",
    samples, X.size(), uncovered, crowded, wrong, weightError);
  Check(samples > 10 && samples < 300, "a subset of the points is sampled", samples, 300);
  Check(uncovered == 0, "every point within R/4 of a sample", uncovered, 0);
  Check(crowded == 0, "samples more than R/4 apart", crowded, 0);
  Check(
    wrong == 0, "neighbourhoods hold the samples within R, none for a non-finite point", wrong, 0);
  CheckSmall(weightError, 1e-15, "weights (1 - d^2/R^2)^2");
}

void TestNeighbourhoodsIndependentOfTheSearch()
{
  // MaterialNeighbourhoods queries once per sample (the candidates of a point are those of the
  // sample covering it); the result must be bitwise that of one query per point over the
  // samples, MakeNeighbourhoods' formulation, whatever order the search returns its ids in: a
  // clustered random cloud with a non-finite point, searched exhaustively and in reverse order.
  std::mt19937 random(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Vec3> X;
  for (int c = 0; c < 5; ++c)
  {
    const Vec3 centre(gauss(random), gauss(random), gauss(random));
    for (int k = 0; k < 300; ++k)
      X.push_back(centre + 0.4 * Vec3(gauss(random), gauss(random), gauss(random)));
  }
  X[123] = Vec3(0.0, INFINITY, 0.0);
  const double R = 0.45;
  const NeighbourSearch reversed = [](const std::vector<Vec3>& points) -> PointQuery {
    const PointQuery all = ExhaustiveSearch(points);
    return [all](const Vec3& x, double radius, std::vector<int>& ids) {
      all(x, radius, ids);
      std::reverse(ids.begin(), ids.end());
    };
  };
  const Neighbourhoods a = MaterialNeighbourhoods(X, R, ExhaustiveSearch);
  const Neighbourhoods b = MaterialNeighbourhoods(X, R, reversed);
  // The reference: the same samples, each point's candidates from its own query.
  std::vector<int> sampleIds = a.samples;
  std::sort(sampleIds.begin(), sampleIds.end());
  sampleIds.erase(std::unique(sampleIds.begin(), sampleIds.end()), sampleIds.end());
  std::vector<std::vector<int>> candidates(X.size());
  for (size_t i = 0; i < X.size(); ++i)
  {
    for (int j : sampleIds)
    {
      if (X[i].allFinite() && (X[j] - X[i]).squaredNorm() <= R * R)
        candidates[i].push_back(j);
    }
    std::shuffle(candidates[i].begin(), candidates[i].end(), random);
  }
  const Neighbourhoods reference = MakeNeighbourhoods(X, candidates, R);
  const auto same = [](const Neighbourhoods& p, const Neighbourhoods& q) {
    return p.offsets == q.offsets && p.samples == q.samples && p.weights == q.weights;
  };
  std::printf("neighbourhoods: %zu entries over %zu points, %zu samples; equal to one query per "
              "point: %d, to a reversed search: %d\n",
    a.samples.size(), X.size(), sampleIds.size(), int(same(a, reference)), int(same(a, b)));
  Check(a.samples.size() > 5 * X.size(), "several samples per neighbourhood",
    static_cast<double>(a.samples.size()), 5.0 * X.size());
  Check(same(a, reference), "bitwise the neighbourhoods of one query per point", 0, 0);
  Check(same(a, b), "bitwise independent of the order the search returns", 0, 0);
}
}

int main()
{
  TestTranslatingSphere();
  TestMaterialNeighbourhoods();
  TestNeighbourhoodsIndependentOfTheSearch();
  return surftrack_test::Finish("TestCoreRigidCompletion");
}
