#include "SurfaceTrackerAdapter.h"

#include "vtkIdList.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkSurfaceTracker.h"

namespace surftrack
{
namespace adapter
{
TrackerOptions MakeOptions(vtkSurfaceTracker* f)
{
  TrackerOptions o;
  o.iso = f->GetIsoValue();
  o.velocity.method = static_cast<VelocityMethod>(f->GetVelocityMethod());
  o.velocity.formula = static_cast<CurvatureFormula>(f->GetCurvatureFormula());
  o.velocity.levelSetWeight = f->GetLevelSetWeight();
  o.velocity.totalVelocityWeight = f->GetTotalVelocityWeight();
  o.velocity.curvatureWeight = f->GetCurvatureWeight();
  o.velocity.singularValueThreshold = f->GetSingularValueThreshold();
  o.rigid.neighbourhoodRadius = f->GetNeighbourhoodRadius();
  o.rigid.completionThreshold = f->GetCompletionThreshold();
  o.rigid.rigidDamping = f->GetRigidDamping();
  o.band.iterations = f->GetBandFlowIterations();
  o.fairing.iterations = f->GetFairingIterations();
  o.fairing.stiffness = f->GetFairingStiffness();
  o.fairing.adaptiveStiffness = f->GetAdaptiveStiffness();
  static_assert(vtkSurfaceTracker::PROJECT_EACH_PASS == int(FairingProjection::EachPass) &&
      vtkSurfaceTracker::PROJECT_ONCE == int(FairingProjection::Once) &&
      vtkSurfaceTracker::PROJECT_NEWTON_STEP == int(FairingProjection::NewtonStep) &&
      vtkSurfaceTracker::PROJECT_LOCAL_QUADRIC == int(FairingProjection::LocalQuadric),
    "vtkSurfaceTracker::FairingProjections must match surftrack::FairingProjection");
  o.fairing.projection = static_cast<FairingProjection>(f->GetFairingProjection());
  // One property for both: every Newton projection of the step and of the fairing.
  o.fairing.projectionIterations = f->GetProjectionIterations();
  o.projection.iterations = f->GetProjectionIterations();
  o.remeshing.enabled = f->GetRemeshing();
  o.remeshing.targetEdgeLength = f->GetTargetEdgeLength();
  o.remeshing.topologyChange = f->GetTopologyChange();
  return o;
}

void SMPFor(std::size_t n, const std::function<void(std::size_t, std::size_t)>& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&](vtkIdType begin, vtkIdType end) {
    body(static_cast<std::size_t>(begin), static_cast<std::size_t>(end));
  });
}

PointQuery LocatorSearch(const std::vector<Vec3>& points)
{
  auto cloud = vtkSmartPointer<vtkPoints>::New();
  cloud->SetDataTypeToDouble();
  cloud->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t i = 0; i < points.size(); ++i)
  {
    cloud->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(cloud);
  auto locator = vtkSmartPointer<vtkStaticPointLocator>::New();
  locator->SetDataSet(data);
  locator->BuildLocator();
  auto found = vtkSmartPointer<vtkIdList>::New();
  return [data, locator, found](const Vec3& x, double radius, std::vector<int>& ids) {
    locator->FindPointsWithinRadius(radius, x.data(), found);
    ids.resize(found->GetNumberOfIds());
    for (vtkIdType k = 0; k < found->GetNumberOfIds(); ++k)
    {
      ids[k] = static_cast<int>(found->GetId(k));
    }
  };
}
}
}
