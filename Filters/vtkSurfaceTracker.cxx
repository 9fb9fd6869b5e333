#include "vtkSurfaceTracker.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include "MeshTracker.h"
#include "SurfaceTrackerAdapter.h"
#include "SurfaceTrackerInput.h"
#include "SurfaceTrackerOutput.h"
#include "SurfaceTrackerParallel.h"
#include "SurfaceTrackerRemeshing.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using surftrack::GridField;
using surftrack::Vec3;
using surftrack::adapter::AnyProcess;
using surftrack::adapter::SMPFor;
using surftrack::adapter::StampOutput;
using surftrack::adapter::WholeRequest;

// The public enums are the core's.
template <typename Core>
constexpr bool Same(int value, Core core)
{
  return value == static_cast<int>(core);
}
static_assert(Same(vtkSurfaceTracker::NORMAL_VELOCITY, surftrack::VelocityMethod::Normal) &&
    Same(vtkSurfaceTracker::TOTAL_VELOCITY, surftrack::VelocityMethod::TotalVelocity) &&
    Same(vtkSurfaceTracker::CURVATURE_INVARIANCE, surftrack::VelocityMethod::CurvatureInvariance) &&
    Same(vtkSurfaceTracker::RIGID_COMPLETION, surftrack::VelocityMethod::RigidCompletion) &&
    Same(vtkSurfaceTracker::BAND_FLOW, surftrack::VelocityMethod::BandFlow),
  "vtkSurfaceTracker::VelocityMethods must match surftrack::VelocityMethod");
static_assert(Same(vtkSurfaceTracker::KANATANI, surftrack::CurvatureFormula::Kanatani) &&
    Same(vtkSurfaceTracker::BELYAEV, surftrack::CurvatureFormula::Belyaev),
  "vtkSurfaceTracker::CurvatureFormulas must match surftrack::CurvatureFormula");
static_assert(Same(vtkSurfaceTracker::TRACKED, surftrack::VertexStatus::Tracked) &&
    Same(vtkSurfaceTracker::OUTSIDE_GRID, surftrack::VertexStatus::OutsideGrid) &&
    Same(vtkSurfaceTracker::DEGENERATE, surftrack::VertexStatus::Degenerate) &&
    Same(vtkSurfaceTracker::UNDETERMINED, surftrack::VertexStatus::Undetermined),
  "vtkSurfaceTracker::VertexStatus must match surftrack::VertexStatus");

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

  GridField Frame; // the field at CachedIndex
  // The field of this pass (RequestedIndex). Once a step is taken it holds the frame before, whose
  // memory the next frame's copy reuses (fresh pages for a whole grid cost more than the copy
  // itself): the tracker keeps two frames' memory between requests, as every step needs.
  GridField Next;
  surftrack::MeshTracker Tracker;         // the mesh at CachedIndex
  vtkSmartPointer<vtkPolyData> Structure; // initial mesh: cells and input arrays
  std::vector<Vec3> InputPoints;          // positions as given, for Displacement
  double TrackedTime = 0.0;
  bool Stopped = false; // tracking cannot go on (bad frame); the mesh stays where it is
  // The output piece of this request. With several pieces, piece 0 gathers the whole field and
  // tracks the whole mesh; the other pieces are empty (docs/PARALLEL.md).
  int Piece = 0;
  int NumberOfPieces = 1;
  int WarnedPieces = 1; // the number of pieces the gathering was last reported for
  // A distributed request: one process per piece, each tracks the vertices in its piece.
  vtkMultiProcessController* Controller = nullptr;
  std::unique_ptr<surftrack::adapter::DistributedRun> Run; // its state (null: not distributed)
  bool EmptyPiece() const
  {
    return this->NumberOfPieces > 1 && this->Piece != 0 && !this->Controller;
  }
  // Remeshing: how the input's arrays ride in the core, and what changed at each tracked frame.
  surftrack::adapter::CarriedArrays Carried;
  std::vector<surftrack::MeshChanges> Changes;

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
  this->BandFlowIterations = defaults.band.iterations;
  this->FairingIterations = defaults.fairing.iterations;
  this->FairingStiffness = defaults.fairing.stiffness;
  this->AdaptiveStiffness = defaults.fairing.adaptiveStiffness;
  this->FairingProjection = static_cast<int>(defaults.fairing.projection);
  this->ProjectionIterations = defaults.projection.iterations; // also the fairing's
  this->Remeshing = defaults.remeshing.enabled;
  this->TargetEdgeLength = defaults.remeshing.targetEdgeLength;
  this->TopologyChange = defaults.remeshing.topologyChange;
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
  this->Internal->Frame = GridField();
  this->Internal->Next = GridField();
  this->Modified();
}

