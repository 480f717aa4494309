# hal roundtrip --script writes the script hal analyze writes to the same
# place (same analysis, same skeleton line), and it checks.
# -DHAL=... -DWORKDIR=... -DINPUT=capture
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
execute_process(COMMAND ${HAL} analyze ${INPUT} -o analysed.hal WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE a)
execute_process(COMMAND ${HAL} roundtrip ${INPUT} --script measured.hal WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE r
                OUTPUT_QUIET)
if(NOT a EQUAL 0 OR NOT r EQUAL 0)
  message(FATAL_ERROR "hal analyze exited ${a}, hal roundtrip ${r}")
endif()
file(READ ${WORKDIR}/analysed.hal analysed)
file(READ ${WORKDIR}/measured.hal measured)
if(NOT analysed STREQUAL measured)
  message(FATAL_ERROR "the round trip's script differs from hal analyze's:\n${measured}\n---\n${analysed}")
endif()
execute_process(COMMAND ${HAL} check measured.hal WORKING_DIRECTORY ${WORKDIR} RESULT_VARIABLE c ERROR_VARIABLE e)
if(NOT c EQUAL 0)
  message(FATAL_ERROR "hal check measured.hal exited ${c}: ${e}")
endif()
