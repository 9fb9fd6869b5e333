#include "SurfaceTrackerOutput.h"

#include "SurfaceTrackerAdapter.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkUnsignedCharArray.h"

namespace surftrack
{
namespace adapter
{
namespace
{
// Adds a double point array of n tuples.
vtkDoubleArray* AddArray(vtkPointData* pd, const char* name, int components, vtkIdType n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  pd->AddArray(a);
  return a;
}

// The tracker's point arrays, n tuples each.
struct TrackerArrays
{
  vtkDoubleArray* Velocity;
  vtkDoubleArray* NormalSpeed;
  vtkDoubleArray* Residual;
  vtkDoubleArray* Determinacy;
  vtkDoubleArray* SurfaceDistance;
  vtkDoubleArray* FairingDisplacement;
  vtkDoubleArray* Displacement;
  vtkUnsignedCharArray* Status;
};

TrackerArrays NewTrackerArrays(vtkPointData* pd, vtkIdType n)
{
  TrackerArrays a;
  a.Velocity = AddArray(pd, "Velocity", 3, n);
  a.NormalSpeed = AddArray(pd, "NormalSpeed", 1, n);
  a.Residual = AddArray(pd, "Residual", 1, n);
  a.Determinacy = AddArray(pd, "Determinacy", 1, n);
  a.SurfaceDistance = AddArray(pd, "SurfaceDistance", 1, n);
  a.FairingDisplacement = AddArray(pd, "FairingDisplacement", 1, n);
  a.Displacement = AddArray(pd, "Displacement", 3, n);
  vtkNew<vtkUnsignedCharArray> status;
  status->SetName("Status");
  status->SetNumberOfTuples(n);
  pd->AddArray(status);
  a.Status = status;
  return a;
}
}

void EmptyOutput(vtkPolyData* output, vtkPolyData* surface)
{
  output->Initialize();
  if (surface)
  {
    output->GetPointData()->CopyAllocate(surface->GetPointData(), 0);
    output->GetCellData()->CopyAllocate(surface->GetCellData(), 0);
  }
  NewTrackerArrays(output->GetPointData(), 0);
}

void AddTrackerArrays(vtkPolyData* output, const MeshTracker& tracker, const GridField& frame,
  const std::vector<Vec3>& inputPoints)
{
  const std::vector<Vec3>& X = tracker.Points();
  const vtkIdType n = static_cast<vtkIdType>(X.size());
  const TrackerArrays arrays = NewTrackerArrays(output->GetPointData(), n);
  std::vector<double> normalSpeed, surfaceDistance;
  tracker.SurfaceMeasures(frame, normalSpeed, surfaceDistance, SMPFor);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const Vec3 d = X[i].allFinite() ? Vec3(X[i] - inputPoints[i]) : Vec3::Zero();
      arrays.Velocity->SetTypedTuple(i, tracker.Velocity()[i].data());
      arrays.Displacement->SetTypedTuple(i, d.data());
      arrays.NormalSpeed->SetValue(i, normalSpeed[i]);
      arrays.SurfaceDistance->SetValue(i, surfaceDistance[i]);
      arrays.Residual->SetValue(i, tracker.Residual()[i]);
      arrays.Determinacy->SetValue(i, tracker.Determinacy()[i]);
      arrays.FairingDisplacement->SetValue(i, tracker.FairingDisplacement()[i]);
      arrays.Status->SetValue(i, static_cast<unsigned char>(tracker.Status()[i]));
    }
  });
}
}
}
