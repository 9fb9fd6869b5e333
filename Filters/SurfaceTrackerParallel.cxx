#include "SurfaceTrackerParallel.h"

#include "SurfaceTrackerAdapter.h"
#include "SurfaceTrackerInput.h"
#include "SurfaceTrackerOutput.h"
#include "vtkSurfaceTracker.h"

#include "vtkCommunicator.h"
#include "vtkExtentTranslator.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkCellData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <climits>
#include <map>
#include <numeric>

namespace surftrack
{
namespace adapter
{
void WholeRequest(vtkInformation* info)
{
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
}

std::string MissingExtent(vtkImageData* image, vtkInformation* info)
{
  if (!image || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return {};
  }
  const int* whole = info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  const int* ext = image->GetExtent();
  bool covers = true;
  for (int a = 0; a < 3; ++a)
  {
    covers = covers && ext[2 * a] <= whole[2 * a] && ext[2 * a + 1] >= whole[2 * a + 1];
  }
  if (covers)
  {
    return {};
  }
  std::string message = "the field input is a piece of the grid (extent";
  for (int k = 0; k < 6; ++k)
  {
    message += " " + std::to_string(ext[k]);
  }
  message += " of the whole extent";
  for (int k = 0; k < 6; ++k)
  {
    message += " " + std::to_string(whole[k]);
  }
  return message + "): the tracker needs the whole grid, and its upstream did not give it";
}

void FieldRequest(vtkInformation* info, int piece, int pieces)
{
  if (piece < 0 || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    WholeRequest(info);
    return;
  }
  int extent[6];
  PieceExtent(piece, pieces, info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), extent);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), piece);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), pieces);
  info->Set(
    vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), DistributedGhostLevels);
  info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent, 6);
}

vtkMultiProcessController* PieceController(int piece, int pieces)
{
  vtkMultiProcessController* c = vtkMultiProcessController::GetGlobalController();
  return c && pieces > 1 && c->GetNumberOfProcesses() == pieces && c->GetLocalProcessId() == piece
    ? c
    : nullptr;
}

bool AnyProcess(vtkMultiProcessController* controller, bool mine)
{
  int in = mine ? 1 : 0, any = 0;
  controller->AllReduce(&in, &any, 1, vtkCommunicator::MAX_OP);
  return any != 0;
}

void PieceExtent(int piece, int pieces, const int whole[6], int extent[6])
{
  int w[6];
  std::copy(whole, whole + 6, w);
  vtkNew<vtkExtentTranslator> translator;
  translator->PieceToExtentThreadSafe(
    piece, pieces, DistributedGhostLevels, w, extent, vtkExtentTranslator::BLOCK_MODE, 0);
}

//------------------------------------------------------------------------------
// Point-to-point messages with each neighbour, pairwise in increasing partner order (the lower
// rank sends first): with blocking sends no cycle can wait on itself.
struct DistributedRun::ControllerCommunicator : public Communicator
{
  explicit ControllerCommunicator(vtkMultiProcessController* c)
    : C(c)
  {
  }
  int Rank() const override { return this->C->GetLocalProcessId(); }
  int Size() const override { return this->C->GetNumberOfProcesses(); }
  void Exchange(const std::vector<int>& ranks, const std::vector<std::vector<char>>& send,
    std::vector<std::vector<char>>& recv) override
  {
    recv.assign(ranks.size(), {});
    std::vector<size_t> order(ranks.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ranks[a] < ranks[b]; });
    const int me = this->Rank();
    for (size_t k : order)
    {
      if (me < ranks[k])
      {
        this->SendTo(ranks[k], send[k]);
        this->ReceiveFrom(ranks[k], recv[k]);
      }
      else
      {
        this->ReceiveFrom(ranks[k], recv[k]);
        this->SendTo(ranks[k], send[k]);
      }
    }
  }
  long long Sum(long long value) override
  {
    long long total = 0;
    this->C->AllReduce(&value, &total, 1, vtkCommunicator::SUM_OP);
    return total;
  }
  std::vector<long long> SumEach(const std::vector<long long>& values) override
  {
    std::vector<long long> sums(values.size());
    this->C->AllReduce(
      values.data(), sums.data(), static_cast<vtkIdType>(values.size()), vtkCommunicator::SUM_OP);
    return sums;
  }
  std::vector<long long> AllGather(const std::vector<long long>& values) override
  {
    std::vector<long long> all(values.size() * this->Size());
    this->C->AllGather(values.data(), all.data(), static_cast<vtkIdType>(values.size()));
    return all;
  }

  // Tags of the tracker's messages (ParaView's own use small ones).
  static constexpr int SizeTag = 730517;
  static constexpr int DataTag = 730518;
  void SendTo(int rank, const std::vector<char>& data)
  {
    const long long n = static_cast<long long>(data.size());
    this->C->Send(&n, 1, rank, SizeTag);
    if (n > 0)
    {
      this->C->Send(data.data(), static_cast<vtkIdType>(n), rank, DataTag);
    }
    this->Bytes += n;
  }
  void ReceiveFrom(int rank, std::vector<char>& data)
  {
    long long n = 0;
    this->C->Receive(&n, 1, rank, SizeTag);
    data.resize(static_cast<size_t>(n));
    if (n > 0)
    {
      this->C->Receive(data.data(), static_cast<vtkIdType>(n), rank, DataTag);
    }
  }

  vtkMultiProcessController* C;
  long long Bytes = 0; // sent, for the message volume
};

