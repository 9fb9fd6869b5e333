#include "Remesh.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

namespace surftrack
{
namespace
{
struct Traits : public OpenMesh::DefaultTraits
{
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  // Collapses and deletions need the status bits (OpenMesh asserts otherwise).
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;
using VH = OpenMesh::VertexHandle;
using FH = OpenMesh::FaceHandle;
using EH = OpenMesh::EdgeHandle;
using HH = OpenMesh::HalfedgeHandle;

Vec3 ToEigen(const Mesh::Point& p)
{
  return Vec3(p[0], p[1], p[2]);
}

Mesh::Point ToOM(const Vec3& p)
{
  return Mesh::Point(p[0], p[1], p[2]);
}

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

// One vertex's relaxed position and where its attributes are resampled from: rows and weights of
// the fan triangle it lands in.
struct Move
{
  bool moved = false;
  Vec3 x = Vec3::Zero();
  std::array<int, 3> rows{ { 0, 0, 0 } };
  std::array<double, 3> w{ { 1.0, 0.0, 0.0 } };
};

class Remesher
{
public:
  Remesher(SurfaceMesh& mesh, const RemeshOptions& options, const SurfaceCallbacks& surface,
    const ParallelFor& parallelFor, RemeshCounts& counts)
    : S(mesh)
    , Opt(options)
    , Surf(surface)
    , For(parallelFor)
    , Counts(counts)
    , L(options.targetEdgeLength)
  {
  }

  bool Build();
  void SplitLong();
  void CollapseShort();
  void Flip();
  void Relax();
  void Project();
  void Extract();

private:
  Vec3 P(VH v) const { return ToEigen(this->M.point(v)); }
  int Row(VH v) const { return this->M.property(this->VRow, v); }
  bool Locked(VH v) const { return this->S.locked[static_cast<size_t>(this->Row(v))] != 0; }
  void Touch(VH v) { this->Touched[static_cast<size_t>(this->Row(v))] = 1; }
  int AppendVertexRow();
  int AppendFaceRow();
  bool CanCollapse(HH h) const;
  bool FlipAllowed(HH h0) const;

