# The pieces the programs share (the option table, the .pvd series, the scene wiring, the exact
# error).
add_subdirectory(common)

# surftrack: the command-line tracker (its option table and report in cli/). Plain VTK only (no
# ParaView classes), so it also builds against a plain VTK >= 9.2.
add_executable(surftrack
  surftrack.cxx
  cli/SurftrackOptions.cxx
  cli/SurftrackReport.cxx)
target_include_directories(surftrack PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cli")
target_link_libraries(surftrack PRIVATE surftrack_common) # and through it the VTK modules below
vtk_module_autoinit(
  TARGETS surftrack
  MODULES SurfaceTracking::Filters VTK::CommonCore VTK::CommonDataModel
          VTK::CommonExecutionModel VTK::IOXML VTK::IOXMLParser)
install(TARGETS surftrack RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# The GLFW viewer (Examples/viewer/README.md).
add_subdirectory(viewer)

# The step-cost benchmark (Examples/BENCHMARK.md).
add_subdirectory(benchmark)
