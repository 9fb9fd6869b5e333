# pvbatch tests of the ParaView plugin (label "plugin"). The rendering test needs an X server:
# run ctest under xvfb-run. Both scripts import helpers from Examples/pvpython_track.py.
find_program(SURFACETRACKING_PVBATCH pvbatch HINTS /usr/bin DOC "ParaView's pvbatch")
if (NOT SURFACETRACKING_PVBATCH)
  message(WARNING "pvbatch not found: the plugin tests are not added")
  return ()
endif ()

# PYTHONDONTWRITEBYTECODE: no __pycache__ in the source tree's Examples/.
set(surfacetracking_plugin_test_env
  "PYTHONPATH=${CMAKE_SOURCE_DIR}/Examples"
  "PYTHONDONTWRITEBYTECODE=1"
  "SURFACETRACKING_BASELINE_DIR=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline"
  "SURFACETRACKING_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")

# Loaded explicitly: LoadPlugin($SURFACETRACKING_PLUGIN, remote=False, ns=globals()).
add_test(NAME Plugin.TestPluginTracking
  COMMAND "${SURFACETRACKING_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginTracking.py")
set_tests_properties(Plugin.TestPluginTracking PROPERTIES
  ENVIRONMENT
    "${surfacetracking_plugin_test_env};SURFACETRACKING_PLUGIN=${SURFACETRACKING_PLUGIN_DIR}/SurfaceTracking.so"
  LABELS plugin
  TIMEOUT 60)

# Auto-loaded by ParaView from PV_PLUGIN_PATH.
add_test(NAME Plugin.TestPluginRendering
  COMMAND "${SURFACETRACKING_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginRendering.py")
set_tests_properties(Plugin.TestPluginRendering PROPERTIES
  ENVIRONMENT "${surfacetracking_plugin_test_env};PV_PLUGIN_PATH=${SURFACETRACKING_PLUGIN_DIR}"
  LABELS plugin
  TIMEOUT 60)

# A .pvd series through ParaView's PVD reader: one frame per step forward, a restart backward.
add_test(NAME Plugin.TestPluginPVDSeries
  COMMAND "${SURFACETRACKING_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginPVDSeries.py")
set_tests_properties(Plugin.TestPluginPVDSeries PROPERTIES
  ENVIRONMENT
    "PYTHONPATH=${SURFACETRACKING_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1;SURFACETRACKING_PLUGIN=${SURFACETRACKING_PLUGIN_DIR}/SurfaceTracking.so"
  LABELS plugin
  TIMEOUT 60)

# A particle series (the tiny SPH scene) through the PVD reader, Metaball Field's automatic
# bounds and the tracker.
add_test(NAME Plugin.TestPluginParticleSeries
  COMMAND "${SURFACETRACKING_PVBATCH}" "${CMAKE_CURRENT_SOURCE_DIR}/TestPluginParticleSeries.py")
set_tests_properties(Plugin.TestPluginParticleSeries PROPERTIES
  ENVIRONMENT
    "PYTHONDONTWRITEBYTECODE=1;SURFACETRACKING_PLUGIN=${SURFACETRACKING_PLUGIN_DIR}/SurfaceTracking.so;SURFACETRACKING_DATA=${CMAKE_SOURCE_DIR}/Testing/Data"
  LABELS plugin
  TIMEOUT 60)
