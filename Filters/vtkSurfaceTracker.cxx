#include "vtkSurfaceTracker.h"

#include "vtkArrayDispatch.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTriangleFilter.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include "MeshTracker.h"
#include "SurfaceTrackerAdapter.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace
{
using surftrack::GridField;
using surftrack::Vec3;
using surftrack::adapter::SMPFor;

// The public enums are the core's.
template <typename Core>
constexpr bool Same(int value, Core core)
{
  return value == static_cast<int>(core);
}
static_assert(Same(vtkSurfaceTracker::NORMAL_VELOCITY, surftrack::VelocityMethod::Normal) &&
    Same(vtkSurfaceTracker::TOTAL_VELOCITY, surftrack::VelocityMethod::TotalVelocity) &&
    Same(vtkSurfaceTracker::CURVATURE_INVARIANCE, surftrack::VelocityMethod::CurvatureInvariance) &&
    Same(vtkSurfaceTracker::RIGID_COMPLETION, surftrack::VelocityMethod::RigidCompletion),
  "vtkSurfaceTracker::VelocityMethods must match surftrack::VelocityMethod");
static_assert(Same(vtkSurfaceTracker::KANATANI, surftrack::CurvatureFormula::Kanatani) &&
    Same(vtkSurfaceTracker::BELYAEV, surftrack::CurvatureFormula::Belyaev),
  "vtkSurfaceTracker::CurvatureFormulas must match surftrack::CurvatureFormula");
static_assert(Same(vtkSurfaceTracker::TRACKED, surftrack::VertexStatus::Tracked) &&
    Same(vtkSurfaceTracker::OUTSIDE_GRID, surftrack::VertexStatus::OutsideGrid) &&
    Same(vtkSurfaceTracker::DEGENERATE, surftrack::VertexStatus::Degenerate) &&
    Same(vtkSurfaceTracker::UNDETERMINED, surftrack::VertexStatus::Undetermined),
  "vtkSurfaceTracker::VertexStatus must match surftrack::VertexStatus");

// Copies component 0 of any numeric array into doubles; counts non-finite values.
struct CopyToDouble
{
  std::vector<double>& Out;
  vtkIdType NonFinite = 0;
  template <typename ArrayT>
  void operator()(ArrayT* array)
  {
    const auto range = vtk::DataArrayTupleRange(array);
    this->Out.resize(range.size());
    vtkIdType bad = 0;
    vtkIdType i = 0;
    for (const auto tuple : range)
    {
      const double v = static_cast<double>(tuple[0]);
      bad += std::isfinite(v) ? 0 : 1;
      this->Out[i++] = v;
    }
    this->NonFinite = bad;
  }
};

// Largest algorithm modification time upstream of (and including) alg.
vtkMTimeType UpstreamMTime(vtkAlgorithm* alg)
{
  if (!alg)
  {
    return 0;
  }
  vtkMTimeType m = alg->GetMTime();
  for (int port = 0; port < alg->GetNumberOfInputPorts(); ++port)
  {
    for (int c = 0; c < alg->GetNumberOfInputConnections(port); ++c)
    {
      m = std::max(m, UpstreamMTime(alg->GetInputAlgorithm(port, c)));
    }
  }
  return m;
}
}

struct vtkSurfaceTracker::Internals
{
  std::vector<double> TimeSteps; // of the field input; empty when it is not temporal
  int StartIndex = 0;
  int TargetIndex = 0;    // frame the current request ends at
  int RequestedIndex = 0; // frame asked of the input in this pass
  bool Continuing = false;
  vtkMTimeType CacheKey = 0;

  GridField Frame;                        // the field at CachedIndex
  surftrack::MeshTracker Tracker;         // the mesh at CachedIndex
  vtkSmartPointer<vtkPolyData> Structure; // initial mesh: cells and input arrays
  std::vector<Vec3> InputPoints;          // positions as given, for Displacement
  double TrackedTime = 0.0;
  bool Stopped = false; // tracking cannot go on (bad frame); the mesh stays where it is

