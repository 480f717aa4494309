# Runs `hal check CASE.hal` in DIR and compares its diagnostics (stderr) with
# CASE.expect byte for byte. An empty .expect means the file is valid (exit 0);
# otherwise the exit status must be 1 and standard output empty.
execute_process(COMMAND ${HAL} check ${CASE}.hal
  WORKING_DIRECTORY ${DIR}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${DIR}/${CASE}.expect expected)
if(expected STREQUAL "")
  set(expected_status 0)
else()
  set(expected_status 1)
endif()
if(NOT status EQUAL expected_status)
  message(FATAL_ERROR "exit status ${status}, expected ${expected_status}\n${err}")
endif()
if(NOT out STREQUAL "")
  message(FATAL_ERROR "unexpected standard output:\n${out}")
endif()
if(NOT err STREQUAL expected)
  message(FATAL_ERROR "diagnostics differ.\n--- expected\n${expected}--- actual\n${err}")
endif()
