#include "vtkMetaballField.h"

#include "SurfaceTrackerParallel.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace
{
// Copies every value of a numeric array (tuple-major, all components) into doubles.
struct CopyToDoubles
{
  template <typename ArrayT>
  void operator()(ArrayT* array, std::vector<double>& values) const
  {
    const auto range = vtk::DataArrayValueRange(array);
    values.assign(range.begin(), range.end());
  }
};

std::vector<double> ToDoubles(vtkDataArray* array)
{
  std::vector<double> values;
  CopyToDoubles worker;
  if (!vtkArrayDispatch::Dispatch::Execute(array, worker, values))
  {
    worker(array, values); // fallback through the vtkDataArray API
  }
  return values;
}

// Why a particle is skipped (none: it contributes).
enum class Fault
{
  None,
  Position,
  Radius,
  Weight
};

Fault Check(const double center[3], double sigma, double weight)
{
  if (!std::isfinite(center[0]) || !std::isfinite(center[1]) || !std::isfinite(center[2]))
  {
    return Fault::Position;
  }
  if (!std::isfinite(sigma) || !(sigma > 0.0))
  {
    return Fault::Radius;
  }
  return std::isfinite(weight) ? Fault::None : Fault::Weight;
}

// A one-component numeric array named `name`, or null.
vtkDataArray* ScalarArray(vtkPointSet* input, const char* name)
{
  vtkDataArray* array = input->GetPointData()->GetArray(name);
  return array && array->GetNumberOfComponents() == 1 ? array : nullptr;
}

// Grows `support` (xmin, xmax, ...) by the support box (centre +- radius) of every particle of
// `input` that contributes; true if there is one.
bool GrowSupport(vtkPointSet* input, double defaultRadius, double support[6])
{
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return false;
  }
  vtkDataArray* radiusArray = ScalarArray(input, "Radius");
  vtkDataArray* weightArray = ScalarArray(input, "Weight");
  const std::vector<double> xyz = ToDoubles(input->GetPoints()->GetData());
  const std::vector<double> radii = radiusArray ? ToDoubles(radiusArray) : std::vector<double>();
  const std::vector<double> weights = weightArray ? ToDoubles(weightArray) : std::vector<double>();
  bool any = false;
  for (vtkIdType id = 0; id < input->GetNumberOfPoints(); ++id)
  {
    const double* c = &xyz[3 * id];
    const double sigma = radiusArray ? radii[id] : defaultRadius;
    if (Check(c, sigma, weightArray ? weights[id] : 1.0) != Fault::None)
    {
      continue;
    }
    any = true;
    for (int a = 0; a < 3; ++a)
    {
      support[2 * a] = std::min(support[2 * a], c[a] - sigma);
      support[2 * a + 1] = std::max(support[2 * a + 1], c[a] + sigma);
    }
  }
  return any;
}

// The output grid: origin (minimum corner), spacing and points per axis, from the requested
// bounds (an axis whose min is not below its max is automatic: `support` plus `margin` cells),
// a uniform `spacing` (> 0) or the `requestedDims`. Empty message on success.
std::string ResolveGrid(const double requested[6], const double* support, double margin,
  double spacing, const int requestedDims[3], double origin[3], double step[3], int dims[3])
{
  vtkIdType points = 1;
  for (int a = 0; a < 3; ++a)
  {
    double lo = requested[2 * a];
    double hi = requested[2 * a + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi))
    {
      return "Invalid ModelBounds: each value must be finite.";
    }
    double cells = 0.0; // margin cells on each side
    if (!(lo < hi))
    {
      lo = support[2 * a];
      hi = support[2 * a + 1];
      cells = margin;
    }
    if (spacing > 0.0)
    {
      const double n = std::ceil((hi - lo) / spacing + 2.0 * cells - 1e-9) + 1.0;
      if (!(n <= 100000.0))
      {
        return "SampleSpacing gives more than 100000 points along an axis.";
      }
      dims[a] = std::max(2, static_cast<int>(n));
      step[a] = spacing;
      origin[a] = 0.5 * (lo + hi) - 0.5 * (dims[a] - 1) * spacing;
    }
    else
    {
      dims[a] = requestedDims[a];
      const double inner = (dims[a] - 1) - 2.0 * cells;
      if (cells > 0.0 && inner >= 1.0)
      {
        step[a] = (hi - lo) / inner;
        origin[a] = lo - cells * step[a];
      }
      else // explicit bounds (bitwise the box given), or too few points for the margin
      {
        step[a] = (hi - lo) / (dims[a] - 1);
        origin[a] = lo;
      }
    }
    points *= dims[a];
  }
  if (points > (vtkIdType(1) << 31))
  {
    return "The grid would have more than 2^31 points.";
  }
  return std::string();
}

