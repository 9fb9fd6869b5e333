#include "TemporalImageSource.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>

namespace surftrack_common
{
using SDDP = vtkStreamingDemandDrivenPipeline;

double TimeSlack(double t)
{
  return 1e-9 * (std::abs(t) + 1.0);
}

vtkStandardNewMacro(TemporalImageSource);

TemporalImageSource::TemporalImageSource()
{
  this->SetNumberOfInputPorts(0);
}

void TemporalImageSource::SetTimeSteps(std::vector<double> times)
{
  this->TimeSteps = std::move(times);
  this->Modified();
}

void TemporalImageSource::SetGridFunction(GridFunction grid)
{
  this->Grid = std::move(grid);
  this->Modified();
}

void TemporalImageSource::SetFrameFunction(FrameFunction frame)
{
  this->Frame = std::move(frame);
  this->Modified();
}

int TemporalImageSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const std::string error = this->Grid ? this->Grid(info) : "no grid function";
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  const std::vector<double>& t = this->TimeSteps;
  if (t.empty())
  {
    info->Remove(SDDP::TIME_STEPS());
    info->Remove(SDDP::TIME_RANGE());
    return 1;
  }
  info->Set(SDDP::TIME_STEPS(), t.data(), static_cast<int>(t.size()));
  const double range[2] = { t.front(), t.back() };
  info->Set(SDDP::TIME_RANGE(), range, 2);
  return 1;
}

int TemporalImageSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const std::vector<double>& times = this->TimeSteps;
  double t = times.empty() ? 0.0 : times.front();
  if (info->Has(SDDP::UPDATE_TIME_STEP()))
  {
    t = info->Get(SDDP::UPDATE_TIME_STEP());
  }
  std::size_t index = 0;
  while (index + 1 < times.size() && times[index + 1] <= t + TimeSlack(t))
  {
    ++index;
  }
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  const std::string error = this->Frame ? this->Frame(index, t, output) : "no frame function";
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!times.empty())
  {
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), times[index]);
  }
  return 1;
}
}
