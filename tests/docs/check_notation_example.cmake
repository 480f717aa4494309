# The example at the top of docs/notation.md (the first ``` block) must pass
# `hal check` and be in canonical form: the reference shows what the tool does.
file(READ ${DOC} text)
string(FIND "${text}" "```\n" start)
math(EXPR start "${start} + 4")
string(SUBSTRING "${text}" ${start} -1 rest)
string(FIND "${rest}" "```" length)
string(SUBSTRING "${rest}" 0 ${length} example)
file(WRITE ${WORKDIR}/notation_example.hal "${example}")
# its skeleton, where the example says it is
file(COPY ${SKELETONS} DESTINATION ${WORKDIR})
foreach(command check "fmt;--check")
  execute_process(COMMAND ${HAL} ${command} notation_example.hal WORKING_DIRECTORY ${WORKDIR}
    RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "hal ${command} on the docs/notation.md example exited ${status}:\n${err}")
  endif()
endforeach()