// A particle that contributes to the sampled extent: its centre, 1/sigma^2, weight, and the
// inclusive index box [Lo, Hi] of the extent's grid points within distance sigma per axis.
struct Particle
{
  double Center[3];
  double Radius2;
  double InvRadius2;
  double Weight;
  int Lo[3];
  int Hi[3];
};

// Why input points were skipped.
struct SkipCounts
{
  vtkIdType BadPosition = 0;
  vtkIdType BadRadius = 0;
  vtkIdType BadWeight = 0;
};

// Inclusive index range [lo, hi] of grid points i with |origin + i*spacing - c| <= r, clamped
// to [extLo, extHi]; lo > hi when the range misses the extent. Clamping happens in double so
// that far-away particles cannot overflow the int conversion.
void SupportRange(
  double c, double r, double origin, double spacing, int extLo, int extHi, int& lo, int& hi)
{
  const double first = std::ceil((c - r - origin) / spacing);
  const double last = std::floor((c + r - origin) / spacing);
  lo = static_cast<int>(std::min(std::max(first, double(extLo)), double(extHi) + 1.0));
  hi = static_cast<int>(std::max(std::min(last, double(extHi)), double(extLo) - 1.0));
}

// Gathers, in input order, the particles whose support meets `extent`; counts skipped points.
std::vector<Particle> GatherParticles(vtkPointSet* input, double defaultRadius,
  double defaultWeight, const double origin[3], const double spacing[3], const int extent[6],
  vtkDataArray* radiusArray, vtkDataArray* weightArray, SkipCounts& skipped)
{
  std::vector<Particle> particles;
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    return particles;
  }
  const std::vector<double> xyz = ToDoubles(input->GetPoints()->GetData());
  const std::vector<double> radii = radiusArray ? ToDoubles(radiusArray) : std::vector<double>();
  const std::vector<double> weights = weightArray ? ToDoubles(weightArray) : std::vector<double>();

  for (vtkIdType id = 0; id < n; ++id)
  {
    Particle p;
    std::copy(&xyz[3 * id], &xyz[3 * id] + 3, p.Center);
    const double sigma = radiusArray ? radii[id] : defaultRadius;
    p.Weight = weightArray ? weights[id] : defaultWeight;
    const Fault fault = Check(p.Center, sigma, p.Weight);
    if (fault != Fault::None)
    {
      ++(fault == Fault::Position  ? skipped.BadPosition
          : fault == Fault::Radius ? skipped.BadRadius
                                   : skipped.BadWeight);
      continue;
    }
    p.Radius2 = sigma * sigma;
    p.InvRadius2 = 1.0 / (sigma * sigma);
    bool meetsExtent = true;
    for (int a = 0; a < 3; ++a)
    {
      SupportRange(p.Center[a], sigma, origin[a], spacing[a], extent[2 * a], extent[2 * a + 1],
        p.Lo[a], p.Hi[a]);
      meetsExtent = meetsExtent && p.Lo[a] <= p.Hi[a];
    }
    if (meetsExtent)
    {
      particles.push_back(p);
    }
  }
  return particles;
}

// The one pass: for each z-slice of the extent, zero it, add the kernel of every particle in
// the slice's bucket (particle order, over the particle's support box only), subtract T.
// Each grid point is written by one thread only, in a fixed order: the result does not depend
// on the backend or thread count.
struct SampleSlices
{
  const std::vector<Particle>& Particles;
  // Bucket of slice kk: SliceParticles[SliceOffsets[kk] .. SliceOffsets[kk+1]), ascending.
  const std::vector<vtkIdType>& SliceOffsets;
  const std::vector<vtkIdType>& SliceParticles;
  const int* Extent;
  const double* Origin;
  const double* Spacing;
  double Threshold;
  double* Values; // the extent's points, x fastest

