/**
 * SurftrackReport: what surftrack tells about a run: the progress on stderr while it tracks, and
 * at the end the summary on stdout and, with several methods, the table summary.csv.
 */
#ifndef SurfaceTracking_SurftrackReport_h
#define SurfaceTracking_SurftrackReport_h

#include "SurftrackOptions.h"

#include "vtkType.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace surftrack_cli
{
/// What one method's run gives; errors in % of the scene's ball radius.
struct Result
{
  int Method = 0;
  vtkIdType Vertices = 0;
  std::size_t Frames = 0;
  std::size_t Written = 0;
  double StepMilliseconds = 0; ///< total over the steps (frames after the first)
  bool HasError = false;
  double FinalMeanError = 0;
  double FinalMaxError = 0;
  double MeanOverFrames = 0; ///< per-frame mean error averaged over the frames after the first
  std::filesystem::path Collection;

  std::size_t Steps() const { return this->Frames > 0 ? this->Frames - 1 : 0; }
  double MillisecondsPerStep() const
  {
    return this->Steps() ? this->StepMilliseconds / this->Steps() : 0.0;
  }
};

/// Progress on stderr: on a terminal a counter rewritten in place (`\r`), otherwise a line every
/// 10%; nothing when quiet.
class Progress
{
public:
  Progress(bool quiet, std::string label, std::size_t total);
  void Update(std::size_t done);

private:
  bool Enabled;
  bool Terminal;
  std::string Label;
  std::size_t Total;
  int LastDecile = 0;
};

/// The summary on stdout: per method the vertices, frames (`times`: those tracked), time per
/// step, errors (scene mode) and output.
void PrintSummary(
  const Options& o, const std::vector<double>& times, const std::vector<Result>& results);

/// One row per method: vertices, frames, ms per step and, in scene mode, the errors.
void WriteSummaryTable(const std::filesystem::path& csv, const std::vector<Result>& results);
}

#endif
