// Remesh (Filters/Core/Remesh.h) on Flying Edges contours of analytic fields (a sphere, a torus,
// two fused metaballs) sampled on a 48^3 grid: the contour's slivers (min-angle 1st percentile a
// few degrees) become good triangles at the automatic target length (one cell):
//  - min-angle 1st percentile >= 20 degrees, edge length p99 / p1 <= 4, median near the target;
//  - every vertex on the surface (the grid field's level set, and the analytic surface within a
//    small fraction of a cell);
//  - idempotence: a second call changes few elements and moves the vertices little;
//  - labels (the octant, a categorical array) are never blended, and none is wrong farther than
//    one target length from its octant's border; a linear function stays within the chord error
//    of the curved surface.
#include "CoreTestUtilities.h"
#include "MeshQuality.h"
#include "Projection.h"
#include "Remesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDoubleArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <set>

using surftrack::Vec3;
using surftrack_test::Check;

namespace
{
const int N = 48;
const double Lo = -1.0, Hi = 1.0;

struct Shape
{
  const char* name;
  std::function<double(const Vec3&)> f;        // the field, surface f = 0
  std::function<double(const Vec3&)> distance; // to the analytic surface (approximate for blobs)
};

double MetaballPair(const Vec3& x)
{
  double f = 0.0;
  for (const Vec3& c : { Vec3(-0.3, 0.0, 0.0), Vec3(0.32, 0.05, 0.0) })
  {
    const double r2 = (x - c).squaredNorm() / (0.55 * 0.55);
    f += r2 < 1.0 ? std::pow(1.0 - r2, 3) : 0.0;
  }
  return 0.3 - f; // negative inside
}

// Flying Edges of f sampled on the grid, as a SurfaceMesh.
surftrack::SurfaceMesh Contour(const surftrack::GridField& field)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(N, N, N);
  image->SetOrigin(Lo, Lo, Lo);
  const double h = field.Spacing()[0];
  image->SetSpacing(h, h, h);
  vtkNew<vtkDoubleArray> values;
  values->SetName("f");
  values->SetNumberOfValues(static_cast<vtkIdType>(field.Values().size()));
  for (size_t i = 0; i < field.Values().size(); ++i)
  {
    values->SetValue(static_cast<vtkIdType>(i), field.Values()[i]);
  }
  image->GetPointData()->SetScalars(values);
  vtkNew<vtkFlyingEdges3D> fe;
  fe->SetInputData(image);
  fe->SetValue(0, 0.0);
  fe->ComputeNormalsOff();
  fe->ComputeGradientsOff();
  fe->ComputeScalarsOff();
  fe->Update();
  vtkPolyData* out = fe->GetOutput();
  surftrack::SurfaceMesh m;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    double p[3];
    out->GetPoint(i, p);
    m.points.emplace_back(p[0], p[1], p[2]);
  }
  vtkIdType n;
  const vtkIdType* ids;
  auto it = vtk::TakeSmartPointer(out->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    it->GetCurrentCell(n, ids);
    m.triangles.push_back(
      { { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) } });
  }
  return m;
}

int Octant(const Vec3& x)
{
  return (x[0] > 0.0) + 2 * (x[1] > 0.0) + 4 * (x[2] > 0.0);
}

