/**
 * TemporalImageSource: a temporal vtkImageData source over a list of frames, each made on request
 * by a callback.
 *
 * It publishes the frames' times as TIME_STEPS and TIME_RANGE (none when the list is empty: a
 * source without time) and the series' grid given by a callback (WHOLE_EXTENT, and ORIGIN,
 * SPACING, DIRECTION and the active scalars' type as known). For each UPDATE_TIME_STEP it makes
 * the frame with that time (the last one at or before it, with the tracker's slack for
 * round-off) by the frame callback and stamps it with DATA_TIME_STEP. A callback that fails
 * returns why; the request fails with that message as its VTK error.
 *
 * The frames come from anywhere: files (PvdSeries.h), grids already sampled (the benchmark), a
 * function of x and t (the robustness tests).
 */
#ifndef SurfaceTracking_TemporalImageSource_h
#define SurfaceTracking_TemporalImageSource_h

#include "vtkImageAlgorithm.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace surftrack_common
{
/// Slack for comparing time values, as vtkSurfaceTracker does: 1e-9 (|t| + 1).
double TimeSlack(double t);

class TemporalImageSource : public vtkImageAlgorithm
{
public:
  static TemporalImageSource* New();
  vtkTypeMacro(TemporalImageSource, vtkImageAlgorithm);

  /// Sets WHOLE_EXTENT, and ORIGIN, SPACING, DIRECTION and the scalars' type as known, on the
  /// output information. Returns "" or why it cannot.
  using GridFunction = std::function<std::string(vtkInformation* info)>;
  /// Fills `output` with frame `index`, the last time step at or before `time` (0 without time
  /// steps); `time` is the requested UPDATE_TIME_STEP, or when none is requested the first time
  /// step (0 without time steps). Returns "" or why it cannot.
  using FrameFunction =
    std::function<std::string(std::size_t index, double time, vtkImageData* output)>;

  /// The frames' times, increasing; empty: no TIME_STEPS (one frame, index 0, time 0).
  void SetTimeSteps(std::vector<double> times);
  const std::vector<double>& GetTimeSteps() const { return this->TimeSteps; }
  void SetGridFunction(GridFunction grid);
  void SetFrameFunction(FrameFunction frame);

protected:
  TemporalImageSource();
  ~TemporalImageSource() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  TemporalImageSource(const TemporalImageSource&) = delete;
  void operator=(const TemporalImageSource&) = delete;

  std::vector<double> TimeSteps;
  GridFunction Grid;
  FrameFunction Frame;
};
}

#endif
