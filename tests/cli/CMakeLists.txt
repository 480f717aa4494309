# The `hal` command line: exit statuses, messages, files written or not.
set(run ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set(src ${CMAKE_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(GLOB examples ${src}/examples/*.hal)

# hal_cli_test(NAME ARGS <args...> STATUS <n> [STDOUT re] [STDERR re] [INPUT f]
#              [COPY from to] [SAME a b] [ABSENT f])
function(hal_cli_test name)
  cmake_parse_arguments(T "" "STATUS;STDOUT;STDERR;INPUT;ABSENT" "ARGS;COPY;SAME" ${ARGN})
  set(defs -DHAL=$<TARGET_FILE:hal> -DWORKDIR=${work}/${name} -DSTATUS=${T_STATUS})
  string(REPLACE ";" "\\;" args "${T_ARGS}")
  list(APPEND defs "-DARGS=${args}")
  foreach(key STDOUT STDERR INPUT ABSENT)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  foreach(key COPY SAME)
    if(T_${key})
      string(REPLACE ";" "\\;" value "${T_${key}}")
      list(APPEND defs "-D${key}=${value}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${run})
endfunction()

# help and usage
hal_cli_test(help ARGS --help STATUS 0 STDOUT "Subcommands:.*check.*fmt")
hal_cli_test(version ARGS --version STATUS 0 STDOUT "^hal 0\\.1")
hal_cli_test(check_help ARGS check --help STATUS 0 STDOUT "Exit status: 0 all valid, 1 diagnostics, 2 usage")
hal_cli_test(fmt_help ARGS fmt --help STATUS 0 STDOUT "--in-place.*--check")
hal_cli_test(no_subcommand ARGS "" STATUS 2 STDERR "subcommand is required")
hal_cli_test(unknown_subcommand ARGS frobnicate STATUS 2
  STDERR "^hal: error: unknown subcommand 'frobnicate' \\(see 'hal --help'\\)\n$")
hal_cli_test(check_without_files ARGS check STATUS 2 STDERR "files is required")
hal_cli_test(check_bad_format ARGS check --format=xml x.hal STATUS 2 STDERR "xml")
hal_cli_test(fmt_in_place_and_check ARGS fmt -i --check x.hal STATUS 2 STDERR "excludes")

# hal check
hal_cli_test(check_examples ARGS check ${examples} STATUS 0 STDOUT "^$" STDERR "^$")
hal_cli_test(check_missing_file ARGS check missing.hal STATUS 2
  STDERR "^hal: error: cannot read 'missing.hal': No such file or directory\n$")
hal_cli_test(check_directory ARGS check ${src}/examples STATUS 2 STDERR "is a directory")
hal_cli_test(check_reports_and_counts ARGS check ${src}/tests/lang/five_errors.hal STATUS 1
  STDERR "five_errors.hal:[0-9]+:[0-9]+: error\\[E[0-9]+\\]: .*hal: 5 errors\n$")
hal_cli_test(check_json ARGS check --format=json ${src}/tests/lang/e041_b_to_y.hal STATUS 1
  STDOUT "^{\"files\":\\[{\"file\":\"[^\"]*e041_b_to_y.hal\",\"errors\":1,\"diagnostics\":\\[{\"file\":\"[^\"]*\",\"line\":[0-9]+,\"column\":[0-9]+,.*\"code\":\"E041\".*}\\]}\\]}\n$"
  STDERR "^$")
hal_cli_test(check_json_valid ARGS check --format=json ${examples} STATUS 0
  STDOUT "^{\"files\":\\[{\"file\":\"[^\"]*\",\"errors\":0,\"diagnostics\":\\[\\]},")
hal_cli_test(check_io_error_wins ARGS check ${src}/tests/lang/e041_b_to_y.hal missing.hal STATUS 2
  STDERR "error\\[E041\\].*cannot read 'missing.hal'.*hal: 1 error in 1 of 2 files")
hal_cli_test(check_json_after_io_error ARGS check --format=json missing.hal ${src}/tests/lang/e041_b_to_y.hal
  STATUS 2 STDOUT "^{\"files\":\\[{\"file\":\"[^\"]*e041_b_to_y.hal\",\"errors\":1,.*\\]}\n$"
  STDERR "cannot read 'missing.hal'")
hal_cli_test(check_stdin ARGS check - INPUT ${src}/tests/lang/e041_b_to_y.hal STATUS 1
  STDERR "^<stdin>:[0-9]+:[0-9]+: error\\[E041\\]")

# hal fmt
hal_cli_test(fmt_check_examples ARGS fmt --check ${examples} STATUS 0 STDOUT "^$" STDERR "^$")
hal_cli_test(fmt_check_not_canonical ARGS fmt --check ${src}/tests/fmt/spacing_alignment.input STATUS 1
  STDERR "spacing_alignment.input' is not in canonical form")
hal_cli_test(fmt_prints ARGS fmt ${src}/tests/fmt/comments.input STATUS 0 STDOUT "^# ")
hal_cli_test(fmt_in_place ARGS fmt -i messy.hal STATUS 0 STDOUT "^$"
  COPY ${src}/tests/fmt/spacing_alignment.input messy.hal
  SAME messy.hal ${src}/tests/fmt/spacing_alignment.expect ABSENT messy.hal.hal-tmp)
hal_cli_test(fmt_in_place_refuses_bad_syntax ARGS fmt -i broken.hal STATUS 1
  STDERR "error\\[E001\\].*not formatting 'broken.hal': it does not parse"
  COPY ${src}/tests/lang/e001_missing_bar.hal broken.hal
  SAME broken.hal ${src}/tests/lang/e001_missing_bar.hal ABSENT broken.hal.hal-tmp)
hal_cli_test(fmt_missing_file ARGS fmt missing.hal STATUS 2 STDERR "cannot read 'missing.hal'")

# hal info
set(humanoid ${src}/examples/skeletons/humanoid.bvh)
hal_cli_test(info_help ARGS info --help STATUS 0 STDOUT "--asf.*--rate.*--format")
hal_cli_test(info_bvh ARGS info ${humanoid} STATUS 0
  STDOUT "format    bvh\njoints    21\nchannels  66\nframes    1\nrate      120 fps\n.*skeleton\n  Hips  Xposition Yposition Zposition Zrotation Xrotation Yrotation\n    Spine  Zrotation")
hal_cli_test(info_rate_override ARGS info ${humanoid} --rate 30 STATUS 0 STDOUT "rate      30 fps\nduration  0.0333333 s")
hal_cli_test(info_json ARGS info --format=json ${humanoid} STATUS 0
  STDOUT "^{\"file\":\"[^\"]*humanoid.bvh\",\"format\":\"bvh\",\"joint_count\":21,\"channel_count\":66,\"frames\":1,.*\"joints\":\\[{\"name\":\"Hips\",\"parent\":null,.*}\\]}\n$")
hal_cli_test(info_asf ARGS info ${src}/tests/lang/skeletons/mini.asf STATUS 0
  STDOUT "format    asf\njoints    3\nchannels  10\nheight    14.5 units \\(0.8184 m\\)")
hal_cli_test(info_malformed ARGS info ${src}/tests/formats/bvh_nan.bvh STATUS 1
  STDERR "bvh_nan.bvh:20:10: error\\[E113\\]: 'NaN' is not a finite number")
hal_cli_test(info_amc_needs_its_asf ARGS info ${src}/tests/formats/amc_nan.amc STATUS 2
  STDERR "needs its skeleton: give --asf FILE")
hal_cli_test(info_unknown_format ARGS info ${src}/README.md STATUS 2
  STDERR "unknown format \\(expected .bvh, .asf or .amc\\)")
hal_cli_test(info_bad_rate ARGS info ${humanoid} --rate 0 STATUS 2 STDERR "--rate must be above 0")

# hal convert: the output is written whole or not at all
hal_cli_test(convert_help ARGS convert --help STATUS 0 STDOUT "-o,--output.*--asf")
hal_cli_test(convert_bvh ARGS convert ${humanoid} -o out.bvh STATUS 0 STDOUT "^$" STDERR "^$")
hal_cli_test(convert_malformed_writes_nothing ARGS convert ${src}/tests/formats/bvh_nan.bvh -o out.bvh STATUS 1
  STDERR "error\\[E113\\]" ABSENT out.bvh)
hal_cli_test(convert_bad_output ARGS convert ${humanoid} -o out.txt STATUS 2
  STDERR "the output must be a .bvh or .amc file" ABSENT out.txt)
hal_cli_test(convert_skeleton_only ARGS convert ${src}/tests/lang/skeletons/mini.asf -o out.bvh STATUS 2
  STDERR "is a skeleton without motion" ABSENT out.bvh)
hal_cli_test(convert_bvh_to_amc ARGS convert ${humanoid} -o out.amc STATUS 2
  STDERR "AMC output needs an ASF skeleton" ABSENT out.amc)

if(EXISTS ${HAL_MOCAP_DIR}/MANIFEST.tsv)
  hal_cli_test(convert_corpus_amc ARGS convert ${HAL_MOCAP_DIR}/cmu-amc/16/16_01.amc -o 16_01.bvh STATUS 0)
  hal_cli_test(info_corpus_amc ARGS info ${HAL_MOCAP_DIR}/cmu-amc/16/16_01.amc STATUS 0
    STDOUT "joints    31\nchannels  62\nframes    322\nrate      120 fps \\(AMC stores no rate: 120 assumed, --rate sets it\\)")
else()
  message(WARNING "motion-capture corpus not found at ${HAL_MOCAP_DIR}: the command-line corpus tests are "
                  "not added (set -DHAL_MOCAP_DIR=...)")
endif()