namespace
{
// The boxes of cells of the pieces vtkExtentTranslator gives (block mode, as ParaView's readers
// and VTK's image algorithms split), relative to the whole extent's first point.
Decomposition Boxes(const GridField& field, int pieces)
{
  Decomposition d;
  d.dims = field.Dimensions();
  d.origin = field.Origin();
  d.spacing = field.Spacing();
  int whole[6] = { 0, d.dims[0] - 1, 0, d.dims[1] - 1, 0, d.dims[2] - 1 };
  vtkNew<vtkExtentTranslator> translator;
  for (int p = 0; p < pieces; ++p)
  {
    int ext[6];
    translator->PieceToExtentThreadSafe(
      p, pieces, 0, whole, ext, vtkExtentTranslator::BLOCK_MODE, 0);
    d.boxes.push_back({ ext[0], ext[1], ext[2], ext[3], ext[4], ext[5] });
  }
  return d;
}
}

namespace
{
// The order of a Flying Edges contour's triangles over the whole grid, from their points' edge
// keys: Flying Edges writes the triangles voxel by voxel, voxel rows (k, j) then i, each voxel's
// in a fixed order, so the key (voxel index, then the triangle's rank among its voxel's so far)
// orders a piece's contour and every other piece's as the serial contour. A triangle's voxel:
// along each axis, the coordinate of a corner on an edge along that axis, else the smallest.
// The triangles of a process's mesh then sum in the serial order (the mesh normals).
class ContourOrder
{
public:
  explicit ContourOrder(const std::array<int, 3>& dims)
    : Dims(dims)
  {
  }
  GlobalId Key(const std::array<GlobalId, 3>& v) const
  {
    std::array<long long, 3> lo = { LLONG_MAX, LLONG_MAX, LLONG_MAX }, on = { -1, -1, -1 };
    for (GlobalId g : v)
    {
      const long long i = g % this->Dims[0];
      g /= this->Dims[0];
      const int axis = static_cast<int>(g % 3);
      g /= 3;
      const long long c[3] = { i, g % this->Dims[1], g / this->Dims[1] };
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], c[a]);
      }
      on[axis] = c[axis];
    }
    long long voxel[3];
    for (int a = 0; a < 3; ++a)
    {
      voxel[a] = on[a] >= 0 ? on[a] : lo[a];
    }
    const GlobalId key =
      (voxel[2] * (this->Dims[1] - 1) + voxel[1]) * (this->Dims[0] - 1) + voxel[0];
    return key * 16 + this->Seen[key]++;
  }

private:
  std::array<int, 3> Dims;
  mutable std::map<GlobalId, int> Seen;
};
}

DistributedRun::DistributedRun(vtkMultiProcessController* controller, const GridField& field)
  : Comm(new ControllerCommunicator(controller))
  , Misses(std::make_shared<std::atomic<long long>>(0))
{
  this->Run.reset(
    new PartitionTracker(*this->Comm, Boxes(field, controller->GetNumberOfProcesses())));
}

DistributedRun::~DistributedRun() = default;

namespace
{
std::string CheckWindow(const Decomposition& d, int rank, int size,
  vtkMultiProcessController* controller, const GridField& field)
{
  std::string why = d.Check();
  // The window must hold the translator's piece with its ghost levels.
  const int whole[6] = { 0, d.dims[0] - 1, 0, d.dims[1] - 1, 0, d.dims[2] - 1 };
  int ext[6];
  PieceExtent(rank, size, whole, ext);
  bool holds = true;
  for (int a = 0; a < 3; ++a)
  {
    const int b = field.WindowBegin()[a];
    holds = holds && b <= ext[2 * a] && b + field.WindowDimensions()[a] - 1 >= ext[2 * a + 1];
  }
  if (AnyProcess(controller, !holds) && why.empty())
  {
    why = "the field's pieces are not vtkExtentTranslator's blocks with " +
      std::to_string(DistributedGhostLevels) + " ghost levels";
  }
  return why;
}
}

