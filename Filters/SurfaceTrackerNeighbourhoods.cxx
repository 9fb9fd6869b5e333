#include "SurfaceTrackerNeighbourhoods.h"

#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

namespace surftrack
{
Neighbourhoods MaterialNeighbourhoods(const std::vector<Vec3>& X, double radius)
{
  // Non-finite points (kept as given) are neither samples nor fitted; the locator sees them at
  // a finite stand-in position.
  std::vector<char> covered(X.size(), 0);
  Vec3 standIn = Vec3::Zero();
  for (size_t i = 0; i < X.size(); ++i)
  {
    if (X[i].allFinite())
    {
      standIn = X[i];
      break;
    }
  }
  vtkNew<vtkPoints> all;
  all->SetDataTypeToDouble();
  all->SetNumberOfPoints(static_cast<vtkIdType>(X.size()));
  for (size_t i = 0; i < X.size(); ++i)
  {
    covered[i] = X[i].allFinite() ? 0 : 1;
    all->SetPoint(static_cast<vtkIdType>(i), (covered[i] ? standIn : X[i]).data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(all);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  std::vector<int> sampleIds;
  vtkNew<vtkIdList> ids;
  for (size_t i = 0; i < X.size(); ++i)
  {
    if (covered[i])
    {
      continue;
    }
    sampleIds.push_back(static_cast<int>(i));
    locator->FindPointsWithinRadius(0.25 * radius, X[i].data(), ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      covered[ids->GetId(k)] = 1;
    }
  }
  vtkNew<vtkPoints> samplePoints;
  samplePoints->SetDataTypeToDouble();
  for (int j : sampleIds)
  {
    samplePoints->InsertNextPoint(X[j].data());
  }
  vtkNew<vtkPolyData> sampleCloud;
  sampleCloud->SetPoints(samplePoints);
  vtkNew<vtkStaticPointLocator> sampleLocator;
  sampleLocator->SetDataSet(sampleCloud);
  sampleLocator->BuildLocator();
  std::vector<std::vector<int>> candidates(X.size());
  for (size_t i = 0; i < X.size(); ++i)
  {
    if (!X[i].allFinite() || sampleIds.empty())
    {
      continue;
    }
    sampleLocator->FindPointsWithinRadius(radius, X[i].data(), ids);
    candidates[i].reserve(ids->GetNumberOfIds());
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      candidates[i].push_back(sampleIds[ids->GetId(k)]);
    }
  }
  return MakeNeighbourhoods(X, candidates, radius);
}
}
