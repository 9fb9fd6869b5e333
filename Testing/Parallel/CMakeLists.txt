# Parallel tests (label "parallel", docs/PARALLEL.md): the tracker under ParaView's MPI against
# the serial run, and the output pieces of one process. MPI runs need mpirun and pvbatch; they use
# --oversubscribe (more ranks than cores) and --allow-run-as-root (CI runs as root).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(surfacetracking_parallel_env
  "PYTHONPATH=${SURFACETRACKING_PYTHONPATH}:${CMAKE_CURRENT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "SURFACETRACKING_DATA=${CMAKE_SOURCE_DIR}/Testing/Data"
  "SURFACETRACKING_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary")

add_test(NAME Parallel.TestTrackerPieces
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/TestTrackerPieces.py")
set_tests_properties(Parallel.TestTrackerPieces PROPERTIES
  ENVIRONMENT "${surfacetracking_parallel_env}" LABELS parallel TIMEOUT 120)

find_program(SURFACETRACKING_MPIRUN NAMES mpirun mpiexec DOC "MPI launcher (OpenMPI's mpirun)")
find_program(SURFACETRACKING_PVBATCH pvbatch HINTS /usr/bin DOC "ParaView's pvbatch")
if (NOT SURFACETRACKING_MPIRUN OR NOT SURFACETRACKING_PVBATCH)
  message(WARNING "mpirun or pvbatch not found: the MPI tests are not added")
  return ()
endif ()
set(surfacetracking_mpirun "${SURFACETRACKING_MPIRUN}" --allow-run-as-root --oversubscribe)
set(surfacetracking_parallel_scenes rotation translation fluid)

foreach (ranks IN ITEMS 2 3)
  # The plugin's proxies, as a ParaView user runs them: the reader splits the grid between ranks.
  if (SURFACETRACKING_BUILD_PLUGIN)
    add_test(NAME Parallel.TestParallelTracking.np${ranks}
      COMMAND ${surfacetracking_mpirun} -np ${ranks} "${SURFACETRACKING_PVBATCH}"
        "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelTracking.py" ${surfacetracking_parallel_scenes})
    set_tests_properties(Parallel.TestParallelTracking.np${ranks} PROPERTIES
      ENVIRONMENT
        "${surfacetracking_parallel_env};SURFACETRACKING_PLUGIN=${SURFACETRACKING_PLUGIN_DIR}/SurfaceTracking.so"
      LABELS parallel PROCESSORS 2 TIMEOUT 300)
  endif ()
  # Plain VTK on every rank (pvbatch --symmetric), pieces sent to rank 0 by vtkMPIController.
  add_test(NAME Parallel.TestParallelController.np${ranks}
    COMMAND ${surfacetracking_mpirun} -np ${ranks} "${SURFACETRACKING_PVBATCH}" --symmetric
      "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelController.py" ${surfacetracking_parallel_scenes})
  set_tests_properties(Parallel.TestParallelController.np${ranks} PROPERTIES
    ENVIRONMENT "${surfacetracking_parallel_env}" LABELS parallel PROCESSORS 2 TIMEOUT 300)
  # Remeshing distributed: the invariants against the serial run (nothing duplicated or lost).
  add_test(NAME Parallel.TestParallelRemeshing.np${ranks}
    COMMAND ${surfacetracking_mpirun} -np ${ranks} "${SURFACETRACKING_PVBATCH}" --symmetric
      "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelRemeshing.py" ${surfacetracking_parallel_scenes})
  set_tests_properties(Parallel.TestParallelRemeshing.np${ranks} PROPERTIES
    ENVIRONMENT "${surfacetracking_parallel_env}" LABELS parallel PROCESSORS 2 TIMEOUT 300)
endforeach ()