bool DistributedRun::Start(vtkImageData* image, vtkDataArray* scalars, GridField& field,
  vtkPolyData* surface, const TrackerOptions& options, std::vector<std::string>& warnings,
  vtkPolyData* structure, std::string& error)
{
  if (options.velocity.method == VelocityMethod::BandFlow && options.band.coarseSigma > 0.0)
  {
    // The coarse pass smooths whole frames (BandFlow.h), which a window does not hold.
    error = "band flow's coarse pass is not distributed: track on one process";
    return false;
  }
  error = CheckWindow(
    this->Run->Part().Boxes(), this->Comm->Rank(), this->Comm->Size(), this->Comm->C, field);
  if (!error.empty())
  {
    return false;
  }
  field.SetMissCounter(this->Misses);
  InitialMesh initial =
    MakeInitialMesh(surface, image, scalars, options.iso, surface ? nullptr : &field);
  const bool first = this->Comm->Rank() == 0;
  // A surface is the same on every process: process 0 reports; a contour is each one's own.
  if (first || !surface)
  {
    warnings = initial.warnings;
  }
  if (AnyProcess(this->Comm->C, initial.unnumbered))
  {
    if (first && !initial.unnumbered)
    {
      warnings.emplace_back("a piece's contour could not be numbered: the output is empty");
    }
    return false;
  }
  PartitionTracker::Mesh mesh;
  // Remeshing carries the numeric point arrays with the vertices (interpolated on splits), and a
  // TrackedPointId array of the surface gives the global ids (the persistent ids of the output).
  std::vector<std::int64_t> given;
  this->Changes.clear();
  this->Carried = CarriedArrays();
  const bool changing = options.remeshing.enabled || options.remeshing.topologyChange;
  if (changing && initial.mesh)
  {
    MeshAttributes attributes = CarryArrays(initial.mesh, initial.points, this->Carried);
    attributes.point.pop_back(); // the input positions: the partition has them
    mesh.channels = std::move(attributes.point);
    given = std::move(attributes.ids);
    for (const std::string& name : this->Carried.dropped)
    {
      if (first)
      {
        warnings.push_back("the array '" + name +
          "' of the initial mesh is not numeric: it is not carried to the output once the mesh "
          "is remeshed or its topology changes");
      }
    }
  }
  mesh.points = std::move(initial.points);
  mesh.ids.resize(mesh.points.size());
  for (size_t i = 0; i < mesh.ids.size(); ++i)
  {
    mesh.ids[i] = !surface ? initial.ids[i] : given.empty() ? static_cast<GlobalId>(i) : given[i];
  }
  const ContourOrder order(field.Dimensions());
  for (size_t t = 0; t < initial.triangles.size(); ++t)
  {
    const auto& tri = initial.triangles[t];
    GlobalTriangle g{ { mesh.ids[tri[0]], mesh.ids[tri[1]], mesh.ids[tri[2]] }, -1 };
    g.cell = surface ? initial.cells[t] : order.Key(g.v);
    mesh.triangles.push_back(g);
  }
  structure->Initialize();
  if (surface && initial.mesh)
  {
    structure->ShallowCopy(initial.mesh);
  }
  const bool started = this->Run->Start(
    field, std::move(mesh), options, DistributedGhostLevels, SMPFor, LocatorSearch, ContourRegion);
  this->Changes.assign(1, this->Run->Changes());
  if (!surface)
  {
    // "No surface" holds for the whole grid only.
    warnings.erase(std::remove_if(warnings.begin(), warnings.end(),
                     [](const std::string& w) { return w.find("no surface") != w.npos; }),
      warnings.end());
    if (!started && first)
    {
      warnings.emplace_back("the first frame has no surface at the iso value: the output is empty");
    }
  }
  return started;
}