  double TimeOf(int index) const { return this->TimeSteps.empty() ? 0.0 : this->TimeSteps[index]; }
  int LastIndex() const { return std::max(0, static_cast<int>(this->TimeSteps.size()) - 1); }
};

vtkStandardNewMacro(vtkSurfaceTracker);

//------------------------------------------------------------------------------
vtkSurfaceTracker::vtkSurfaceTracker()
  : Internal(new Internals)
{
  const surftrack::TrackerOptions defaults;
  this->IsoValue = defaults.iso;
  this->VelocityMethod = static_cast<int>(defaults.velocity.method);
  this->CurvatureFormula = static_cast<int>(defaults.velocity.formula);
  this->LevelSetWeight = defaults.velocity.levelSetWeight;
  this->TotalVelocityWeight = defaults.velocity.totalVelocityWeight;
  this->CurvatureWeight = defaults.velocity.curvatureWeight;
  this->SingularValueThreshold = defaults.velocity.singularValueThreshold;
  this->NeighbourhoodRadius = defaults.rigid.neighbourhoodRadius;
  this->CompletionThreshold = defaults.rigid.completionThreshold;
  this->RigidDamping = defaults.rigid.rigidDamping;
  this->FairingIterations = defaults.fairing.iterations;
  this->FairingStiffness = defaults.fairing.stiffness;
  this->AdaptiveStiffness = defaults.fairing.adaptiveStiffness;
  this->ProjectionIterations = defaults.projection.iterations; // also the fairing's
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

vtkSurfaceTracker::~vtkSurfaceTracker() = default;

//------------------------------------------------------------------------------
void vtkSurfaceTracker::SetSurfaceConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSurfaceTracker::SetSurfaceData(vtkDataObject* surface)
{
  this->SetInputDataInternal(1, surface);
}

void vtkSurfaceTracker::ResetCache()
{
  this->CachedIndex = -1;
  this->Internal->Continuing = false;
  this->Modified();
}

double vtkSurfaceTracker::GetLengthScale() const
{
  return this->CachedIndex < 0 ? 0.0 : this->Internal->Tracker.LengthScale();
}

//------------------------------------------------------------------------------
int vtkSurfaceTracker::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkSurfaceTracker::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  Internals& in = *this->Internal;
  in.TimeSteps.clear();
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const int n = inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    const double* t = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    in.TimeSteps.assign(t, t + n);
  }
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  if (in.TimeSteps.empty())
  {
    in.StartIndex = 0;
    return 1;
  }
  // First time step at or after StartTime (the last one if StartTime is beyond them all).
  in.StartIndex = in.LastIndex();
  for (int k = 0; k < static_cast<int>(in.TimeSteps.size()); ++k)
  {
    if (in.TimeSteps[k] >= this->StartTime)
    {
      in.StartIndex = k;
      break;
    }
  }
  const std::vector<double> steps(in.TimeSteps.begin() + in.StartIndex, in.TimeSteps.end());
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), static_cast<int>(steps.size()));
  const double range[2] = { steps.front(), steps.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSurfaceTracker::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);

  if (!in.Continuing)
  {
    // A new request: where does it end, and is the cache still good?
    const vtkMTimeType key = std::max(this->GetMTime(),
      std::max(UpstreamMTime(this->GetInputAlgorithm(0, 0)),
        this->GetNumberOfInputConnections(1) ? UpstreamMTime(this->GetInputAlgorithm(1, 0)) : 0));
    if (key != in.CacheKey)
    {
      this->CachedIndex = -1;
      in.CacheKey = key;
    }
    in.TargetIndex = in.StartIndex;
    if (!in.TimeSteps.empty() && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      // The last time step at or before t (with a little slack for round-off).
      const double slack = 1e-9 * (std::abs(t) + 1.0);
      for (int k = in.StartIndex; k <= in.LastIndex() && in.TimeSteps[k] <= t + slack; ++k)
      {
        in.TargetIndex = k;
      }
    }
    if (this->CachedIndex > in.TargetIndex)
    {
      this->CachedIndex = -1;
    }
  }

  if (this->CachedIndex < 0)
  {
    in.RequestedIndex = in.StartIndex;
  }
  else if (this->CachedIndex < in.TargetIndex && !in.Stopped)
  {
    in.RequestedIndex = this->CachedIndex + 1;
  }
  else
  {
    in.RequestedIndex = this->CachedIndex;
  }
  if (!in.TimeSteps.empty())
  {
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), in.TimeOf(in.RequestedIndex));
    if (this->GetNumberOfInputConnections(1))
    {
      inputVector[1]->GetInformationObject(0)->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), in.TimeOf(in.StartIndex));
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
// The field of one frame, or an empty field with an error message.
GridField FrameField(
  vtkImageData* image, vtkDataArray* scalars, std::string& error, vtkIdType& nonFinite)
{
  nonFinite = 0;
  if (!image || !scalars)
  {
    error = "the field input has no point scalars to track (set the array with "
            "SetInputArrayToProcess, or make one active)";
    return {};
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    error = std::string("the field array '") + (scalars->GetName() ? scalars->GetName() : "") +
      "' has " + std::to_string(scalars->GetNumberOfComponents()) + " components; it needs 1";
    return {};
  }
  vtkMatrix3x3* dir = image->GetDirectionMatrix();
  if (dir && !dir->IsIdentity())
  {
    error = "oriented images (non-identity direction matrix) are not supported";
    return {};
  }
  int dims[3];
  image->GetDimensions(dims);
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] < surftrack::StencilSize)
    {
      error = "the field grid needs at least 6 points along each axis";
      return {};
    }
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    error = std::string("the field array '") + (scalars->GetName() ? scalars->GetName() : "") +
      "' has " + std::to_string(scalars->GetNumberOfTuples()) + " values for " +
      std::to_string(image->GetNumberOfPoints()) + " grid points (point scalars are needed)";
    return {};
  }
  std::vector<double> values;
  CopyToDouble copy{ values };
  if (!vtkArrayDispatch::Dispatch::Execute(scalars, copy))
  {
    copy(scalars);
  }
  nonFinite = copy.NonFinite;
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  const int* ext = image->GetExtent();
  Vec3 o(origin[0] + ext[0] * spacing[0], origin[1] + ext[2] * spacing[1],
    origin[2] + ext[4] * spacing[2]);
  if (!(spacing[0] > 0 && spacing[1] > 0 && spacing[2] > 0))
  {
    error = "the field grid needs positive spacing";
    return {};
  }
  return GridField(
    { dims[0], dims[1], dims[2] }, o, Vec3(spacing[0], spacing[1], spacing[2]), std::move(values));
}

