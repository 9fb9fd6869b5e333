// Curvature of level sets: analytic sphere, ellipsoid and torus values; the Kanatani and Belyaev
// formulas agree; the automatic-differentiation gradients and time derivatives agree with
// finite differences of the curvatures themselves.
#include "Curvature.h"

#include "CoreTestUtilities.h"

#include <random>

using namespace surftrack;
using surftrack_test::Check;
using surftrack_test::CheckSmall;
using surftrack_test::Smooth;

namespace
{
const CurvatureFormula Formulas[2] = { CurvatureFormula::Kanatani, CurvatureFormula::Belyaev };

void TestSphere()
{
  for (CurvatureFormula formula : Formulas)
  {
    for (double sign : { 1.0, -1.0 })
    {
      // f = sign (|x|^2 - R^2): the level set through x is the sphere of radius r = |x|.
      const Vec3 x(0.3, -0.5, 0.2);
      const double r = x.norm();
      FieldSample s;
      s.jet.f = sign * (x.squaredNorm() - 0.25);
      s.jet.g = sign * 2.0 * x;
      s.jet.H = sign * 2.0 * Mat3::Identity();
      const CurvatureJet c = CurvatureDerivatives(s, formula);
      CheckSmall(c.K - 1.0 / (r * r), 1e-12, "sphere K = 1/r^2");
      CheckSmall(c.H - sign / r, 1e-12, "sphere H = 1/r for f increasing outward");
      CheckSmall((c.gradK + 2.0 * x / std::pow(r, 4)).norm(), 1e-11, "sphere grad K");
      CheckSmall((c.gradH + sign * x / std::pow(r, 3)).norm(), 1e-11, "sphere grad H");
      CheckSmall(c.Kt, 1e-14, "static sphere K_t = 0");
    }
  }
}

void TestEllipsoid()
{
  const double a = 1.0, b = 0.7, cc = 0.4;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 20; ++t)
  {
    Vec3 d(u(rng), u(rng), u(rng));
    d.normalize();
    // The point of the ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 in direction d.
    const Vec3 x =
      d / std::sqrt(d[0] * d[0] / (a * a) + d[1] * d[1] / (b * b) + d[2] * d[2] / (cc * cc));
    const Vec3 inv2(1 / (a * a), 1 / (b * b), 1 / (cc * cc));
    const Vec3 g = 2.0 * x.cwiseProduct(inv2);
    const Mat3 H = 2.0 * inv2.asDiagonal().toDenseMatrix();
    const double h = x.cwiseProduct(inv2).norm();
    const double abc2 = a * a * b * b * cc * cc;
    const double Kexact = 1.0 / (abc2 * std::pow(h, 4));
    const double Hexact =
      -(x.squaredNorm() - a * a - b * b - cc * cc) / (2.0 * abc2 * std::pow(h, 3));
    for (CurvatureFormula formula : Formulas)
    {
      double K, Hm;
      Curvatures(g, H, formula, K, Hm);
      CheckSmall((K - Kexact) / Kexact, 1e-12, "ellipsoid K");
      CheckSmall((Hm - Hexact) / Hexact, 1e-12, "ellipsoid H");
    }
  }
}

void TestTorus()
{
  const double R = 1.0, r = 0.35;
  for (double v = 0.1; v < 6.2; v += 0.7)
  {
    const double uAngle = 0.3 + v;
    const double rho = R + r * std::cos(v);
    const Vec3 x(rho * std::cos(uAngle), rho * std::sin(uAngle), r * std::sin(v));
    // f = (rho - R)^2 + z^2 - r^2, rho = sqrt(x^2 + y^2).
    const double p = std::hypot(x[0], x[1]);
    const Vec3 g(2 * x[0] - 2 * R * x[0] / p, 2 * x[1] - 2 * R * x[1] / p, 2 * x[2]);
    Mat3 H = Mat3::Zero();
    const double p3 = p * p * p;
    H(0, 0) = 2 - 2 * R * x[1] * x[1] / p3;
    H(1, 1) = 2 - 2 * R * x[0] * x[0] / p3;
    H(0, 1) = H(1, 0) = 2 * R * x[0] * x[1] / p3;
    H(2, 2) = 2;
    const double Kexact = std::cos(v) / (r * rho);
    const double Hexact = (R + 2 * r * std::cos(v)) / (2 * r * rho);
    for (CurvatureFormula formula : Formulas)
    {
      double K, Hm;
      Curvatures(g, H, formula, K, Hm);
      CheckSmall(K - Kexact, 1e-11, "torus K");
      CheckSmall(Hm - Hexact, 1e-11, "torus H");
    }
  }
}

