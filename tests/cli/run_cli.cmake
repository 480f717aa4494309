# Runs `HAL ARGS...` in WORKDIR and checks its exit status and output.
#   ARGS      the arguments, a ;-list
#   STATUS    the expected exit status
#   STDOUT    a regular expression standard output must match ("^$": empty)
#   STDERR    a regular expression standard error must match
#   INPUT     a file given as standard input
#   COPY      "FROM;TO": copy FROM to TO (in WORKDIR) before running
#   SAME      "A;B": after running, files A and B must be byte-identical
#   ABSENT    a file that must not exist after running
#   EXISTS    a ;-list of files that must exist after running
# WORKDIR starts empty, so no file of an earlier run can pass for this one's.
file(REMOVE_RECURSE ${WORKDIR})
if(COPY)
  list(GET COPY 0 from)
  list(GET COPY 1 to)
  file(MAKE_DIRECTORY ${WORKDIR})
  configure_file(${from} ${WORKDIR}/${to} COPYONLY)
endif()
file(MAKE_DIRECTORY ${WORKDIR})
set(input_args)
if(INPUT)
  set(input_args INPUT_FILE ${INPUT})
endif()
execute_process(COMMAND ${HAL} ${ARGS} WORKING_DIRECTORY ${WORKDIR} ${input_args}
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL STATUS)
  message(FATAL_ERROR "exit status ${status}, expected ${STATUS}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED STDOUT AND NOT out MATCHES "${STDOUT}")
  message(FATAL_ERROR "stdout does not match '${STDOUT}':\n${out}")
endif()
if(DEFINED STDERR AND NOT err MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr does not match '${STDERR}':\n${err}")
endif()
if(SAME)
  list(GET SAME 0 a)
  list(GET SAME 1 b)
  file(READ ${WORKDIR}/${a} text_a)
  file(READ ${b} text_b)
  if(NOT text_a STREQUAL text_b)
    message(FATAL_ERROR "${a} differs from ${b}:\n${text_a}")
  endif()
endif()
if(ABSENT AND EXISTS ${WORKDIR}/${ABSENT})
  message(FATAL_ERROR "${ABSENT} should not exist")
endif()
foreach(file IN LISTS EXISTS)
  if(NOT EXISTS ${WORKDIR}/${file})
    message(FATAL_ERROR "${file} should exist")
  endif()
endforeach()
