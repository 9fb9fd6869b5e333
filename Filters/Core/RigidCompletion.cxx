#include "RigidCompletion.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace surftrack
{
RowBlock CompletionRows(const FieldSample& s, const VelocityOptions& options, double lengthScale)
{
  RowBlock rows;
  if (UsableSample(s, lengthScale))
  {
    VelocityOptions rigid = options;
    rigid.method = VelocityMethod::RigidCompletion;
    Eigen::Matrix<double, 6, 3> A;
    Eigen::Matrix<double, 6, 1> b;
    VelocityRows(s, rigid, lengthScale, A, b);
    rows.A = A.topRows<3>();
    rows.b = b.head<3>();
    rows.valid = rows.A.allFinite() && rows.b.allFinite();
  }
  return rows;
}

PointQuery ExhaustiveSearch(const std::vector<Vec3>& points)
{
  return [points](const Vec3& x, double radius, std::vector<int>& ids) {
    ids.clear();
    for (size_t j = 0; j < points.size(); ++j)
    {
      if ((points[j] - x).squaredNorm() <= radius * radius)
      {
        ids.push_back(static_cast<int>(j));
      }
    }
  };
}

namespace
{
// Sample j into point i's neighbourhood (the last one in n) when it lies within the radius,
// weighted (1 - d^2/R^2)^2.
void AddIfWithin(const std::vector<Vec3>& X, std::size_t i, int j, Neighbourhoods& n)
{
  const double q = (X[j] - X[i]).squaredNorm() / (n.radius * n.radius);
  if (q < 1.0)
  {
    n.samples.push_back(j);
    n.weights.push_back((1.0 - q) * (1.0 - q));
  }
}
}

Neighbourhoods MaterialNeighbourhoods(
  const std::vector<Vec3>& X, double radius, const NeighbourSearch& search)
{
  std::vector<int> finite; // indices into X of the points searched
  std::vector<Vec3> points;
  for (size_t i = 0; i < X.size(); ++i)
  {
    if (X[i].allFinite())
    {
      finite.push_back(static_cast<int>(i));
      points.push_back(X[i]);
    }
  }
  if (points.empty())
  {
    return MakeNeighbourhoods(X, std::vector<std::vector<int>>(X.size()), radius);
  }
  // The fit samples, greedily in index order; cover[k]: a sample within radius/4 of point k
  // (the first one found, the point itself for a sample).
  std::vector<int> ids;
  std::vector<int> cover(points.size(), -1);
  std::vector<int> sampleIds; // indices into X
  std::vector<Vec3> samples;
  const PointQuery nearPoints = search(points);
  for (size_t k = 0; k < points.size(); ++k)
  {
    if (cover[k] >= 0)
    {
      continue;
    }
    const int sample = static_cast<int>(samples.size());
    sampleIds.push_back(finite[k]);
    samples.push_back(points[k]);
    cover[k] = sample;
    nearPoints(points[k], 0.25 * radius, ids);
    for (int id : ids)
    {
      cover[id] = cover[id] >= 0 ? cover[id] : sample;
    }
  }
  // Every sample within radius of a point lies within 5/4 radius of the sample covering it, so
  // one query per sample gives each point its candidates (instead of one query per point); the
  // exact test below keeps the same samples, and the ids are sorted, so the neighbourhoods are
  // those of one query per point.
  const PointQuery nearSamples = search(samples);
  std::vector<std::vector<int>> around(samples.size());
  for (size_t s = 0; s < samples.size(); ++s)
  {
    nearSamples(samples[s], 1.25 * radius * (1.0 + 1e-9), around[s]);
    // Sample s has the s-th smallest id: sorted, a list gives its points' samples in id order.
    std::sort(around[s].begin(), around[s].end());
  }
  Neighbourhoods n;
  n.radius = radius;
  n.offsets.assign(X.size() + 1, 0);
  size_t next = 0; // the next point of `finite`
  for (size_t i = 0; i < X.size(); ++i)
  {
    if (next < finite.size() && finite[next] == static_cast<int>(i))
    {
      for (int s : around[cover[next]])
      {
        AddIfWithin(X, i, sampleIds[s], n);
      }
      ++next;
    }
    n.offsets[i + 1] = static_cast<int>(n.samples.size());
  }
  return n;
}

Neighbourhoods MakeNeighbourhoods(
  const std::vector<Vec3>& X, const std::vector<std::vector<int>>& candidates, double radius)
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
      AddIfWithin(X, i, j, n);
    }
    n.offsets[i + 1] = static_cast<int>(n.samples.size());
  }
  return n;
}