// Triangles of a polydata (after triangulation); false with a message if there are none.
bool TriangleMesh(vtkPolyData* mesh, std::vector<Vec3>& points,
  std::vector<std::array<int, 3>>& triangles, vtkIdType& dropped)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  points.resize(np);
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    points[i] = Vec3(p[0], p[1], p[2]);
  }
  triangles.clear();
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts;
  const vtkIdType* ids;
  dropped = 0;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (npts != 3)
    {
      continue;
    }
    if (std::any_of(ids, ids + 3, [&](vtkIdType id) { return id < 0 || id >= np; }))
    {
      ++dropped;
      continue;
    }
    triangles.push_back(
      { static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2]) });
  }
  return !triangles.empty();
}

// The mesh without the triangles that use non-finite points, and without unused points.
vtkSmartPointer<vtkPolyData> WithoutNonFinitePoints(vtkPolyData* mesh)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  std::vector<bool> finite(np);
  bool all = true;
  for (vtkIdType i = 0; i < np; ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    finite[i] = std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
    all = all && finite[i];
  }
  if (all)
  {
    return mesh;
  }
  vtkNew<vtkCellArray> kept;
  vtkIdType npts;
  const vtkIdType* ids;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids);)
  {
    if (std::all_of(ids, ids + npts, [&](vtkIdType id) { return finite[id]; }))
    {
      kept->InsertNextCell(npts, ids);
    }
  }
  vtkNew<vtkPolyData> filtered;
  filtered->SetPoints(mesh->GetPoints());
  filtered->GetPointData()->PassData(mesh->GetPointData());
  filtered->SetPolys(kept);
  vtkNew<vtkCleanPolyData> clean; // drops the unused points, merges nothing
  clean->SetInputData(filtered);
  clean->PointMergingOff();
  clean->Update();
  return clean->GetOutput();
}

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

