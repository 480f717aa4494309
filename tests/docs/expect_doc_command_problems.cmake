# Runs check_doc_commands.py on bad_commands.md and requires exactly its four
# problems, in order, and exit status 1.
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${HAL} ${DOCUMENT}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REPLACE "${DOCUMENT}" "bad_commands.md" out "${out}")
set(expected "bad_commands.md:4: 'hal check' has no option '--frobnicate'
bad_commands.md:5: 'hal analyze' has no option '-Z'
bad_commands.md:6: 'hal chek': no such subcommand
bad_commands.md:7: 'hal measure cvi' has no option '--nope'
")
if(NOT status EQUAL 1 OR NOT out STREQUAL expected)
  message(FATAL_ERROR "exit status ${status} (expected 1); output:\n${out}\nexpected:\n${expected}\nstderr:\n${err}")
endif()
if(NOT err MATCHES "^4 hal command lines in 1 documents: 4 problems\n$")
  message(FATAL_ERROR "stderr: ${err}")
endif()
