cmake_minimum_required(VERSION 3.16)
# C is needed: ParaView's VTK MPI module asks for MPI::MPI_C.
project(SurfaceTracking VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(BUILD_SHARED_LIBS ON)
include(GNUInstallDirs)
include(CTest)

# Debian's ParaView ships its VTK under its own prefix; a plain VTK >= 9.2 works too (set VTK_DIR).
if (NOT VTK_DIR AND EXISTS "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk")
  set(VTK_DIR "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk" CACHE PATH "VTK config dir")
endif ()

# The python3 first on PATH may not see ParaView's VTK; Debian's does.
if (NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with ParaView's VTK")
endif ()

set(surfacetracking_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonSystem
  FiltersCore FiltersGeneral ImagingCore IOXML IOImage IOLegacy ParallelCore
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation RenderingUI InteractionStyle
  TestingRendering)
option(SURFACETRACKING_WRAP_PYTHON "Build the surfacetracking Python package" ON)
if (SURFACETRACKING_WRAP_PYTHON)
  list(APPEND surfacetracking_vtk_components Python WrappingPythonCore)
endif ()
find_package(VTK 9.2 REQUIRED COMPONENTS ${surfacetracking_vtk_components})
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# Half-edge connectivity for remeshing (BSD-3; Debian libopenmesh-dev), linked privately.
find_package(OpenMesh REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

vtk_module_scan(
  MODULE_FILES        "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module"
  REQUEST_MODULES     SurfaceTracking::Filters
  PROVIDES_MODULES    surfacetracking_modules
  ENABLE_TESTS        OFF)
vtk_module_build(
  MODULES             ${surfacetracking_modules}
  INSTALL_EXPORT      SurfaceTracking
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/SurfaceTracking"
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/SurfaceTracking")

if (SURFACETRACKING_WRAP_PYTHON)
  vtk_module_python_default_destination(surfacetracking_python_destination)
  vtk_module_wrap_python(
    MODULES             ${surfacetracking_modules}
    TARGET              SurfaceTracking::Python
    PYTHON_PACKAGE      surfacetracking
    MODULE_DESTINATION  "${surfacetracking_python_destination}"
    INSTALL_EXPORT      SurfaceTrackingPython
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/SurfaceTracking"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF)
  # The wrapper makes only the extension module; the package's Python files are ours.
  set(SURFACETRACKING_PYTHONPATH "${CMAKE_BINARY_DIR}/${surfacetracking_python_destination}")
  file(GLOB surfacetracking_py_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Python/surfacetracking/*.py")
  foreach (py IN LISTS surfacetracking_py_files)
    get_filename_component(name "${py}" NAME)
    configure_file("${py}" "${SURFACETRACKING_PYTHONPATH}/surfacetracking/${name}" COPYONLY)
  endforeach ()
  install(FILES ${surfacetracking_py_files}
    DESTINATION "${surfacetracking_python_destination}/surfacetracking")
endif ()

# The ParaView plugin wraps the module above for the server manager (no rebuild of its sources).
# Components, not a bare find_package(ParaView): that one asks for Qt development packages.
option(SURFACETRACKING_BUILD_PLUGIN "Build the SurfaceTracking ParaView plugin" ON)
if (SURFACETRACKING_BUILD_PLUGIN)
  find_package(ParaView REQUIRED COMPONENTS RemotingCore RemotingServerManager VTKExtensionsCore)
  add_subdirectory(Plugin)
endif ()

add_subdirectory(Examples)
if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
