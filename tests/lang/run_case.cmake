# Runs `hal check CASE.hal` in DIR and compares its diagnostics (stderr) with
# CASE.expect byte for byte. An empty .expect means the file is valid (exit 0);
# otherwise the exit status must be 1 and standard output empty. Only cases
# named skeleton_* read the skeleton their script declares (from
# tests/lang/skeletons/); the others are checked with --no-skeleton.
set(skeleton_flag --no-skeleton)
if(CASE MATCHES "^skeleton_")
  set(skeleton_flag)
endif()
execute_process(COMMAND ${HAL} check ${skeleton_flag} ${CASE}.hal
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
