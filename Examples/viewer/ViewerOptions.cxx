#include "ViewerOptions.h"

#include "CommandLine.h"

#include <iostream>

namespace
{
using namespace surftrack_common;

const char* const Usage =
  "usage: surftrack_viewer [options]\n"
  "\n"
  "Tracks a paper scene live (vtkPaperSceneSource -> vtkMetaballField ->\n"
  "vtkSurfaceTracker), one time step per frame, in a GLFW window: the implicit surface\n"
  "(translucent contour of the current field) and the tracked mesh, coloured by\n"
  "Determinacy or by a checker painted on the first frame and carried by the tracker.\n"
  "The text line gives the method, the step and time, and the mean distance of the\n"
  "vertices from their exact positions under the scene's motion, in % of the ball radius.\n";

const char* const Keys =
  "Keys:\n"
  "  1 2 3 4 5  method: normal / total velocity / curvature invariance / rigid completion /\n"
  "             band flow (restarts the run)\n"
  "  F          fairing on/off (10 <-> 0 passes per step; restarts the run)\n"
  "  C          colouring: Determinacy (log scale, blue 1e-4 or less .. red 1) /\n"
  "             the checker painted on the first frame\n"
  "  Space      pause / resume\n"
  "  N          one step (when paused)\n"
  "  R          restart from the first frame\n"
  "  S          save a screenshot, surftrack_viewer_NNN.png in the current folder\n"
  "  Q, Esc     quit\n"
  "Mouse: left drag orbits, right drag or wheel zooms, middle drag pans\n"
  "(shift + left pans, ctrl + left spins).\n"
  "\n"
  "The run pauses at the end of the series. Exit status: 0 success, 1 runtime failure\n"
  "(no display, no OpenGL 3.2 context, tracking failed), 2 bad usage.\n";

/// "WxH" (e.g. 960x720) in screen coordinates.
void ParseSize(const std::string& option, const std::string& text, int& width, int& height)
{
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
  {
    throw UsageError(option + " needs WIDTHxHEIGHT (e.g. 960x720), not '" + text + "'");
  }
  width = ParseInteger(option + " width", text.substr(0, x), 64, 16384);
  height = ParseInteger(option + " height", text.substr(x + 1), 64, 16384);
}
} // namespace

const char* MethodTitle(int method)
{
  const char* title = vtkSurfaceTracker::GetVelocityMethodTitle(method);
  return title ? title : "?";
}

bool ParseViewerOptions(int argc, char* argv[], ViewerOptions& o)
{
  // Scene and method names come from the module (vtkPaperSceneSource::GetSceneName,
  // vtkSurfaceTracker::GetVelocityMethodName), so the CLI, the viewer and Python agree.
  const Choices scenes =
    ChoicesOf(vtkPaperSceneSource::GetSceneName, vtkPaperSceneSource::SCREW + 1);
  const Choices methods =
    ChoicesOf(vtkSurfaceTracker::GetVelocityMethodName, vtkSurfaceTracker::BAND_FLOW + 1);
  const Choices colours = { { "determinacy", 0 }, { "checker", 1 } };

  CommandLine cl(Usage, Keys);
  cl.Section("Options:");
  cl.Choice("--scene", "NAME", JoinNames(scenes, ", ", " or "), Bind(o.Scene), scenes);
  cl.Integer("--grid", "N", "field sampled on N^3 points", Bind(o.Grid), 8, 512);
  cl.Integer("--frames-per-revolution", "N", "time steps per revolution",
    Bind(o.FramesPerRevolution), 1, 1 << 20);
  cl.Real("--revolutions", "R", "length of the series, in revolutions", Bind(o.Revolutions),
    Bounds::Positive());
  cl.Choice("--method", "NAME", JoinNames(methods, ", ", " or "), Bind(o.Method), methods);
  cl.Choice("--colour, --color", "NAME", JoinNames(colours, ", ", " or "),
    { o.Checker ? 1 : 0, [&o](const int& colour) { o.Checker = colour == 1; } }, colours);
  cl.Custom("--size", "WxH", "window size",
      [&o](const std::string& name, const std::string& size) {
        ParseSize(name, size, o.Width, o.Height);
      })
    .DefaultValue(std::to_string(o.Width) + "x" + std::to_string(o.Height));
  cl.Integer("--frames", "N",
      "headless: run N time steps in an invisible window, render, print the text line and exit",
      Bind(o.Frames), 0, 1 << 24)
    .DefaultText("");
  cl.Text("--screenshot", "FILE.png", "headless: also write the last frame to FILE.png",
    Bind(o.Screenshot));
  cl.Flag("-h, --help", "print this help and exit", Bind(o.Help));
  cl.Parse(argc, argv);
  if (o.Help)
  {
    cl.PrintHelp(std::cout);
  }
  return !o.Help;
}