// A time-dependent field: Smooth with phase c(t) = c0 + w t; the sample at (x, t).
FieldSample TimeSample(const Vec3& x, double t, double w)
{
  Smooth s;
  s.c += w * t;
  FieldSample fs;
  fs.jet = s.ExactJet(x);
  // d/dt of any derivative: w/b times one more y-derivative.
  const double k = w / s.b;
  fs.ft = k * s.Derivative(x, 0, 1, 0);
  for (int a = 0; a < 3; ++a)
  {
    int o[3] = { 0, 1, 0 };
    ++o[a];
    fs.gt[a] = k * s.Derivative(x, o[0], o[1], o[2]);
    for (int b = 0; b < 3; ++b)
    {
      int q[3] = { o[0], o[1], o[2] };
      ++q[b];
      fs.Ht(a, b) = k * s.Derivative(x, q[0], q[1], q[2]);
    }
  }
  return fs;
}

void TestDerivativesAgainstFiniteDifferences()
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  const double w = 0.9, delta = 1e-5;
  double worstGrad = 0, worstTime = 0, worstAgree = 0;
  for (int t = 0; t < 50; ++t)
  {
    const Vec3 x(u(rng), u(rng), u(rng));
    const FieldSample s = TimeSample(x, 0.0, w);
    const CurvatureJet ck = CurvatureDerivatives(s, CurvatureFormula::Kanatani);
    const CurvatureJet cb = CurvatureDerivatives(s, CurvatureFormula::Belyaev);
    const double scaleK = std::abs(ck.K) + ck.gradK.norm() + std::abs(ck.Kt);
    const double scaleH = std::abs(ck.H) + ck.gradH.norm() + std::abs(ck.Ht);
    worstAgree = std::max({ worstAgree, std::abs(ck.K - cb.K) / scaleK,
      (ck.gradK - cb.gradK).norm() / scaleK, std::abs(ck.Kt - cb.Kt) / scaleK,
      std::abs(ck.H - cb.H) / scaleH, (ck.gradH - cb.gradH).norm() / scaleH });
    for (CurvatureFormula formula : Formulas)
    {
      const CurvatureJet c = CurvatureDerivatives(s, formula);
      auto curv = [&](const FieldSample& fs, double& K, double& H) {
        Curvatures(fs.jet.g, fs.jet.H, formula, K, H);
      };
      for (int a = 0; a < 3; ++a)
      {
        Vec3 e = Vec3::Zero();
        e[a] = delta;
        double Kp, Hp, Km, Hm;
        curv(TimeSample(x + e, 0.0, w), Kp, Hp);
        curv(TimeSample(x - e, 0.0, w), Km, Hm);
        worstGrad = std::max(worstGrad, std::abs((Kp - Km) / (2 * delta) - c.gradK[a]) / scaleK);
        worstGrad = std::max(worstGrad, std::abs((Hp - Hm) / (2 * delta) - c.gradH[a]) / scaleH);
      }
      double Kp, Hp, Km, Hm;
      curv(TimeSample(x, delta, w), Kp, Hp);
      curv(TimeSample(x, -delta, w), Km, Hm);
      worstTime = std::max(worstTime, std::abs((Kp - Km) / (2 * delta) - c.Kt) / scaleK);
      worstTime = std::max(worstTime, std::abs((Hp - Hm) / (2 * delta) - c.Ht) / scaleH);
    }
  }
  std::printf("curvature: autodiff vs finite differences: gradient %.2e, time %.2e; "
              "Kanatani vs Belyaev %.2e (relative)\n",
    worstGrad, worstTime, worstAgree);
  CheckSmall(worstGrad, 1e-7, "grad K, grad H match finite differences");
  CheckSmall(worstTime, 1e-7, "K_t, H_t match finite differences");
  CheckSmall(worstAgree, 1e-10, "Kanatani and Belyaev agree with their derivatives");
}

void TestScaleInvariance()
{
  // Multiplying f by a positive constant leaves K and H unchanged; scaling space by s divides
  // K by s^2 and H by s.
  const FieldSample s = TimeSample(Vec3(0.2, -0.3, 0.5), 0.0, 0.4);
  const CurvatureJet c = CurvatureDerivatives(s, CurvatureFormula::Kanatani);
  FieldSample scaled = s;
  scaled.jet.g *= 7.0;
  scaled.jet.H *= 7.0;
  for (double& v : scaled.jet.third)
    v *= 7.0;
  scaled.gt *= 7.0;
  scaled.Ht *= 7.0;
  const CurvatureJet c7 = CurvatureDerivatives(scaled, CurvatureFormula::Kanatani);
  CheckSmall((c7.K - c.K) / c.K, 1e-10, "K invariant under f -> 7 f");
  CheckSmall((c7.H - c.H) / c.H, 1e-10, "H invariant under f -> 7 f");
  CheckSmall(
    (c7.gradK - c.gradK).norm() / c.gradK.norm(), 1e-10, "grad K invariant under f -> 7 f");
}
}

int main()
{
  TestSphere();
  TestEllipsoid();
  TestTorus();
  TestDerivativesAgainstFiniteDifferences();
  TestScaleInvariance();
  return surftrack_test::Finish("TestCoreCurvature");
}
