#surftrack_common : the pieces the programs share(Examples / common/*.h say what each holds): the
# option table, VTK's messages as one line, the temporal image source, the .pvd series reader
# and writer, the scene -> field wiring, and stepping the tracker with the exact error. Plain
# VTK only, like the CLI.
add_library(surftrack_common STATIC
  CommandLine.cxx
  Messages.cxx
  PvdSeries.cxx
  SceneField.cxx
  TemporalImageSource.cxx
  Tracking.cxx)
target_include_directories(surftrack_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(surftrack_common
  PUBLIC
    SurfaceTracking::Filters
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::IOXML
    VTK::IOXMLParser)
