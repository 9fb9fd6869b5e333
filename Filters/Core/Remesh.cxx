// The remesher's operations (Remesh.h): split, collapse, flip, tangential relaxation and
// projection, in that order at each iteration.
#include "Remesher.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace surftrack
{
namespace remesh
{
namespace
{
// Barycentric coordinates (of corners p, a, b) of q's projection onto the plane of the triangle;
// false for a degenerate triangle.
bool Barycentric(
  const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& q, std::array<double, 3>& w)
{
  const Vec3 e1 = a - p, e2 = b - p, v = q - p;
  const double d00 = e1.dot(e1), d01 = e1.dot(e2), d11 = e2.dot(e2);
  const double denom = d00 * d11 - d01 * d01;
  if (!(denom > 1e-24 * d00 * d11))
  {
    return false;
  }
  const double d20 = v.dot(e1), d21 = v.dot(e2);
  w[1] = (d11 * d20 - d01 * d21) / denom;
  w[2] = (d00 * d21 - d01 * d20) / denom;
  w[0] = 1.0 - w[1] - w[2];
  return true;
}
}

void Remesher::SplitLong()
{
  const double high2 = std::pow(4.0 / 3.0 * this->L, 2);
  const auto length2 = [this](EH eh) {
    const HH h = this->M.halfedge_handle(eh, 0);
    return (this->P(this->M.from_vertex_handle(h)) - this->P(this->M.to_vertex_handle(h)))
      .squaredNorm();
  };
  // Longest edge first: the longest edge of the mesh is the longest of its triangles, and
  // bisecting triangles at their longest edge ends and keeps their angles away from 0 (Rivara).
  // In any other order, bisection can thin triangles without end.
  std::priority_queue<std::pair<double, int>> queue;
  for (const EH eh : this->M.edges())
  {
    if (length2(eh) > high2)
    {
      queue.emplace(length2(eh), eh.idx());
    }
  }
  while (!queue.empty())
  {
    const auto [l2, e] = queue.top();
    queue.pop();
    const EH eh(e);
    const HH h = this->M.halfedge_handle(eh, 0);
    const VH a = this->M.from_vertex_handle(h), b = this->M.to_vertex_handle(h);
    if (length2(eh) != l2 || this->Locked(a) || this->Locked(b))
    {
      continue; // an edge split since it was queued: its halves are queued
    }
    if (this->Opt.maxVertices > 0 && this->M.n_vertices() >= this->Opt.maxVertices)
    {
      ++this->Counts.cappedSplits;
      continue;
    }
    // Only the longest edge of its triangles is bisected. Every longer edge was queued before it,
    // so this holds unless a longer one was refused or locked: then bisecting this one would cut
    // a triangle with that long edge again and again, its apex nearing it, without end.
    bool longest = true;
    for (const HH side : { h, this->M.opposite_halfedge_handle(h) })
    {
      if (!this->M.is_boundary(side))
      {
        const HH next = this->M.next_halfedge_handle(side);
        longest = longest && length2(this->M.edge_handle(next)) <= l2 &&
          length2(this->M.edge_handle(this->M.next_halfedge_handle(next))) <= l2;
      }
    }
    const Vec3 mid = 0.5 * (this->P(a) + this->P(b));
    if (!longest || !this->OnSurface(mid, std::sqrt(l2)))
    {
      ++this->Counts.refusedSplits; // it spans a gap: its halves would be as long once projected
      continue;
    }
    const int ra = this->Row(a), rb = this->Row(b);
    const int older = this->S.ids[ra] <= this->S.ids[rb] ? ra : rb;
    const int row = this->AppendVertexRow();
    for (Channel& c : this->S.pointChannels)
    {
      const int m = c.components;
      for (int k = 0; k < m; ++k)
      {
        c.values[row * m + k] = c.mode == ChannelMode::Linear
          ? 0.5 * (c.values[ra * m + k] + c.values[rb * m + k])
          : c.values[older * m + k];
      }
    }
    const VH v = this->M.add_vertex(ToOM(mid));
    this->M.split_copy(eh, v); // the new triangles copy their parents' face rows
    this->M.property(this->VRow, v) = row;
    this->Touch(a);
    this->Touch(b);
    ++this->Counts.splits;
    for (const EH around : this->M.ve_range(v))
    {
      if (length2(around) > high2)
      {
        queue.emplace(length2(around), around.idx());
      }
    }
  }
}

bool Remesher::OnSurface(const Vec3& mid, double length) const
{
  Vec3 y = mid;
  return this->Surf.project(y) && y.allFinite() && (y - mid).norm() <= 0.25 * length;
}

bool Remesher::CanCollapse(HH h) const
{
  const Mesh& m = this->M;
  const VH v0 = m.from_vertex_handle(h), v1 = m.to_vertex_handle(h);
  if (this->Locked(v0))
  {
    return false;
  }
  // A boundary vertex goes only along the boundary, so the boundary keeps its shape.
  if (m.is_boundary(v0) && (!m.is_boundary(v1) || !m.is_boundary(m.edge_handle(h))))
  {
    return false;
  }
  // The geometric test first: it is cheap, and where the mesh is stretched it refuses most
  // collapses before OpenMesh's link condition is evaluated (the result is the same).
  const Vec3 p1 = this->P(v1);
  const double high2 = std::pow(4.0 / 3.0 * this->L, 2);
  for (const VH w : m.vv_range(v0))
  {
    if (w != v1 && (this->P(w) - p1).squaredNorm() > high2)
    {
      return false; // it would make a long edge
    }
  }
  if (!const_cast<Mesh&>(m).is_collapse_ok(h))
  {
    return false;
  }
  const double tiny = 1e-24 * std::pow(this->L, 4);
  for (const FH f : m.vf_range(v0))
  {
    std::array<Vec3, 3> before, after;
    int k = 0;
    bool touchesV1 = false;
    for (const VH w : m.fv_range(f))
    {
      touchesV1 = touchesV1 || w == v1;
      before[k] = this->P(w);
      after[k] = w == v0 ? p1 : before[k];
      ++k;
    }
    if (touchesV1)
    {
      continue; // deleted by the collapse
    }
    const Vec3 n0 = (before[1] - before[0]).cross(before[2] - before[0]);
    const Vec3 n1 = (after[1] - after[0]).cross(after[2] - after[0]);
    if (!(n1.squaredNorm() > tiny) || (n0.squaredNorm() > tiny && n0.dot(n1) <= 0.0))
    {
      return false; // it would fold or flatten a triangle
    }
  }
  return true;
}

void Remesher::CollapseShort()
{
  const double low2 = std::pow(4.0 / 5.0 * this->L, 2);
  for (size_t e = 0; e < this->M.n_edges(); ++e)
  {
    const EH eh(static_cast<int>(e));
    if (this->M.status(eh).deleted())
    {
      continue;
    }
    const HH h01 = this->M.halfedge_handle(eh, 0), h10 = this->M.halfedge_handle(eh, 1);
    const VH v0 = this->M.from_vertex_handle(h01), v1 = this->M.to_vertex_handle(h01);
    if ((this->P(v0) - this->P(v1)).squaredNorm() >= low2)
    {
      continue;
    }
    bool remove0 = this->CanCollapse(h01), remove1 = this->CanCollapse(h10);
    if (remove0 && remove1)
    {
      // Keep the vertex of higher valence (Botsch and Kobbelt), else the older one.
      const size_t d0 = this->M.valence(v0), d1 = this->M.valence(v1);
      const bool keep0 =
        d0 != d1 ? d0 > d1 : this->S.ids[this->Row(v0)] < this->S.ids[this->Row(v1)];
      (keep0 ? remove0 : remove1) = false;
    }
    if (remove0 || remove1)
    {
      this->M.collapse(remove0 ? h01 : h10);
      this->Garbage = true;
      this->Touch(remove0 ? v1 : v0);
      ++this->Counts.collapses;
    }
  }
  this->CollectGarbage();
}

bool Remesher::FlipAllowed(HH h0) const
{
  const Mesh& m = this->M;
  const HH h1 = m.opposite_halfedge_handle(h0);
  const FH f0 = m.face_handle(h0), f1 = m.face_handle(h1);
  const int r0 = m.property(this->FRow, f0), r1 = m.property(this->FRow, f1);
  if (r0 != r1)
  {
    for (const Channel& c : this->S.cellChannels)
    {
      if (c.mode == ChannelMode::Nearest &&
        !std::equal(c.values.begin() + r0 * c.components,
          c.values.begin() + (r0 + 1) * c.components, c.values.begin() + r1 * c.components))
      {
        return false; // a border between categorical cell values stays an edge
      }
    }
  }
  // The quad a b c d (triangles a b c and b a d) must stay unfolded with the diagonal c d.
  const Vec3 a = this->P(m.from_vertex_handle(h0)), b = this->P(m.to_vertex_handle(h0));
  const Vec3 c = this->P(m.to_vertex_handle(m.next_halfedge_handle(h0)));
  const Vec3 d = this->P(m.to_vertex_handle(m.next_halfedge_handle(h1)));
  const Vec3 nsum = (b - a).cross(c - a) + (a - b).cross(d - b);
  const Vec3 nA = (a - c).cross(d - c), nB = (b - d).cross(c - d);
  const double tiny = 1e-24 * std::pow(this->L, 4);
  return nA.squaredNorm() > tiny && nB.squaredNorm() > tiny && nA.dot(nsum) > 0.0 &&
    nB.dot(nsum) > 0.0;
}

void Remesher::Flip()
{
  const auto target = [this](VH v) { return this->M.is_boundary(v) ? 4 : 6; };
  // Valences kept up to date through the flips (OpenMesh counts them by circulating).
  std::vector<int> valence(this->M.n_vertices());
  for (const VH v : this->M.vertices())
  {
    valence[v.idx()] = static_cast<int>(this->M.valence(v));
  }
  for (size_t e = 0; e < this->M.n_edges(); ++e)
  {
    const EH eh(static_cast<int>(e));
    if (this->M.is_boundary(eh))
    {
      continue;
    }
    const HH h0 = this->M.halfedge_handle(eh, 0), h1 = this->M.halfedge_handle(eh, 1);
    const VH a = this->M.from_vertex_handle(h0), b = this->M.to_vertex_handle(h0);
    if (!this->Opt.flipLockedEdges && (this->Locked(a) || this->Locked(b)))
    {
      continue;
    }
    const VH c = this->M.to_vertex_handle(this->M.next_halfedge_handle(h0));
    const VH d = this->M.to_vertex_handle(this->M.next_halfedge_handle(h1));
    const VH quad[4] = { a, b, c, d };
    const int change[4] = { -1, -1, 1, 1 };
    int before = 0, after = 0;
    for (int k = 0; k < 4; ++k)
    {
      const int dev = valence[quad[k].idx()] - target(quad[k]);
      before += dev * dev;
      after += (dev + change[k]) * (dev + change[k]);
    }
    if (after >= before || !this->M.is_flip_ok(eh) || !this->FlipAllowed(h0))
    {
      continue;
    }
    const FH f0 = this->M.face_handle(h0), f1 = this->M.face_handle(h1);
    const int r0 = this->M.property(this->FRow, f0), r1 = this->M.property(this->FRow, f1);
    if (r0 != r1 && !this->S.cellChannels.empty())
    {
      // Both new triangles cover parts of both old ones: Linear cell values become the
      // area-weighted mean (Nearest ones are equal here, FlipAllowed).
      const double w0 = (this->P(b) - this->P(a)).cross(this->P(c) - this->P(a)).norm();
      const double w1 = (this->P(a) - this->P(b)).cross(this->P(d) - this->P(b)).norm();
      const double sum = w0 + w1 > 0.0 ? w0 + w1 : 1.0;
      const int row = this->AppendFaceRow();
      for (Channel& ch : this->S.cellChannels)
      {
        const int m = ch.components;
        for (int k = 0; k < m; ++k)
        {
          ch.values[row * m + k] = ch.mode == ChannelMode::Linear
            ? (w0 * ch.values[r0 * m + k] + w1 * ch.values[r1 * m + k]) / sum
            : ch.values[r0 * m + k];
        }
      }
      this->M.property(this->FRow, f0) = row;
      this->M.property(this->FRow, f1) = row;
    }
    this->M.flip(eh); // OpenMesh keeps the two face handles
    for (int k = 0; k < 4; ++k)
    {
      valence[quad[k].idx()] += change[k];
      this->Touch(quad[k]);
    }
    ++this->Counts.flips;
  }
}

bool Remesher::TouchBadTriangles()
{
  const double cosine = std::cos(this->Opt.qualityAngle * M_PI / 180.0);
  bool any = false;
  for (const FH f : this->M.faces())
  {
    std::array<VH, 3> v;
    int k = 0;
    for (const VH w : this->M.fv_range(f))
    {
      v[k++] = w;
    }
    bool bad = false;
    for (k = 0; k < 3 && !bad; ++k)
    {
      const Vec3 p = this->P(v[k]);
      const Vec3 a = this->P(v[(k + 1) % 3]) - p, b = this->P(v[(k + 2) % 3]) - p;
      bad = a.dot(b) > cosine * a.norm() * b.norm(); // the angle at v[k] is below the limit
    }
    if (bad)
    {
      for (const VH w : v)
      {
        this->Touch(w);
      }
      any = true;
    }
  }
  return any;
}

void Remesher::Relax()
{
  const size_t n = this->M.n_vertices();
  // Which vertices move: all, or the touched ones and their neighbours; every touched vertex is
  // projected (a new one sits on a chord).
  this->Moving.assign(n, 0);
  for (size_t i = 0; i < n; ++i)
  {
    const VH v(static_cast<int>(i));
    if (this->Opt.relaxation == Relaxation::All || this->Touched[this->Row(v)])
    {
      this->Moving[i] = 1;
      if (this->Opt.relaxation == Relaxation::Touched)
      {
        for (const VH w : this->M.vv_range(v))
        {
          this->Moving[w.idx()] = 1;
        }
      }
    }
  }
  if (this->Opt.relaxation == Relaxation::None)
  {
    return;
  }
  std::vector<Move> moves(n);
  this->For(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const VH v(static_cast<int>(i));
      if (!this->Moving[i] || this->M.is_isolated(v) || this->M.is_boundary(v) || this->Locked(v))
      {
        continue;
      }
      const Vec3 p = this->P(v);
      // The fan: triangles (v, a, b) in order, their area-weighted centroid and normal.
      std::vector<std::array<VH, 2>> fan;
      Vec3 centroid = Vec3::Zero(), meshNormal = Vec3::Zero();
      double area = 0.0;
      for (const HH h : this->M.voh_range(v))
      {
        const VH a = this->M.to_vertex_handle(h);
        const VH b = this->M.to_vertex_handle(this->M.next_halfedge_handle(h));
        fan.push_back({ { a, b } });
        const Vec3 nf = (this->P(a) - p).cross(this->P(b) - p);
        const double af = nf.norm();
        centroid += af * (p + this->P(a) + this->P(b)) / 3.0;
        meshNormal += nf;
        area += af;
      }
      Vec3 normal;
      if (!(area > 0.0) || !this->Surf.normal || !this->Surf.normal(p, normal) ||
        !normal.allFinite() || !(normal.squaredNorm() > 0.0))
      {
        normal = meshNormal;
      }
      if (!(normal.squaredNorm() > 0.0) || !(area > 0.0))
      {
        continue;
      }
      normal.normalize();
      Vec3 t = centroid / area - p;
      t -= normal.dot(t) * normal;
      // Land inside the fan, or do not move: the resampling below needs a triangle to read from.
      for (int attempt = 0; attempt < 4 && !moves[i].moved; ++attempt, t *= 0.5)
      {
        const Vec3 q = p + t;
        for (const auto& ab : fan)
        {
          std::array<double, 3> w;
          if (Barycentric(p, this->P(ab[0]), this->P(ab[1]), q, w) && w[0] >= 0.0 && w[1] >= 0.0 &&
            w[2] >= 0.0)
          {
            moves[i] = { true, q, { { this->Row(v), this->Row(ab[0]), this->Row(ab[1]) } }, w };
            break;
          }
        }
      }
    }
  });
  // Jacobi: every value is read from the rows before any is written.
  for (Channel& c : this->S.pointChannels)
  {
    const int m = c.components;
    std::vector<double> fresh(n * static_cast<size_t>(m));
    this->For(n, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
      {
        const Move& mv = moves[i];
        if (!mv.moved)
        {
          continue;
        }
        const int nearest =
          static_cast<int>(std::max_element(mv.w.begin(), mv.w.end()) - mv.w.begin());
        for (int k = 0; k < m; ++k)
        {
          double value = 0.0;
          if (c.mode == ChannelMode::Linear)
          {
            for (int j = 0; j < 3; ++j)
            {
              value += mv.w[j] * c.values[mv.rows[j] * m + k];
            }
          }
          else
          {
            value = c.values[mv.rows[nearest] * m + k];
          }
          fresh[i * m + k] = value;
        }
      }
    });
    for (size_t i = 0; i < n; ++i)
    {
      if (moves[i].moved)
      {
        std::copy_n(fresh.begin() + i * m, m, c.values.begin() + moves[i].rows[0] * m);
      }
    }
  }
  for (size_t i = 0; i < n; ++i)
  {
    if (moves[i].moved)
    {
      this->M.set_point(VH(static_cast<int>(i)), ToOM(moves[i].x));
    }
  }
}

