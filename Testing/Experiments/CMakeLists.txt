# Experiments (Examples/experiments/): image comparisons (C++, vtkRegressionTestImage) of small
# versions of the paper's Fig. 6 rotation and of the attribute-advection rendering, one test per
# method; numeric checks at reduced size and `run_all.py --quick` end to end (Python). Label
# "experiments". Rendering needs an X server: run ctest under xvfb-run.
add_executable(TestExperimentRendering TestExperimentRendering.cxx)
target_link_libraries(TestExperimentRendering PRIVATE SurfaceTracking::Filters
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
  VTK::InteractionStyle VTK::TestingRendering)
vtk_module_autoinit(TARGETS TestExperimentRendering
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
set(surfacetracking_experiment_tests)
foreach (kind IN ITEMS Rotation Attributes)
  string(TOLOWER "${kind}" kind_arg)
  foreach (method IN ITEMS Normal Total Curvature Rigid)
    string(TOLOWER "${method}" method_arg)
    set(name "Experiments.TestExperiment${kind}.${method_arg}")
    add_test(NAME "${name}"
      COMMAND TestExperimentRendering "${kind_arg}" "${method_arg}"
        -V "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/TestExperiment${kind}${method}.png"
        -T "${CMAKE_BINARY_DIR}/Testing/Temporary")
    list(APPEND surfacetracking_experiment_tests "${name}")
  endforeach ()
endforeach ()
set_tests_properties(${surfacetracking_experiment_tests} PROPERTIES
  LABELS "experiments;rendering"
  TIMEOUT 120)

if (NOT SURFACETRACKING_WRAP_PYTHON)
  return ()
endif ()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(surfacetracking_experiments_dir "${CMAKE_SOURCE_DIR}/Examples/experiments")
# PYTHONDONTWRITEBYTECODE: no __pycache__ in the source tree's Examples/experiments/.
set(surfacetracking_experiments_env
  "PYTHONPATH=${SURFACETRACKING_PYTHONPATH}:${surfacetracking_experiments_dir}"
  "PYTHONDONTWRITEBYTECODE=1"
  "SURFACETRACKING_BASELINE_DIR=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline"
  "SURFACETRACKING_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary/Experiments")

set(surfacetracking_experiment_tests)
# TestFluidHarness: the fluid experiment's measures; TestFluidTargets: issue 11's targets on the
# tiny SPH scene, expected failures until the numerics meet them.
foreach (name IN ITEMS TestExperimentNumbers TestExperimentRunAll TestFluidHarness
    TestFluidTargets)
  add_test(NAME "Experiments.${name}"
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py")
  list(APPEND surfacetracking_experiment_tests "Experiments.${name}")
endforeach ()
set_tests_properties(${surfacetracking_experiment_tests} PROPERTIES
  ENVIRONMENT "${surfacetracking_experiments_env}"
  LABELS experiments
  TIMEOUT 180)
# every experiment at --quick size, the fluid one included (about 1 min unloaded; the machine is
# shared)
set_tests_properties(Experiments.TestExperimentRunAll PROPERTIES TIMEOUT 420)
