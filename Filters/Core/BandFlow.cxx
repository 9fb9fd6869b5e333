#include "BandFlow.h"

#include "Projection.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace surftrack
{
namespace
{
using Mat12 = Eigen::Matrix<double, 12, 12>;
using Vec12 = Eigen::Matrix<double, 12, 1>;
using Mat9 = Eigen::Matrix<double, 9, 9>;
using Vec9 = Eigen::Matrix<double, 9, 1>;

// The band of one fit sample: f0 at its points, and the scale 1 / |grad f0(x_s)| of its rows (its
// points are those of its slot in the flat arrays).
struct Band
{
  double scale = 0.0;
  bool valid = false;
};

// The rows of one band point at the current warp: a' d = b (already scaled).
struct Row
{
  Vec3 a = Vec3::Zero();
  double b = 0.0;
  double mismatch = 0.0; // scale * (f1(q) - f0(p))
  bool valid = false;
};

// Solve the 12 x 12 normal equations N theta = r, theta = (t, vec(rho B) row-major): the linear
// part on the Schur complement with filter factors e^2 / (e^2 + mu^2), mu = damping * (largest
// eigenvalue of the translation block), as RigidCompletion's rotation; the translation with a
// round-off floor. False when the translation block is empty.
bool SolveAffine(
  const Mat12& N, const Vec12& r, double damping, Vec3& t, Mat3& Bs, double& determinacy)
{
  const Mat3 Ntt = N.block<3, 3>(0, 0);
  const Eigen::Matrix<double, 3, 9> NtB = N.block<3, 9>(0, 3);
  const Mat9 NBB = N.block<9, 9>(3, 3);
  const Eigen::SelfAdjointEigenSolver<Mat3> ett(Ntt);
  const double top = ett.eigenvalues().maxCoeff();
  if (!(top > 0.0) || !std::isfinite(top))
  {
    return false;
  }
  determinacy = std::sqrt(std::max(ett.eigenvalues().minCoeff(), 0.0) / top);
  const Vec3 inv =
    ett.eigenvalues().unaryExpr([&](double e) { return e / (e * e + 1e-24 * top * top); });
  const Mat3 NttInv = ett.eigenvectors() * inv.asDiagonal() * ett.eigenvectors().transpose();
  const Mat9 S = NBB - NtB.transpose() * NttInv * NtB;
  const Vec9 sRhs = r.tail<9>() - NtB.transpose() * (NttInv * r.head<3>());
  const Eigen::SelfAdjointEigenSolver<Mat9> es(S);
  const double mu = damping * top;
  Vec9 b = Vec9::Zero();
  for (int k = 0; k < 9; ++k)
  {
    const double e = std::max(es.eigenvalues()[k], 0.0);
    const Vec9 axis = es.eigenvectors().col(k);
    b += (e / (e * e + mu * mu)) * axis.dot(sRhs) * axis;
  }
  t = NttInv * (r.head<3>() - NtB * b);
  for (int row = 0; row < 3; ++row)
  {
    for (int col = 0; col < 3; ++col)
    {
      Bs(row, col) = b[3 * row + col];
    }
  }
  return t.allFinite() && Bs.allFinite();
}

// The field convolved with a Gaussian of sigma cells (per axis, separable, truncated at 3 sigma,
// the edge samples repeated beyond the grid): the coarse scale of the coarse-to-fine passes.
GridField Smoothed(const GridField& field, double sigma, const ParallelFor& parallelFor)
{
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> w(2 * r + 1);
  double sum = 0.0;
  for (int k = -r; k <= r; ++k)
  {
    w[k + r] = std::exp(-0.5 * k * k / (sigma * sigma));
    sum += w[k + r];
  }
  for (double& v : w)
  {
    v /= sum;
  }
  const auto& d = field.Dimensions();
  const long stride[3] = { 1, d[0], static_cast<long>(d[0]) * d[1] };
  std::vector<double> a = field.Values(), b(a.size());
  for (int axis = 0; axis < 3; ++axis)
  {
    parallelFor(a.size(), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        const long c = (static_cast<long>(i) / stride[axis]) % d[axis];
        double acc = 0.0;
        for (int k = -r; k <= r; ++k)
        {
          const long m = std::clamp(c + k, 0L, static_cast<long>(d[axis]) - 1);
          acc += w[k + r] * a[i + (m - c) * stride[axis]];
        }
        b[i] = acc;
      }
    });
    a.swap(b);
  }
  return GridField(d, field.Origin(), field.Spacing(), std::move(a));
}
}

