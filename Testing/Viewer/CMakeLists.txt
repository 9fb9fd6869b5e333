# The GLFW viewer, headless: a screenshot compared with its baseline (label "rendering"; needs
# an X server: run ctest under xvfb-run).
if (NOT TARGET surftrack_viewer)
  return ()
endif ()

# No rendering here (the image is read from a file): no autoinit needed.
add_executable(surftrack_compare_image CompareImage.cxx)
target_link_libraries(surftrack_compare_image PRIVATE VTK::CommonCore VTK::TestingRendering)

set(viewer_image "${CMAKE_BINARY_DIR}/Testing/Temporary/TestViewer.png")
add_test(NAME Viewer.TestViewer
  COMMAND "${CMAKE_COMMAND}"
    "-DVIEWER=$<TARGET_FILE:surftrack_viewer>"
    "-DVIEWER_ARGS=--scene rotation --grid 32 --frames-per-revolution 60 --frames 15 --method rigid --size 400x300"
    "-DIMAGE=${viewer_image}"
    "-DCOMPARE=$<TARGET_FILE:surftrack_compare_image>"
    "-DBASELINE=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline/TestViewer.png"
    "-DOUTPUT_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunViewerTest.cmake")
# No VTK test driver here: nothing unmasks floating-point exceptions (which crash Mesa's llvmpipe
# with SIGFPE), and the viewer masks them itself with vtkFloatingPointExceptions::Disable().
set_tests_properties(Viewer.TestViewer PROPERTIES
  LABELS rendering
  TIMEOUT 60)