void Run(const Shape& shape)
{
  const surftrack::GridField field = surftrack_test::SampleField(shape.f, N, Lo, Hi);
  const double h = field.MeanSpacing();
  const surftrack::SurfaceCallbacks surface = surftrack_test::LevelSetSurface(field);

  surftrack::SurfaceMesh mesh = Contour(field);
  const surftrack::MeshQuality q0 = surftrack::MeasureQuality(mesh.points, mesh.triangles);
  const size_t v0 = mesh.points.size();
  surftrack::Channel label{ "octant", 1, surftrack::ChannelMode::Nearest, {} };
  surftrack::Channel u{ "u", 1, surftrack::ChannelMode::Linear, {} };
  const Vec3 a(1.0, 2.0, -1.0);
  for (const Vec3& p : mesh.points)
  {
    label.values.push_back(Octant(p));
    u.values.push_back(a.dot(p));
  }
  mesh.pointChannels = { label, u };

  surftrack::RemeshOptions options;
  options.targetEdgeLength = surftrack::AutomaticEdgeLength(h);
  const auto t0 = std::chrono::steady_clock::now();
  const surftrack::RemeshCounts c = surftrack::Remesh(mesh, options, surface);
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const surftrack::MeshQuality q = surftrack::MeasureQuality(mesh.points, mesh.triangles);
  const double L = options.targetEdgeLength;
  std::printf("%s: Flying Edges %zu vertices, min-angle p1 %.2f deg (min %.2f), edge p99/p1 %.1f\n",
    shape.name, v0, q0.minAngleP1, q0.minAngleMin, q0.edgeP99 / q0.edgeP1);
  std::printf("  remeshed (L = 1 cell, %d iterations, %.1f ms): %zu vertices, %ld splits, %ld "
              "collapses, %ld flips, %ld projection failures\n",
    options.iterations, ms, mesh.points.size(), c.splits, c.collapses, c.flips,
    c.projectionFailures);
  std::printf("  min-angle p1 %.2f deg (min %.2f), edges p1 %.3f median %.3f p99 %.3f L, p99/p1 "
              "%.2f\n",
    q.minAngleP1, q.minAngleMin, q.edgeP1 / L, q.edgeMedian / L, q.edgeP99 / L,
    q.edgeP99 / q.edgeP1);
  Check(c.error.empty() && c.projectionFailures == 0, "remeshed without failures");
  Check(q.minAngleP1 >= 20.0, "min-angle 1st percentile >= 20 deg", q.minAngleP1, 20.0);
  Check(q.edgeP99 / q.edgeP1 <= 4.0, "edge length p99/p1 <= 4", q.edgeP99 / q.edgeP1, 4.0);
  Check(std::abs(q.edgeMedian / L - 1.0) <= 0.2, "median edge within 20 % of the target",
    q.edgeMedian / L, 1.0);

  double worstLevel = 0.0, worstDistance = 0.0, worstLinear = 0.0;
  int blended = 0, wrong = 0, wrongFar = 0;
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    const Vec3& p = mesh.points[i];
    surftrack::Jet jet;
    field.Evaluate(p, 1, jet);
    worstLevel = std::max(worstLevel, std::abs(jet.f) / jet.g.norm());
    worstDistance = std::max(worstDistance, std::abs(shape.distance(p)));
    worstLinear = std::max(worstLinear, std::abs(mesh.pointChannels[1].values[i] - a.dot(p)));
    const double l = mesh.pointChannels[0].values[i];
    blended += l != std::round(l) || l < 0.0 || l > 7.0;
    const bool isWrong = l != Octant(p);
    wrong += isWrong;
    wrongFar += isWrong && p.cwiseAbs().minCoeff() > L;
  }
  std::printf("  on the surface: grid level set %.2e cells, analytic %.2e cells; labels: %d "
              "blended, %d (%.2f %%) off their octant, %d farther than L from its border; "
              "linear function off by %.3f cells x |a|\n",
    worstLevel / h, worstDistance / h, blended, wrong, 100.0 * wrong / mesh.points.size(), wrongFar,
    worstLinear / h / a.norm());
  Check(worstLevel <= 1e-8 * h, "vertices on the grid field's level set", worstLevel / h, 1e-8);
  Check(worstDistance <= 0.02 * h, "vertices on the analytic surface", worstDistance / h, 0.02);
  Check(blended == 0, "labels never blended", blended, 0);
  Check(wrongFar == 0, "labels in their octant away from its border", wrongFar, 0);
  // A new or relaxed vertex's value is interpolated on a chord, then the vertex moves onto the
  // surface: an error of the chord's sag L^2 / (8 r) (0.025 cells on the torus' tube, r = 5
  // cells) each time, a few times per vertex.
  Check(worstLinear <= 0.15 * h * a.norm(), "a linear function within the chord error",
    worstLinear / h / a.norm(), 0.15);

  // Idempotence: a second call on the remeshed mesh changes little.
  std::map<std::int64_t, Vec3> before;
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    before[mesh.ids[i]] = mesh.points[i];
  }
  const size_t v1 = mesh.points.size();
  const surftrack::RemeshCounts c2 = surftrack::Remesh(mesh, options, surface);
  double moved = 0.0;
  size_t kept = 0;
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    const auto it = before.find(mesh.ids[i]);
    if (it != before.end())
    {
      moved += (mesh.points[i] - it->second).norm();
      ++kept;
    }
  }
  const double changed = static_cast<double>(c2.splits + c2.collapses + c2.flips) / v1;
  const surftrack::MeshQuality q2 = surftrack::MeasureQuality(mesh.points, mesh.triangles);
  std::printf("  second call: %ld splits, %ld collapses, %ld flips (%.1f %% of the vertices), "
              "%zu -> %zu vertices, kept vertices moved %.3f L on average; min-angle p1 %.2f, "
              "p99/p1 %.2f\n",
    c2.splits, c2.collapses, c2.flips, 100.0 * changed, v1, mesh.points.size(),
    moved / std::max<size_t>(kept, 1) / L, q2.minAngleP1, q2.edgeP99 / q2.edgeP1);
  Check(changed <= 0.05, "second call: at most 5 % as many operations as vertices", changed, 0.05);
  Check(moved / kept <= 0.1 * L, "second call: vertices move little", moved / kept / L, 0.1);
  Check(q2.minAngleP1 >= 20.0 && q2.edgeP99 / q2.edgeP1 <= 4.0, "second call: quality kept");
}
}