  void operator()(vtkIdType kkBegin, vtkIdType kkEnd) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    for (vtkIdType kk = kkBegin; kk < kkEnd; ++kk)
    {
      double* slice = this->Values + kk * nx * ny;
      std::fill(slice, slice + nx * ny, 0.0);
      const double z = this->Origin[2] + (this->Extent[4] + kk) * this->Spacing[2];
      for (vtkIdType b = this->SliceOffsets[kk]; b < this->SliceOffsets[kk + 1]; ++b)
      {
        const Particle& p = this->Particles[this->SliceParticles[b]];
        const double dz = z - p.Center[2];
        for (int j = p.Lo[1]; j <= p.Hi[1]; ++j)
        {
          const double dy = this->Origin[1] + j * this->Spacing[1] - p.Center[1];
          const double dyz2 = dy * dy + dz * dz;
          if (dyz2 * p.InvRadius2 >= 1.0)
          {
            continue;
          }
          double* row = slice + (j - this->Extent[2]) * nx - this->Extent[0];
          // Only the row's points within the support (widened by a cell against round-off); a
          // point outside adds w * 0 = +-0, which leaves a sum that started at +0 unchanged,
          // so the loop needs no branch and vectorises.
          const double half = std::sqrt(std::max(0.0, p.Radius2 - dyz2));
          const double x0 = this->Origin[0] - p.Center[0];
          const int lo =
            std::max(p.Lo[0], static_cast<int>(std::floor((-half - x0) / this->Spacing[0])) - 1);
          const int hi =
            std::min(p.Hi[0], static_cast<int>(std::ceil((half - x0) / this->Spacing[0])) + 1);
          for (int i = lo; i <= hi; ++i)
          {
            const double dx = this->Origin[0] + i * this->Spacing[0] - p.Center[0];
            const double r2 = (dx * dx + dyz2) * p.InvRadius2;
            const double s = std::max(0.0, 1.0 - r2);
            row[i] += p.Weight * s * s * s;
          }
        }
      }
      for (vtkIdType n = 0; n < nx * ny; ++n)
      {
        slice[n] -= this->Threshold;
      }
    }
  }
};
} // anonymous namespace

// The grid chosen in RequestInformation, and the automatic bounds' cache: the support box over
// all time steps of one upstream state (producer, port, pipeline MTime, time steps, radius).
struct vtkMetaballField::Internals
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  // The last output's samples, reused for the next frame when nobody else holds them (a fresh
  // array's first touch, page faults in the kernel, costs more than sampling at 256^3).
  vtkSmartPointer<vtkDoubleArray> Samples;

  bool CacheValid = false;
  vtkAlgorithm* Producer = nullptr;
  int Port = -1;
  vtkMTimeType PipelineMTime = 0;
  std::vector<double> Times;
  double DefaultRadius = 0.0;
  bool Any = false;
  double Support[6];
};

vtkStandardNewMacro(vtkMetaballField);

//------------------------------------------------------------------------------
vtkMetaballField::vtkMetaballField()
  : ModelBounds{ 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 }
  , BoundsMargin(4.0)
  , SampleSpacing(0.0)
  , SampleDimensions{ 64, 64, 64 }
  , Threshold(0.3)
  , DefaultRadius(1.0)
  , DefaultWeight(1.0)
  , Internal(new Internals)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkMetaballField::~vtkMetaballField() = default;

