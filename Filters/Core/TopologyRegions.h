// SurfaceTracking core, private to Topology.cxx: the grid cut into blocks, and where on them the
// mesh and the field disagree (steps 1 and 2 of Topology.h).
#ifndef SurfaceTracking_TopologyRegions_h
#define SurfaceTracking_TopologyRegions_h

#include "Topology.h"

namespace surftrack
{
namespace topology
{
/// The grid's cells cut into blocks of size^3 cells.
struct Blocks
{
  Blocks(const GridField& f, int size)
    : Size(std::max(1, size))
    , Origin(f.Origin())
    , Spacing(f.Spacing())
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Cells[a] = f.Dimensions()[a] - 1;
      this->N[a] = (this->Cells[a] + this->Size - 1) / this->Size;
    }
  }
  std::size_t Count() const
  {
    return static_cast<std::size_t>(this->N[0]) * this->N[1] * this->N[2];
  }
  std::size_t Index(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) +
      static_cast<std::size_t>(this->N[0]) * (j + this->N[1] * k);
  }
  // The cell holding x (clamped onto the grid's last cell); false outside the grid.
  bool Cell(const Vec3& x, std::array<int, 3>& c) const
  {
    for (int a = 0; a < 3; ++a)
    {
      const double u = (x[a] - this->Origin[a]) / this->Spacing[a];
      if (!(u >= 0.0 && u <= this->Cells[a]))
      {
        return false;
      }
      c[a] = std::min(static_cast<int>(u), this->Cells[a] - 1);
    }
    return true;
  }
  // Whether the cell touches the grid's faces.
  bool BoundaryCell(const std::array<int, 3>& c) const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (c[a] <= 0 || c[a] >= this->Cells[a] - 1)
      {
        return true;
      }
    }
    return false;
  }
  // The block holding x, or -1 outside the grid.
  long Block(const Vec3& x) const
  {
    std::array<int, 3> c;
    if (!this->Cell(x, c))
    {
      return -1;
    }
    return static_cast<long>(this->Index(c[0] / this->Size, c[1] / this->Size, c[2] / this->Size));
  }

  // The grid points { i0, i1, j0, j1, k0, k1 } of the blocks where in(index) holds, a point
  // beyond them on each side (within the grid): the box a region's contour is taken on.
  template <typename In>
  std::array<int, 6> Extent(const In& in) const
  {
    std::array<int, 6> e{ { this->Cells[0], 0, this->Cells[1], 0, this->Cells[2], 0 } };
    for (int k = 0; k < this->N[2]; ++k)
      for (int j = 0; j < this->N[1]; ++j)
        for (int i = 0; i < this->N[0]; ++i)
          if (in(this->Index(i, j, k)))
          {
            const int c[3] = { i, j, k };
            for (int a = 0; a < 3; ++a)
            {
              e[2 * a] = std::min(e[2 * a], std::max(0, c[a] * this->Size - 1));
              e[2 * a + 1] =
                std::max(e[2 * a + 1], std::min(this->Cells[a], (c[a] + 1) * this->Size + 1));
            }
          }
    return e;
  }

  int Size;
  Vec3 Origin, Spacing;
  std::array<int, 3> Cells, N;
};

/// Marks the blocks where the mesh and the field disagree (step 1), counting what it found.
/// The surface cells on the grid's faces do not count as uncovered: the field's surface is cut
/// there by the grid, and a mesh may end there.
void Detect(const SurfaceMesh& m, const GridField& field, const TopologyOptions& o,
  const Blocks& blocks, const ParallelFor& parallelFor, std::vector<char>& marked,
  TopologyResult& found);

/// Part of Detect (a serial run's): marks the blocks where the connected components of the mesh
/// and those of the field's surface disagree, from the occupied cells (those within coverage of
/// a vertex). Their surface cells (corners straddling iso) reached from the cells holding a
/// vertex, over the surface as marching cubes connects it (face neighbours through a face whose
/// corners straddle iso):
///  - merges: labelled with the mesh components of the vertices they start from, breadth first;
///    where two labels meet, the field has one surface and the mesh two pieces (two balls fused
///    through a bridge thinner than the coverage, which leaves no cell uncovered);
///  - splits: in connected pieces; a mesh component with vertices on two pieces is joined where
///    the field is not (a neck pinched off by less than a cell, whose triangles are not off the
///    surface): its edges between two pieces, or to a cell on none, are marked.
void ComponentsDisagree(const SurfaceMesh& m, const GridField& field, const TopologyOptions& o,
  const Blocks& blocks, const std::vector<char>& occupied, std::vector<char>& marked,
  TopologyResult& found);

/// The blocks marked or next to a marked one (26 neighbours).
std::vector<char> Dilate(const std::vector<char>& marked, const Blocks& b);

/// Connected groups (26-connected) of the region's blocks: a label per block (-1 outside) and
/// the number of groups.
int Label(const std::vector<char>& region, const Blocks& b, std::vector<int>& label);
}
}

#endif
