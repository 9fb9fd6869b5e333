# Core (VTK-free) numerics tests: link the plain C++ object library only.
foreach (name IN ITEMS TestCoreDerivatives TestCoreCurvature TestCoreVelocity TestCoreRigidCompletion)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE SurfaceTrackingCore)
  add_test(NAME Core.${name} COMMAND ${name})
endforeach ()
