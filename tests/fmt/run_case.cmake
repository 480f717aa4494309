# Runs `hal fmt CASE.input` in DIR: its output must equal CASE.expect, and
# formatting CASE.expect must give CASE.expect again (idempotence).
foreach(input ${CASE}.input ${CASE}.expect)
  execute_process(COMMAND ${HAL} fmt ${input}
    WORKING_DIRECTORY ${DIR}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "hal fmt ${input} exited ${status}\n${err}")
  endif()
  file(READ ${DIR}/${CASE}.expect expected)
  if(NOT out STREQUAL expected)
    message(FATAL_ERROR "hal fmt ${input} differs.\n--- expected\n${expected}--- actual\n${out}")
  endif()
endforeach()
