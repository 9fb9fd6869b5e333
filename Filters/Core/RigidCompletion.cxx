#include "RigidCompletion.h"

#include <Eigen/Cholesky>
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
      N.block<3, 3>(3, 0) = N.block<3, 3>(0, 3).transpose();
      const double top = Eigen::SelfAdjointEigenSolver<Mat6>(N, Eigen::EigenvaluesOnly)
                           .eigenvalues()
                           .maxCoeff();
      if (!(top > 0.0) || !std::isfinite(top))
      {
        continue;
      }
      // Damp the rotation (so that an invisible spin falls back to none) and, for round-off
      // only, the translation.
      Mat6 damped = N;
      damped.diagonal().head<3>().array() += rigidDamping * top;
      damped.diagonal().tail<3>().array() += 1e-12 * top;
      const Vec6 theta = damped.ldlt().solve(r);
      if (theta.allFinite())
      {
        fitted[i] = theta.tail<3>(); // u(x_i) = c
      }
    }
  });
}
}
