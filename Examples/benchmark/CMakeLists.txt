# surftrack_benchmark: the cost of a tracking step against vtkFlyingEdges3D (Examples/BENCHMARK.md).
# It times the core (SurfaceTrackingCore, linked directly for MeshTracker and its phases) and the
# VTK filter (SurfaceTracking::Filters) on frames sampled by vtkMetaballField; its options through
# the programs' option table (surftrack_common).
add_executable(surftrack_benchmark
  surftrack_benchmark.cxx
  BenchmarkMeasures.cxx
  BenchmarkReport.cxx
  BenchmarkScenes.cxx)
target_link_libraries(surftrack_benchmark
  PRIVATE
    SurfaceTrackingCore
    SurfaceTracking::Filters
    surftrack_common
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::FiltersCore)
vtk_module_autoinit(
  TARGETS surftrack_benchmark
  MODULES SurfaceTracking::Filters VTK::CommonCore VTK::CommonDataModel
          VTK::CommonExecutionModel VTK::FiltersCore)

# A few seconds: every backend gives the same mesh, and the filter agrees (no timing checked).
if (BUILD_TESTING)
  add_test(NAME Benchmark.Smoke COMMAND surftrack_benchmark --quick --smoke)
endif ()

# surftrack_remesh_benchmark: remeshing's cost against a step, and the target edge length
# (Filters/Core/Remesh.h), on the same scenes and tracker start.
add_executable(surftrack_remesh_benchmark
  surftrack_remesh_benchmark.cxx BenchmarkMeasures.cxx BenchmarkScenes.cxx)
target_link_libraries(surftrack_remesh_benchmark
  PRIVATE SurfaceTrackingCore SurfaceTracking::Filters surftrack_common VTK::FiltersCore)
vtk_module_autoinit(TARGETS surftrack_remesh_benchmark
  MODULES SurfaceTracking::Filters VTK::FiltersCore)
