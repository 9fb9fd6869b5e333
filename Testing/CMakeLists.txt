add_subdirectory(Cxx)
if (SURFACETRACKING_WRAP_PYTHON)
  add_subdirectory(Python)
endif ()
