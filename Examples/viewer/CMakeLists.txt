# surftrack_viewer: the tracker live in a GLFW window (VTK renders through
# vtkGenericOpenGLRenderWindow; this VTK has no RenderingExternal module). Needs GLFW >= 3.3
# (Debian: libglfw3-dev); without it the viewer is skipped.
find_package(glfw3 3.3 QUIET)
if (NOT glfw3_FOUND)
  message(WARNING "GLFW 3.3 not found (Debian: apt install libglfw3-dev): surftrack_viewer is not built")
  return ()
endif ()

add_executable(surftrack_viewer
  surftrack_viewer.cxx
  GlfwVtkWindow.cxx
  TrackingView.cxx
  ViewerOptions.cxx)
target_link_libraries(surftrack_viewer
  PRIVATE
    surftrack_common
    SurfaceTracking::Filters
    glfw
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersCore
    VTK::IOImage
    VTK::InteractionStyle
    VTK::RenderingCore
    VTK::RenderingFreeType
    VTK::RenderingOpenGL2
    VTK::RenderingUI)
# The OpenGL render-window, interactor-style and text-rendering factories.
vtk_module_autoinit(
  TARGETS surftrack_viewer
  MODULES SurfaceTracking::Filters VTK::CommonCore VTK::FiltersCore VTK::IOImage
          VTK::InteractionStyle VTK::RenderingCore VTK::RenderingFreeType
          VTK::RenderingOpenGL2 VTK::RenderingUI)
install(TARGETS surftrack_viewer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
