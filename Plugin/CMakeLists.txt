# The SurfaceTracking ParaView plugin. paraview_plugin_build adds SurfaceTracking/ (the folder of
# paraview.plugin) and puts the plugin in
#   <build>/lib/paraview-<major>.<minor>/plugins/SurfaceTracking/SurfaceTracking.so
# (installed under <prefix>/<libdir>/paraview-<major>.<minor>/plugins/SurfaceTracking/).
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/SurfaceTracking/paraview.plugin"
  PROVIDES_PLUGINS  surfacetracking_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

set(surfacetracking_plugin_subdir
  "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins")
# For the tests and the example: the folder holding SurfaceTracking.so.
set(SURFACETRACKING_PLUGIN_DIR
  "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/${surfacetracking_plugin_subdir}/SurfaceTracking"
  CACHE INTERNAL "Build-tree folder of the SurfaceTracking ParaView plugin")

# The XML help generator needs Qt tools, which are not required here.
paraview_plugin_build(
  PLUGINS                   ${surfacetracking_plugins}
  LIBRARY_DESTINATION       "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY      "${surfacetracking_plugin_subdir}"
  RUNTIME_DESTINATION       "${CMAKE_INSTALL_BINDIR}"
  PLUGINS_FILE_NAME         "surfacetracking.plugins.xml"
  DISABLE_XML_DOCUMENTATION ON)
