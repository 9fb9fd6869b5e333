#include "Tracking.h"

#include "Messages.h"
#include "TemporalImageSource.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPaperSceneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkSurfaceTracker.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace surftrack_common
{
using SDDP = vtkStreamingDemandDrivenPipeline;

std::vector<double> TrackerTimeSteps(vtkSurfaceTracker* tracker, MessageLog* log)
{
  if (log)
  {
    log->Take(""); // errors from before are not this pass's
  }
  tracker->UpdateInformation();
  if (log && log->HasErrors())
  {
    throw std::runtime_error(log->Take(""));
  }
  vtkInformation* info = tracker->GetOutputInformation(0);
  if (!info->Has(SDDP::TIME_STEPS()) || info->Length(SDDP::TIME_STEPS()) == 0)
  {
    throw std::runtime_error("the field series has no time steps");
  }
  const double* t = info->Get(SDDP::TIME_STEPS());
  return { t, t + info->Length(SDDP::TIME_STEPS()) };
}

vtkPolyData* TrackTo(vtkSurfaceTracker* tracker, double t, MessageLog* log)
{
  if (log)
  {
    log->Take(""); // errors from before are not this step's
  }
  const int ok = tracker->UpdateTimeStep(t);
  std::ostringstream message;
  if (!ok || (log && log->HasErrors()))
  {
    message << "tracking failed at time " << t;
    throw std::runtime_error(log ? log->Take(message.str()) : message.str());
  }
  vtkPolyData* output = tracker->GetOutput();
  if (output->GetNumberOfPoints() == 0)
  {
    message << "nothing to track: no surface at iso value " << tracker->GetIsoValue() << " at time "
            << t;
    throw std::runtime_error(message.str());
  }
  vtkDataArray* tracked = output->GetFieldData()->GetArray("TrackedTime");
  if (!tracked || std::abs(tracked->GetTuple1(0) - t) > TimeSlack(t))
  {
    message << "tracking stopped before time " << t;
    throw std::runtime_error(message.str());
  }
  return output;
}

namespace
{
// Whether the tracker changed the mesh since the start: any split, collapse, flip or topology
// event in the per-frame counts of its field data.
bool Changed(vtkPolyData* mesh)
{
  for (const char* name :
    { "RemeshSplits", "RemeshCollapses", "RemeshFlips", "TopologyEvents", "TopologyFallbacks" })
  {
    vtkDataArray* counts = mesh->GetFieldData()->GetArray(name);
    for (vtkIdType i = 0; counts && i < counts->GetNumberOfTuples(); ++i)
    {
      if (counts->GetComponent(i, 0) != 0.0)
      {
        return true;
      }
    }
  }
  return false;
}
}

ExactError::ExactError(vtkPaperSceneSource* scene, double t0, vtkPolyData* start)
  : Scene(scene)
{
  scene->GetRigidMotion(t0, this->R0, this->C0);
  this->Material = this->Unmoved(start, nullptr);
}

vtkSmartPointer<vtkPoints> ExactError::Unmoved(vtkPolyData* mesh, vtkDataArray* displacement) const
{
  const double* R = this->R0;
  const double* c = this->C0;
  auto material = vtkSmartPointer<vtkPoints>::New();
  material->SetDataTypeToDouble();
  material->SetNumberOfPoints(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double x[3], x0[3];
    mesh->GetPoint(i, x);
    if (displacement)
    {
      for (int j = 0; j < 3; ++j)
      {
        x[j] -= displacement->GetComponent(i, j);
      }
    }
    for (int j = 0; j < 3; ++j)
    {
      x0[j] = R[0 + j] * (x[0] - c[0]) + R[3 + j] * (x[1] - c[1]) + R[6 + j] * (x[2] - c[2]);
    }
    material->SetPoint(i, x0);
  }
  return material;
}

ExactError::Distances ExactError::Measure(double t, vtkPolyData* mesh, bool addArray) const
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  // A mesh that changed (remeshing or topology change counted in its field data): each vertex's
  // start is its position less Displacement (carried, and interpolated on new vertices).
  vtkDataArray* displacement = mesh->GetPointData()->GetArray("Displacement");
  const bool remeshed = displacement && Changed(mesh);
  const vtkSmartPointer<vtkPoints> material =
    remeshed ? this->Unmoved(mesh, displacement) : this->Material;
  if (n != material->GetNumberOfPoints())
  {
    throw std::runtime_error("the tracked mesh has another number of points than at the start");
  }
  vtkNew<vtkPoints> exact;
  exact->SetDataTypeToDouble();
  this->Scene->TransformPoints(t, material, exact);
  vtkNew<vtkDoubleArray> error;
  error->SetName("ExactPositionError");
  error->SetNumberOfTuples(n);
  Distances d;
  double sum = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3], e[3];
    mesh->GetPoint(i, x);
    exact->GetPoint(i, e);
    const double distance = std::sqrt(vtkMath::Distance2BetweenPoints(x, e));
    error->SetValue(i, distance);
    sum += distance;
    d.Max = std::max(d.Max, distance);
  }
  d.Mean = n ? sum / n : 0.0;
  if (addArray)
  {
    mesh->GetPointData()->AddArray(error);
  }
  return d;
}

double ExactError::Percent(double length) const
{
  return 100.0 * length / this->Scene->GetBallRadius();
}

void UseEveryCore()
{
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE"))
  {
    vtkSMPTools::SetBackend("STDThread");
  }
}
}
