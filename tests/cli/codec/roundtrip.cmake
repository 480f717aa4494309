# cli.codec_roundtrip_*: `hal expand IN -o flat.hal` beside a copy of IN's
# folder (the codec stores flat scripts; the skeleton path stays as written),
# `hal encode flat.hal -o a.halb`, `hal decode a.halb -o a.hal`,
# then a.hal must check, equal EXPECT when given, decode to the same text on
# standard output, and encode again to the same bytes (a lossless encoding
# depends only on the values), run in an emptied WORKDIR.
#   HAL, IN, WORKDIR; EXPECT (optional) the exact text the decoder must write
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

get_filename_component(examples ${IN} DIRECTORY)
file(COPY ${examples}/ DESTINATION ${WORKDIR}/src)
get_filename_component(name ${IN} NAME)
run_hal(expand src/${name} -o src/flat.hal)
run_hal(encode --no-skeleton src/flat.hal -o a.halb)
run_hal(decode a.halb -o a.hal)
file(READ ${WORKDIR}/a.hal decoded)
if(DEFINED EXPECT)
  file(READ ${EXPECT} expected)
  if(NOT decoded STREQUAL expected)
    message(FATAL_ERROR "the decoded script differs from ${EXPECT}:\n${decoded}")
  endif()
endif()
run_hal(check --no-skeleton a.hal)
run_hal(decode a.halb)
if(NOT out STREQUAL decoded)
  message(FATAL_ERROR "decode to standard output differs from decode -o:\n${out}")
endif()
run_hal(encode --no-skeleton a.hal -o b.halb)
file(SHA256 ${WORKDIR}/a.halb first)
file(SHA256 ${WORKDIR}/b.halb second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "encoding the decoded script gives other bytes")
endif()
