# Plain C++17 + Eigen numerics, no VTK headers: testable and benchmarkable alone.
# An OBJECT library, so that it links into the VTK module without an export of its own.
add_library(SurfaceTrackingCore OBJECT
  Core/BandFlow.cxx
  Core/Curvature.cxx
  Core/Fairing.cxx
  Core/GridField.cxx
  Core/MeshTracker.cxx
  Core/MeshTrackerChanges.cxx
  Core/MeshQuality.cxx
  Core/Parallel.cxx
  Core/Partition.cxx
  Core/PartitionBoxes.cxx
  Core/PartitionMigrate.cxx
  Core/PartitionOutput.cxx
  Core/PartitionRegions.cxx
  Core/PartitionRemesh.cxx
  Core/PartitionTracker.cxx
  Core/Projection.cxx
  Core/Remesh.cxx
  Core/RemeshMesh.cxx
  Core/RestLengths.cxx
  Core/RigidCompletion.cxx
  Core/Seams.cxx
  Core/SurfaceRecovery.cxx
  Core/Topology.cxx
  Core/TopologyRegions.cxx
  Core/Velocity.cxx)
set_target_properties(SurfaceTrackingCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(SurfaceTrackingCore PUBLIC "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
target_link_libraries(SurfaceTrackingCore PUBLIC Eigen3::Eigen PRIVATE OpenMeshCore)

vtk_module_add_module(SurfaceTracking::Filters
  CLASSES
    vtkMetaballField
    vtkPaperSceneSource
    vtkSurfaceMeshMeasures
    vtkSurfaceTracker
  SOURCES
    SurfaceTrackerAdapter.cxx
    SurfaceTrackerInput.cxx
    SurfaceTrackerOutput.cxx
    SurfaceTrackerParallel.cxx
    SurfaceTrackerRemeshing.cxx
  PRIVATE_HEADERS
    SurfaceTrackerAdapter.h
    SurfaceTrackerInput.h
    SurfaceTrackerOutput.h
    SurfaceTrackerParallel.h
    SurfaceTrackerRemeshing.h)
vtk_module_sources(SurfaceTracking::Filters PRIVATE $<TARGET_OBJECTS:SurfaceTrackingCore>)
vtk_module_include(SurfaceTracking::Filters PRIVATE "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/Core>")
vtk_module_link(SurfaceTracking::Filters PRIVATE "$<BUILD_INTERFACE:Eigen3::Eigen>"
  "$<BUILD_INTERFACE:OpenMeshCore>")
