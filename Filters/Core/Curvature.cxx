#include "Curvature.h"

#include <unsupported/Eigen/AutoDiff>

#include <cmath>

namespace surftrack
{
namespace
{
// Derivatives with respect to (x, y, z, t).
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 4, 1>>;

template <class S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using M3 = Eigen::Matrix<S, 3, 3>;

// Paper Eq. 9 (Kanatani).
template <class S>
void KanataniCurvatures(const V3<S>& g, const M3<S>& h, S& K, S& H)
{
  using std::sqrt;
  const S gg = g.dot(g);
  const S norm = sqrt(gg);
  const S lap = h.trace();
  const V3<S> hg = h * g;
  const S ghg = g.dot(hg);
  const S gh2g = hg.dot(hg); // g' Hf^2 g, Hf symmetric
  const S trH2 = (h * h).trace();
  K = (lap * lap - trH2) / (S(2) * gg) + (gh2g - lap * ghg) / (gg * gg);
  H = (lap / norm - ghg / (gg * norm)) / S(2);
}

// Paper Appendix A.2 (Belyaev): K = -det([Hf g; g' 0]) / |g|^4. For symmetric Hf the bordered
// determinant is -g' adj(Hf) g, written out with the cofactors.
template <class S>
void BelyaevCurvatures(const V3<S>& g, const M3<S>& h, S& K, S& H)
{
  using std::sqrt;
  M3<S> adj;
  adj(0, 0) = h(1, 1) * h(2, 2) - h(1, 2) * h(2, 1);
  adj(0, 1) = h(0, 2) * h(2, 1) - h(0, 1) * h(2, 2);
  adj(0, 2) = h(0, 1) * h(1, 2) - h(0, 2) * h(1, 1);
  adj(1, 0) = h(1, 2) * h(2, 0) - h(1, 0) * h(2, 2);
  adj(1, 1) = h(0, 0) * h(2, 2) - h(0, 2) * h(2, 0);
  adj(1, 2) = h(0, 2) * h(1, 0) - h(0, 0) * h(1, 2);
  adj(2, 0) = h(1, 0) * h(2, 1) - h(1, 1) * h(2, 0);
  adj(2, 1) = h(0, 1) * h(2, 0) - h(0, 0) * h(2, 1);
  adj(2, 2) = h(0, 0) * h(1, 1) - h(0, 1) * h(1, 0);
  const S gg = g.dot(g);
  const S norm = sqrt(gg);
  const S detM = -g.dot(adj * g);
  K = -detM / (gg * gg);
  const S sum = g.dot(h * g); // sum_ij f_i f_j f_ij
  H = (h.trace() / norm - sum / (gg * norm)) / S(2);
}

template <class S>
void CurvaturesOf(const V3<S>& g, const M3<S>& h, CurvatureFormula formula, S& K, S& H)
{
  if (formula == CurvatureFormula::Belyaev)
  {
    BelyaevCurvatures(g, h, K, H);
  }
  else
  {
    KanataniCurvatures(g, h, K, H);
  }
}
}

void Curvatures(const Vec3& g, const Mat3& hessian, CurvatureFormula formula, double& K, double& H)
{
  CurvaturesOf<double>(g, hessian, formula, K, H);
}

CurvatureJet CurvatureDerivatives(const FieldSample& s, CurvatureFormula formula)
{
  // Seed: d g_i / d x_j = Hf_ij, d g_i / dt = g_t,i; d Hf_ij / d x_k = f_ijk, d Hf_ij / dt =
  // Hf_t,ij.
  V3<Dual> g;
  M3<Dual> h;
  for (int i = 0; i < 3; ++i)
  {
    Eigen::Matrix<double, 4, 1> d;
    d << s.jet.H(i, 0), s.jet.H(i, 1), s.jet.H(i, 2), s.gt[i];
    g[i] = Dual(s.jet.g[i], d);
    for (int j = 0; j < 3; ++j)
    {
      Eigen::Matrix<double, 4, 1> e;
      e << s.jet.T(i, j, 0), s.jet.T(i, j, 1), s.jet.T(i, j, 2), s.Ht(i, j);
      h(i, j) = Dual(s.jet.H(i, j), e);
    }
  }
  Dual K, H;
  CurvaturesOf<Dual>(g, h, formula, K, H);

  CurvatureJet c;
  c.K = K.value();
  c.H = H.value();
  c.gradK = K.derivatives().head<3>();
  c.gradH = H.derivatives().head<3>();
  c.Kt = K.derivatives()[3];
  c.Ht = H.derivatives()[3];
  return c;
}
}
