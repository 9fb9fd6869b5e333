#include "GlfwVtkWindow.h"

#include "vtkCommand.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkGenericRenderWindowInteractor.h"
#include "vtkInteractorStyleTrackballCamera.h"

// VTK loads the OpenGL functions itself; GLFW must not include any OpenGL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdexcept>

namespace
{
/// The description of GLFW's last error, for the exception that reports it.
std::string LastGlfwError()
{
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  return code == GLFW_NO_ERROR ? "unknown reason" : (description ? description : "no description");
}

GlfwVtkWindow* Self(GLFWwindow* window)
{
  return static_cast<GlfwVtkWindow*>(glfwGetWindowUserPointer(window));
}
} // namespace

GlfwVtkWindow::GlfwVtkWindow(int width, int height, const std::string& title, bool visible)
{
  if (!glfwInit())
  {
    throw std::runtime_error("cannot start GLFW: " + LastGlfwError() +
      " (no display? run under xvfb-run for headless use)");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 2);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  // VTK renders into its own framebuffer objects and blits the result: the window's default
  // framebuffer needs neither depth nor multisampling.
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  glfwWindowHint(GLFW_SAMPLES, 0);
  this->Window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!this->Window)
  {
    const std::string reason = LastGlfwError();
    glfwTerminate();
    throw std::runtime_error("cannot create a window with an OpenGL 3.2 core context: " + reason);
  }
  glfwSetWindowUserPointer(this->Window, this);
  glfwMakeContextCurrent(this->Window);
  glfwSwapInterval(visible ? 1 : 0);

  vtkGenericOpenGLRenderWindow* rw = this->RenderWindow;
  rw->SetOwnContext(false);
  rw->SetMapped(true);
  rw->SetIsDirect(true);
  rw->SetSupportsOpenGL(true);
  rw->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &GlfwVtkWindow::OnMakeCurrent);
  rw->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &GlfwVtkWindow::OnIsCurrent);
  rw->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, this, &GlfwVtkWindow::OnSupportsOpenGL);
  rw->AddObserver(vtkCommand::WindowIsDirectEvent, this, &GlfwVtkWindow::OnIsDirect);
  rw->AddObserver(vtkCommand::WindowFrameEvent, this, &GlfwVtkWindow::OnFrame);

  int fbWidth = 0, fbHeight = 0;
  glfwGetFramebufferSize(this->Window, &fbWidth, &fbHeight);
  rw->SetSize(fbWidth, fbHeight);

  vtkNew<vtkInteractorStyleTrackballCamera> style;
  this->Interactor->SetRenderWindow(rw);
  this->Interactor->SetInteractorStyle(style);
  // The program's loop renders once per frame; input only asks for it.
  this->Interactor->EnableRenderOff();
  this->Interactor->UpdateSize(fbWidth, fbHeight);
  this->Interactor->Enable();

  glfwSetFramebufferSizeCallback(this->Window, &GlfwVtkWindow::FramebufferSizeCallback);
  glfwSetMouseButtonCallback(this->Window, &GlfwVtkWindow::MouseButtonCallback);
  glfwSetCursorPosCallback(this->Window, &GlfwVtkWindow::CursorPositionCallback);
  glfwSetScrollCallback(this->Window, &GlfwVtkWindow::ScrollCallback);
  glfwSetCharCallback(this->Window, &GlfwVtkWindow::CharCallback);
  glfwSetKeyCallback(this->Window, &GlfwVtkWindow::KeyCallback);
  glfwSetWindowRefreshCallback(this->Window, &GlfwVtkWindow::RefreshCallback);
}

GlfwVtkWindow::~GlfwVtkWindow()
{
  // Release buffers, textures and shaders while their context exists; afterwards the render
  // window's events find no window and do nothing.
  this->RenderWindow->Finalize();
  this->RenderWindow->RemoveAllObservers();
  glfwDestroyWindow(this->Window);
  this->Window = nullptr;
  glfwTerminate();
}

void GlfwVtkWindow::Render()
{
  this->RenderWindow->Render();
  this->RenderRequested = false;
}

bool GlfwVtkWindow::TakeRenderRequest()
{
  const bool requested = this->RenderRequested;
  this->RenderRequested = false;
  return requested;
}

bool GlfwVtkWindow::ShouldClose() const
{
  return glfwWindowShouldClose(this->Window);
}

void GlfwVtkWindow::RequestClose()
{
  glfwSetWindowShouldClose(this->Window, GLFW_TRUE);
}

void GlfwVtkWindow::PollEvents()
{
  glfwPollEvents();
}

void GlfwVtkWindow::WaitEvents(double seconds)
{
  glfwWaitEventsTimeout(seconds);
}

//------------------------------------------------------------------------------
// The generic render window's questions, answered from GLFW.