  SurfaceMesh& S;
  const RemeshOptions& Opt;
  const SurfaceCallbacks& Surf;
  const ParallelFor& For;
  RemeshCounts& Counts;
  const double L;
  Mesh M;
  // Each vertex and face points at its row in S's tables (point channels, ids and locked flags;
  // cell channels). Rows are appended for new elements and gathered by Extract().
  OpenMesh::VPropHandleT<int> VRow;
  OpenMesh::FPropHandleT<int> FRow;
  std::size_t VertexRows = 0, FaceRows = 0;
  // Per vertex row: created or changed by an operation (or active), and the last projection's
  // failure; the vertices (by index) that steps 4 and 5 move this iteration.
  std::vector<char> Touched, Failed, Moving;
};

int Remesher::AppendVertexRow()
{
  for (Channel& c : this->S.pointChannels)
  {
    c.values.resize(c.values.size() + static_cast<size_t>(c.components), 0.0);
  }
  this->S.ids.push_back(this->S.nextId++);
  this->S.locked.push_back(0);
  this->Touched.push_back(1);
  this->Failed.push_back(0);
  return static_cast<int>(this->VertexRows++);
}

int Remesher::AppendFaceRow()
{
  for (Channel& c : this->S.cellChannels)
  {
    c.values.resize(c.values.size() + static_cast<size_t>(c.components), 0.0);
  }
  return static_cast<int>(this->FaceRows++);
}

bool Remesher::Build()
{
  SurfaceMesh& s = this->S;
  const size_t nv = s.points.size(), nf = s.triangles.size();
  const auto sized = [](const std::vector<Channel>& channels, size_t n) {
    return std::all_of(channels.begin(), channels.end(), [n](const Channel& c) {
      return c.components >= 1 && c.values.size() == n * static_cast<size_t>(c.components);
    });
  };
  if (!(this->L > 0.0) || !std::isfinite(this->L))
  {
    this->Counts.error = "the target edge length must be positive and finite";
  }
  else if (!this->Surf.project)
  {
    this->Counts.error = "no projection callback";
  }
  else if (!sized(s.pointChannels, nv) || !sized(s.cellChannels, nf))
  {
    this->Counts.error = "a channel's size is not #elements x components (components >= 1)";
  }
  else if ((!s.ids.empty() && s.ids.size() != nv) || (!s.locked.empty() && s.locked.size() != nv))
  {
    this->Counts.error = "ids and locked must be empty or have one entry per point";
  }
  else if (!std::all_of(
             s.points.begin(), s.points.end(), [](const Vec3& p) { return p.allFinite(); }))
  {
    this->Counts.error = "a point is not finite";
  }
  else if (!std::all_of(s.triangles.begin(), s.triangles.end(), [nv](const std::array<int, 3>& t) {
             return std::all_of(
               t.begin(), t.end(), [nv](int i) { return i >= 0 && static_cast<size_t>(i) < nv; });
           }))
  {
    this->Counts.error = "a triangle's vertex index is out of range";
  }
  for (size_t i = 0; i < nv && this->Counts.error.empty(); ++i)
  {
    if (!s.points[i].allFinite() && (s.locked.empty() || !s.locked[i]))
    {
      this->Counts.error = "a point that is not locked is not finite";
    }
  }
  if (!this->Counts.error.empty())
  {
    return false;
  }
  this->Touched = s.active;
  this->Touched.resize(nv, 0);
  this->Failed.assign(nv, 0);
  s.active.clear();
  if (s.ids.empty())
  {
    s.ids.resize(nv);
    std::iota(s.ids.begin(), s.ids.end(), s.nextId);
  }
  for (const std::int64_t id : s.ids)
  {
    s.nextId = std::max(s.nextId, id + 1);
  }
  s.locked.resize(nv, 0);
  this->VertexRows = nv;
  this->FaceRows = nf;

  this->M.add_property(this->VRow);
  this->M.add_property(this->FRow);
  std::vector<VH> handles(nv);
  for (size_t i = 0; i < nv; ++i)
  {
    handles[i] = this->M.add_vertex(ToOM(s.points[i]));
    this->M.property(this->VRow, handles[i]) = static_cast<int>(i);
  }
  // OpenMesh prints an error for each face it refuses; those are handled here.
  const bool verbose = ::omerr().is_enabled();
  ::omerr().disable();
  for (size_t f = 0; f < nf; ++f)
  {
    const std::array<int, 3>& t = s.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      ++this->Counts.droppedTriangles;
      continue;
    }
    FH fh = this->M.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
    if (!fh.is_valid())
    {
      // A non-manifold edge or vertex: the triangle gets copies of its vertices (as OpenMesh's
      // own importer does), and so a boundary of its own there.
      std::array<VH, 3> copies;
      for (int k = 0; k < 3; ++k)
      {
        const int from = t[k];
        const int row = this->AppendVertexRow();
        for (Channel& c : s.pointChannels)
        {
          const size_t m = static_cast<size_t>(c.components);
          std::copy_n(c.values.begin() + from * m, m, c.values.begin() + row * m);
        }
        s.locked[row] = s.locked[from];
        copies[k] = this->M.add_vertex(ToOM(s.points[from]));
        this->M.property(this->VRow, copies[k]) = row;
        ++this->Counts.duplicatedVertices;
      }
      fh = this->M.add_face(copies[0], copies[1], copies[2]);
    }
    if (fh.is_valid())
    {
      this->M.property(this->FRow, fh) = static_cast<int>(f);
    }
    else
    {
      ++this->Counts.droppedTriangles;
    }
  }
  if (verbose)
  {
    ::omerr().enable();
  }
  return true;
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
    const VH v = this->M.add_vertex(ToOM(0.5 * (this->P(a) + this->P(b))));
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
  if (!const_cast<Mesh&>(m).is_collapse_ok(h))
  {
    return false;
  }
  const Vec3 p1 = this->P(v1);
  const double high2 = std::pow(4.0 / 3.0 * this->L, 2);
  for (const VH w : m.vv_range(v0))
  {
    if (w != v1 && (this->P(w) - p1).squaredNorm() > high2)
    {
      return false; // it would make a long edge
    }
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
      this->Touch(remove0 ? v1 : v0);
      ++this->Counts.collapses;
    }
  }
  this->M.garbage_collection();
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
  for (size_t e = 0; e < this->M.n_edges(); ++e)
  {
    const EH eh(static_cast<int>(e));
    if (this->M.is_boundary(eh))
    {
      continue;
    }
    const HH h0 = this->M.halfedge_handle(eh, 0), h1 = this->M.halfedge_handle(eh, 1);
    const VH a = this->M.from_vertex_handle(h0), b = this->M.to_vertex_handle(h0);
    const VH c = this->M.to_vertex_handle(this->M.next_halfedge_handle(h0));
    const VH d = this->M.to_vertex_handle(this->M.next_halfedge_handle(h1));
    const VH quad[4] = { a, b, c, d };
    const int change[4] = { -1, -1, 1, 1 };
    int before = 0, after = 0;
    for (int k = 0; k < 4; ++k)
    {
      const int dev = static_cast<int>(this->M.valence(quad[k])) - target(quad[k]);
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
    for (const VH v : quad)
    {
      this->Touch(v);
    }
    ++this->Counts.flips;
  }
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

void Remesher::Extract()
{
  this->M.garbage_collection();
  SurfaceMesh& s = this->S;
  const size_t nv = this->M.n_vertices(), nf = this->M.n_faces();
  std::vector<int> vrow(nv), frow(nf);
  s.points.resize(nv);
  for (size_t i = 0; i < nv; ++i)
  {
    const VH v(static_cast<int>(i));
    vrow[i] = this->Row(v);
    s.points[i] = this->P(v);
  }
  s.triangles.resize(nf);
  for (size_t f = 0; f < nf; ++f)
  {
    const FH fh(static_cast<int>(f));
    frow[f] = this->M.property(this->FRow, fh);
    int k = 0;
    for (const VH w : this->M.fv_range(fh))
    {
      s.triangles[f][k++] = w.idx();
    }
  }
  const auto gather = [](std::vector<Channel>& channels, const std::vector<int>& rows) {
    for (Channel& c : channels)
    {
      const size_t m = static_cast<size_t>(c.components);
      std::vector<double> out(rows.size() * m);
      for (size_t i = 0; i < rows.size(); ++i)
      {
        std::copy_n(c.values.begin() + rows[i] * m, m, out.begin() + i * m);
      }
      c.values = std::move(out);
    }
  };
  gather(s.pointChannels, vrow);
  gather(s.cellChannels, frow);
  std::vector<std::int64_t> ids(nv);
  std::vector<char> locked(nv);
  s.unprojected.assign(nv, 0);
  for (size_t i = 0; i < nv; ++i)
  {
    ids[i] = s.ids[vrow[i]];
    locked[i] = s.locked[vrow[i]];
    s.unprojected[i] = this->Failed[vrow[i]];
  }
  s.ids = std::move(ids);
  s.locked = std::move(locked);
}
}

RemeshCounts Remesh(SurfaceMesh& mesh, const RemeshOptions& options,
  const SurfaceCallbacks& surface, const ParallelFor& parallelFor)
{
  RemeshCounts counts;
  Remesher r(mesh, options, surface, parallelFor, counts);
  if (!r.Build())
  {
    return counts;
  }
  for (int it = 0; it < options.iterations; ++it)
  {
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