double vtkSurfaceTracker::GetLengthScale() const
{
  const Internals& in = *this->Internal;
  return this->CachedIndex < 0 ? 0.0
    : in.Run                   ? in.Run->Tracker().LengthScale()
                               : in.Tracker.LengthScale();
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

const surftrack::adapter::DistributedRun* vtkSurfaceTracker::Distributed() const
{
  return this->Internal->Run.get();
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
  vtkInformation* surfaceInfo =
    this->GetNumberOfInputConnections(1) ? inputVector[1]->GetInformationObject(0) : nullptr;

  if (!in.Continuing)
  {
    const bool pieces = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
    in.NumberOfPieces =
      pieces ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) : 1;
    in.Piece = outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      ? outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
      : 0;
    in.Controller = surftrack::adapter::PieceController(in.Piece, in.NumberOfPieces);
    if (static_cast<bool>(in.Controller) != static_cast<bool>(in.Run))
    {
      this->CachedIndex = -1; // distributed and not keep different states
    }
  }
  // Every piece asks for the whole surface (the other pieces only for its arrays, so that their
  // empty outputs have the same arrays as piece 0's).
  if (surfaceInfo)
  {
    WholeRequest(surfaceInfo);
  }
  if (in.EmptyPiece())
  {
    // Nothing to track here: one pass at the requested time, on this piece of the field, and
    // the tracking state (piece 0's, when the pieces run in one process) is left alone.
    if (!in.TimeSteps.empty() && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
    {
      inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
        outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()));
    }
    return 1;
  }
  // The whole grid (piece 0 of 1, no ghosts), or this process's piece with ghost levels.
  surftrack::adapter::FieldRequest(inInfo, in.Controller ? in.Piece : -1, in.NumberOfPieces);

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
    if (surfaceInfo)
    {
      surfaceInfo->Set(
        vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), in.TimeOf(in.StartIndex));
    }
  }
  return 1;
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

  if (in.EmptyPiece())
  {
    // Piece 0 tracks the whole mesh (the warning is its); this piece is empty, with its arrays.
    surftrack::adapter::EmptyOutput(output, surface);
    finish();
    StampOutput(output, outputVector->GetInformationObject(0), nullptr);
    return 1;
  }
  if (!std::isfinite(this->IsoValue))
  {
    return fail("the iso value is not finite");
  }
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const std::string partial =
    in.Controller ? std::string() : surftrack::adapter::MissingExtent(image, inInfo);
  if (!partial.empty())
  {
    return fail(partial);
  }
  vtkDataArray* scalars = image ? this->GetInputArrayToProcess(0, inputVector) : nullptr;
  if (image && !scalars)
  {
    vtkInformation* asked = this->GetInputArrayInformation(0);
    const std::string missing = surftrack::adapter::MissingArray(image,
      asked && asked->Has(vtkDataObject::FIELD_NAME()) ? asked->Get(vtkDataObject::FIELD_NAME())
                                                       : nullptr);
    if (!missing.empty())
    {
      return fail(missing);
    }
  }
  std::string error;
  vtkIdType nonFinite = 0;
  const int* whole = in.Controller && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT())
    ? inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT())
    : nullptr;
  in.Next = surftrack::adapter::FrameField(
    image, scalars, error, nonFinite, whole, in.Next.ReleaseValues());
  if (in.Controller && AnyProcess(in.Controller, in.Next.Empty() || !whole))
  {
    // Every process stops together.
    return fail(error.empty() ? "distributed tracking: another process's piece of the field is "
                                "unusable (see its error)"
                              : error);
  }
  if (in.Next.Empty())
  {
    return fail(error.empty() ? "no field input" : error);
  }
  if (in.Run)
  {
    in.Next.SetMissCounter(in.Run->MissCounter());
  }
  if (nonFinite > 0)
  {
    vtkWarningMacro(<< nonFinite << " non-finite field values at time "
                    << in.TimeOf(in.RequestedIndex)
                    << "; vertices whose stencil touches them stop (Status DEGENERATE)");
  }

  if (this->CachedIndex < 0)
  {
    if (!this->StartTracking(image, scalars, surface))
    {
      finish();
      surftrack::adapter::EmptyOutput(output, surface, static_cast<bool>(in.Run));
      return 1;
    }
  }
  else if (in.RequestedIndex == this->CachedIndex + 1)
  {
    this->AdvanceTracking();
  }

  const int total = std::max(1, in.TargetIndex - in.StartIndex);
  this->UpdateProgress(static_cast<double>(this->CachedIndex - in.StartIndex) / total);
  const bool abort = in.Controller ? AnyProcess(in.Controller, this->GetAbortExecute() != 0)
                                   : this->GetAbortExecute() != 0;
  if (this->CachedIndex < in.TargetIndex && !in.Stopped && !abort)
  {
    in.Continuing = true;
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  finish();
  if (in.NumberOfPieces > 1 && !in.Controller && in.WarnedPieces != in.NumberOfPieces)
  {
    // Said once per tracking run and number of pieces.
    vtkWarningMacro(<< "the output is asked for in " << in.NumberOfPieces
                    << " pieces, and distributed tracking does not support this configuration"
                    << ": piece 0 reads the whole field and tracks the whole mesh, the other "
                       "pieces are empty (docs/PARALLEL.md)");
    in.WarnedPieces = in.NumberOfPieces;
  }
  this->FillOutput(output, outputVector->GetInformationObject(0));
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSurfaceTracker::StartTracking(
  vtkImageData* image, vtkDataArray* scalars, vtkPolyData* surface)
{
  // The initial mesh, projected onto the surface of the start frame.
  Internals& in = *this->Internal;
  in.Run.reset();
  if (in.Controller)
  {
    return this->StartDistributed(image, scalars, surface);
  }
  surftrack::adapter::InitialMesh initial =
    surftrack::adapter::MakeInitialMesh(surface, image, scalars, this->IsoValue);
  for (const std::string& warning : initial.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (initial.triangles.empty())
  {
    return false;
  }
  in.Structure = vtkSmartPointer<vtkPolyData>::New();
  in.Structure->CopyStructure(initial.mesh);
  in.Structure->GetPointData()->PassData(initial.mesh->GetPointData());
  in.Structure->GetCellData()->PassData(initial.mesh->GetCellData());
  in.InputPoints = initial.points;
  if (surface)
  {
    double range[2];
    scalars->GetFiniteRange(range, 0);
    if (!(this->IsoValue >= range[0] && this->IsoValue <= range[1]))
    {
      vtkWarningMacro(<< "the iso value " << this->IsoValue << " is outside the range [" << range[0]
                      << ", " << range[1] << "] of the field at time "
                      << in.TimeOf(in.RequestedIndex)
                      << ": there is no surface to track; vertices that cannot reach one stay "
                         "as given (Status DEGENERATE)");
    }
  }
  const surftrack::TrackerOptions options = surftrack::adapter::MakeOptions(this);
  surftrack::MeshAttributes attributes;
  if (options.remeshing.enabled || options.remeshing.topologyChange)
  {
    attributes = surftrack::adapter::CarryArrays(initial.mesh, initial.points, in.Carried);
    for (const std::string& name : in.Carried.dropped)
    {
      vtkWarningMacro(<< "the array '" << name << "' of the initial mesh is not numeric: it is "
                      << "not carried to the output once the mesh is remeshed or its topology "
                      << "changes");
    }
  }
  in.Tracker.Start(in.Next, std::move(initial.points), std::move(initial.triangles), options,
    SMPFor, surftrack::adapter::LocatorSearch, std::move(attributes),
    surftrack::adapter::ContourRegion);
  in.Changes.assign(1, in.Tracker.Changes());
  const auto& status = in.Tracker.Status();
  const auto outside =
    std::count(status.begin(), status.end(), surftrack::VertexStatus::OutsideGrid);
  if (outside > 0)
  {
    vtkWarningMacro(<< surftrack::adapter::OutsideGridWarning(image, outside, status.size()));
  }
  this->Started();
  return true;
}

bool vtkSurfaceTracker::StartDistributed(
  vtkImageData* image, vtkDataArray* scalars, vtkPolyData* surface)
{
  // Every process: its piece of the mesh, with the serial run's numbers (docs/PARALLEL.md).
  Internals& in = *this->Internal;
  in.Run.reset(new surftrack::adapter::DistributedRun(in.Controller, in.Next));
  in.Structure = vtkSmartPointer<vtkPolyData>::New();
  std::vector<std::string> warnings;
  std::string error;
  const bool started = in.Run->Start(image, scalars, in.Next, surface,
    surftrack::adapter::MakeOptions(this), warnings, in.Structure, error);
  if (!error.empty())
  {
    vtkErrorMacro(<< "distributed tracking: " << error);
  }
  for (const std::string& warning : warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (started)
  {
    this->Started();
  }
  return started;
}

void vtkSurfaceTracker::Started()
{
  Internals& in = *this->Internal;
  std::swap(in.Frame, in.Next);
  in.Stopped = false;
  this->CachedIndex = in.RequestedIndex;
  in.TrackedTime = in.TimeOf(this->CachedIndex);
  if (in.TimeSteps.size() < 2 && in.Piece == 0)
  {
    vtkWarningMacro("the field has a single time step: the output is the initial mesh");
  }
  in.WarnedPieces = 1;
}

//------------------------------------------------------------------------------
void vtkSurfaceTracker::AdvanceTracking()
{
  // One step from the cached frame to the next one.
  Internals& in = *this->Internal;
  const double dt = in.TimeOf(in.RequestedIndex) - in.TimeOf(this->CachedIndex);
  if (!in.Next.SameGeometry(in.Frame))
  {
    vtkErrorMacro(<< "the frame at time " << in.TimeOf(in.RequestedIndex)
                  << " has a grid (dimensions, origin or spacing) different from the previous "
                     "frame: tracking stops at time "
                  << in.TrackedTime);
    in.Stopped = true;
    return;
  }
  if (!(dt > 0.0))
  {
    vtkErrorMacro(<< "time steps must increase (" << in.TimeOf(this->CachedIndex) << " then "
                  << in.TimeOf(in.RequestedIndex) << "): tracking stops at time "
                  << in.TrackedTime);
    in.Stopped = true;
    return;
  }
  std::string report;
  if (in.Run)
  {
    report = in.Run->Step(in.Frame, in.Next, dt, in.TimeOf(in.RequestedIndex));
  }
  else
  {
    in.Tracker.Step(in.Frame, in.Next, dt, SMPFor);
    in.Changes.push_back(in.Tracker.Changes());
    report = surftrack::adapter::CapWarning(in.Changes.back(), in.TimeOf(in.RequestedIndex));
  }
  if (!report.empty() && in.Piece == 0)
  {
    vtkWarningMacro(<< report);
  }
  std::swap(in.Frame, in.Next);
  this->CachedIndex = in.RequestedIndex;
  in.TrackedTime = in.TimeOf(this->CachedIndex);
}

//------------------------------------------------------------------------------
void vtkSurfaceTracker::FillOutput(vtkPolyData* output, vtkInformation* outInfo)
{
  // The initial structure and arrays, at the tracked positions, with the tracker's arrays.
  Internals& in = *this->Internal;
  if (in.Run)
  {
    in.Run->FillOutput(output, in.Frame, in.Structure); // this piece, with the ghosts it uses
    StampOutput(output, outInfo, &in.TrackedTime);
    return;
  }
  const surftrack::MeshTracker& tracker = in.Tracker;
  const auto& X = tracker.Points();
  // Once the mesh changed (remeshing, topology change): the core's mesh and arrays; until then
  // the initial ones, at the tracked positions.
  const bool remeshed = tracker.MeshHasChanged();
  std::vector<Vec3> remeshedInput;
  if (remeshed)
  {
    surftrack::adapter::RemeshedOutput(tracker, in.Carried, output, remeshedInput);
  }
  else
  {
    output->CopyStructure(in.Structure);
    output->GetPointData()->PassData(in.Structure->GetPointData());
    output->GetCellData()->PassData(in.Structure->GetCellData());
    output->SetPoints(surftrack::adapter::MakePoints(X));
  }
  const std::vector<Vec3>& inputPoints = remeshed ? remeshedInput : in.InputPoints;

  surftrack::adapter::AddTrackerArrays(output, tracker, in.Frame, inputPoints);

  surftrack::adapter::StampOutput(output, outInfo, &in.TrackedTime);
  const surftrack::RemeshingOptions& changing = tracker.Options().remeshing;
  if (changing.enabled || changing.topologyChange)
  {
    surftrack::adapter::AddChangeArrays(tracker, in.Changes, output);
  }
}

//------------------------------------------------------------------------------
namespace
{
const char* const VelocityMethodNames[][2] = { { "normal", "normal velocity" },
  { "total", "total velocity" }, { "curvature", "curvature invariance" },
  { "rigid", "rigid completion" }, { "band", "band flow" } };
}

const char* vtkSurfaceTracker::GetVelocityMethodName(int method)
{
  return method >= NORMAL_VELOCITY && method <= BAND_FLOW ? VelocityMethodNames[method][0]
                                                          : nullptr;
}

const char* vtkSurfaceTracker::GetVelocityMethodTitle(int method)
{
  return method >= NORMAL_VELOCITY && method <= BAND_FLOW ? VelocityMethodNames[method][1]
                                                          : nullptr;
}

int vtkSurfaceTracker::GetVelocityMethodFromName(const char* name)
{
  for (int m = NORMAL_VELOCITY; name && m <= BAND_FLOW; ++m)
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
  os << indent << "FairingProjection: " << this->FairingProjection << "\n";
  os << indent << "ProjectionIterations: " << this->ProjectionIterations << "\n";
  os << indent << "StartTime: " << this->StartTime << "\n";
  os << indent << "NeighbourhoodRadius: " << this->NeighbourhoodRadius << "\n";
  os << indent << "CompletionThreshold: " << this->CompletionThreshold << "\n";
  os << indent << "RigidDamping: " << this->RigidDamping << "\n";
  os << indent << "BandFlowIterations: " << this->BandFlowIterations << "\n";
  os << indent << "Remeshing: " << this->Remeshing << "\n";
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "TopologyChange: " << this->TopologyChange << "\n";
  os << indent << "CachedTimeIndex: " << this->CachedIndex << "\n";
}
