# cli.codec_holds_roundtrip: a notation-2 script (holds in tracks and in a
# word, a pose held for a stated duration in seconds), in canonical form:
# `hal encode IN -o a.halb` writes exactly the bytes of HALB (the format of
# notation 2 stays as documented), `hal decode a.halb -o a.hal` gives back IN
# byte for byte, as does decoding HALB to standard output; a lossy encoding
# keeps the holds and decodes to a script that checks. Run in an emptied WORKDIR.
#   HAL, IN, HALB, WORKDIR
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})

function(run_hal)
  execute_process(COMMAND ${HAL} ${ARGN} WORKING_DIRECTORY ${WORKDIR}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0 OR NOT err STREQUAL "")
    message(FATAL_ERROR "hal ${ARGN}: exit status ${status}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(READ ${IN} original)
run_hal(encode --no-skeleton ${IN} -o a.halb)
file(SHA256 ${WORKDIR}/a.halb written)
file(SHA256 ${HALB} expected)
if(NOT written STREQUAL expected)
  message(FATAL_ERROR "hal encode ${IN} does not write the bytes of ${HALB}")
endif()
run_hal(decode a.halb -o a.hal)
file(READ ${WORKDIR}/a.hal decoded)
if(NOT decoded STREQUAL original)
  message(FATAL_ERROR "the decoded script differs from ${IN}:\n${decoded}")
endif()
run_hal(decode ${HALB})
if(NOT out STREQUAL original)
  message(FATAL_ERROR "decoding ${HALB} does not give ${IN}:\n${out}")
endif()
run_hal(encode --no-skeleton ${IN} -o lossy.halb --value-step 4 --time-step 4)
run_hal(decode lossy.halb -o lossy.hal)
run_hal(check --no-skeleton lossy.hal)
file(READ ${WORKDIR}/lossy.hal lossy)
if(NOT lossy MATCHES "^hal 2\n.* G [0-9]+f \\+[0-9]+  H [0-9]+f .*: HBGHRY\n.*duration ")
  message(FATAL_ERROR "the lossy encoding lost a hold or the stated duration:\n${lossy}")
endif()