// A band of the sphere squeezed along the surface (as a neck that thins within one step): the
// quality pass (RemeshOptions::qualityAngle) relaxes the squeezed triangles and runs a second
// iteration, where one plain iteration leaves slivers; on a mesh without a bad triangle it
// changes nothing (bitwise the plain remesh).
void TestSqueezed()
{
  const auto sphere = [](const Vec3& x) { return x.norm() - 0.6; };
  const surftrack::GridField field = surftrack_test::SampleField(sphere, N, Lo, Hi);
  const surftrack::SurfaceCallbacks surface = surftrack_test::LevelSetSurface(field);
  surftrack::RemeshOptions options;
  options.targetEdgeLength = surftrack::AutomaticEdgeLength(field.MeanSpacing());
  surftrack::SurfaceMesh good = Contour(field);
  surftrack::Remesh(good, options, surface);

  surftrack::RemeshOptions plain = options, quality = options;
  plain.iterations = quality.iterations = 1;
  plain.relaxation = quality.relaxation = surftrack::Relaxation::Touched;
  quality.qualityAngle = 20.0;
  quality.maxIterations = 2;
  surftrack::SurfaceMesh a = good, b = good;
  surftrack::Remesh(a, plain, surface);
  surftrack::Remesh(b, quality, surface);
  Check(a.points == b.points && a.triangles == b.triangles,
    "no triangle below the quality angle: bitwise the plain remesh");

  surftrack::SurfaceMesh squeezed = good;
  for (Vec3& p : squeezed.points)
  {
    if (std::abs(p[2]) < 0.3)
    {
      p[2] *= 0.35; // towards the equator, then back onto the sphere
      p *= 0.6 / p.norm();
    }
  }
  const surftrack::MeshQuality q0 = surftrack::MeasureQuality(squeezed.points, squeezed.triangles);
  surftrack::SurfaceMesh c = squeezed, d = squeezed;
  const surftrack::RemeshCounts cc = surftrack::Remesh(c, plain, surface);
  const surftrack::RemeshCounts cd = surftrack::Remesh(d, quality, surface);
  const surftrack::MeshQuality qc = surftrack::MeasureQuality(c.points, c.triangles);
  const surftrack::MeshQuality qd = surftrack::MeasureQuality(d.points, d.triangles);
  std::printf("squeezed band: min-angle p1 %.2f deg (min %.2f); one plain iteration %.2f (min "
              "%.2f, %ld operations), with the quality pass %.2f (min %.2f, %ld operations)\n",
    q0.minAngleP1, q0.minAngleMin, qc.minAngleP1, qc.minAngleMin,
    cc.splits + cc.collapses + cc.flips, qd.minAngleP1, qd.minAngleMin,
    cd.splits + cd.collapses + cd.flips);
  Check(qc.minAngleP1 < 20.0, "the squeeze is beyond one plain iteration", qc.minAngleP1, 20.0);
  Check(qd.minAngleP1 >= 20.0, "the quality pass mends it: min-angle p1 >= 20 deg", qd.minAngleP1,
    20.0);
}

int main()
{
  TestSqueezed();
  const Shape sphere{ "sphere", [](const Vec3& x) { return x.norm() - 0.6; },
    [](const Vec3& x) { return x.norm() - 0.6; } };
  const auto torus = [](const Vec3& x) {
    const double rho = std::hypot(x[0], x[1]) - 0.55;
    return std::hypot(rho, x[2]) - 0.22;
  };
  const Shape ring{ "torus", torus, torus };
  // The blobs' field is not a distance: |f| / |grad f| is its first-order distance.
  const Shape blobs{ "two fused metaballs", MetaballPair, [](const Vec3& x) {
                      const double e = 1e-6;
                      Vec3 g;
                      for (int k = 0; k < 3; ++k)
                      {
                        Vec3 d = Vec3::Zero();
                        d[k] = e;
                        g[k] = (MetaballPair(x + d) - MetaballPair(x - d)) / (2 * e);
                      }
                      return MetaballPair(x) / g.norm();
                    } };
  for (const Shape& s : { sphere, ring, blobs })
  {
    Run(s);
  }
  return surftrack_test::Finish("TestRemeshQuality");
}
