// The velocity solve on exact field samples of rigid motions: the curvature-invariance rows hold
// exactly under rotation, the total-velocity rows only under translation; the result does not
// change when f is multiplied by a constant and scales with space.
#include "Velocity.h"

#include "CoreTestUtilities.h"

#include <random>

using namespace surftrack;
using surftrack_test::Check;
using surftrack_test::CheckSmall;
using surftrack_test::Smooth;

namespace
{
Mat3 Cross(const Vec3& w)
{
  Mat3 m;
  m << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  return m;
}

// The sample at (x, t = 0) of f(x, t) = f0(R(t)'(x - c(t))) with R(0) = I, c(0) = 0, angular
// velocity w and translation velocity u: the material velocity is v = w x x + u, and
//   f_t = -g'v,  g_t = W g - Hf v,  Hf_t = W Hf - Hf W - T[v]   (W = [w]x).
FieldSample RigidSample(
  const Vec3& x, const Vec3& w, const Vec3& u, double fieldScale = 1.0, double spaceScale = 1.0)
{
  // Space scaled by s: f(x) = f0(x / s), so derivatives of order k gain s^-k.
  const Smooth f0;
  const double s = spaceScale;
  FieldSample fs;
  const Jet j = f0.ExactJet(x / s);
  fs.jet.f = fieldScale * j.f;
  fs.jet.g = fieldScale * j.g / s;
  fs.jet.H = fieldScale * j.H / (s * s);
  for (int m = 0; m < 10; ++m)
    fs.jet.third[m] = fieldScale * j.third[m] / (s * s * s);
  const Vec3 v = w.cross(x) + u;
  const Mat3 W = Cross(w);
  fs.ft = -fs.jet.g.dot(v);
  fs.gt = W * fs.jet.g - fs.jet.H * v;
  Mat3 Tv;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      Tv(a, b) = fs.jet.T(a, b, 0) * v[0] + fs.jet.T(a, b, 1) * v[1] + fs.jet.T(a, b, 2) * v[2];
  fs.Ht = W * fs.jet.H - fs.jet.H * W - Tv;
  return fs;
}

VelocityOptions Options(VelocityMethod method, double tvWeight = 0.0)
{
  VelocityOptions o;
  o.method = method;
  o.totalVelocityWeight = tvWeight;
  o.singularValueThreshold = 1e-9;
  return o;
}

void TestRigidMotions()
{
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  double ciRot = 0, ciTrans = 0, tvTrans = 0, tvRot = 0, normalTan = 0, normalNormal = 0;
  int determined = 0;
  for (int t = 0; t < 100; ++t)
  {
    const Vec3 x(u(rng), u(rng), u(rng));
    const Vec3 w(u(rng), u(rng), u(rng)), trans(u(rng), u(rng), u(rng));
    const Vec3 vRot = w.cross(x) + trans;
    const FieldSample rot = RigidSample(x, w, trans);
    const FieldSample tr = RigidSample(x, Vec3::Zero(), trans);
    for (CurvatureFormula formula : { CurvatureFormula::Kanatani, CurvatureFormula::Belyaev })
    {
      VelocityOptions ci = Options(VelocityMethod::CurvatureInvariance, 0.0);
      ci.formula = formula;
      const VelocityResult r = SolveVelocity(rot, ci, 1.0);
      if (r.rank == 3)
      {
        ++determined;
        ciRot = std::max(ciRot, (r.v - vRot).norm() / vRot.norm());
      }
      VelocityOptions all = Options(VelocityMethod::CurvatureInvariance, 1.0);
      all.formula = formula;
      ciTrans = std::max(ciTrans, (SolveVelocity(tr, all, 1.0).v - trans).norm() / trans.norm());
    }
    const VelocityResult tv = SolveVelocity(tr, Options(VelocityMethod::TotalVelocity), 1.0);
    tvTrans = std::max(tvTrans, (tv.v - trans).norm() / trans.norm());
    tvRot = std::max(tvRot,
      (SolveVelocity(rot, Options(VelocityMethod::TotalVelocity), 1.0).v - vRot).norm() /
        vRot.norm());
    const Vec3 n = rot.jet.g.normalized();
    const VelocityResult nv = SolveVelocity(rot, Options(VelocityMethod::Normal), 1.0);
    normalNormal = std::max(normalNormal, std::abs(nv.v.dot(n) - vRot.dot(n)) / vRot.norm());
    normalTan = std::max(normalTan, (nv.v - nv.v.dot(n) * n).norm());
  }
  std::printf("rigid motion, relative velocity error: curvature invariance %.2e (rotation, %d of "
              "200 fully determined), %.2e (translation, all rows); total velocity %.2e "
              "(translation) %.2e (rotation)\n",
    ciRot, determined, ciTrans, tvTrans, tvRot);
  Check(determined > 150, "the asymmetric field determines the velocity almost everywhere",
    determined, 150);
  CheckSmall(ciRot, 1e-6, "curvature invariance is exact under rotation");
  CheckSmall(ciTrans, 1e-9, "all six rows are exact under translation");
  CheckSmall(tvTrans, 1e-9, "total velocity is exact under translation");
  Check(tvRot > 0.1, "total velocity is wrong under rotation", tvRot, 0.1);
  CheckSmall(normalNormal, 1e-12, "normal velocity has the exact normal component");
  CheckSmall(normalTan, 1e-15, "normal velocity has no tangential component");
}

void TestInvariance()
{
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  double fieldWorst = 0, spaceWorst = 0, detWorst = 0;
  for (int t = 0; t < 50; ++t)
  {
    const Vec3 x(u(rng), u(rng), u(rng));
    const Vec3 w(u(rng), u(rng), u(rng)), trans(u(rng), u(rng), u(rng));
    for (VelocityMethod m : { VelocityMethod::Normal, VelocityMethod::TotalVelocity,
           VelocityMethod::CurvatureInvariance })
    {
      VelocityOptions o;
      o.method = m; // defaults, including the total-velocity weight
      const VelocityResult r = SolveVelocity(RigidSample(x, w, trans), o, 1.0);
      const VelocityResult rf = SolveVelocity(RigidSample(x, w, trans, 1e3), o, 1.0);
      const VelocityResult rf2 = SolveVelocity(RigidSample(x, w, trans, 1e-3), o, 1.0);
      // Space scaled by 10: the point moves to 10 x, velocities scale by 10.
      const double s = 10.0;
      // The length unit l scales with space too: 1 -> s.
      const VelocityResult rs = SolveVelocity(RigidSample(s * x, w, s * trans, 1.0, s), o, s);
      const double scale = r.v.norm();
      fieldWorst =
        std::max({ fieldWorst, (rf.v - r.v).norm() / scale, (rf2.v - r.v).norm() / scale });
      spaceWorst = std::max(spaceWorst, (rs.v - s * r.v).norm() / (s * scale));
      detWorst = std::max({ detWorst, std::abs(rf.determinacy - r.determinacy),
        std::abs(rs.determinacy - r.determinacy) });
    }
  }
  std::printf("invariance: f scaled by 1e3 and 1e-3 %.2e, space scaled by 10 %.2e, "
              "determinacy %.2e\n",
    fieldWorst, spaceWorst, detWorst);
  CheckSmall(fieldWorst, 1e-9, "velocity unchanged when f is multiplied by a constant");
  CheckSmall(spaceWorst, 1e-9, "velocity scales with space");
  CheckSmall(detWorst, 1e-9, "determinacy is invariant");
}

void TestDegenerate()
{
  FieldSample s; // zero gradient
  VelocityOptions o;
  Check(!SolveVelocity(s, o, 1.0).valid, "zero gradient is reported invalid");
  s.jet.g = Vec3(1, 0, 0);
  s.ft = NAN;
  Check(!SolveVelocity(s, o, 1.0).valid, "NaN time derivative is reported invalid");
  // A sphere: the tangential velocity is undetermined by level set + curvature rows.
  FieldSample sphere;
  const Vec3 x(0.3, 0.4, 0.0);
  sphere.jet.g = 2 * x;
  sphere.jet.H = 2 * Mat3::Identity();
  sphere.ft = -sphere.jet.g.dot(Vec3(0.1, 0, 0));
  sphere.gt = -sphere.jet.H * Vec3(0.1, 0, 0);
  VelocityOptions ci = Options(VelocityMethod::CurvatureInvariance, 0.0);
  ci.singularValueThreshold = 1e-6;
  const VelocityResult r = SolveVelocity(sphere, ci, 1.0);
  Check(r.valid && r.rank == 1, "sphere: only the normal direction is determined", r.rank, 1);
  CheckSmall(r.determinacy, 1e-12, "sphere: determinacy 0 without total-velocity rows");
}
}

int main()
{
  TestRigidMotions();
  TestInvariance();
  TestDegenerate();
  return surftrack_test::Finish("TestCoreVelocity");
}
