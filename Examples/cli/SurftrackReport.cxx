#include "SurftrackReport.h"

#include "Messages.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <stdexcept>

#ifdef _WIN32
#include <io.h>
#define surftrack_isatty(fd) _isatty(fd)
#define surftrack_fileno(f) _fileno(f)
#else
#include <unistd.h>
#define surftrack_isatty(fd) isatty(fd)
#define surftrack_fileno(f) fileno(f)
#endif

namespace surftrack_cli
{
Progress::Progress(bool quiet, std::string label, std::size_t total)
  : Enabled(!quiet)
  , Terminal(surftrack_isatty(surftrack_fileno(stderr)) != 0)
  , Label(std::move(label))
  , Total(std::max<std::size_t>(total, 1))
{
}

void Progress::Update(std::size_t done)
{
  if (!this->Enabled)
  {
    return;
  }
  const int percent = static_cast<int>(100 * done / this->Total);
  if (this->Terminal)
  {
    std::cerr << "\rsurftrack: " << this->Label << ": frame " << done << "/" << this->Total << " ("
              << percent << "%)" << (done == this->Total ? "\n" : "") << std::flush;
  }
  else if (percent / 10 > this->LastDecile || done == this->Total)
  {
    this->LastDecile = percent / 10;
    std::cerr << "surftrack: " << this->Label << ": " << percent << "% (" << done << "/"
              << this->Total << " frames)\n";
  }
}

void PrintSummary(
  const Options& o, const std::vector<double>& times, const std::vector<Result>& results)
{
  std::cout << std::fixed;
  for (const Result& r : results)
  {
    std::cout << "method " << MethodName(r.Method);
    if (r.Method == vtkSurfaceTracker::CURVATURE_INVARIANCE)
    {
      std::cout << " (formula " << FormulaName(o.Tracker.Prototype->GetCurvatureFormula()) << ")";
    }
    std::cout << "\n  vertices           " << r.Vertices << "\n  frames tracked     " << r.Frames
              << std::setprecision(6) << std::defaultfloat << " (t = " << times.front() << " to "
              << times.back() << "), " << r.Written << " written"
              << "\n  time per step      " << std::fixed << std::setprecision(3);
    if (r.Steps())
    {
      std::cout << r.MillisecondsPerStep() << " ms (" << r.Steps() << " steps, "
                << vtkSMPTools::GetEstimatedNumberOfThreads() << " thread(s), "
                << vtkSMPTools::GetBackend() << ")";
    }
    else
    {
      std::cout << "- (a single frame)";
    }
    if (r.HasError)
    {
      std::cout << std::setprecision(4) << "\n  error at end       mean " << r.FinalMeanError
                << " %, max " << r.FinalMaxError << " % of the ball radius"
                << "\n  error over frames  mean " << r.MeanOverFrames << " % of the ball radius";
    }
    std::cout << "\n  output             " << r.Collection.string() << "\n";
  }
  if (results.size() > 1)
  {
    std::cout << "summary            " << (std::filesystem::path(o.Output) / "summary.csv").string()
              << "\n";
  }
}

void WriteSummaryTable(const std::filesystem::path& csv, const std::vector<Result>& results)
{
  std::ofstream out(csv);
  const bool errors = !results.empty() && results.front().HasError;
  out << "method,vertices,frames,ms_per_step"
      << (errors ? ",mean_error_pct,max_error_pct,mean_over_frames_pct" : "") << "\n";
  out << std::setprecision(8);
  for (const Result& r : results)
  {
    out << MethodName(r.Method) << "," << r.Vertices << "," << r.Frames << ",";
    if (r.Steps())
    {
      out << r.MillisecondsPerStep();
    }
    if (errors)
    {
      out << "," << r.FinalMeanError << "," << r.FinalMaxError << "," << r.MeanOverFrames;
    }
    out << "\n";
  }
  out.close();
  if (!out)
  {
    throw std::runtime_error("cannot write " + surftrack_common::Quoted(csv));
  }
}
}
