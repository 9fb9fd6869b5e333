# Python tests run with Debian's /usr/bin/python3 (which sees ParaView's VTK) and the package
# from the build tree.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(surfacetracking_python_tests
  TestFluidData
  TestMetaballField
  TestPaperSceneSource
  TestSurfaceTracker
  TestSurfaceTrackerNoVertexLost
  TestSurfaceTrackerRemeshing
  TestSurftrackCLI)
foreach (name IN LISTS surfacetracking_python_tests)
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py")
    add_test(NAME Python.${name}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py")
    set_tests_properties(Python.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${SURFACETRACKING_PYTHONPATH};SURFTRACK_EXE=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/surftrack;SURFACETRACKING_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
  endif ()
endforeach ()

# Examples/fluids/sph_interpolator_field.py: VTK's vtkSPHInterpolator as the field source, on the
# tiny SPH scene, with its own checks (the field's range, the tracked surface at the particles).
add_test(NAME Python.ExampleSPHInterpolatorField
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/fluids/sph_interpolator_field.py"
    --check)
set_tests_properties(Python.ExampleSPHInterpolatorField PROPERTIES
  ENVIRONMENT "PYTHONPATH=${SURFACETRACKING_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1"
  TIMEOUT 60)
