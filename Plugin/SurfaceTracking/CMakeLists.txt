# The plugin wraps the module built at the top level (SurfaceTracking::Filters, by name: no
# MODULE_FILES, so its sources are not built again) for the client-server layer, and adds the
# server-manager XML of its three classes.
paraview_add_plugin(SurfaceTracking
  VERSION            "${PROJECT_VERSION}"
  MODULES            SurfaceTracking::Filters
  SERVER_MANAGER_XML SurfaceTracking.xml
  XML_DOCUMENTATION  OFF)
