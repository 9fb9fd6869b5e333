# Runs surftrack_viewer headless, then compares its screenshot with the baseline.
# -D VIEWER=exe -D VIEWER_ARGS="args" (space separated) -D IMAGE=out.png -D COMPARE=exe
# -D BASELINE=png -D OUTPUT_DIR=dir
file(REMOVE "${IMAGE}") # a stale screenshot must not pass
separate_arguments(args UNIX_COMMAND "${VIEWER_ARGS}")
execute_process(COMMAND "${VIEWER}" ${args} --screenshot "${IMAGE}" RESULT_VARIABLE status)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "surftrack_viewer failed (exit status ${status})")
endif ()
execute_process(COMMAND "${COMPARE}" "${IMAGE}" "${BASELINE}" "${OUTPUT_DIR}" 0.15
  RESULT_VARIABLE status)
if (NOT status EQUAL 0)
  message(FATAL_ERROR "the screenshot '${IMAGE}' differs from the baseline '${BASELINE}'")
endif ()
