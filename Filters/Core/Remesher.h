// SurfaceTracking core, private to Remesh.cxx and RemeshMesh.cxx: the OpenMesh half-edge mesh
// the remesher works on, and the remesher's state (Remesh.h).
#ifndef SurfaceTracking_Remesher_h
#define SurfaceTracking_Remesher_h

#include "Remesh.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

namespace surftrack
{
namespace remesh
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

inline Vec3 ToEigen(const Mesh::Point& p)
{
  return Vec3(p[0], p[1], p[2]);
}

inline Mesh::Point ToOM(const Vec3& p)
{
  return Mesh::Point(p[0], p[1], p[2]);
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
  /// Marks the vertices of triangles with an angle below options.qualityAngle as touched;
  /// whether there were any.
  bool TouchBadTriangles();

private:
  Vec3 P(VH v) const { return ToEigen(this->M.point(v)); }
  int Row(VH v) const { return this->M.property(this->VRow, v); }
  bool Locked(VH v) const { return this->S.locked[static_cast<size_t>(this->Row(v))] != 0; }
  void Touch(VH v) { this->Touched[static_cast<size_t>(this->Row(v))] = 1; }
  int AppendVertexRow();
  int AppendFaceRow();
  bool OnSurface(const Vec3& mid, double length) const;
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
  // Elements deleted (by collapses) since the last garbage collection: OpenMesh's collection
  // costs a pass over every element and property, so it runs only when there is garbage.
  bool Garbage = false;
  void CollectGarbage()
  {
    if (this->Garbage)
    {
      this->M.garbage_collection();
      this->Garbage = false;
    }
  }
};
}
}

#endif
