# Core (VTK-free) numerics tests: link the plain C++ object library only.
foreach (name IN ITEMS TestCoreDerivatives TestCoreCurvature TestCoreVelocity TestCoreRigidCompletion
    TestCoreProjection TestCoreBandFlow TestCoreFairing)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE SurfaceTrackingCore)
  add_test(NAME Core.${name} COMMAND ${name})
endforeach ()
# The dispatched field evaluation against GridField.cxx built again for the baseline alone.
add_executable(TestCoreDispatch TestCoreDispatch.cxx GridFieldBaseline.cxx)
target_include_directories(TestCoreDispatch PRIVATE "${PROJECT_SOURCE_DIR}/Filters/Core")
target_link_libraries(TestCoreDispatch PRIVATE SurfaceTrackingCore)
add_test(NAME Core.TestCoreDispatch COMMAND TestCoreDispatch)

# The distributed core against the serial one, processes simulated by threads.
find_package(Threads REQUIRED)
add_executable(TestCorePartition TestCorePartition.cxx)
target_link_libraries(TestCorePartition PRIVATE SurfaceTrackingCore Threads::Threads)
add_test(NAME Core.TestCorePartition COMMAND TestCorePartition)
set_tests_properties(Core.TestCorePartition PROPERTIES LABELS parallel)

# The VTK module from C++, as a user links it.
add_executable(TestSurfaceTrackerPipeline TestSurfaceTrackerPipeline.cxx)
target_link_libraries(TestSurfaceTrackerPipeline PRIVATE SurfaceTracking::Filters VTK::CommonCore
  VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath)
add_test(NAME Cxx.TestSurfaceTrackerPipeline COMMAND TestSurfaceTrackerPipeline)

# Remeshing (Filters/Core/Remesh.h): exact rules on a plane, VTK-free.
add_executable(TestCoreRemesh TestCoreRemesh.cxx)
target_link_libraries(TestCoreRemesh PRIVATE SurfaceTrackingCore)
add_test(NAME Core.TestCoreRemesh COMMAND TestCoreRemesh)

# Remeshing Flying Edges contours of analytic fields: the quality targets, vertices on the
# surface, idempotence, labels (the core with VTK's contour filter only).
add_executable(TestRemeshQuality TestRemeshQuality.cxx)
target_link_libraries(TestRemeshQuality PRIVATE SurfaceTrackingCore VTK::CommonCore
  VTK::CommonDataModel VTK::FiltersCore)
add_test(NAME Cxx.TestRemeshQuality COMMAND TestRemeshQuality)

# Topology change (Filters/Core/Topology.h) on meshes of the wrong topology for the field, with
# the VTK adapter's region contour (Filters/SurfaceTrackerRemeshing.h, private to the module:
# the test links the module, which holds the core, and reads the private headers).
add_executable(TestCoreTopology TestCoreTopology.cxx)
target_link_libraries(TestCoreTopology PRIVATE SurfaceTracking::Filters Eigen3::Eigen
  VTK::CommonCore VTK::CommonDataModel)
target_include_directories(TestCoreTopology PRIVATE "${PROJECT_SOURCE_DIR}/Filters"
  "${PROJECT_SOURCE_DIR}/Filters/Core")
add_test(NAME Cxx.TestCoreTopology COMMAND TestCoreTopology)