void FitRigidVelocities(const std::vector<Vec3>& X, const std::vector<RowBlock>& rows,
  const Neighbourhoods& nb, double rigidDamping, std::vector<Vec3>& fitted,
  std::vector<double>& trust, const ParallelFor& parallelFor, const Distribution& distribution)
{
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  fitted.assign(X.size(), Vec3::Zero());
  trust.assign(X.size(), 1.0);
  if (distribution.Sum(static_cast<long long>(nb.samples.size())) == 0)
  {
    return;
  }
  // Per sample, Q = s A'A and q = s A'b (s its robustness weight), shared by every
  // neighbourhood it is in.
  std::vector<Mat3> Q(X.size());
  std::vector<Vec3> q(X.size());
  auto weigh = [&](const std::vector<double>& robust) {
    parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t j = begin; j < end; ++j)
      {
        Q[j] = rows[j].valid ? Mat3(robust[j] * rows[j].A.transpose() * rows[j].A) : Mat3::Zero();
        q[j] = rows[j].valid ? Vec3(robust[j] * rows[j].A.transpose() * rows[j].b) : Vec3::Zero();
      }
    });
  };
  auto fit = [&]() {
    parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        if (!distribution.Owns(i))
        {
          continue;
        }
        // u(x_j) = c + (rho w) x y_j with y_j = (x_j - x_i)/rho, i.e. u = M_j theta,
        // M_j = [-[y_j]x, I], theta = (rho w, c).
        // Rotation is scaled by the neighbourhood's own extent rho (weighted RMS distance), so
        // that the damping below compares its visibility with that of a generic shape that size.
        double sumW = 0.0, sumWD2 = 0.0;
        for (int e = nb.offsets[i]; e < nb.offsets[i + 1]; ++e)
        {
          const int j = nb.samples[e];
          if (rows[j].valid)
          {
            sumW += nb.weights[e];
            sumWD2 += nb.weights[e] * (X[j] - X[i]).squaredNorm();
          }
        }
        if (!(sumWD2 > 0.0))
        {
          continue;
        }
        const double invRho = std::sqrt(sumW / sumWD2);
        // The normal equations N theta = r, N = [Nww Nwc; Nwc' Ncc], summed over the samples:
        //   Nww += w (-Y)' Q (-Y) = -w Y Q Y,  Nwc += w (-Y)' Q = w Y Q,  Ncc += w Q,
        //   r   += w [(-Y)' q; q] = w [Y q; q],  Y = [y]x.
        // Written out for the cross-product matrix (its zero entries dropped: a sum with an
        // exact zero term is the sum of the others, so these are bitwise the products with Y
        // in full), and of the symmetric Nww and Ncc only the lower triangles, the only part
        // the eigen solvers below read (S's lower triangle depends only on Nww's).
        double nww[3][3] = {}; // lower triangle, [row][col] with col <= row
        double ncc[3][3] = {}; // lower triangle
        double nwc[3][3] = {};
        double rw[3] = {}, rc[3] = {};
        for (int e = nb.offsets[i]; e < nb.offsets[i + 1]; ++e)
        {
          const int j = nb.samples[e];
          if (!rows[j].valid)
          {
            continue;
          }
          const double w = nb.weights[e];
          const Vec3 y = (X[j] - X[i]) * invRho;
          const Mat3& Qj = Q[j];
          // M = Q Y, column by column: Y's columns are (0, y2, -y1), (-y2, 0, y0), (y1, -y0, 0).
          double M[3][3];
          for (int a = 0; a < 3; ++a)
          {
            M[a][0] = Qj(a, 1) * y[2] + Qj(a, 2) * -y[1];
            M[a][1] = Qj(a, 0) * -y[2] + Qj(a, 2) * y[0];
            M[a][2] = Qj(a, 0) * y[1] + Qj(a, 1) * -y[0];
          }
          // (w Y) B for a 3 x 3 B, row by row: w Y's rows are w (0, -y2, y1), w (y2, 0, -y0),
          // w (-y1, y0, 0).
          const double u0 = w * y[0], u1 = w * y[1], u2 = w * y[2];
          for (int c = 0; c < 3; ++c)
          {
            // Nww -= (w Y) M: lower triangle.
            nww[c][c] -= c == 0
              ? -u2 * M[1][0] + u1 * M[2][0]
              : (c == 1 ? u2 * M[0][1] + -u0 * M[2][1] : -u1 * M[0][2] + u0 * M[1][2]);
            for (int a = c + 1; a < 3; ++a)
            {
              nww[a][c] -= a == 1 ? u2 * M[0][c] + -u0 * M[2][c] : -u1 * M[0][c] + u0 * M[1][c];
            }
            // Nwc += (w Y) Q.
            nwc[0][c] += -u2 * Qj(1, c) + u1 * Qj(2, c);
            nwc[1][c] += u2 * Qj(0, c) + -u0 * Qj(2, c);
            nwc[2][c] += -u1 * Qj(0, c) + u0 * Qj(1, c);
            for (int a = c; a < 3; ++a)
            {
              ncc[a][c] += w * Qj(a, c);
            }
          }
          const Vec3& qj = q[j];
          rw[0] += -u2 * qj[1] + u1 * qj[2];
          rw[1] += u2 * qj[0] + -u0 * qj[2];
          rw[2] += -u1 * qj[0] + u0 * qj[1];
          for (int a = 0; a < 3; ++a)
          {
            rc[a] += w * qj[a];
          }
        }
        // Eliminate the translation c: what remains, S w' = s (S the Schur complement), is the
        // rotation information that no translation explains. Filter it with factors
        // e^2 / (e^2 + mu^2), mu = rigidDamping * (largest eigenvalue of the translation block):
        // an invisible spin (e ~ 0) falls back to none, a visible one is kept almost unbiased.
        Mat3 Nww = Mat3::Zero(), Nwc, Ncc = Mat3::Zero();
        Vec6 r;
        for (int a = 0; a < 3; ++a)
        {
          for (int c = 0; c <= a; ++c)
          {
            Nww(a, c) = nww[a][c];
            Ncc(a, c) = ncc[a][c];
          }
          for (int c = 0; c < 3; ++c)
          {
            Nwc(a, c) = nwc[a][c];
          }
          r[a] = rw[a];
          r[3 + a] = rc[a];
        }
        const Eigen::SelfAdjointEigenSolver<Mat3> ecc(Ncc);
        const double top = ecc.eigenvalues().maxCoeff();
        if (!(top > 0.0) || !std::isfinite(top))
        {
          continue;
        }
        // Ncc^-1 with a round-off floor (a flat neighbourhood does not fix its sliding).
        const Vec3 inv =
          ecc.eigenvalues().unaryExpr([&](double e) { return e / (e * e + 1e-24 * top * top); });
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
  };

  // Iteratively reweighted least squares, one reweighting: rows that disagree with the rigid
  // motion fitted around them (e.g. where the field is not smooth enough for third derivatives,
  // as on the support sphere r = 1 of a metaball, where they jump) get Cauchy weights
  // 1 / (1 + (r / s)^2), s = twice the median residual.
  std::vector<double> robust(X.size(), 1.0);
  weigh(robust);
  fit();
  std::vector<double> residual(X.size(), 0.0);
  for (size_t j = 0; j < X.size(); ++j)
  {
    residual[j] = rows[j].valid ? (rows[j].A * fitted[j] - rows[j].b).norm() : 0.0;
  }
  std::vector<double> valid;
  for (size_t j = 0; j < X.size(); ++j)
  {
    if (distribution.Owns(j) && rows[j].valid && std::isfinite(residual[j]))
    {
      valid.push_back(residual[j]);
    }
  }
  const long long count = distribution.Sum(static_cast<long long>(valid.size()));
  if (count == 0)
  {
    return;
  }
  const double scale = 2.0 * KthSmallest(valid, count / 2, distribution);
  if (!(scale > 0.0))
  {
    return;
  }
  for (size_t j = 0; j < X.size(); ++j)
  {
    const double z = residual[j] / scale;
    robust[j] = std::isfinite(z) ? 1.0 / (1.0 + z * z) : 0.0;
  }
  distribution.Sync({ Entries(robust) }); // the second fit reads the ghosts' weights
  weigh(robust);
  fit();
  trust = robust;
}

void CompleteVelocities(const std::vector<Vec3>& X, const std::vector<RowBlock>& rows,
  const Neighbourhoods& neighbourhoods, const RigidCompletionOptions& options,
  std::vector<VelocityResult>& results, const ParallelFor& parallelFor,
  const Distribution& distribution)
{
  std::vector<Vec3> fitted;
  std::vector<double> trust;
  FitRigidVelocities(
    X, rows, neighbourhoods, options.rigidDamping, fitted, trust, parallelFor, distribution);
  results.assign(X.size(), VelocityResult());
  parallelFor(X.size(), [&](std::size_t begin, std::size_t end) {
    Eigen::Matrix<double, 6, 3> A;
    Eigen::Matrix<double, 6, 1> b;
    for (std::size_t i = begin; i < end; ++i)
    {
      if (!distribution.Owns(i) || !rows[i].valid)
      {
        continue;
      }
      A.topRows<3>() = rows[i].A;
      b.head<3>() = rows[i].b;
      // Rows weighted by trust against the prior: the same as damping lambda / sqrt(trust).
      const double threshold = options.completionThreshold / std::sqrt(std::max(trust[i], 1e-12));
      SolveDamped(A, b, 3, threshold, fitted[i], results[i]);
    }
  });
}
}
