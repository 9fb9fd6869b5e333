// The remesher's import of a SurfaceMesh into OpenMesh (with the checks of its input and the
// copies that keep it manifold) and its export with every attribute gathered (Remesh.h).
#include "Remesher.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace surftrack
{
namespace remesh
{
int Remesher::AppendVertexRow()
{
  for (Channel& c : this->S.pointChannels)
  {
    c.values.resize(c.values.size() + static_cast<size_t>(c.components), 0.0);
  }
  this->S.ids.push_back(this->S.nextId);
  this->S.nextId += this->S.idStride;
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

void Remesher::Extract()
{
  this->CollectGarbage();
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
}