//------------------------------------------------------------------------------
void vtkMetaballField::SetSampleDimensions(int i, int j, int k)
{
  int dims[3] = { i, j, k };
  if (i < 2 || j < 2 || k < 2)
  {
    vtkErrorMacro("SampleDimensions (" << i << ", " << j << ", " << k
                                       << ") must each be at least 2; clamped to 2.");
    for (int& d : dims)
    {
      d = std::max(d, 2);
    }
  }
  if (dims[0] != this->SampleDimensions[0] || dims[1] != this->SampleDimensions[1] ||
    dims[2] != this->SampleDimensions[2])
  {
    std::copy(dims, dims + 3, this->SampleDimensions);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkMetaballField::SetSampleDimensions(const int dims[3])
{
  this->SetSampleDimensions(dims[0], dims[1], dims[2]);
}

//------------------------------------------------------------------------------
int vtkMetaballField::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port != 0)
  {
    return 0;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  // Without an input the output is still defined (-T everywhere).
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkMetaballField::SupportBounds(vtkInformation* inInfo, double support[6])
{
  Internals& cache = *this->Internal;
  int port = 0;
  vtkAlgorithm* producer =
    this->GetNumberOfInputConnections(0) > 0 ? this->GetInputAlgorithm(0, 0, port) : nullptr;
  if (!producer || !inInfo)
  {
    return false;
  }
  using SDDP = vtkStreamingDemandDrivenPipeline;
  auto* executive = vtkDemandDrivenPipeline::SafeDownCast(producer->GetExecutive());
  std::vector<double> times;
  if (inInfo->Has(SDDP::TIME_STEPS()))
  {
    const double* t = inInfo->Get(SDDP::TIME_STEPS());
    times.assign(t, t + inInfo->Length(SDDP::TIME_STEPS()));
  }
  const vtkMTimeType mtime = executive ? executive->GetPipelineMTime() : producer->GetMTime();
  if (cache.CacheValid && cache.Producer == producer && cache.Port == port &&
    cache.PipelineMTime == mtime && cache.Times == times &&
    cache.DefaultRadius == this->DefaultRadius)
  {
    std::copy(cache.Support, cache.Support + 6, support);
    return cache.Any;
  }

  // Walk the input through its time steps, last to first (the upstream ends at the first time
  // step), then restore the request this filter's input had.
  const bool hadRequest = inInfo->Has(SDDP::UPDATE_TIME_STEP()) != 0;
  const double previous = hadRequest ? inInfo->Get(SDDP::UPDATE_TIME_STEP()) : 0.0;
  for (int a = 0; a < 3; ++a)
  {
    support[2 * a] = std::numeric_limits<double>::infinity();
    support[2 * a + 1] = -std::numeric_limits<double>::infinity();
  }
  bool any = false;
  const size_t steps = std::max<size_t>(times.size(), 1);
  for (size_t k = steps; k-- > 0;)
  {
    if (times.empty())
    {
      producer->Update(port);
    }
    else
    {
      vtkNew<vtkInformationVector> requests;
      requests->SetNumberOfInformationObjects(producer->GetNumberOfOutputPorts());
      requests->GetInformationObject(port)->Set(SDDP::UPDATE_TIME_STEP(), times[k]);
      producer->Update(port, requests);
    }
    any = GrowSupport(vtkPointSet::SafeDownCast(producer->GetOutputDataObject(port)),
            this->DefaultRadius, support) ||
      any;
    this->UpdateProgress(0.5 * (steps - k) / steps);
  }
  if (hadRequest)
  {
    inInfo->Set(SDDP::UPDATE_TIME_STEP(), previous);
  }
  else
  {
    inInfo->Remove(SDDP::UPDATE_TIME_STEP());
  }

  cache.CacheValid = true;
  cache.Producer = producer;
  cache.Port = port;
  // after the walk: a reader that marks itself modified when its time step changes counts too
  cache.PipelineMTime = executive ? executive->GetPipelineMTime() : producer->GetMTime();
  cache.Times = times;
  cache.DefaultRadius = this->DefaultRadius;
  cache.Any = any;
  std::copy(support, support + 6, cache.Support);
  return any;
}

//------------------------------------------------------------------------------
int vtkMetaballField::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  double support[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
  const double* b = this->ModelBounds;
  if (!(b[0] < b[1] && b[2] < b[3] && b[4] < b[5]) &&
    !this->SupportBounds(inputVector[0]->GetInformationObject(0), support))
  {
    if (this->GetNumberOfInputConnections(0) > 0) // (no input at all is reported once, below)
    {
      vtkWarningMacro("Automatic bounds without particles: (-1, 1) on the automatic axes.");
    }
    const double unit[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
    std::copy(unit, unit + 6, support);
  }
  int dims[3];
  const std::string error =
    ResolveGrid(this->ModelBounds, support, this->BoundsMargin, this->SampleSpacing,
      this->SampleDimensions, this->Internal->Origin, this->Internal->Spacing, dims);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const int wholeExtent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  // TIME_STEPS and TIME_RANGE were already copied from the input by the executive.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), this->Internal->Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), this->Internal->Spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkMetaballField::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Any particle may reach the extent asked for (a piece of the grid, in a distributed run): the
  // field of any extent needs every particle, not the piece of the particles the pipeline would
  // otherwise pass on.
  if (vtkInformation* inInfo = inputVector[0]->GetInformationObject(0))
  {
    surftrack::adapter::WholeRequest(inInfo);
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkMetaballField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkPointSet* input = inInfo ? vtkPointSet::GetData(inInfo) : nullptr;
  if (!output)
  {
    vtkErrorMacro("No image output.");
    return 0;
  }
  const double* origin = this->Internal->Origin;
  const double* spacing = this->Internal->Spacing;
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);

  vtkSmartPointer<vtkDoubleArray>& field = this->Internal->Samples;
  // Held by this filter, and perhaps still by the output it is about to replace.
  const int owners = 1 + (field && output->GetPointData()->GetScalars() == field.GetPointer());
  if (!field || field->GetReferenceCount() > owners)
  {
    field = vtkSmartPointer<vtkDoubleArray>::New();
    field->SetName("Metaball");
  }
  field->SetNumberOfTuples(output->GetNumberOfPoints());
  field->Modified();
  output->GetPointData()->SetScalars(field);
  double* values = field->GetPointer(0);
  if (this->GetReleaseDataFlag() || vtkDataObject::GetGlobalReleaseDataFlag())
  {
    field = nullptr; // the output alone owns it, and frees it with its data
  }
  if (output->GetNumberOfPoints() == 0)
  {
    return 1;
  }

  std::vector<Particle> particles;
  if (!input)
  {
    vtkWarningMacro("No input particles: the field is -Threshold everywhere.");
  }
  else if (input->GetNumberOfPoints() == 0)
  {
    vtkWarningMacro("The input has no points: the field is -Threshold everywhere.");
  }
  else
  {
    vtkDataArray* arrays[2] = { input->GetPointData()->GetArray("Radius"),
      input->GetPointData()->GetArray("Weight") };
    for (vtkDataArray*& array : arrays)
    {
      if (array && array->GetNumberOfComponents() != 1)
      {
        vtkWarningMacro("Point array '" << array->GetName() << "' has "
                                        << array->GetNumberOfComponents()
                                        << " components, not 1: ignored, default used.");
        array = nullptr;
      }
    }
    SkipCounts skipped;
    particles = GatherParticles(input, this->DefaultRadius, this->DefaultWeight, origin, spacing,
      extent, arrays[0], arrays[1], skipped);
    if (skipped.BadPosition > 0)
    {
      vtkWarningMacro(
        "Skipped " << skipped.BadPosition << " particle(s) with a non-finite position.");
    }
    if (skipped.BadRadius > 0)
    {
      vtkWarningMacro("Skipped " << skipped.BadRadius
                                 << " particle(s) with a non-positive or non-finite radius.");
    }
    if (skipped.BadWeight > 0)
    {
      vtkWarningMacro("Skipped " << skipped.BadWeight << " particle(s) with a non-finite weight.");
    }
  }

  // Bucket the particles by z-slice (compressed rows, particle order kept within a slice).
  const vtkIdType nz = extent[5] - extent[4] + 1;
  std::vector<vtkIdType> sliceOffsets(nz + 1, 0);
  for (const Particle& p : particles)
  {
    for (int k = p.Lo[2]; k <= p.Hi[2]; ++k)
    {
      ++sliceOffsets[k - extent[4] + 1];
    }
  }
  for (vtkIdType kk = 0; kk < nz; ++kk)
  {
    sliceOffsets[kk + 1] += sliceOffsets[kk];
  }
  std::vector<vtkIdType> sliceParticles(sliceOffsets[nz]);
  std::vector<vtkIdType> fill(sliceOffsets.begin(), sliceOffsets.end() - 1);
  for (vtkIdType id = 0; id < static_cast<vtkIdType>(particles.size()); ++id)
  {
    for (int k = particles[id].Lo[2]; k <= particles[id].Hi[2]; ++k)
    {
      sliceParticles[fill[k - extent[4]]++] = id;
    }
  }

  SampleSlices sampler{ particles, sliceOffsets, sliceParticles, extent, origin, spacing,
    this->Threshold, values };
  vtkSMPTools::For(0, nz, sampler);
  return 1;
}

//------------------------------------------------------------------------------
void vtkMetaballField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelBounds: (" << this->ModelBounds[0] << ", " << this->ModelBounds[1] << ", "
     << this->ModelBounds[2] << ", " << this->ModelBounds[3] << ", " << this->ModelBounds[4] << ", "
     << this->ModelBounds[5] << ")\n";
  os << indent << "BoundsMargin: " << this->BoundsMargin << "\n";
  os << indent << "SampleSpacing: " << this->SampleSpacing << "\n";
  os << indent << "SampleDimensions: (" << this->SampleDimensions[0] << ", "
     << this->SampleDimensions[1] << ", " << this->SampleDimensions[2] << ")\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "DefaultRadius: " << this->DefaultRadius << "\n";
  os << indent << "DefaultWeight: " << this->DefaultWeight << "\n";
}
