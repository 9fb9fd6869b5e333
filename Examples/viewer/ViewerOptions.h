/**
 * ViewerOptions: the command line of surftrack_viewer (what to track, how, and whether to run
 * interactively or headless), as a table (Examples/common/CommandLine.h) with its help text.
 */
#ifndef ViewerOptions_h
#define ViewerOptions_h

#include "vtkPaperSceneSource.h"
#include "vtkSurfaceTracker.h"

#include <string>

struct ViewerOptions
{
  int Scene = vtkPaperSceneSource::ROTATION;
  int Grid = 48;                             ///< metaball field sampled on Grid^3 points
  int FramesPerRevolution = 120;             ///< scene time steps per revolution (per unit time)
  double Revolutions = 3;                    ///< length of the series, in revolutions
  int Method = vtkSurfaceTracker::BAND_FLOW; ///< the tracker's default
  bool Checker = false; ///< colour by the painted checker instead of Determinacy
  int Width = 960;      ///< window size in screen coordinates
  int Height = 720;
  int Frames = -1;        ///< headless: time steps to run before the screenshot; -1 = interactive
  std::string Screenshot; ///< headless: PNG written after the last step (empty: none)
  bool Help = false;

  /// --frames or --screenshot given: run, save, exit, in an invisible window.
  bool Headless() const { return this->Frames >= 0 || !this->Screenshot.empty(); }
};

/// Parses argv into `o` (throws surftrack_common::UsageError); for --help prints the help (the
/// options with their defaults, the keys and the mouse buttons) to stdout instead and returns
/// false.
bool ParseViewerOptions(int argc, char* argv[], ViewerOptions& o);

/// "normal velocity", "total velocity", ... for the on-screen text.
const char* MethodTitle(int method);

#endif
