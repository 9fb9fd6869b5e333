#include "Velocity.h"

#include <Eigen/QR>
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

int VelocityRows(const FieldSample& s, const VelocityOptions& o, double l,
  Eigen::Matrix<double, 6, 3>& A, Eigen::Matrix<double, 6, 1>& b)
{
  const Vec3& g = s.jet.g;
  const double norm = g.norm();
  const Vec3 n = g / norm;

  // Level set, divided by |g|: n'v = -f_t / |g|.
  A.row(0) = o.levelSetWeight * n.transpose();
  b[0] = -o.levelSetWeight * s.ft / norm;
  int rows = 1;
  if (o.method == VelocityMethod::Normal)
  {
    return rows;
  }

  if (o.method == VelocityMethod::TotalVelocity || o.method == VelocityMethod::CurvatureInvariance)
  {
    // Total velocity, scaled by l / |g|: P (Hf v + g_t) = 0.
    const double tvWeight =
      (o.method == VelocityMethod::TotalVelocity) ? 1.0 : o.totalVelocityWeight;
    const Mat3 P = Mat3::Identity() - n * n.transpose();
    const double tvScale = tvWeight * l / norm;
    A.block<3, 3>(rows, 0) = tvScale * P * s.jet.H;
    b.segment<3>(rows) = -tvScale * P * s.gt;
    rows += 3;
  }
  if (o.method == VelocityMethod::TotalVelocity)
  {
    return rows;
  }

  // Curvature invariance, scaled by l^2 (H) and l^3 (K): gradH'v = -H_t, gradK'v = -K_t.
  const CurvatureJet c = CurvatureDerivatives(s, o.formula);
  const double hScale = o.curvatureWeight * l * l;
  const double kScale = hScale * l;
  A.row(rows) = hScale * c.gradH.transpose();
  b[rows] = -hScale * c.Ht;
  A.row(rows + 1) = kScale * c.gradK.transpose();
  b[rows + 1] = -kScale * c.Kt;
  return rows + 2;
}

void SolveDamped(const Eigen::Matrix<double, 6, 3>& A, const Eigen::Matrix<double, 6, 1>& b,
  int rows, double threshold, const Vec3& prior, VelocityResult& r)
{
  r.valid = false;
  // Rows past `rows` are zero: they change neither the singular values, nor V, nor U'b, so the
  // factorisations can have fixed sizes. A = Q [R; 0] (Householder), then R = U S V' (Jacobi):
  // the singular values of A to round-off of sigma_max, as an SVD of A itself gives them, at a
  // fraction of the cost of Eigen's dynamic-size SVD.
  Eigen::Matrix<double, 6, 3> Az = Eigen::Matrix<double, 6, 3>::Zero();
  Eigen::Matrix<double, 6, 1> bz = Eigen::Matrix<double, 6, 1>::Zero();
  Az.topRows(rows) = A.topRows(rows);
  bz.head(rows) = b.head(rows);
  if (!Az.allFinite() || !bz.allFinite() || !prior.allFinite())
  {
    return;
  }
  const Eigen::HouseholderQR<Eigen::Matrix<double, 6, 3>> qr(Az);
  const Mat3 R = qr.matrixQR().topRows<3>().triangularView<Eigen::Upper>();
  const Eigen::Matrix<double, 6, 1> qtb = qr.householderQ().adjoint() * bz;
  const Eigen::JacobiSVD<Mat3> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 sigma = svd.singularValues();
  if (!(sigma[0] > 0.0))
  {
    return;
  }
  // Tikhonov filter factors sigma^2 / (sigma^2 + lambda^2) rather than a hard cut-off: the
  // solution is continuous in the data, a barely determined direction cannot get a huge
  // velocity (at most |u'b| / (2 lambda)), and undetermined directions take the prior.
  const double lambda = threshold * sigma[0];
  const Vec3 ub = svd.matrixU().transpose() * qtb.head<3>();
  r.v = Vec3::Zero();
  r.rank = 0;
  for (int k = 0; k < 3; ++k)
  {
    const Vec3 vk = svd.matrixV().col(k);
    const double denom = sigma[k] * sigma[k] + lambda * lambda;
    r.v += (sigma[k] * ub[k] / denom + (lambda * lambda / denom) * vk.dot(prior)) * vk;
    r.rank += (sigma[k] > lambda) ? 1 : 0;
  }
  r.determinacy = sigma[2] / sigma[0];
  r.residual = (Az * r.v - bz).norm();
  r.valid = r.v.allFinite();
}

bool UsableSample(const FieldSample& s, double lengthScale)
{
  // The gradient must stand out of the round-off of the field's own scale (a constant field's
  // stencils give |g| ~ 1e-16 |f| / l, which is no direction).
  const double gg = s.jet.g.squaredNorm();
  const double l = lengthScale;
  const double fieldScale = std::abs(s.jet.f) + s.jet.H.cwiseAbs().maxCoeff() * l * l;
  return AllFinite(s) && gg > 0.0 && std::isfinite(gg) && std::sqrt(gg) * l > 1e-9 * fieldScale;
}

VelocityResult SolveVelocity(const FieldSample& s, const VelocityOptions& o, double lengthScale)
{
  VelocityResult r;
  if (!UsableSample(s, lengthScale))
  {
    return r;
  }
  const double gg = s.jet.g.squaredNorm();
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
  const int rows = VelocityRows(s, o, lengthScale, A, b);
  SolveDamped(A, b, rows, o.singularValueThreshold, Vec3::Zero(), r);
  return r;
}
}