void GlfwVtkWindow::OnMakeCurrent(vtkObject*, unsigned long, void*)
{
  glfwMakeContextCurrent(this->Window);
}

void GlfwVtkWindow::OnIsCurrent(vtkObject*, unsigned long, void* callData)
{
  *static_cast<bool*>(callData) = this->Window && glfwGetCurrentContext() == this->Window;
}

void GlfwVtkWindow::OnSupportsOpenGL(vtkObject*, unsigned long, void* callData)
{
  // The context was created as 3.2 core, VTK's minimum.
  *static_cast<int*>(callData) = this->Window ? 1 : 0;
}

void GlfwVtkWindow::OnIsDirect(vtkObject*, unsigned long, void* callData)
{
  *static_cast<int*>(callData) = 1;
}

void GlfwVtkWindow::OnFrame(vtkObject*, unsigned long, void*)
{
  glfwSwapBuffers(this->Window);
}

//------------------------------------------------------------------------------
// GLFW input, given to the interactor.

void GlfwVtkWindow::SetEventInformation(double x, double y, int mods)
{
  // Cursor positions are in screen coordinates; VTK's are framebuffer pixels, origin bottom left.
  int width = 0, height = 0, fbWidth = 0, fbHeight = 0;
  glfwGetWindowSize(this->Window, &width, &height);
  glfwGetFramebufferSize(this->Window, &fbWidth, &fbHeight);
  const double sx = width > 0 ? static_cast<double>(fbWidth) / width : 1.0;
  const double sy = height > 0 ? static_cast<double>(fbHeight) / height : 1.0;
  this->Interactor->SetEventInformationFlipY(static_cast<int>(x * sx), static_cast<int>(y * sy),
    (mods & GLFW_MOD_CONTROL) ? 1 : 0, (mods & GLFW_MOD_SHIFT) ? 1 : 0);
}

void GlfwVtkWindow::FramebufferSizeCallback(GLFWwindow* window, int width, int height)
{
  GlfwVtkWindow* self = Self(window);
  self->Interactor->UpdateSize(width, height);
  self->RenderRequested = true;
}

void GlfwVtkWindow::MouseButtonCallback(GLFWwindow* window, int button, int action, int mods)
{
  GlfwVtkWindow* self = Self(window);
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  self->SetEventInformation(x, y, mods);
  const bool press = action == GLFW_PRESS;
  unsigned long event = vtkCommand::NoEvent;
  switch (button)
  {
    case GLFW_MOUSE_BUTTON_LEFT:
      event = press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
      break;
    case GLFW_MOUSE_BUTTON_MIDDLE:
      event = press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
      break;
    case GLFW_MOUSE_BUTTON_RIGHT:
      event = press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
      break;
    default:
      return;
  }
  self->Interactor->InvokeEvent(event, nullptr);
  self->RenderRequested = true;
}

void GlfwVtkWindow::CursorPositionCallback(GLFWwindow* window, double x, double y)
{
  GlfwVtkWindow* self = Self(window);
  int mods = 0;
  if (glfwGetKey(window, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
    glfwGetKey(window, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS)
  {
    mods |= GLFW_MOD_CONTROL;
  }
  if (glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
    glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
  {
    mods |= GLFW_MOD_SHIFT;
  }
  self->SetEventInformation(x, y, mods);
  self->Interactor->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
  // Only a drag changes the view.
  for (int button : { GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_MIDDLE, GLFW_MOUSE_BUTTON_RIGHT })
  {
    if (glfwGetMouseButton(window, button) == GLFW_PRESS)
    {
      self->RenderRequested = true;
    }
  }
}

void GlfwVtkWindow::ScrollCallback(GLFWwindow* window, double, double dy)
{
  if (dy == 0)
  {
    return;
  }
  GlfwVtkWindow* self = Self(window);
  double x = 0, y = 0;
  glfwGetCursorPos(window, &x, &y);
  self->SetEventInformation(x, y, 0);
  self->Interactor->InvokeEvent(
    dy > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, nullptr);
  self->RenderRequested = true;
}

void GlfwVtkWindow::CharCallback(GLFWwindow* window, unsigned int codepoint)
{
  GlfwVtkWindow* self = Self(window);
  if (self->KeyHandler)
  {
    self->KeyHandler(codepoint);
  }
}

void GlfwVtkWindow::KeyCallback(GLFWwindow* window, int key, int, int action, int)
{
  GlfwVtkWindow* self = Self(window);
  if (key == GLFW_KEY_ESCAPE && action == GLFW_PRESS && self->KeyHandler)
  {
    self->KeyHandler(27);
  }
}

void GlfwVtkWindow::RefreshCallback(GLFWwindow* window)
{
  Self(window)->RenderRequested = true;
}
