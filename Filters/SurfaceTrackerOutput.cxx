#include "SurfaceTrackerOutput.h"

#include "SurfaceTrackerAdapter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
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

vtkUnsignedCharArray* AddGhosts(vtkPointData* pd, vtkIdType n)
{
  vtkNew<vtkUnsignedCharArray> ghosts;
  ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  ghosts->SetNumberOfTuples(n);
  pd->AddArray(ghosts);
  return ghosts;
}
}

void AddTrackedPoints(vtkPolyData* output, const TrackedPoints& p)
{
  const vtkIdType n = static_cast<vtkIdType>(p.n);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, p.points[i].data());
  }
  output->SetPoints(points);
  AddTrackerArrays(output, p);
}

void AddTrackerArrays(vtkPolyData* output, const TrackedPoints& p)
{
  const vtkIdType n = static_cast<vtkIdType>(p.n);
  const TrackerArrays arrays = NewTrackerArrays(output->GetPointData(), n);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const Vec3& x = p.points[i];
      const Vec3 d = x.allFinite() ? Vec3(x - p.input[i]) : Vec3::Zero();
      arrays.Velocity->SetTypedTuple(i, p.velocity[i].data());
      arrays.Displacement->SetTypedTuple(i, d.data());
      arrays.NormalSpeed->SetValue(i, p.normalSpeed[i]);
      arrays.SurfaceDistance->SetValue(i, p.surfaceDistance[i]);
      arrays.Residual->SetValue(i, p.residual[i]);
      arrays.Determinacy->SetValue(i, p.determinacy[i]);
      arrays.FairingDisplacement->SetValue(i, p.fairing[i]);
      arrays.Status->SetValue(i, static_cast<unsigned char>(p.status[i]));
    }
  });
}

void AddTrackerArrays(vtkPolyData* output, const MeshTracker& tracker, const GridField& frame,
  const std::vector<Vec3>& inputPoints)
{
  std::vector<double> normalSpeed, surfaceDistance;
  tracker.SurfaceMeasures(frame, normalSpeed, surfaceDistance, SMPFor);
  TrackedPoints p;
  p.n = tracker.Points().size();
  p.points = tracker.Points().data();
  p.input = inputPoints.data();
  p.velocity = tracker.Velocity().data();
  p.residual = tracker.Residual().data();
  p.determinacy = tracker.Determinacy().data();
  p.fairing = tracker.FairingDisplacement().data();
  p.normalSpeed = normalSpeed.data();
  p.surfaceDistance = surfaceDistance.data();
  p.status = tracker.Status().data();
  AddTrackerArrays(output, p);
}

void FillPiece(vtkPolyData* output, const PartitionTracker::Output& piece, vtkPolyData* surface)
{
  output->Initialize();
  const vtkIdType n = static_cast<vtkIdType>(piece.ids.size());
  vtkNew<vtkCellArray> polys;
  for (const auto& t : piece.triangles)
  {
    const vtkIdType ids[3] = { t[0], t[1], t[2] };
    polys->InsertNextCell(3, ids);
  }
  output->SetPolys(polys);
  if (surface)
  {
    vtkPointData* pd = output->GetPointData();
    pd->CopyAllocate(surface->GetPointData(), n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      pd->CopyData(surface->GetPointData(), static_cast<vtkIdType>(piece.ids[i]), i);
    }
    vtkCellData* cd = output->GetCellData();
    const vtkIdType m = static_cast<vtkIdType>(piece.cells.size());
    cd->CopyAllocate(surface->GetCellData(), m);
    for (vtkIdType c = 0; c < m; ++c)
    {
      cd->CopyData(surface->GetCellData(), static_cast<vtkIdType>(piece.cells[c]), c);
    }
  }
  TrackedPoints p;
  p.n = piece.ids.size();
  p.points = piece.points.data();
  p.input = piece.input.data();
  p.velocity = piece.velocity.data();
  p.residual = piece.residual.data();
  p.determinacy = piece.determinacy.data();
  p.fairing = piece.fairing.data();
  p.normalSpeed = piece.normalSpeed.data();
  p.surfaceDistance = piece.surfaceDistance.data();
  p.status = piece.status.data();
  AddTrackedPoints(output, p);
  vtkUnsignedCharArray* ghosts = AddGhosts(output->GetPointData(), n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    ghosts->SetValue(i, piece.owned[i] ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
}

void EmptyOutput(vtkPolyData* output, vtkPolyData* surface, bool ghosts)
{
  output->Initialize();
  if (surface)
  {
    output->GetPointData()->CopyAllocate(surface->GetPointData(), 0);
    output->GetCellData()->CopyAllocate(surface->GetCellData(), 0);
  }
  NewTrackerArrays(output->GetPointData(), 0);
  if (ghosts)
  {
    AddGhosts(output->GetPointData(), 0);
  }
}

void StampOutput(vtkPolyData* output, vtkInformation* outInfo, const double* trackedTime)
{
  if (trackedTime)
  {
    vtkNew<vtkDoubleArray> tracked;
    tracked->SetName("TrackedTime");
    tracked->InsertNextValue(*trackedTime);
    output->GetFieldData()->AddArray(tracked);
  }
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }
}
}
}
