/**
 * SurftrackOptions: the command line of surftrack, as a table (Examples/common/CommandLine.h)
 * bound to the Options it fills, and its --help text.
 *
 * The tracker's parameters are named once, by their option: their values live in a prototype
 * vtkSurfaceTracker (whose defaults are the options' defaults) and are copied to each tracker
 * the program makes.
 */
#ifndef SurfaceTracking_SurftrackOptions_h
#define SurfaceTracking_SurftrackOptions_h

#include "CommandLine.h"

#include "vtkNew.h"
#include "vtkSurfaceTracker.h"

#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace surftrack_cli
{
/// Parameters of a prototype tracker bound to options, and copied to the trackers made.
struct TrackerParameters
{
  vtkNew<vtkSurfaceTracker> Prototype;

  /// A slot reading and writing the prototype through its getter and setter; registers the copy.
  template <typename T>
  surftrack_common::Slot<T> operator()(
    void (vtkSurfaceTracker::*set)(T), T (vtkSurfaceTracker::*get)())
  {
    vtkSurfaceTracker* prototype = this->Prototype;
    this->Copies.push_back(
      [=](vtkSurfaceTracker* tracker) { (tracker->*set)((prototype->*get)()); });
    return { (prototype->*get)(), [=](const T& value) { (prototype->*set)(value); } };
  }

  /// Gives `tracker` the prototype's values of every bound parameter.
  void CopyTo(vtkSurfaceTracker* tracker) const
  {
    for (const auto& copy : this->Copies)
    {
      copy(tracker);
    }
  }

private:
  std::vector<std::function<void(vtkSurfaceTracker*)>> Copies;
};

/// Everything the command line sets; the tracker and scene defaults are read from default
/// instances of the classes, so they are stated in one place only.
struct Options
{
  std::filesystem::path Series;  ///< FIELD.pvd; empty in scene mode
  std::filesystem::path Surface; ///< initial mesh; empty: contour the first frame
  int Scene = -1;                ///< a vtkPaperSceneSource::SceneType; -1: read Series
  double Revolutions = 0;
  int FramesPerRevolution = 0;
  int Grid = 64;         ///< scene field: Grid^3 samples
  std::string ArrayName; ///< empty: the active scalars
  TrackerParameters Tracker;
  std::vector<int> Methods; ///< vtkSurfaceTracker::VelocityMethods, run in turn
  double StartTime = -std::numeric_limits<double>::infinity();
  double EndTime = std::numeric_limits<double>::infinity();
  int Every = 1;   ///< write every Every-th frame (and the last)
  int Threads = 0; ///< 0: STDThread on every core, unless VTK_SMP_BACKEND_IN_USE is set
  bool Quiet = false;
  std::string Output = "surftrack-out";
  bool Help = false;

  Options();
};

/// Parses the command line into `o` (throws surftrack_common::UsageError); for --help prints
/// the help to stdout instead and returns false.
bool ParseArguments(int argc, char* argv[], Options& o);

/// "normal", "total", "curvature", "rigid"; "kanatani", "belyaev".
std::string MethodName(int method);
std::string FormulaName(int formula);
}

#endif