void Remesher::Project()
{
  const size_t n = this->M.n_vertices();
  std::vector<char> failed(n, 0);
  this->For(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      const VH v(static_cast<int>(i));
      if (!this->Moving[i] || this->Locked(v))
      {
        continue;
      }
      Vec3 x = this->P(v);
      failed[i] = !(this->Surf.project(x) && x.allFinite());
      if (!failed[i])
      {
        this->M.set_point(v, ToOM(x));
      }
    }
  });
  for (size_t i = 0; i < n; ++i)
  {
    if (this->Moving[i])
    {
      this->Failed[this->Row(VH(static_cast<int>(i)))] = failed[i];
    }
  }
  this->Counts.projectionFailures = std::count(this->Failed.begin(), this->Failed.end(), 1);
}
}

RemeshCounts Remesh(SurfaceMesh& mesh, const RemeshOptions& options,
  const SurfaceCallbacks& surface, const ParallelFor& parallelFor)
{
  RemeshCounts counts;
  remesh::Remesher r(mesh, options, surface, parallelFor, counts);
  if (!r.Build())
  {
    return counts;
  }
  const int most = std::max(options.iterations, options.maxIterations);
  for (int it = 0; it < most; ++it)
  {
    const bool bad = options.qualityAngle > 0.0 && r.TouchBadTriangles();
    if (it >= options.iterations && !bad)
    {
      break;
    }
    r.SplitLong();
    r.CollapseShort();
    if (options.flips)
    {
      r.Flip();
    }
    r.Relax();
    r.Project();
  }
  r.Extract();
  return counts;
}

double AutomaticEdgeLength(double meanSpacing)
{
  return meanSpacing;
}
}