TrackerArrays AddTrackerArrays(vtkPointData* pd, vtkIdType n)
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

// An empty output that still has every array a user filters on: the surface input's point and
// cell arrays and the tracker's own, with no tuples.
void EmptyOutput(vtkPolyData* output, vtkPolyData* surface)
{
  output->Initialize();
  if (surface)
  {
    output->GetPointData()->CopyAllocate(surface->GetPointData(), 0);
    output->GetCellData()->CopyAllocate(surface->GetCellData(), 0);
  }
  AddTrackerArrays(output->GetPointData(), 0);
}
}

//------------------------------------------------------------------------------
int vtkSurfaceTracker::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* surface =
    this->GetNumberOfInputConnections(1) ? vtkPolyData::GetData(inputVector[1], 0) : nullptr;

  auto finish = [&]() {
    in.Continuing = false;
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  };
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    this->CachedIndex = -1;
    in.CacheKey = 0; // try again on the next request
    finish();
    output->Initialize();
    return 0;
  };

  if (!std::isfinite(this->IsoValue))
  {
    return fail("the iso value is not finite");
  }
  vtkDataArray* scalars = image ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
  std::string error;
  vtkIdType nonFinite = 0;
  GridField frame = FrameField(image, scalars, error, nonFinite);
  if (frame.Empty())
  {
    return fail(error.empty() ? "no field input" : error);
  }
  if (nonFinite > 0)
  {
    vtkWarningMacro(<< nonFinite << " non-finite field values at time "
                    << in.TimeOf(in.RequestedIndex)
                    << "; vertices whose stencil touches them stop (Status DEGENERATE)");
  }

  const surftrack::TrackerOptions options = surftrack::adapter::MakeOptions(this);

  if (this->CachedIndex < 0)
  {
    // Start: the initial mesh, projected onto the surface of the start frame.
    vtkSmartPointer<vtkPolyData> mesh;
    if (surface)
    {
      if (surface->GetNumberOfPoints() == 0 || surface->GetNumberOfCells() == 0)
      {
        vtkWarningMacro("the surface input is empty: the output is empty");
        finish();
        EmptyOutput(output, surface);
        return 1;
      }
      const bool polygons =
        surface->GetNumberOfPolys() > 0 && surface->GetPolys()->IsHomogeneous() != 3;
      const bool onlyTriangles = surface->GetNumberOfVerts() == 0 &&
        surface->GetNumberOfLines() == 0 && surface->GetNumberOfStrips() == 0 && !polygons;
      if (onlyTriangles)
      {
        mesh = surface;
      }
      else
      {
        if (surface->GetNumberOfVerts() || surface->GetNumberOfLines())
        {
          vtkWarningMacro("the surface input has vertex or line cells: they are dropped");
        }
        if (surface->GetNumberOfStrips() || polygons)
        {
          vtkWarningMacro("the surface input has polygons or strips: they are triangulated");
        }
        vtkNew<vtkTriangleFilter> tri;
        tri->SetInputData(surface);
        tri->PassVertsOff();
        tri->PassLinesOff();
        tri->Update();
        mesh = tri->GetOutput();
      }
    }
    else
    {
      vtkNew<vtkImageData> copy;
      copy->ShallowCopy(image);
      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetInputData(copy);
      contour->SetInputArrayToProcess(
        0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, scalars->GetName());
      contour->SetValue(0, this->IsoValue);
      contour->ComputeNormalsOff();
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOff();
      contour->Update();
      mesh = WithoutNonFinitePoints(contour->GetOutput());
      if (mesh->GetNumberOfPoints() != contour->GetOutput()->GetNumberOfPoints())
      {
        vtkWarningMacro("the contour of the first frame crosses non-finite field values: its "
                        "triangles there are dropped");
      }
    }
    std::vector<Vec3> points;
    std::vector<std::array<int, 3>> triangles;
    vtkIdType dropped = 0;
    const bool hasTriangles = TriangleMesh(mesh, points, triangles, dropped);
    if (dropped > 0)
    {
      vtkWarningMacro(<< dropped
                      << " triangles of the surface input refer to points that do not "
                         "exist: they are ignored");
    }
    if (!hasTriangles)
    {
      vtkWarningMacro(<< (surface ? "the surface input has no triangles"
                                  : "the first frame has no surface at the iso value")
                      << ": the output is empty");
      finish();
      EmptyOutput(output, surface);
      return 1;
    }
    in.Structure = vtkSmartPointer<vtkPolyData>::New();
    in.Structure->CopyStructure(mesh);
    in.Structure->GetPointData()->PassData(mesh->GetPointData());
    in.Structure->GetCellData()->PassData(mesh->GetCellData());
    in.InputPoints = points;
    const auto nonFinitePoints =
      std::count_if(points.begin(), points.end(), [](const Vec3& x) { return !x.allFinite(); });
    if (nonFinitePoints > 0)
    {
      vtkWarningMacro(<< nonFinitePoints
                      << " points of the surface input have non-finite "
                         "coordinates: they stay as given (Status DEGENERATE)");
    }
    if (surface)
    {
      double range[2];
      scalars->GetFiniteRange(range, 0);
      if (!(this->IsoValue >= range[0] && this->IsoValue <= range[1]))
      {
        vtkWarningMacro(<< "the iso value " << this->IsoValue << " is outside the range ["
                        << range[0] << ", " << range[1] << "] of the field at time "
                        << in.TimeOf(in.RequestedIndex)
                        << ": there is no surface to track; vertices that cannot reach one stay "
                           "as given (Status DEGENERATE)");
      }
    }
    in.Tracker.Start(frame, std::move(points), std::move(triangles), options, SMPFor,
      surftrack::adapter::LocatorSearch);
    in.Frame = std::move(frame);
    in.Stopped = false;
    this->CachedIndex = in.RequestedIndex;
    in.TrackedTime = in.TimeOf(this->CachedIndex);
    if (in.TimeSteps.size() < 2)
    {
      vtkWarningMacro("the field has a single time step: the output is the initial mesh");
    }
  }
  else if (in.RequestedIndex == this->CachedIndex + 1)
  {
    const double dt = in.TimeOf(in.RequestedIndex) - in.TimeOf(this->CachedIndex);
    if (!frame.SameGeometry(in.Frame))
    {
      vtkErrorMacro(<< "the frame at time " << in.TimeOf(in.RequestedIndex)
                    << " has a grid (dimensions, origin or spacing) different from the previous "
                       "frame: tracking stops at time "
                    << in.TrackedTime);
      in.Stopped = true;
    }
    else if (!(dt > 0.0))
    {
      vtkErrorMacro(<< "time steps must increase (" << in.TimeOf(this->CachedIndex) << " then "
                    << in.TimeOf(in.RequestedIndex) << "): tracking stops at time "
                    << in.TrackedTime);
      in.Stopped = true;
    }
    else
    {
      in.Tracker.Step(in.Frame, frame, dt, SMPFor);
      in.Frame = std::move(frame);
      this->CachedIndex = in.RequestedIndex;
      in.TrackedTime = in.TimeOf(this->CachedIndex);
    }
  }

  const int total = std::max(1, in.TargetIndex - in.StartIndex);
  this->UpdateProgress(static_cast<double>(this->CachedIndex - in.StartIndex) / total);
  if (this->CachedIndex < in.TargetIndex && !in.Stopped && !this->GetAbortExecute())
  {
    in.Continuing = true;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  finish();

  // The output: the initial structure and arrays, at the tracked positions, with our arrays.
  const auto& X = in.Tracker.Points();
  const vtkIdType n = static_cast<vtkIdType>(X.size());
  output->CopyStructure(in.Structure);
  output->GetPointData()->PassData(in.Structure->GetPointData());
  output->GetCellData()->PassData(in.Structure->GetCellData());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, X[i].data());
  }
  output->SetPoints(points);

  const TrackerArrays arrays = AddTrackerArrays(output->GetPointData(), n);

  const auto& V = in.Tracker.Velocity();
  const auto& S = in.Tracker.Status();
  std::vector<double> normalSpeed, surfaceDistance;
  in.Tracker.SurfaceMeasures(in.Frame, normalSpeed, surfaceDistance, SMPFor);
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType i = begin; i < end; ++i)
    {
      const Vec3 d = X[i].allFinite() ? Vec3(X[i] - in.InputPoints[i]) : Vec3::Zero();
      arrays.Velocity->SetTypedTuple(i, V[i].data());
      arrays.Displacement->SetTypedTuple(i, d.data());
      arrays.NormalSpeed->SetValue(i, normalSpeed[i]);
      arrays.SurfaceDistance->SetValue(i, surfaceDistance[i]);
      arrays.Residual->SetValue(i, in.Tracker.Residual()[i]);
      arrays.Determinacy->SetValue(i, in.Tracker.Determinacy()[i]);
      arrays.FairingDisplacement->SetValue(i, in.Tracker.FairingDisplacement()[i]);
      arrays.Status->SetValue(i, static_cast<unsigned char>(S[i]));
    }
  });

  vtkNew<vtkDoubleArray> tracked;
  tracked->SetName("TrackedTime");
  tracked->InsertNextValue(in.TrackedTime);
  output->GetFieldData()->AddArray(tracked);
  if (outputVector->GetInformationObject(0)->Has(
        vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(),
      outputVector->GetInformationObject(0)->Get(
        vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
  }
  return 1;
}

//------------------------------------------------------------------------------
namespace
{
const char* const VelocityMethodNames[][2] = { { "normal", "normal velocity" },
  { "total", "total velocity" }, { "curvature", "curvature invariance" },
  { "rigid", "rigid completion" } };
}

const char* vtkSurfaceTracker::GetVelocityMethodName(int method)
{
  return method >= NORMAL_VELOCITY && method <= RIGID_COMPLETION ? VelocityMethodNames[method][0]
                                                                 : nullptr;
}

const char* vtkSurfaceTracker::GetVelocityMethodTitle(int method)
{
  return method >= NORMAL_VELOCITY && method <= RIGID_COMPLETION ? VelocityMethodNames[method][1]
                                                                 : nullptr;
}

int vtkSurfaceTracker::GetVelocityMethodFromName(const char* name)
{
  for (int m = NORMAL_VELOCITY; name && m <= RIGID_COMPLETION; ++m)
  {
    if (std::strcmp(name, VelocityMethodNames[m][0]) == 0)
    {
      return m;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
void vtkSurfaceTracker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "VelocityMethod: " << this->VelocityMethod << "\n";
  os << indent << "CurvatureFormula: " << this->CurvatureFormula << "\n";
  os << indent << "LevelSetWeight: " << this->LevelSetWeight << "\n";
  os << indent << "TotalVelocityWeight: " << this->TotalVelocityWeight << "\n";
  os << indent << "CurvatureWeight: " << this->CurvatureWeight << "\n";
  os << indent << "SingularValueThreshold: " << this->SingularValueThreshold << "\n";
  os << indent << "FairingIterations: " << this->FairingIterations << "\n";
  os << indent << "FairingStiffness: " << this->FairingStiffness << "\n";
  os << indent << "AdaptiveStiffness: " << this->AdaptiveStiffness << "\n";
  os << indent << "ProjectionIterations: " << this->ProjectionIterations << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  os << indent << "NeighbourhoodRadius: " << this->NeighbourhoodRadius << "\n";
  os << indent << "CompletionThreshold: " << this->CompletionThreshold << "\n";
  os << indent << "RigidDamping: " << this->RigidDamping << "\n";
  os << indent << "CachedTimeIndex: " << this->CachedIndex << "\n";
}
