/**
 * surftrack_viewer: vtkSurfaceTracker as desktop users meet it, live in a GLFW window.
 *
 * A paper scene (vtkPaperSceneSource -> vtkMetaballField -> vtkSurfaceTracker, see TrackingView)
 * advances one time step per frame while the user orbits the camera, switches the velocity
 * method, fairing and colouring, pauses, steps and saves screenshots (keys in --help). VTK renders
 * into the GLFW window's OpenGL context through vtkGenericOpenGLRenderWindow (see GlfwVtkWindow).
 *
 * Headless mode (--frames N, --screenshot FILE): N steps in an invisible window, one render, the
 * PNG, the text line on stdout, exit 0. It needs an X server like any GLX program: under
 * `xvfb-run -a` when there is no display. Exit status 1 when GLFW, the OpenGL context or the
 * tracking fails, 2 on a bad command line.
 */
#include "CommandLine.h"
#include "GlfwVtkWindow.h"
#include "Messages.h"
#include "Tracking.h"
#include "TrackingView.h"
#include "ViewerOptions.h"

#include "vtkFloatingPointExceptions.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

namespace
{
/// Writes what the window shows to a PNG file; throws std::runtime_error on failure.
void SaveScreenshot(GlfwVtkWindow& window, const std::string& file)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window.GetRenderWindow());
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(file.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(file))
  {
    throw std::runtime_error("cannot write the screenshot '" + file + "'");
  }
}

/// surftrack_viewer_NNN.png: the first name not yet taken in the current folder.
std::string NextScreenshotName()
{
  for (int i = 0;; ++i)
  {
    char name[64];
    std::snprintf(name, sizeof(name), "surftrack_viewer_%03d.png", i);
    if (!std::filesystem::exists(name))
    {
      return name;
    }
  }
}

int RunHeadless(const ViewerOptions& o, GlfwVtkWindow& window, TrackingView& view)
{
  if (o.Frames > view.GetNumberOfSteps())
  {
    throw std::runtime_error("--frames " + std::to_string(o.Frames) + " is past the series' " +
      std::to_string(view.GetNumberOfSteps()) + " steps (raise --revolutions)");
  }
  for (int k = 0; k < o.Frames; ++k)
  {
    view.Advance();
  }
  window.Render();
  if (!o.Screenshot.empty())
  {
    SaveScreenshot(window, o.Screenshot);
  }
  std::cout << view.StatusLine() << "\n";
  return 0;
}

int RunInteractive(GlfwVtkWindow& window, TrackingView& view)
{
  bool paused = false;
  bool stepOnce = false;
  std::string message; // the last action's result or failure, shown until the next key
  auto note = [&]() {
    std::string text = view.AtEnd() ? "end: R restarts" : (paused ? "paused" : "");
    if (!message.empty())
    {
      text += (text.empty() ? "" : " | ") + message;
    }
    view.SetNote(text);
  };
  // Keys that change the tracking restart it, and may fail like a step does.
  auto guarded = [&](auto action) {
    try
    {
      action();
    }
    catch (const std::exception& e)
    {
      message = e.what();
      paused = true;
    }
  };
  window.KeyHandler = [&](unsigned int key) {
    message.clear();
    switch (key)
    {
      case '1':
      case '2':
      case '3':
      case '4':
      case '5':
        guarded([&] { view.SetMethod(static_cast<int>(key - '1')); });
        break;
      case 'f':
      case 'F':
        guarded([&] { view.ToggleFairing(); });
        break;
      case 'c':
      case 'C':
        view.ToggleColouring();
        break;
      case ' ':
        paused = !paused;
        break;
      case 'n':
      case 'N':
        stepOnce = paused;
        break;
      case 'r':
      case 'R':
        guarded([&] { view.Restart(); });
        break;
      case 's':
      case 'S':
        guarded([&] {
          const std::string file = NextScreenshotName();
          SaveScreenshot(window, file);
          std::cout << "saved " << file << std::endl;
          message = "saved " + file;
        });
        break;
      case 'q':
      case 'Q':
      case 27:
        window.RequestClose();
        break;
      default:
        return;
    }
    note();
    window.Render();
  };

  note();
  window.Render();
  while (!window.ShouldClose())
  {
    if ((paused || view.AtEnd()) && !stepOnce)
    {
      GlfwVtkWindow::WaitEvents(0.1);
    }
    else
    {
      GlfwVtkWindow::PollEvents();
    }
    const bool step = (!paused || stepOnce) && !view.AtEnd();
    stepOnce = false;
    if (step)
    {
      guarded([&] { view.Advance(); });
      if (view.AtEnd())
      {
        paused = true;
      }
      note();
    }
    if (step || window.TakeRenderRequest())
    {
      window.Render();
    }
  }
  return 0;
}
} // namespace

int main(int argc, char* argv[])
{
  // VTK's messages as one line each; the errors also as they come (an interactive run does not
  // ask for every one), and the tracking's in its failure message.
  surftrack_common::MessageLog* log = surftrack_common::MessageLog::Install("surftrack_viewer");
  log->EchoErrors = true;
  return surftrack_common::RunProgram("surftrack_viewer", [&]() {
    ViewerOptions options;
    if (!ParseViewerOptions(argc, argv, options))
    {
      return 0; // --help
    }
    // Mesa's llvmpipe raises floating-point exceptions that are masked by default; a test
    // driver or a debugger that unmasks them would crash it (SIGFPE).
    vtkFloatingPointExceptions::Disable();
    surftrack_common::UseEveryCore();
    // The window first: without a display, fail before the tracking's first frame.
    GlfwVtkWindow window(options.Width, options.Height, "surftrack_viewer", !options.Headless());
    TrackingView view(options, log);
    window.GetRenderWindow()->AddRenderer(view.GetRenderer());
    view.SetNote(""); // the text size follows the window's
    return options.Headless() ? RunHeadless(options, window, view) : RunInteractive(window, view);
  });
}
