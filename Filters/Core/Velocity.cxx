#include "Velocity.h"

#include <Eigen/SVD>

#include <cmath>

namespace surftrack
{
namespace
{
bool AllFinite(const FieldSample& s)
{
  return std::isfinite(s.jet.f) && s.jet.g.allFinite() && s.jet.H.allFinite() &&
    std::isfinite(s.ft) && s.gt.allFinite() && s.Ht.allFinite();
}
}

int VelocityRows(const FieldSample& s, const VelocityOptions& o, Eigen::Matrix<double, 6, 3>& A,
  Eigen::Matrix<double, 6, 1>& b)
{
  const Vec3& g = s.jet.g;
  const double norm = g.norm();
  const Vec3 n = g / norm;

  // Level set, divided by |g|: n'v = -f_t / |g|.
  A.row(0) = o.levelSetWeight * n.transpose();
  b[0] = -o.levelSetWeight * s.ft / norm;
  if (o.method == VelocityMethod::Normal)
  {
    return 1;
  }

  const double l = o.lengthScale;

  // Total velocity, scaled by l / |g|: P (Hf v + g_t) = 0.
  const double tvWeight =
    (o.method == VelocityMethod::TotalVelocity) ? 1.0 : o.totalVelocityWeight;
  const Mat3 P = Mat3::Identity() - n * n.transpose();
  const double tvScale = tvWeight * l / norm;
  A.block<3, 3>(1, 0) = tvScale * P * s.jet.H;
  b.segment<3>(1) = -tvScale * P * s.gt;
  if (o.method == VelocityMethod::TotalVelocity)
  {
    return 4;
  }

  // Curvature invariance, scaled by l^2 (H) and l^3 (K): gradH'v = -H_t, gradK'v = -K_t.
  const CurvatureJet c = CurvatureDerivatives(s, o.formula);
  const double hScale = o.curvatureWeight * l * l;
  const double kScale = hScale * l;
  A.row(4) = hScale * c.gradH.transpose();
  b[4] = -hScale * c.Ht;
  A.row(5) = kScale * c.gradK.transpose();
  b[5] = -kScale * c.Kt;
  return 6;
}

VelocityResult SolveVelocity(const FieldSample& s, const VelocityOptions& o)
{
  VelocityResult r;
  const double gg = s.jet.g.squaredNorm();
  if (!AllFinite(s) || !(gg > 0.0) || !std::isfinite(gg))
  {
    return r;
  }
  if (o.method == VelocityMethod::Normal)
  {
    // Paper Eq. 4: the minimum-norm solution of the level-set row alone.
    r.v = -s.ft * s.jet.g / gg;
    r.rank = 1;
    r.valid = r.v.allFinite();
    return r;
  }

  Eigen::Matrix<double, 6, 3> A;
  Eigen::Matrix<double, 6, 1> b;
  const int rows = VelocityRows(s, o, A, b);
  const auto Au = A.topRows(rows);
  const auto bu = b.head(rows);
  if (!Au.allFinite() || !bu.allFinite())
  {
    return r;
  }
  Eigen::JacobiSVD<Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 6, 3>> svd(
    Au, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Vec3 sigma = svd.singularValues();
  if (!(sigma[0] > 0.0))
  {
    return r;
  }
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> ub = svd.matrixU().transpose() * bu;
  // Tikhonov filter factors sigma / (sigma^2 + lambda^2) rather than a hard cut-off: the solution
  // is continuous in the data, and a barely determined direction cannot get a huge velocity
  // (at most |u'b| / (2 lambda)).
  const double lambda = o.singularValueThreshold * sigma[0];
  for (int k = 0; k < 3; ++k)
  {
    r.v += (sigma[k] * ub[k] / (sigma[k] * sigma[k] + lambda * lambda)) * svd.matrixV().col(k);
    r.rank += (sigma[k] > lambda) ? 1 : 0;
  }
  r.determinacy = sigma[2] / sigma[0];
  r.residual = (Au * r.v - bu).norm();
  r.valid = r.v.allFinite();
  return r;
}
}
