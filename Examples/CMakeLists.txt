# surftrack: the command-line tracker. Plain VTK only (no ParaView classes), so it also builds
# against a plain VTK >= 9.2.
add_executable(surftrack surftrack.cxx)
target_link_libraries(surftrack
  PRIVATE
    SurfaceTracking::Filters
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOXML
    VTK::IOXMLParser)
vtk_module_autoinit(
  TARGETS surftrack
  MODULES SurfaceTracking::Filters VTK::CommonCore VTK::CommonDataModel
          VTK::CommonExecutionModel VTK::IOXML VTK::IOXMLParser)
install(TARGETS surftrack RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The GLFW viewer (Examples/viewer/README.md).
add_subdirectory(viewer)

# The step-cost benchmark (Examples/BENCHMARK.md).
add_subdirectory(benchmark)