void BandDisplacements(const GridField& f0, const GridField& f1, const std::vector<Vec3>& X,
  const Neighbourhoods& nb, const BandFlowOptions& options, std::vector<AffineMotion>& motions,
  std::vector<BandResult>& results, const std::vector<char>& usable, const ParallelFor& parallelFor,
  const Distribution& distribution)
{
  const size_t n = X.size();
  results.assign(n, BandResult());
  if (motions.size() != n)
  {
    motions.assign(n, AffineMotion());
  }
  // Distributed, every process makes the same syncs (also one without samples).
  const bool distributed = distribution.Distributed();
  if (nb.Empty() && !distributed)
  {
    return;
  }
  // The fit samples: every vertex that is some neighbourhood's sample.
  std::vector<int> bandOf(n, -1);
  std::vector<int> samples;
  for (int j : nb.samples)
  {
    if (bandOf[j] < 0)
    {
      bandOf[j] = 0;
    }
  }
  // Each sample's slot in the per-sample arrays: its index among the samples (distributed, a
  // ghost sample's entries are synced from its owner, which computes them, through bandOf).
  for (size_t j = 0; j < n; ++j)
  {
    if (bandOf[j] == 0)
    {
      bandOf[j] = static_cast<int>(samples.size());
      samples.push_back(static_cast<int>(j));
    }
  }
  const size_t slots = samples.size();
  const auto bySample = [&](auto& values, std::size_t entries = 1) {
    return VertexArray{ values.data(), entries * sizeof(values[0]), bandOf.data() };
  };
  const auto computed = [&](std::size_t q) { return distribution.Owns(samples[q]); };
  const int K = std::max(options.bandPoints, 0);
  const int m = 2 * K + 1;
  const double delta = options.bandSpacing * f0.MeanSpacing();

  std::vector<AffineMotion> current(slots);
  for (size_t q = 0; q < samples.size(); ++q)
  {
    current[bandOf[samples[q]]] = motions[samples[q]];
  }
  std::vector<double> residual(slots, 0.0), determinacy(slots, 0.0);
  // One pass on the frames (g0, g1): the band points, then warped Gauss-Newton iterations from
  // the samples' current fits (the last step's motion at each sample, or the last pass's).
  const auto pass = [&](const GridField& g0, const GridField& g1, int iterations) {
    // 1. The band points along each sample's normal, and f0 there.
    std::vector<Band> bands(slots);
    std::vector<Vec3> P(slots * m);
    std::vector<double> F0(slots * m, 0.0);
    parallelFor(samples.size(), [&](std::size_t begin, std::size_t end) {
      Jet jet;
      for (std::size_t q = begin; q < end; ++q)
      {
        const Vec3& x = X[samples[q]];
        Band& band = bands[bandOf[samples[q]]];
        const int first = bandOf[samples[q]] * m;
        if (!computed(q) || (!usable.empty() && !usable[samples[q]]) || !x.allFinite() ||
          !g0.Evaluate(x, 1, jet))
        {
          continue;
        }
        const double g = jet.g.norm();
        if (!(g > 0.0) || !std::isfinite(g) || !std::isfinite(jet.f))
        {
          continue;
        }
        const Vec3 normal = jet.g / g;
        band.scale = 1.0 / g;
        band.valid = true;
        for (int k = 0; k < m; ++k)
        {
          const Vec3 p = ClampToBox(g0, x + ((k - K) * delta) * normal);
          P[first + k] = p;
          band.valid = band.valid && g0.Evaluate(p, 0, jet) && std::isfinite(jet.f);
          F0[first + k] = jet.f;
        }
      }
    });

    // 2. Warped Gauss-Newton: rows at the current warp, then the fit at every sample.
    std::vector<Row> rows(P.size());
    std::vector<AffineMotion> next(slots);
    for (int it = 0; it < iterations; ++it)
    {
      parallelFor(samples.size(), [&](std::size_t begin, std::size_t end) {
        Jet jet;
        for (std::size_t q = begin; q < end; ++q)
        {
          if (!computed(q))
          {
            continue; // a ghost sample's rows come from its owner
          }
          const int slot = bandOf[samples[q]];
          const Band& band = bands[slot];
          const Vec3& xs = X[samples[q]];
          const AffineMotion& motion = current[slot];
          for (int k = 0; k < m; ++k)
          {
            Row& row = rows[slot * m + k];
            row.valid = false;
            if (!band.valid)
            {
              continue;
            }
            const Vec3& p = P[slot * m + k];
            const Vec3 d = motion.valid ? motion.At(p, xs) : Vec3::Zero();
            const Vec3 w = ClampToBox(g1, p + d);
            if (!g1.Evaluate(w, 1, jet) || !std::isfinite(jet.f) || !jet.g.allFinite())
            {
              continue;
            }
            row.a = band.scale * jet.g;
            row.mismatch = band.scale * (jet.f - F0[slot * m + k]);
            row.b = row.a.dot(w - p) - row.mismatch;
            row.valid = true;
          }
        }
      });
      // The ghost samples' rows (and, before the first fits, their bands) from their owners.
      if (distributed)
      {
        const std::size_t points = static_cast<std::size_t>(m);
        std::vector<VertexArray> arrays{ bySample(rows, points) };
        if (it == 0)
        {
          arrays.push_back(bySample(bands));
          arrays.push_back(bySample(P, points));
        }
        distribution.Sync(arrays);
      }
      parallelFor(samples.size(), [&](std::size_t begin, std::size_t end) {
        for (std::size_t q = begin; q < end; ++q)
        {
          const int s = samples[q];
          const int slot = bandOf[s];
          next[slot] = AffineMotion();
          if (!computed(q))
          {
            continue;
          }
          // The neighbourhood's extent rho (weighted RMS distance of its samples), which scales
          // the linear part to a displacement.
          double sumW = 0.0, sumWD2 = 0.0;
          for (int e = nb.offsets[s]; e < nb.offsets[s + 1]; ++e)
          {
            const int j = nb.samples[e];
            if (bands[bandOf[j]].valid)
            {
              sumW += nb.weights[e];
              sumWD2 += nb.weights[e] * (X[j] - X[s]).squaredNorm();
            }
          }
          if (!(sumW > 0.0))
          {
            continue;
          }
          const double rho = sumWD2 > 0.0 ? std::sqrt(sumWD2 / sumW) : nb.radius;
          const double invRho = 1.0 / rho;
          Mat12 N = Mat12::Zero();
          Vec12 r = Vec12::Zero();
          double bb = 0.0, sumRows = 0.0;
          for (int e = nb.offsets[s]; e < nb.offsets[s + 1]; ++e)
          {
            const int first = bandOf[nb.samples[e]] * m;
            if (!bands[bandOf[nb.samples[e]]].valid)
            {
              continue;
            }
            const double w = nb.weights[e];
            for (int k = 0; k < m; ++k)
            {
              const Row& row = rows[first + k];
              if (!row.valid)
              {
                continue;
              }
              const Vec3 y = (P[first + k] - X[s]) * invRho;
              Vec12 phi;
              phi.head<3>() = row.a;
              for (int a = 0; a < 3; ++a)
              {
                phi.segment<3>(3 + 3 * a) = row.a[a] * y;
              }
              N.noalias() += w * phi * phi.transpose();
              r.noalias() += (w * row.b) * phi;
              bb += w * row.b * row.b;
              sumRows += w;
            }
          }
          Vec3 t;
          Mat3 Bs;
          double det = 0.0;
          if (!(sumRows > 0.0) || !SolveAffine(N, r, options.linearDamping, t, Bs, det))
          {
            continue;
          }
          Vec12 theta;
          theta.head<3>() = t;
          for (int a = 0; a < 3; ++a)
          {
            theta.segment<3>(3 + 3 * a) = Bs.row(a).transpose();
          }
          const double rss = theta.dot(N * theta) - 2.0 * theta.dot(r) + bb;
          next[slot].t = t;
          next[slot].B = Bs * invRho;
          next[slot].valid = next[slot].t.allFinite() && next[slot].B.allFinite();
          residual[slot] = std::sqrt(std::max(rss, 0.0) / sumRows);
          determinacy[slot] = det;
        }
      });
      for (size_t q = 0; q < samples.size(); ++q)
      {
        current[bandOf[samples[q]]] = next[bandOf[samples[q]]];
      }
    }
    // The ghost samples' fits, for the means at the owned vertices.
    distribution.Sync({ bySample(current), bySample(residual), bySample(determinacy) });
  };
  if (options.coarseSigma > 0.0 && options.coarseIterations > 0)
  {
    // Coarse to fine: a displacement of a few cells per frame is beyond the linearisation on the
    // bumps of a particle field (one particle spacing); on the smoothed frames it is not.
    pass(Smoothed(f0, options.coarseSigma, parallelFor),
      Smoothed(f1, options.coarseSigma, parallelFor), options.coarseIterations);
  }
  pass(f0, f1, std::max(options.iterations, 1));

  // 3. Each vertex: the weighted mean of its samples' fits at its position.
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      BandResult& res = results[i];
      if (!distribution.Owns(i) || !X[i].allFinite())
      {
        continue;
      }
      double sumW = 0.0;
      Mat3 B = Mat3::Zero();
      for (int e = nb.offsets[i]; e < nb.offsets[i + 1]; ++e)
      {
        const int j = nb.samples[e];
        const AffineMotion& motion = current[bandOf[j]];
        if (!motion.valid)
        {
          continue;
        }
        const double w = nb.weights[e];
        res.d += w * motion.At(X[i], X[j]);
        B += w * motion.B;
        res.residual += w * residual[bandOf[j]];
        res.determinacy += w * determinacy[bandOf[j]];
        sumW += w;
      }
      if (sumW > 0.0)
      {
        res.d /= sumW;
        res.residual /= sumW;
        res.determinacy /= sumW;
        res.valid = res.d.allFinite();
      }
      // The motion of the next step's start, at every vertex (any of them may be a sample then).
      motions[i].t = res.d;
      motions[i].B = B / std::max(sumW, 1e-300);
      motions[i].valid = res.valid;
    }
  });
}
}
