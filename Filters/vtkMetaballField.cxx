#include "vtkMetaballField.h"

#include "vtkArrayDispatch.h"
#include "vtkDataArrayRange.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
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

// Origin (the minimum corner) and spacing of the grid spanning `bounds` with `dims` points
// per axis. False if the bounds are not finite or some min is not below its max.
bool GridGeometry(const double bounds[6], const int dims[3], double origin[3], double spacing[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const double lo = bounds[2 * a];
    const double hi = bounds[2 * a + 1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    {
      return false;
    }
    origin[a] = lo;
    spacing[a] = (hi - lo) / (dims[a] - 1);
  }
  return true;
}

// A particle that contributes to the sampled extent: its centre, 1/sigma^2, weight, and the
// inclusive index box [Lo, Hi] of the extent's grid points within distance sigma per axis.
struct Particle
{
  double Center[3];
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
    if (!std::isfinite(p.Center[0]) || !std::isfinite(p.Center[1]) || !std::isfinite(p.Center[2]))
    {
      ++skipped.BadPosition;
      continue;
    }
    if (!std::isfinite(sigma) || !(sigma > 0.0))
    {
      ++skipped.BadRadius;
      continue;
    }
    if (!std::isfinite(p.Weight))
    {
      ++skipped.BadWeight;
      continue;
    }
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
          for (int i = p.Lo[0]; i <= p.Hi[0]; ++i)
          {
            const double dx = this->Origin[0] + i * this->Spacing[0] - p.Center[0];
            const double r2 = (dx * dx + dyz2) * p.InvRadius2;
            if (r2 < 1.0)
            {
              const double s = 1.0 - r2;
              row[i] += p.Weight * s * s * s;
            }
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

vtkStandardNewMacro(vtkMetaballField);

//------------------------------------------------------------------------------
vtkMetaballField::vtkMetaballField()
  : ModelBounds{ -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 }
  , SampleDimensions{ 64, 64, 64 }
  , Threshold(0.3)
  , DefaultRadius(1.0)
  , DefaultWeight(1.0)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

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
int vtkMetaballField::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  double origin[3];
  double spacing[3];
  if (!GridGeometry(this->ModelBounds, this->SampleDimensions, origin, spacing))
  {
    vtkErrorMacro("Invalid ModelBounds: each min must be finite and less than its max.");
    return 0;
  }
  const int wholeExtent[6] = { 0, this->SampleDimensions[0] - 1, 0, this->SampleDimensions[1] - 1,
    0, this->SampleDimensions[2] - 1 };
  // TIME_STEPS and TIME_RANGE were already copied from the input by the executive.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_DOUBLE, 1);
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

  double origin[3];
  double spacing[3];
  if (!output || !GridGeometry(this->ModelBounds, this->SampleDimensions, origin, spacing))
  {
    vtkErrorMacro("Invalid ModelBounds: each min must be finite and less than its max.");
    return 0;
  }
  int extent[6];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), extent);
  output->SetExtent(extent);
  output->SetOrigin(origin);
  output->SetSpacing(spacing);

  vtkNew<vtkDoubleArray> field;
  field->SetName("Metaball");
  field->SetNumberOfTuples(output->GetNumberOfPoints());
  output->GetPointData()->SetScalars(field);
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
    this->Threshold, field->GetPointer(0) };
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
  os << indent << "SampleDimensions: (" << this->SampleDimensions[0] << ", "
     << this->SampleDimensions[1] << ", " << this->SampleDimensions[2] << ")\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "DefaultRadius: " << this->DefaultRadius << "\n";
  os << indent << "DefaultWeight: " << this->DefaultWeight << "\n";
}
