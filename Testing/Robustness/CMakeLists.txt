# Robustness tests (docs/ROBUSTNESS.md), label "robustness": bad input from C++ (also run by the
# sanitizer job, .ci/sanitize.sh, hence the Cxx. prefix) and from Python, randomised inputs, and
# the long run of the three-ball rotation (a short one by default; the 5000-step one, label
# "long", with -DSURFACETRACKING_LONG_TESTS=ON).
option(SURFACETRACKING_LONG_TESTS "Register the 5000-step long run (label long, ~11 min)" OFF)

foreach (name IN ITEMS TestRobustnessBadInputCxx TestRobustnessLongRun)
  add_executable(${name} ${name}.cxx)
  # surftrack_common: the programs' TemporalImageSource, under the tests' FunctionSource.
  target_link_libraries(${name} PRIVATE surftrack_common SurfaceTracking::Filters VTK::CommonCore
    VTK::CommonDataModel VTK::CommonExecutionModel)
endforeach ()
add_test(NAME Cxx.TestRobustnessBadInput COMMAND TestRobustnessBadInputCxx)
set_tests_properties(Cxx.TestRobustnessBadInput PROPERTIES LABELS robustness TIMEOUT 300)

# The core with Eigen's assertions on (no NDEBUG), as in a Debug build.
file(GLOB surftrack_core_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Filters/Core/*.cxx")
add_executable(TestRobustnessCoreAssertions TestRobustnessCoreAssertions.cxx
  ${surftrack_core_sources})
target_include_directories(TestRobustnessCoreAssertions PRIVATE
  "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(TestRobustnessCoreAssertions PRIVATE Eigen3::Eigen OpenMeshCore)
target_compile_options(TestRobustnessCoreAssertions PRIVATE -UNDEBUG)
add_test(NAME Core.TestRobustnessAssertions COMMAND TestRobustnessCoreAssertions)
# Eigen's assertions on (no NDEBUG): e.g. JacobiSVD's thin U needs a dynamic column count.
set_tests_properties(Core.TestRobustnessAssertions PROPERTIES LABELS robustness)
# One revolution: the same checks as the long run, in about 20 s.
add_test(NAME Robustness.LongRunShort
  COMMAND TestRobustnessLongRun --steps 120 --grid 32 --checkpoints 3)
set_tests_properties(Robustness.LongRunShort PROPERTIES LABELS robustness TIMEOUT 300)
if (SURFACETRACKING_LONG_TESTS)
  add_test(NAME Robustness.LongRun COMMAND TestRobustnessLongRun --steps 5000 --grid 32)
  set_tests_properties(Robustness.LongRun PROPERTIES LABELS "robustness;long" TIMEOUT 3600)
endif ()

if (SURFACETRACKING_WRAP_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  foreach (name IN ITEMS BadInput Randomised)
    add_test(NAME Robustness.${name}
      COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestRobustness${name}.py")
    set_tests_properties(Robustness.${name} PROPERTIES
      LABELS robustness TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${SURFACETRACKING_PYTHONPATH};SURFTRACK_EXE=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/surftrack;SURFACETRACKING_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
  endforeach ()
endif ()
