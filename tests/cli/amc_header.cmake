# An AMC that hal writes names its skeleton in its header, as CMU's files do
# ("#!OML:ASF PATH", PATH relative to the AMC's folder), so `hal info` reads
# it with no --asf and no .asf beside it (issue 16, 10): `hal convert` and
# `hal compile` of INPUT (an .amc, or a .hal script with an ASF skeleton) to
# WORKDIR/sub/back.amc, then `hal info` of that.
file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR}/sub)
function(run_hal)
  execute_process(COMMAND ${HAL} ${ARGN} WORKING_DIRECTORY ${WORKDIR}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "hal ${ARGN}: exit status ${status}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
if(INPUT MATCHES "\\.hal$")
  run_hal(compile ${INPUT} -o sub/back.amc)
else()
  run_hal(convert ${INPUT} -o sub/back.amc)
endif()
file(STRINGS ${WORKDIR}/sub/back.amc header LIMIT_COUNT 1)
get_filename_component(asf_name ${ASF} NAME)
string(REPLACE "." "\\." asf_name "${asf_name}")
if(NOT header MATCHES "^#!OML:ASF \\.\\./[^ ]*${asf_name}$")
  message(FATAL_ERROR "the header does not name the skeleton relative to the AMC's folder: '${header}'")
endif()
run_hal(info sub/back.amc)
if(NOT out MATCHES "\nformat    amc \\(skeleton \\.\\./[^)]*${asf_name}\\)\n")
  message(FATAL_ERROR "hal info found another skeleton:\n${out}")
endif()