std::string DistributedRun::Step(const GridField& f0, const GridField& f1, double dt, double time)
{
  const long long stranded = this->Run->Stranded(), refused = this->Run->RemeshRefused(),
                  undone = this->Run->TopologyUndone();
  this->Run->Step(f0, f1, dt, SMPFor);
  const long long misses = this->TakeMisses();
  const long long lost = this->Run->Stranded() - stranded;
  std::string report;
  const auto add = [&](const std::string& text) { report += (report.empty() ? "" : "; ") + text; };
  const RemeshingOptions& changing = this->Run->Tracker().Options().remeshing;
  if (changing.enabled || changing.topologyChange)
  {
    this->Changes.push_back(this->Run->Changes());
    report = CapWarning(this->Changes.back(), time);
    if (this->Run->RemeshRefused() > refused)
    {
      add("distributed remeshing, step to time " + std::to_string(time) +
        ": the remesher refused the part of " +
        std::to_string(this->Run->RemeshRefused() - refused) + " processes (left as they were)");
    }
    if (this->Run->TopologyUndone() > undone)
    {
      add("distributed topology change, step to time " + std::to_string(time) + ": " +
        std::to_string(this->Run->TopologyUndone() - undone) +
        " regions where the mesh and the field disagree have vertices on processes that are not "
        "the neighbours of the one that would replace them, and were left as they were for this "
        "step (a serial run replaces them; with fewer processes the boxes are larger)");
    }
  }
  if (misses > 0 || lost > 0)
  {
    add("distributed tracking, step to time " + std::to_string(time) + ": " +
      std::to_string(misses) + " field evaluations fell outside their process's " +
      std::to_string(DistributedGhostLevels) + " ghost levels and " + std::to_string(lost) +
      " vertices or ghosts lay beyond the neighbouring processes (vertices moving several cells "
      "in one step): those vertices stopped for the step, and the result differs from a serial "
      "run");
  }
  return report;
}

PartitionTracker::Output DistributedRun::Output(const GridField& field)
{
  return this->Run->MakeOutput(field, SMPFor);
}

void DistributedRun::FillOutput(vtkPolyData* output, const GridField& field, vtkPolyData* structure)
{
  const bool surface = structure->GetNumberOfPoints() > 0;
  const PartitionTracker::Output piece = this->Output(field);
  const RemeshingOptions& changing = this->Run->Tracker().Options().remeshing;
  if (!changing.enabled && !changing.topologyChange)
  {
    FillPiece(output, piece, surface ? structure : nullptr);
    return;
  }
  // Remeshed: the carried point arrays (after the rest position), the cell arrays of each
  // triangle's input cell, the persistent ids and the counts.
  FillPiece(output, piece, nullptr);
  const vtkIdType n = static_cast<vtkIdType>(piece.ids.size());
  if (this->Carried.prototype)
  {
    vtkPointData* prototype = this->Carried.prototype->GetPointData();
    std::vector<Channel> channels;
    size_t offset = 3;
    for (int a = 0; a < prototype->GetNumberOfArrays(); ++a)
    {
      const size_t m = static_cast<size_t>(prototype->GetArray(a)->GetNumberOfComponents());
      Channel c{ "", static_cast<int>(m), ChannelMode::Linear, {} };
      c.values.reserve(m * piece.ids.size());
      for (size_t i = 0; i < piece.ids.size(); ++i)
      {
        const auto begin = piece.carried.begin() + i * piece.width + offset;
        c.values.insert(c.values.end(), begin, begin + m);
      }
      offset += m;
      channels.push_back(std::move(c));
    }
    Restore(channels, prototype, n, output->GetPointData());
  }
  if (surface)
  {
    vtkCellData* cd = output->GetCellData();
    const vtkIdType m = static_cast<vtkIdType>(piece.cells.size());
    cd->CopyAllocate(structure->GetCellData(), m);
    for (vtkIdType c = 0; c < m; ++c)
    {
      cd->CopyData(structure->GetCellData(), static_cast<vtkIdType>(piece.cells[c]), c);
    }
  }
  AddChangeArrays(
    std::vector<std::int64_t>(piece.ids.begin(), piece.ids.end()), this->Changes, output);
}

long long DistributedRun::SentBytes() const
{
  return this->Comm->Bytes;
}

double DistributedRun::PhaseSeconds(int phase, bool cpu) const
{
  if (phase < 0 || phase >= PartitionTimes::Count)
  {
    return 0.0;
  }
  const PartitionTimes& t = this->Run->Times();
  return cpu ? t.cpu[phase] : t.wall[phase];
}

long long DistributedRun::TakeMisses()
{
  return this->Comm->Sum(this->Misses->exchange(0));
}
}
}

int vtkSurfaceTracker::GetNumberOfDistributedPhases()
{
  return surftrack::PartitionTimes::Count;
}

const char* vtkSurfaceTracker::GetDistributedPhaseName(int phase)
{
  return surftrack::PartitionTimes::Name(phase);
}

bool vtkSurfaceTracker::GetDistributed() const
{
  return this->Distributed() != nullptr;
}

long long vtkSurfaceTracker::GetSentBytes() const
{
  return this->Distributed() ? this->Distributed()->SentBytes() : 0;
}

double vtkSurfaceTracker::GetDistributedPhaseSeconds(int phase, bool cpu) const
{
  return this->Distributed() ? this->Distributed()->PhaseSeconds(phase, cpu) : 0.0;
}
