#include "ViewerOptions.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace
{
// Scene and method names come from the module (vtkPaperSceneSource::GetSceneName,
// vtkSurfaceTracker::GetVelocityMethodName), so the CLI, the viewer and Python agree.
template <typename NameOf, typename FromName>
int ValueOf(
  NameOf nameOf, FromName fromName, int count, const std::string& option, const std::string& name)
{
  const int value = fromName(name.c_str());
  if (value >= 0)
  {
    return value;
  }
  std::string known;
  for (int v = 0; v < count; ++v)
  {
    known += std::string(known.empty() ? "" : ", ") + nameOf(v);
  }
  throw UsageError(option + ": unknown value '" + name + "' (one of: " + known + ")");
}

int SceneFromName(const std::string& option, const std::string& name)
{
  return ValueOf(vtkPaperSceneSource::GetSceneName, vtkPaperSceneSource::GetSceneFromName,
    vtkPaperSceneSource::SCREW + 1, option, name);
}

int MethodFromName(const std::string& option, const std::string& name)
{
  return ValueOf(vtkSurfaceTracker::GetVelocityMethodName,
    vtkSurfaceTracker::GetVelocityMethodFromName, vtkSurfaceTracker::RIGID_COMPLETION + 1, option,
    name);
}

int ParseInt(const std::string& option, const std::string& text, int lo, int hi)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE)
  {
    throw UsageError(option + " needs an integer, not '" + text + "'");
  }
  if (v < lo || v > hi)
  {
    throw UsageError(
      option + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " + text);
  }
  return static_cast<int>(v);
}

double ParsePositive(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v <= 0)
  {
    throw UsageError(option + " needs a positive number, not '" + text + "'");
  }
  return v;
}

/// "WxH" (e.g. 960x720) in screen coordinates.
void ParseSize(const std::string& option, const std::string& text, int& width, int& height)
{
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
  {
    throw UsageError(option + " needs WIDTHxHEIGHT (e.g. 960x720), not '" + text + "'");
  }
  width = ParseInt(option + " width", text.substr(0, x), 64, 16384);
  height = ParseInt(option + " height", text.substr(x + 1), 64, 16384);
}
} // namespace

const char* SceneName(int scene)
{
  const char* name = vtkPaperSceneSource::GetSceneName(scene);
  return name ? name : "?";
}

const char* MethodName(int method)
{
  const char* name = vtkSurfaceTracker::GetVelocityMethodName(method);
  return name ? name : "?";
}

const char* MethodTitle(int method)
{
  const char* title = vtkSurfaceTracker::GetVelocityMethodTitle(method);
  return title ? title : "?";
}

void PrintViewerUsage(std::ostream& os)
{
  const ViewerOptions d;
  os << "usage: surftrack_viewer [options]\n"
        "\n"
        "Tracks a paper scene live (vtkPaperSceneSource -> vtkMetaballField ->\n"
        "vtkSurfaceTracker), one time step per frame, in a GLFW window: the implicit surface\n"
        "(translucent contour of the current field) and the tracked mesh, coloured by\n"
        "Determinacy or by a checker painted on the first frame and carried by the tracker.\n"
        "The text line gives the method, the step and time, and the mean distance of the\n"
        "vertices from their exact positions under the scene's motion, in % of the ball radius.\n"
        "\n"
        "Options:\n"
        "  --scene NAME               rotation, translation, orbit, fused or screw (default "
     << SceneName(d.Scene) << ")\n"
     << "  --grid N                   field sampled on N^3 points (default " << d.Grid << ")\n"
     << "  --frames-per-revolution N  time steps per revolution (default " << d.FramesPerRevolution
     << ")\n"
     << "  --revolutions R            length of the series, in revolutions (default "
     << d.Revolutions << ")\n"
     << "  --method NAME              normal, total, curvature or rigid (default "
     << MethodName(d.Method) << ")\n"
     << "  --colour NAME              determinacy or checker (default "
     << (d.Checker ? "checker" : "determinacy") << ")\n"
     << "  --size WxH                 window size (default " << d.Width << "x" << d.Height
     << ")\n"
        "  --frames N                 headless: run N time steps in an invisible window,\n"
        "                             render, print the text line and exit\n"
        "  --screenshot FILE.png      headless: also write the last frame to FILE.png\n"
        "  -h, --help                 print this help and exit\n"
        "\n"
        "Keys:\n"
        "  1 2 3 4    method: normal / total velocity / curvature invariance / rigid\n"
        "             completion (restarts the run)\n"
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
}

ViewerOptions ParseViewerOptions(int argc, char* argv[])
{
  ViewerOptions o;
  for (int i = 1; i < argc; ++i)
  {
    std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      o.Help = true;
      continue;
    }
    // "--name=value" or "--name value".
    std::string value;
    bool hasValue = false;
    const auto eq = arg.find('=');
    if (arg.rfind("--", 0) == 0 && eq != std::string::npos)
    {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      hasValue = true;
    }
    auto next = [&]() -> std::string {
      if (hasValue)
      {
        return value;
      }
      if (i + 1 >= argc)
      {
        throw UsageError(arg + " needs a value");
      }
      return argv[++i];
    };
    if (arg == "--scene")
    {
      o.Scene = SceneFromName(arg, next());
    }
    else if (arg == "--grid")
    {
      o.Grid = ParseInt(arg, next(), 8, 512);
    }
    else if (arg == "--frames-per-revolution")
    {
      o.FramesPerRevolution = ParseInt(arg, next(), 1, 1 << 20);
    }
    else if (arg == "--revolutions")
    {
      o.Revolutions = ParsePositive(arg, next());
    }
    else if (arg == "--method")
    {
      o.Method = MethodFromName(arg, next());
    }
    else if (arg == "--colour" || arg == "--color")
    {
      const std::string name = next();
      if (name != "determinacy" && name != "checker")
      {
        throw UsageError(arg + ": unknown value '" + name + "' (one of: determinacy, checker)");
      }
      o.Checker = name == "checker";
    }
    else if (arg == "--size")
    {
      ParseSize(arg, next(), o.Width, o.Height);
    }
    else if (arg == "--frames")
    {
      o.Frames = ParseInt(arg, next(), 0, 1 << 24);
    }
    else if (arg == "--screenshot")
    {
      o.Screenshot = next();
      if (o.Screenshot.empty())
      {
        throw UsageError("--screenshot needs a file name");
      }
    }
    else
    {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    }
  }
  return o;
}
