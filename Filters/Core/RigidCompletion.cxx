#include "RigidCompletion.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace surftrack
{
namespace
{
Mat3 Cross(const Vec3& y)
{
  Mat3 m;
  m << 0, -y[2], y[1], y[2], 0, -y[0], -y[1], y[0], 0;
  return m;
}
}

Neighbourhoods MakeNeighbourhoods(const std::vector<Vec3>& X,
  const std::vector<std::vector<int>>& candidates, double radius)
{
  Neighbourhoods n;
  n.radius = radius;
  n.offsets.assign(X.size() + 1, 0);
  for (size_t i = 0; i < X.size(); ++i)
  {
    std::vector<int> ids = candidates[i];
    std::sort(ids.begin(), ids.end()); // a fixed order: sums do not depend on the locator
    for (int j : ids)
    {
      const double q = (X[j] - X[i]).squaredNorm() / (radius * radius);
      if (q < 1.0)
      {
        n.samples.push_back(j);
        n.weights.push_back((1.0 - q) * (1.0 - q));
      }
    }
    n.offsets[i + 1] = static_cast<int>(n.samples.size());
  }
  return n;
}

void FitRigidVelocities(const std::vector<Vec3>& X, const std::vector<RowBlock>& rows,
  const Neighbourhoods& nb, double rigidDamping, std::vector<Vec3>& fitted,
  const ParallelFor& parallelFor)
{
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  fitted.assign(X.size(), Vec3::Zero());
  if (nb.Empty())
  {
    return;
  }
  // Per sample, Q = A'A and q = A'b, shared by every neighbourhood it is in.
  std::vector<Mat3> Q(X.size());
  std::vector<Vec3> q(X.size());
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t j = begin; j < end; ++j)
    {
      Q[j] = rows[j].valid ? Mat3(rows[j].A.transpose() * rows[j].A) : Mat3::Zero();
      q[j] = rows[j].valid ? Vec3(rows[j].A.transpose() * rows[j].b) : Vec3::Zero();
    }
  });
  const double invR = 1.0 / nb.radius;
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      // u(x_j) = c + (R w) x y_j with y_j = (x_j - x_i)/R, i.e. u = M_j theta,
      // M_j = [-[y_j]x, I], theta = (R w, c).
      Mat6 N = Mat6::Zero();
      Vec6 r = Vec6::Zero();
      for (int e = nb.offsets[i]; e < nb.offsets[i + 1]; ++e)
      {
        const int j = nb.samples[e];
        if (!rows[j].valid)
        {
          continue;
        }
        const double w = nb.weights[e];
        const Mat3 Y = Cross((X[j] - X[i]) * invR);
        const Mat3 QY = Q[j] * Y;
        N.block<3, 3>(0, 0) -= w * (Y * QY);       // (-Y)' Q (-Y) = -Y Q Y
        N.block<3, 3>(0, 3) += w * (Y * Q[j]);     // (-Y)' Q = Y Q
        N.block<3, 3>(3, 3) += w * Q[j];
        r.head<3>() += w * (Y * q[j]);             // (-Y)' q
        r.tail<3>() += w * q[j];
      }
      // Eliminate the translation c: what remains, S w' = s (S the Schur complement), is the
      // rotation information that no translation explains. Filter it with factors
      // e^2 / (e^2 + mu^2), mu = rigidDamping * (largest eigenvalue of the translation block):
      // an invisible spin (e ~ 0) falls back to none, a visible one is kept almost unbiased.
      const Mat3 Nww = N.block<3, 3>(0, 0);
      const Mat3 Nwc = N.block<3, 3>(0, 3);
      const Mat3 Ncc = N.block<3, 3>(3, 3);
      const Eigen::SelfAdjointEigenSolver<Mat3> ecc(Ncc);
      const double top = ecc.eigenvalues().maxCoeff();
      if (!(top > 0.0) || !std::isfinite(top))
      {
        continue;
      }
      // Ncc^-1 with a round-off floor (a flat neighbourhood does not fix its sliding).
      const Vec3 inv = ecc.eigenvalues().unaryExpr(
        [&](double e) { return e / (e * e + 1e-24 * top * top); });
      const Mat3 NccInv = ecc.eigenvectors() * inv.asDiagonal() * ecc.eigenvectors().transpose();
      const Mat3 S = Nww - Nwc * NccInv * Nwc.transpose();
      const Vec3 sRhs = r.head<3>() - Nwc * (NccInv * r.tail<3>());
      const Eigen::SelfAdjointEigenSolver<Mat3> es(S);
      const double mu = rigidDamping * top;
      Vec3 w = Vec3::Zero();
      for (int k = 0; k < 3; ++k)
      {
        const double e = std::max(es.eigenvalues()[k], 0.0);
        const Vec3 axis = es.eigenvectors().col(k);
        w += (e / (e * e + mu * mu)) * axis.dot(sRhs) * axis;
      }
      Vec6 theta;
      theta.head<3>() = w;
      theta.tail<3>() = NccInv * (r.tail<3>() - Nwc.transpose() * w);
      if (theta.allFinite())
      {
        fitted[i] = theta.tail<3>(); // u(x_i) = c
      }
    }
  });
}
}
