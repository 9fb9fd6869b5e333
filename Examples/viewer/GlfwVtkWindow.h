/**
 * GlfwVtkWindow: VTK rendering inside a GLFW window, without VTK::RenderingExternal.
 *
 * GLFW creates the window and an OpenGL 3.2 core context; a vtkGenericOpenGLRenderWindow renders
 * into that context. The generic window owns no context (SetOwnContext(false)) and asks its user,
 * by events, to make the context current, to say whether it is current, whether OpenGL is
 * supported, and to show a finished frame: this class answers them from GLFW
 * (glfwMakeContextCurrent, glfwGetCurrentContext, glfwSwapBuffers). Its size is the window's
 * framebuffer size, in pixels (larger than the window's screen size on high-DPI screens).
 *
 * GLFW's mouse input goes to a vtkGenericRenderWindowInteractor with a trackball camera style
 * (left: orbit, middle: pan, right and wheel: zoom), which is never Start()ed: the program runs
 * its own loop and calls PollEvents()/WaitEvents(). The interactor's own rendering is off; input
 * only marks the window as needing a render (TakeRenderRequest). Keys are not given to VTK (its
 * styles bind letters to actions such as stereo on '3'): they go to the KeyHandler.
 *
 * One GLFW window per program: the constructor initialises GLFW, the destructor releases VTK's
 * graphics resources while the context still exists, then destroys the window and terminates
 * GLFW.
 */
#ifndef GlfwVtkWindow_h
#define GlfwVtkWindow_h

#include "vtkNew.h"

#include <functional>
#include <string>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;
struct GLFWwindow;

class GlfwVtkWindow
{
public:
  /// Opens a window of width x height screen coordinates (invisible when !visible, for headless
  /// runs) with an OpenGL 3.2 core context. Throws std::runtime_error with GLFW's reason when
  /// GLFW cannot start (no display) or the context cannot be created.
  GlfwVtkWindow(int width, int height, const std::string& title, bool visible);
  ~GlfwVtkWindow();
  GlfwVtkWindow(const GlfwVtkWindow&) = delete;
  GlfwVtkWindow& operator=(const GlfwVtkWindow&) = delete;

  vtkGenericOpenGLRenderWindow* GetRenderWindow() const { return this->RenderWindow; }

  /// Called with the character typed (Unicode code point, as the keyboard layout gives it) or,
  /// for Escape, with 27.
  std::function<void(unsigned int)> KeyHandler;

  /// Renders the VTK scene into the window and shows it.
  void Render();

  /// True once after any input or resize that changes what the window shows.
  bool TakeRenderRequest();

  bool ShouldClose() const;
  void RequestClose();

  /// Processes pending GLFW events without waiting.
  static void PollEvents();
  /// Waits at most `seconds` for GLFW events, then processes them.
  static void WaitEvents(double seconds);

private:
  void OnMakeCurrent(vtkObject*, unsigned long, void*);
  void OnIsCurrent(vtkObject*, unsigned long, void* callData);
  void OnSupportsOpenGL(vtkObject*, unsigned long, void* callData);
  void OnIsDirect(vtkObject*, unsigned long, void* callData);
  void OnFrame(vtkObject*, unsigned long, void*);

  static void FramebufferSizeCallback(GLFWwindow* window, int width, int height);
  static void MouseButtonCallback(GLFWwindow* window, int button, int action, int mods);
  static void CursorPositionCallback(GLFWwindow* window, double x, double y);
  static void ScrollCallback(GLFWwindow* window, double dx, double dy);
  static void CharCallback(GLFWwindow* window, unsigned int codepoint);
  static void KeyCallback(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void RefreshCallback(GLFWwindow* window);

  /// Sets the interactor's event position from a GLFW cursor position (screen coordinates, y
  /// down) and modifier keys: framebuffer pixels, y up.
  void SetEventInformation(double x, double y, int mods);

  GLFWwindow* Window = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkNew<vtkGenericRenderWindowInteractor> Interactor;
  bool RenderRequested = true;
};

#endif
