# The `hal` command line: exit statuses, messages, files written or not.
set(run ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
set(src ${CMAKE_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
file(GLOB examples ${src}/examples/*.hal)

# hal_cli_test(NAME ARGS <args...> STATUS <n> [STDOUT re] [STDERR re] [INPUT f]
#              [COPY from to] [SAME a b] [ABSENT f] [EXISTS f...])
function(hal_cli_test name)
  cmake_parse_arguments(T "" "STATUS;STDOUT;STDERR;INPUT;ABSENT" "ARGS;COPY;SAME;EXISTS" ${ARGN})
  set(defs -DHAL=$<TARGET_FILE:hal> -DWORKDIR=${work}/${name} -DSTATUS=${T_STATUS})
  string(REPLACE ";" "\\;" args "${T_ARGS}")
  list(APPEND defs "-DARGS=${args}")
  foreach(key STDOUT STDERR INPUT ABSENT)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  foreach(key COPY SAME EXISTS)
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

# hal compile: a script to motion, written whole or not at all
set(scripts ${CMAKE_CURRENT_SOURCE_DIR}/scripts)
hal_cli_test(compile_help ARGS compile --help STATUS 0 STDOUT "--method.*--rate.*--action")
hal_cli_test(compile_walk ARGS compile ${src}/examples/walk.hal -o walk.bvh STATUS 0 STDOUT "^$" STDERR "^$"
  EXISTS walk.bvh)
hal_cli_test(compile_walk_paper ARGS compile ${src}/examples/walk.hal -o walk.bvh --method paper STATUS 0
  STDERR "^$" EXISTS walk.bvh)
hal_cli_test(compile_walk_rest_ends ARGS compile ${src}/examples/walk.hal -o walk.bvh --ends rest STATUS 0
  STDERR "^$" EXISTS walk.bvh)
hal_cli_test(compile_bad_ends ARGS compile ${src}/examples/walk.hal -o walk.bvh --ends open STATUS 2
  STDERR "--ends: open not in" ABSENT walk.bvh)
hal_cli_test(compile_bad_output ARGS compile ${src}/examples/walk.hal -o walk.txt STATUS 2
  STDERR "^hal: error: 'walk.txt': the output must be a .bvh or .amc file\n$" ABSENT walk.txt)
hal_cli_test(compile_bad_method ARGS compile ${src}/examples/walk.hal -o walk.bvh --method best STATUS 2
  STDERR "best" ABSENT walk.bvh)
hal_cli_test(compile_qualitative ARGS compile ${scripts}/qualitative.hal -o out.bvh STATUS 1
  STDERR "qualitative.hal:8:3: error\\[E070\\]: track 'RightHip.Xrotation' is qualitative: a word alone cannot be compiled\n"
  ABSENT out.bvh)
hal_cli_test(compile_invalid ARGS compile ${src}/tests/lang/five_errors.hal -o out.bvh STATUS 1
  STDERR "five_errors.hal:[0-9]+:[0-9]+: error" ABSENT out.bvh)
hal_cli_test(compile_no_skeleton ARGS compile ${scripts}/no_skeleton.hal -o out.bvh STATUS 1
  STDERR "declares no skeleton: the compiler needs one" ABSENT out.bvh)
hal_cli_test(compile_unknown_action ARGS compile ${scripts}/two_actions.hal -o out.bvh --action sideways STATUS 2
  STDERR "has no action 'sideways' \\(it has up, down\\)" ABSENT out.bvh)
hal_cli_test(compile_second_action ARGS compile ${scripts}/two_actions.hal -o out.bvh --action down STATUS 0
  EXISTS out.bvh)
hal_cli_test(compile_amc_needs_asf ARGS compile ${src}/examples/walk.hal -o walk.amc STATUS 2
  STDERR "AMC output needs an ASF skeleton" ABSENT walk.amc)
hal_cli_test(compile_missing ARGS compile missing.hal -o out.bvh STATUS 2 STDERR "missing.hal" ABSENT out.bvh)

# hal roundtrip: analyze, compile back, compare
hal_cli_test(roundtrip_help ARGS roundtrip --help STATUS 0 STDOUT "--method.*--format")
hal_cli_test(roundtrip_bvh ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh STATUS 0
  STDOUT "^file +[^\n]*swing.bvh \\(120 frames at 120 fps, 9 DOFs analysed\\)\nanalysis +cutoff 4 Hz, min swing 0, min speed swing 0\nmethod +smooth, ends free-translations\nscript +[0-9]+ bytes, [^\n]*\natoms +[0-9]+ [^\n]*\nangles +mean [0-9.]+ deg, max [0-9.]+ deg\npositions +mean")
hal_cli_test(roundtrip_json ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --format json --method paper
  STATUS 0 STDOUT "^\\{\"file\":[^\n]*\"method\":\"paper\"[^\n]*\"dofs\":\\[\\{\"track\":\"Hips.Xposition\"")
hal_cli_test(roundtrip_options ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --cutoff 6 --min-swing 0.05
  --min-speed-swing 0.6 --ends rest STATUS 0
  STDOUT "\nanalysis +cutoff 6 Hz, min swing 0.05, min speed swing 0.6\nmethod +smooth, ends rest\n")
hal_cli_test(roundtrip_json_options ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --format json --ends free
  STATUS 0 STDOUT "\"method\":\"smooth\",\"ends\":\"free\",\"cutoff\":4,\"min_swing\":0,\"min_speed_swing\":0,")
hal_cli_test(roundtrip_hold_speed ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/rest.bvh --hold-speed 1 STATUS 0
  STDOUT "\nanalysis +cutoff 4 Hz, min swing 0, min speed swing 0, holds below 1 deg/s\n")
hal_cli_test(roundtrip_hold_speed_json ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/rest.bvh --hold-speed 1 --format json
  STATUS 0 STDOUT "\"min_speed_swing\":0,\"hold_speed\":1,")
hal_cli_test(roundtrip_bad_hold_speed ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/rest.bvh --hold-speed -1 STATUS 2
  STDERR "^hal: error: --hold-speed must be 0 or more\n$")
hal_cli_test(roundtrip_bad_min_swing ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --min-swing -1 STATUS 2
  STDERR "^hal: error: --min-swing must be 0 or more\n$")
hal_cli_test(roundtrip_bad_cutoff ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --cutoff 0 STATUS 2
  STDERR "^hal: error: --cutoff must be above 0\n$")
hal_cli_test(roundtrip_bad_rate ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --rate -5 STATUS 2
  STDERR "^hal: error: --rate must be above 0 and at most 1000000\n$")
hal_cli_test(roundtrip_bad_ends ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --ends none STATUS 2
  STDERR "--ends: none not in \\{rest,free-translations,free\\}")
hal_cli_test(roundtrip_writes_bvh ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -o back.bvh STATUS 0
  EXISTS back.bvh)
hal_cli_test(roundtrip_bad_output ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -o back.txt STATUS 2
  STDERR "written as a .bvh file" ABSENT back.txt)
hal_cli_test(roundtrip_malformed ARGS roundtrip ${src}/tests/formats/bvh_nan.bvh STATUS 1 STDERR "bvh_nan.bvh:20:10: error")

# hal compress-bench: every method over its sweep (docs/compression.md)
hal_cli_test(compress_bench_help ARGS compress-bench --help STATUS 0 STDOUT "--list.*--format.*--jobs.*Exit status")
hal_cli_test(compress_bench_run ARGS compress-bench ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -q STATUS 0
  STDOUT "^# hal compress-bench: 1 clips\n.*\n## [^\n]*swing\.bvh \\(120 frames at 120 fps, 9 DOFs, [0-9]+ bytes\\)\n.*\n\\| kinetology \\|.*\n\\| piecewise-linear \\|.*\n\\| uniform-linear \\|.*\n\\| uniform-cubic \\|.*## Table 2\n.*\n\\| swing \\| 4 \\| 120 \\| [0-9.]+% \\|")
hal_cli_test(compress_bench_json ARGS compress-bench ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --format json -q STATUS 0
  STDOUT "^\\{\"clips\":\\[\\{\"file\":[^\n]*\"points\":\\[\\{\"method\":\"kinetology\",\"setting\":\"0.5 Hz, swings 0/0, lossless, smooth\",\"bytes\":[0-9]+,")
hal_cli_test(compress_bench_writes_file ARGS compress-bench ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -q -o report.md
  STATUS 0 STDOUT "^$" EXISTS report.md)
hal_cli_test(compress_bench_nothing ARGS compress-bench STATUS 2 STDERR "^hal: error: no capture to compress: give files or --list\n$")
hal_cli_test(compress_bench_missing_list ARGS compress-bench --list missing.txt STATUS 2 STDERR "missing.txt")
hal_cli_test(compress_bench_malformed ARGS compress-bench ${src}/tests/formats/bvh_nan.bvh -q STATUS 1
  STDERR "bvh_nan.bvh:20:10: error")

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

# hal analyze: capture -> script; several inputs make a batch (tests/cli/captures
# are small captures written by make_captures.py)
set(captures ${src}/tests/cli/captures)
set(swing ${captures}/swing.bvh)
set(steps ${CMAKE_CURRENT_SOURCE_DIR}/analyze_steps.cmake)
# hal_analyze_steps(NAME MODE <check|jobs> INPUTS <paths...> [OUTPUT path] [SKELETON file] [EXTRA <args...>])
function(hal_analyze_steps name)
  cmake_parse_arguments(T "" "MODE;OUTPUT;SKELETON" "INPUTS;EXTRA" ${ARGN})
  set(defs -DHAL=$<TARGET_FILE:hal> -DWORKDIR=${work}/${name} -DMODE=${T_MODE})
  foreach(key INPUTS EXTRA)
    string(REPLACE ";" "\\;" value "${T_${key}}")
    list(APPEND defs "-D${key}=${value}")
  endforeach()
  foreach(key OUTPUT SKELETON)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${steps})
endfunction()

hal_cli_test(analyze_help ARGS analyze --help STATUS 0
  STDOUT "-o,--output OUT.*--list FILE.*--asf FILE.*--rate FPS.*--dof SELECTION.*  all .*  rotations .*  lower-body .*  upper-body .*--cutoff HZ[^\n]*\\(default: [0-9.]+\\).*--rolloff F.*--min-atom DURATION.*\\(default: [0-9.]+(ms|f)\\).*--hold-speed DEG/S +A DOF slower than this for at least --min-atom is at rest: a hold, H \\(notation 2\\).*0: no holds, a notation 1 script \\(default: 1\\).*--constant-below DEG.*--decimals N.*-j,--jobs N.*-q,--quiet.*Exit status: 0 success, 1 an input has problems \\(reported file:line:col\\), 2 usage or I/O error\\.")
hal_cli_test(analyze_listed_in_help ARGS --help STATUS 0 STDOUT "Subcommands:.*analyze")
hal_cli_test(analyze_bvh_stdout ARGS analyze ${swing} STATUS 0 STDERR "^$"
  STDOUT "^hal 1\nrate 120\nskeleton \"[^\"]*tests/cli/captures/swing.bvh\"\nmeta source \"${swing}\"\n.*\naction swing\n  Hips\\.Xposition .*\n  LeftKnee\\.Xrotation [^\n]*\\| [BGRY] .*\nend\n$")
hal_cli_test(analyze_action_from_stem ARGS analyze 9-swing.v2.bvh STATUS 0 STDERR "^$"
  COPY ${swing} 9-swing.v2.bvh
  STDOUT "^hal 1\nrate 120\nskeleton \"9-swing.v2.bvh\"\nmeta source \"9-swing.v2.bvh\"\n.*\naction clip_9-swing_v2\n")
hal_cli_test(analyze_writes_file ARGS analyze ${swing} -o swing.hal STATUS 0 STDOUT "^$" STDERR "^$"
  EXISTS swing.hal ABSENT swing.hal.hal-tmp)
hal_cli_test(analyze_options ARGS analyze ${swing} --dof LeftKnee --cutoff 4 --rolloff 0 --min-atom 6f
                                  --constant-below 1 --decimals 1 --rate 100 STATUS 0 STDERR "^$"
  STDOUT "^hal 1\nrate 100\n.*lowpass 4 Hz.*rolloff 0\\).*6f.*1 deg.*1 decimal.*\naction swing\n  LeftKnee\\.Zrotation [^\n]*\n  LeftKnee\\.Xrotation +20 \\| [^\n]*[0-9]\\.[0-9][^\n]*\n  LeftKnee\\.Yrotation [^\n]*\nend\n$")
hal_cli_test(analyze_output_to_folder ARGS analyze ${swing} -o scripts STATUS 0 STDOUT "^$" COPY ${swing} scripts/x.bvh
  EXISTS scripts/swing.hal)
hal_cli_test(analyze_never_overwrites_a_capture ARGS analyze ${swing} -o swing.bvh STATUS 2 COPY ${swing} swing.bvh
  STDERR "^hal: error: -o 'swing.bvh' names a capture: the script is a \\.hal file\n$" SAME swing.bvh ${swing})
hal_cli_test(analyze_min_atom_seconds ARGS analyze ${swing} --min-atom 0.05s STATUS 0 STDOUT "50ms")
# holds (docs/analyzer.md, "Holds"): captures/rest.bvh's knee rests, bends, rests, straightens and
# rests; a script with holds is notation 2, --hold-speed 0 writes notation 1
set(rest ${captures}/rest.bvh)
hal_cli_test(analyze_holds ARGS analyze ${rest} STATUS 0 STDERR "^$"
  STDOUT "^hal 2\nrate 120\n.*\nmeta analysis \"[^\n]*; holds: speed < 1 deg/s or 0\\.005 of height/s for >= 50ms; [^\n]*\"\n.*\n  LeftKnee\\.Xrotation +[-0-9.]+ \\| H +[0-9]+f +B [^\n]* G [^\n]* H [^\n]* R [^\n]* Y [^\n]* H +[0-9]+f\n")
hal_cli_test(analyze_hold_speed ARGS analyze ${rest} --hold-speed 5 --dof LeftKnee.Xrotation STATUS 0
  STDOUT "holds: speed < 5 deg/s or 0\\.025 of height/s.*\\| H +[0-9]+f +B [^\n]* G [^\n]* H [^\n]* R [^\n]* Y [^\n]* H +[0-9]+f\nend\n$")
hal_cli_test(analyze_no_holds ARGS analyze ${rest} --hold-speed 0 STATUS 0 STDERR "^$"
  STDOUT "^hal 1\n.*of peak speed; constant when .*\n  LeftKnee\\.Xrotation +[-0-9.]+ \\|( +[BGRY] +[0-9]+f +[-+][0-9.]+)+\n  LeftKnee\\.Yrotation")
hal_cli_test(analyze_bad_hold_speed ARGS analyze ${rest} --hold-speed -1 STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --hold-speed must be 0 or more\n$")
hal_cli_test(analyze_hold_speed_not_a_number ARGS analyze ${rest} --hold-speed fast STATUS 2 STDOUT "^$"
  STDERR "--hold-speed")
hal_analyze_steps(analyze_holds_pass_check MODE check INPUTS ${rest} OUTPUT rest.hal SKELETON ${rest})
hal_analyze_steps(analyze_many_holds_pass_check MODE check INPUTS ${captures} OUTPUT out EXTRA --hold-speed 20)
hal_analyze_steps(analyze_bvh_passes_check MODE check INPUTS ${swing} OUTPUT scripts/swing.hal SKELETON ${swing})
hal_analyze_steps(analyze_amc_passes_check MODE check INPUTS ${captures}/amc/step.amc OUTPUT step.hal
  SKELETON ${captures}/amc/step.asf)
hal_analyze_steps(analyze_amc_with_asf_passes_check MODE check INPUTS ${captures}/amc/step.amc OUTPUT a/b/step.hal
  SKELETON ${captures}/amc/step.asf EXTRA --asf ${captures}/amc/step.asf)
hal_cli_test(analyze_bad_min_atom ARGS analyze ${swing} --min-atom 50 STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --min-atom '50' is not a duration: write milliseconds \\(50ms\\), seconds \\(0\\.05s\\) or frames \\(6f\\)\n$")
hal_cli_test(analyze_negative_min_atom ARGS analyze ${swing} --min-atom -2f STATUS 2 STDERR "--min-atom '-2f' is not a duration")
hal_cli_test(analyze_bad_dof ARGS analyze ${swing} --dof Hipz STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --dof: unknown joint 'Hipz' \\(did you mean 'Hips'\\?\\)\n$")
hal_cli_test(analyze_bad_dof_channel ARGS analyze ${swing} --dof Hips.Qrotation STATUS 2
  STDERR "^hal: error: --dof: joint 'Hips' has no channel 'Qrotation' \\(it has Xposition, Yposition, Zposition, Zrotation, Xrotation, Yrotation\\)\n$")
hal_cli_test(analyze_bad_cutoff ARGS analyze ${swing} --cutoff 0 STATUS 2 STDERR "^hal: error: --cutoff must be above 0\n$")
hal_cli_test(analyze_bad_rolloff ARGS analyze ${swing} --rolloff -1 STATUS 2 STDERR "^hal: error: --rolloff must be 0 or more\n$")
hal_cli_test(analyze_bad_constant_below ARGS analyze ${swing} --constant-below -1 STATUS 2
  STDERR "^hal: error: --constant-below must be 0 or more\n$")
hal_cli_test(analyze_bad_decimals ARGS analyze ${swing} --decimals 10 STATUS 2
  STDERR "^hal: error: --decimals must be from 0 to 9\n$")
hal_cli_test(analyze_bad_jobs ARGS analyze ${swing} ${captures} -o out --jobs 0 STATUS 2
  STDERR "^hal: error: --jobs must be at least 1\n$" ABSENT out)
hal_cli_test(analyze_bad_rate ARGS analyze ${swing} --rate 0 STATUS 2 STDERR "^hal: error: --rate must be above 0")
hal_cli_test(analyze_no_input ARGS analyze STATUS 2 STDERR "^hal: error: give a capture, a folder or --list FILE\n$")
hal_cli_test(analyze_missing_file ARGS analyze missing.bvh STATUS 2 STDOUT "^$"
  STDERR "^hal: error: cannot read 'missing.bvh': No such file or directory\n$")
hal_cli_test(analyze_unknown_format ARGS analyze ${src}/README.md STATUS 2 STDERR "unknown format")
hal_cli_test(analyze_skeleton_only ARGS analyze ${src}/tests/lang/skeletons/mini.asf STATUS 2
  STDERR "is a skeleton without motion: analyze its \\.amc")
hal_cli_test(analyze_malformed ARGS analyze ${src}/tests/formats/bvh_nan.bvh -o out.hal STATUS 1 STDOUT "^$"
  STDERR "^[^\n]*bvh_nan\\.bvh:20:10: error\\[E113\\]: 'NaN' is not a finite number\n" ABSENT out.hal)
hal_cli_test(analyze_one_frame ARGS analyze ${humanoid} STATUS 1 STDOUT "^$"
  STDERR "^hal: error: '[^']*humanoid\\.bvh' has 1 frame: analysis needs at least 2\n$")

# hal analyze, batches
hal_cli_test(analyze_batch_needs_output ARGS analyze ${swing} ${captures}/sway.bvh STATUS 2
  STDERR "^hal: error: several inputs need -o DIR, the folder to write their scripts to\n$")
hal_cli_test(analyze_batch_output_is_a_file ARGS analyze ${captures} -o taken STATUS 2 COPY ${swing} taken
  STDERR "^hal: error: -o 'taken' is a file: several inputs need a folder\n$")
hal_cli_test(analyze_batch_same_output ARGS analyze ${swing} ${captures} -o out STATUS 2 STDOUT "^$"
  STDERR "^hal: error: '[^']*swing\\.bvh' and '[^']*swing\\.bvh' would both be written to 'out/swing\\.hal'\n$"
  ABSENT out)
hal_cli_test(analyze_batch_same_stem ARGS analyze ${swing} swing.bvh -o out STATUS 2 COPY ${swing} swing.bvh
  STDERR "would both be written to 'out/swing\\.hal'" ABSENT out)
# --jobs 1: the lines come in the order files finish, here the sorted order
hal_cli_test(analyze_batch_folder ARGS analyze ${captures} -o out --jobs 1 STATUS 0 STDOUT "^$"
  STDERR "^\\[1/4\\] [^\n]*amc/step\\.amc: [0-9]+ dofs, [0-9]+ atoms\n\\[2/4\\] [^\n]*rest\\.bvh: 9 dofs, [0-9]+ atoms\n\\[3/4\\] [^\n]*sway\\.bvh: [0-9]+ dofs, [0-9]+ atoms\n\\[4/4\\] [^\n]*swing\\.bvh: 9 dofs, [0-9]+ atoms\nfiles      4 \\(4 succeeded, 0 failed\\)\ndofs       40\natoms      [0-9]+\nsamples    [0-9]+ \\(frames × dofs\\)\natom rate  [0-9.]+ atoms per second per dof\nwall time  [^\n]* s, [^\n]* files/s\n$"
  EXISTS out/amc/step.hal out/rest.hal out/sway.hal out/swing.hal)
hal_cli_test(analyze_batch_quiet ARGS analyze ${captures} -o out --quiet STATUS 0 STDERR "^files      4 \\(4 succeeded")
hal_cli_test(analyze_batch_partial_failure ARGS analyze ${swing} ${src}/tests/formats/bvh_nan.bvh -o out --jobs 2
  STATUS 1 EXISTS out/swing.hal ABSENT out/bvh_nan.hal
  STDERR "\\[[12]/2\\] [^\n]*bvh_nan\\.bvh: failed: [^\n]*bvh_nan\\.bvh:20:10: error\\[E113\\]: 'NaN' is not a finite number\n.*files      2 \\(1 succeeded, 1 failed\\)\n.*failed \\(1 of 1\\): [^\n]*bvh_nan\\.bvh\n[^\n]*bvh_nan\\.bvh:20:10: error\\[E113\\]: 'NaN' is not a finite number\n 20 \\| ")
hal_cli_test(analyze_batch_missing_file ARGS analyze ${swing} missing.bvh -o out STATUS 2 EXISTS out/swing.hal
  STDERR "\\[[12]/2\\] missing\\.bvh: failed: cannot read 'missing\\.bvh': No such file or directory\n.*files      2 \\(1 succeeded, 1 failed\\)\n.*failed \\(1 of 1\\): missing\\.bvh\nhal: error: cannot read 'missing\\.bvh': No such file or directory\n$")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/analyze.list "# captures for cli.analyze_list\n\n  ${swing}  \n${captures}/amc\n")
hal_cli_test(analyze_list ARGS analyze --list ${CMAKE_CURRENT_BINARY_DIR}/analyze.list -o out -q STATUS 0
  STDERR "^files      2 \\(2 succeeded, 0 failed\\)" EXISTS out/swing.hal out/step.hal ABSENT out/sway.hal)
hal_cli_test(analyze_list_missing ARGS analyze --list missing.list -o out STATUS 2
  STDERR "^hal: error: cannot read 'missing.list': No such file or directory\n$")
hal_analyze_steps(analyze_batch_passes_check MODE check INPUTS ${captures} OUTPUT out)
hal_analyze_steps(analyze_jobs_same_bytes MODE jobs INPUTS ${swing} ${captures}/sway.bvh ${captures}/amc)

# hal analyze --cycles: one cycle and its repetition (tests/cli/cycles: captures written by make_walk.py)
set(cycles ${CMAKE_CURRENT_SOURCE_DIR}/cycles)
hal_cli_test(analyze_cycles_help ARGS analyze --help STATUS 0
  STDOUT "--cycles +A periodic capture \\(a walk\\) as one cycle and its repetition.*--cycle-dof DOF.*default: lfemur\\.rx.*--cycles needs at least two cycles")
hal_cli_test(analyze_cycles ARGS analyze ${cycles}/walk.amc --cycles STATUS 0 STDERR "^$"
  STDOUT "^hal 2\nrate 120\nskeleton \"[^\"]*tests/cli/cycles/walk\\.asf\"\nmeta source [^\n]*\nmeta analysis [^\n]*\nmeta cycles \"4 cycles between the minima of lfemur\\.rx \\(frames 30 150 270 390 510\\): 4 played as the representative, 0 written out; 4 of 10 DOFs cyclic, the others flat\"\n\naction walk\n  play lead_in\n  then cycle repeat 4\n  then tail\n  root\\.tx +=[^\n]*\n  root\\.tz +0 \\| B 599f [^\n]*\n.*\nend\n\naction lead_in\n  root\\.ty .*\nend\n\naction cycle\n  root\\.ty .*\n  lfemur\\.rx +-30 \\| B 30f +\\+25  G 30f +\\+25  R 30f +-25  Y 30f +-25\n.*\nend\n\naction tail\n.*\nend\n$")
hal_analyze_steps(analyze_cycles_check_and_expand MODE expand INPUTS ${cycles}/walk.amc OUTPUT walk.hal EXTRA --cycles)
hal_cli_test(analyze_cycles_other_dof ARGS analyze ${cycles}/walk.amc --cycles --cycle-dof lfemur.ry STATUS 0
  STDOUT "\nmeta cycles \"4 cycles between the minima of lfemur\\.ry \\(frames 71 191 311 431 551\\): ")
hal_cli_test(analyze_cycles_one_cycle ARGS analyze ${cycles}/short.amc --cycles -o short.hal STATUS 1 STDOUT "^$"
  STDERR "^hal: error: '[^']*short\\.amc': 2 minima of lfemur\\.rx: a repetition needs two cycles, three minima\n$"
  ABSENT short.hal)
hal_cli_test(analyze_cycles_no_hip ARGS analyze ${swing} --cycles -o swing.hal STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --cycle-dof: unknown joint 'lfemur' \\(name the DOF whose minima part the cycles, e\\.g\\. lThigh\\.Xrotation\\)\n$"
  ABSENT swing.hal)
hal_cli_test(analyze_cycle_dof_needs_cycles ARGS analyze ${cycles}/walk.amc --cycle-dof lfemur.ry STATUS 2
  STDOUT "^$" STDERR "--cycle-dof requires --cycles")
hal_cli_test(analyze_cycles_batch ARGS analyze ${cycles}/walk.amc ${cycles}/short.amc --cycles -o out -q STATUS 1
  STDERR "^files      2 \\(1 succeeded, 1 failed\\).*failed \\(1 of 1\\): [^\n]*short\\.amc\nhal: error: [^\n]*2 minima of lfemur\\.rx"
  EXISTS out/walk.hal ABSENT out/short.hal)

if(EXISTS ${HAL_MOCAP_DIR}/MANIFEST.tsv)
  hal_analyze_steps(analyze_corpus_cycles MODE expand INPUTS ${HAL_MOCAP_DIR}/cmu-amc/16/16_15.amc OUTPUT 16_15.hal
    EXTRA --cycles)
  hal_cli_test(convert_corpus_amc ARGS convert ${HAL_MOCAP_DIR}/cmu-amc/16/16_01.amc -o 16_01.bvh STATUS 0)
  hal_analyze_steps(analyze_corpus_amc_passes_check MODE check INPUTS ${HAL_MOCAP_DIR}/cmu-amc/16/16_01.amc
    OUTPUT 16_01.hal SKELETON ${HAL_MOCAP_DIR}/cmu-amc/16/16.asf)
  hal_analyze_steps(analyze_corpus_jobs_same_bytes MODE jobs
    INPUTS ${HAL_MOCAP_DIR}/cmu-amc/16 ${HAL_MOCAP_DIR}/cmu-bvh/daz-friendly/02/02_03.bvh)
  hal_cli_test(info_corpus_amc ARGS info ${HAL_MOCAP_DIR}/cmu-amc/16/16_01.amc STATUS 0
    STDOUT "joints    31\nchannels  62\nframes    322\nrate      120 fps \\(AMC stores no rate: 120 assumed, --rate sets it\\)")
else()
  message(WARNING "motion-capture corpus not found at ${HAL_MOCAP_DIR}: the command-line corpus tests are "
                  "not added (set -DHAL_MOCAP_DIR=...)")
endif()

# hal encode / decode: the binary kineteme codec (docs/codec.md); tests/cli/codec holds
# tiny.hal and the fixtures made from its encoding: truncated.halb (7 bytes short),
# corrupt.halb (one payload bit flipped), bad_channel.halb ('Qrotation', CRC recomputed)
set(codec ${CMAKE_CURRENT_SOURCE_DIR}/codec)
hal_cli_test(encode_help ARGS encode --help STATUS 0
  STDOUT "-o,--output.*--value-step DEG.*--translation-step UNITS.*--time-step FRAMES.*--no-skeleton.*Exit status: 0 success, 1 the script has problems \\(reported file:line:col\\) or cannot be\nencoded with these steps, 2 usage or I/O error\\.")
hal_cli_test(decode_help ARGS decode --help STATUS 0
  STDOUT "-o,--output.*FILE: byte N: error: MESSAGE.*Exit status: 0 success, 1 the file is corrupt, 2 usage or I/O error\\.")
hal_cli_test(codec_listed_in_help ARGS --help STATUS 0 STDOUT "encode.*decode")
foreach(example ${examples})
  get_filename_component(stem ${example} NAME_WE)
  set(expect)
  if(stem STREQUAL "walk")
    set(expect -DEXPECT=${codec}/walk.expect)
  endif()
  add_test(NAME cli.codec_roundtrip_${stem}
    COMMAND ${CMAKE_COMMAND} -DHAL=$<TARGET_FILE:hal> -DIN=${example} -DWORKDIR=${work}/codec_roundtrip_${stem}
            ${expect} -P ${codec}/roundtrip.cmake)
endforeach()
hal_cli_test(encode_writes_file ARGS encode ${codec}/tiny.hal -o tiny.halb STATUS 0 STDOUT "^$" STDERR "^$"
  EXISTS tiny.halb ABSENT tiny.halb.hal-tmp)
hal_cli_test(decode_to_stdout ARGS decode ${codec}/bad_channel.halb STATUS 1 STDOUT "^$"
  STDERR "^[^\n]*bad_channel\\.halb: byte 33: error: unknown channel 'Qrotation'\n$")
hal_cli_test(decode_corrupt ARGS decode ${codec}/corrupt.halb -o out.hal STATUS 1 STDOUT "^$"
  STDERR "^[^\n]*corrupt\\.halb: byte 69: error: checksum mismatch: stored f45e8301, computed a447d49e\n$" ABSENT out.hal)
hal_cli_test(decode_truncated ARGS decode ${codec}/truncated.halb -o out.hal STATUS 1
  STDERR "^[^\n]*truncated\\.halb: byte 66: error: truncated: the header announces 73 bytes, the file has 66\n$"
  ABSENT out.hal)
hal_cli_test(decode_failure_keeps_old_output ARGS decode ${codec}/corrupt.halb -o kept.hal STATUS 1
  COPY ${codec}/tiny.hal kept.hal SAME kept.hal ${codec}/tiny.hal ABSENT kept.hal.hal-tmp)
hal_cli_test(decode_not_halb ARGS decode ${src}/README.md -o out.hal STATUS 1
  STDERR "README\\.md: byte 0: error: not a hal binary script \\(no HALB signature\\)\n$" ABSENT out.hal)
hal_cli_test(decode_stdin ARGS decode - INPUT ${codec}/truncated.halb STATUS 1 STDERR "^<stdin>: byte 66: error: truncated")
hal_cli_test(encode_bad_script ARGS encode ${src}/tests/lang/e041_b_to_y.hal -o out.halb STATUS 1
  STDERR "e041_b_to_y\\.hal:[0-9]+:[0-9]+: error\\[E041\\]: .*hal: 1 error\n$" ABSENT out.halb)
hal_cli_test(encode_missing ARGS encode missing.hal -o out.halb STATUS 2
  STDERR "^hal: error: cannot read 'missing.hal': No such file or directory\n$" ABSENT out.halb)
hal_cli_test(decode_missing ARGS decode missing.halb -o out.hal STATUS 2
  STDERR "^hal: error: cannot read 'missing.halb': No such file or directory\n$" ABSENT out.hal)
hal_cli_test(encode_needs_output ARGS encode ${codec}/tiny.hal STATUS 2 STDERR "--output is required")
hal_cli_test(encode_bad_step ARGS encode ${codec}/tiny.hal -o out.halb --value-step 0 STATUS 2
  STDERR "--value-step" ABSENT out.halb)
hal_cli_test(encode_lossy ARGS encode ${src}/examples/jump.hal -o jump.halb --value-step 2 --time-step 2 STATUS 0
  STDERR "^$" EXISTS jump.halb)
hal_cli_test(encode_lossy_too_coarse ARGS encode ${codec}/tiny.hal -o out.halb --time-step 30 STATUS 1
  STDERR "^hal: error: [^\n]*tiny\\.hal: track Head\\.Xrotation: time step 30 too coarse: 3 atoms in 1 steps\n$"
  ABSENT out.halb)
# notation 2 (holds, stated durations): holds.hal is in canonical form, holds.halb its encoding,
# bad_notation.halb the same with notation byte 3 (CRC recomputed)
add_test(NAME cli.codec_holds_roundtrip
  COMMAND ${CMAKE_COMMAND} -DHAL=$<TARGET_FILE:hal> -DIN=${codec}/holds.hal -DHALB=${codec}/holds.halb
          -DWORKDIR=${work}/codec_holds_roundtrip -P ${codec}/holds_roundtrip.cmake)
hal_cli_test(decode_bad_notation ARGS decode ${codec}/bad_notation.halb -o out.hal STATUS 1 STDOUT "^$"
  STDERR "^[^\n]*bad_notation\\.halb: byte 6: error: unsupported notation version 3 \\(this hal reads versions 1 and 2\\)\n$"
  ABSENT out.hal)

# hal measure
set(captures ${src}/tests/cli/captures)
hal_cli_test(measure_help ARGS measure --help STATUS 0 STDOUT "cvi.*views.*Exit status: 0 success")
hal_cli_test(measure_cvi_help ARGS measure cvi --help STATUS 0
  STDOUT "--joint.*--representation.*--states.*--cameras.*--radius.*--height.*--output.*Fig\\. 4.*Exit status")
hal_cli_test(measure_views_help ARGS measure views --help STATUS 0 STDOUT "--joints.*Fig\\. 5.*Exit status")
hal_cli_test(measure_needs_subcommand ARGS measure STATUS 2 STDERR "subcommand is required")
hal_cli_test(measure_cvi_svg ARGS measure cvi ${captures}/swing.bvh --joint LeftKnee -o knee.svg STATUS 0
  STDOUT "^file             [^\n]*swing\\.bvh \\(120 frames at 120 fps\\)\njoint            LeftKnee, internal representation, 4-state system\ncameras          8, radius [0-9.]+, height 0\nview-invariance  mean (0\\.(2[5-9]|[3-9][0-9])[0-9]|1\\.000)\ncompactness      mean [0-9]+\\.[0-9][0-9] segments per view\nfigure           knee\\.svg\n$"
  STDERR "^$" EXISTS knee.svg ABSENT knee.svg.hal-tmp)
hal_cli_test(measure_cvi_png_json ARGS measure cvi ${captures}/swing.bvh --joint LeftKnee --states 2 --cameras 4
  --representation external -o knee.png --format json STATUS 0
  STDOUT "^{\"file\":\"[^\"]*swing\\.bvh\",\"frames\":120,\"rate\":[0-9.]+,\"joint\":\"LeftKnee\",\"representation\":\"external\",\"states\":2,\"cameras\":4,\"radius\":[0-9.]+,\"height\":0,\"mean_invariance\":(0\\.[5-9][0-9]*|1),\"mean_compactness\":[0-9.]+,\"compactness\":\\[[0-9]+,[0-9]+,[0-9]+,[0-9]+\\],\"figure\":\"knee\\.png\"}\n$"
  EXISTS knee.png)
hal_cli_test(measure_cvi_amc ARGS measure cvi ${captures}/amc/step.amc --joint lfemur --representation external -o step.svg
  STATUS 0 STDOUT "joint            lfemur, external representation" EXISTS step.svg)
hal_cli_test(measure_cvi_bad_extension ARGS measure cvi ${captures}/swing.bvh --joint LeftKnee -o knee.pdf STATUS 2
  STDOUT "^$" STDERR "^hal: error: 'knee\\.pdf': a figure is written as \\.svg or \\.png\n$" ABSENT knee.pdf)
hal_cli_test(measure_cvi_unknown_joint ARGS measure cvi ${captures}/swing.bvh --joint Knee -o knee.svg STATUS 2
  STDOUT "^$" STDERR "^hal: error: unknown joint 'Knee'\n$" ABSENT knee.svg)
hal_cli_test(measure_cvi_root_has_no_angle ARGS measure cvi ${captures}/swing.bvh --joint Hips -o hips.svg STATUS 2
  STDERR "^hal: error: joint 'Hips' has no limb angle" ABSENT hips.svg)
hal_cli_test(measure_cvi_bad_input ARGS measure cvi ${src}/tests/formats/bvh_bom_crlf_error.bvh --joint x -o x.svg
  STATUS 1 STDOUT "^$" STDERR "bvh_bom_crlf_error\\.bvh:[0-9]+:[0-9]+: error\\[E1[0-9][0-9]\\]" ABSENT x.svg)
hal_cli_test(measure_cvi_missing_file ARGS measure cvi missing.bvh --joint x -o x.svg STATUS 2
  STDERR "cannot read 'missing.bvh'" ABSENT x.svg)
hal_cli_test(measure_cvi_bad_states ARGS measure cvi ${captures}/swing.bvh --joint LeftKnee --states 3 -o k.svg STATUS 2
  STDERR "--states" ABSENT k.svg)
hal_cli_test(measure_cvi_no_cameras ARGS measure cvi ${captures}/swing.bvh --joint LeftKnee --cameras 0 -o k.svg STATUS 2
  STDERR "^hal: error: --cameras must be 1 to 360\n$" ABSENT k.svg)
hal_cli_test(measure_cvi_needs_output ARGS measure cvi ${captures}/swing.bvh --joint LeftKnee STATUS 2
  STDERR "--output is required")
hal_cli_test(measure_views_text ARGS measure views ${captures}/sway.bvh --joints Spine STATUS 0
  STDOUT "^file     [^\n]*sway\\.bvh \\(45 frames at 60 fps\\); 8 cameras, radius [0-9.]+, height 0\njoint  representation  invariance-2  compactness-2  invariance-4  compactness-4\nSpine  external +[01]\\.[0-9]+ +[0-9.]+ +[01]\\.[0-9]+ +[0-9.]+\nSpine  internal +[01]\\.[0-9]+ +[0-9.]+ +[01]\\.[0-9]+ +[0-9.]+\n$")
hal_cli_test(measure_views_json_png ARGS measure views ${captures}/sway.bvh --joints Spine --format json -o views.png
  STATUS 0
  STDOUT "^{\"file\":\"[^\"]*sway\\.bvh\",\"frames\":45,\"rate\":[0-9.]+,\"cameras\":8,\"radius\":[0-9.]+,\"height\":0,\"joints\":\\[{\"joint\":\"Spine\",\"external\":{\"invariance2\":[0-9.]+,\"compactness2\":[0-9.]+,\"invariance4\":[0-9.]+,\"compactness4\":[0-9.]+},\"internal\":{\"invariance2\":[0-9.]+,\"compactness2\":[0-9.]+,\"invariance4\":[0-9.]+,\"compactness4\":[0-9.]+}}\\],\"figure\":\"views\\.png\"}\n$"
  EXISTS views.png)
hal_cli_test(measure_views_unknown_joint ARGS measure views ${captures}/sway.bvh --joints Spine,Tail -o views.svg STATUS 2
  STDOUT "^$" STDERR "^hal: error: unknown joint 'Tail'\n$" ABSENT views.svg)
hal_cli_test(measure_views_bad_extension ARGS measure views ${captures}/sway.bvh -o views.jpg STATUS 2
  STDERR "'views\\.jpg': a figure is written as \\.svg or \\.png" ABSENT views.jpg)

# hal measure reproducibility / selectivity: one performance twice shares every word
# (reproducibility exactly 1) and differs by nothing (0%)
hal_cli_test(measure_reproducibility_help ARGS measure reproducibility --help STATUS 0
  STDOUT "--dof.*--cycle-dof.*--whole.*--figure.*Exit status")
hal_cli_test(measure_reproducibility_identical ARGS measure reproducibility ${captures}/swing.bvh ${captures}/swing.bvh
  --whole --figure rep.svg STATUS 0 EXISTS rep.svg
  STDOUT "^2 performers: swing, swing\n.*\n\\| LeftKnee\\.Xrotation \\| GRYBGRYB \\| 2 of 2 \\| 1\\.000 \\| BGRYBGRY \\(2 of 2\\) \\| 1\\.000 \\|  \\|\n")
hal_cli_test(measure_reproducibility_no_cycle_dof ARGS measure reproducibility ${captures}/swing.bvh STATUS 1
  STDERR "^hal: error: swing: unknown joint 'lfemur'\n$")
hal_cli_test(measure_reproducibility_nothing ARGS measure reproducibility STATUS 2
  STDERR "^hal: error: no performance to compare: give captures or --list\n$")
hal_cli_test(measure_reproducibility_bad_figure ARGS measure reproducibility ${captures}/swing.bvh --whole --figure rep.jpg
  STATUS 2 STDERR "'rep\\.jpg': a figure is written as \\.svg or \\.png" ABSENT rep.jpg)
hal_cli_test(measure_selectivity_identical ARGS measure selectivity ${captures}/swing.bvh ${captures}/swing.bvh --whole
  -o sel.md STATUS 0 STDOUT "^$" EXISTS sel.md)
hal_cli_test(measure_selectivity_stdout ARGS measure selectivity ${captures}/swing.bvh ${captures}/swing.bvh --whole STATUS 0
  STDOUT "\\| swing / swing \\| 9 of 9 \\| 0 0 0 0 0 0 0 0 0 \\| 17 \\| 0 \\| 0\\.0% \\| 0\\.0% \\|")
hal_cli_test(measure_selectivity_bad_cycle ARGS measure selectivity ${captures}/swing.bvh --whole --shortest-cycle 3
  STATUS 2 STDERR "^hal: error: --shortest-cycle must be above 0 and below --longest-cycle\n$")

# hal compress-bench --plots: one figure per clip
hal_cli_test(compress_bench_plots ARGS compress-bench ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -q --plots curves
  --plot-format png -o report.md STATUS 0 EXISTS curves/swing.png)
hal_cli_test(compress_bench_bad_plot_format ARGS compress-bench ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -q
  --plots curves --plot-format pdf STATUS 2 STDERR "--plot-format: pdf not in \\{svg,png\\}" ABSENT curves)
hal_cli_test(measure_selectivity_skip_all ARGS measure selectivity ${captures}/swing.bvh --whole --skip 200 STATUS 1
  STDERR "^hal: error: '[^']*swing\\.bvh' has no motion to measure \\(at least 2 frames after --skip 200\\)\n$")
hal_cli_test(measure_selectivity_figure ARGS measure selectivity ${captures}/swing.bvh ${captures}/swing.bvh --whole
  --dof Hips.Xrotation --figure atoms.png -o sel.md STATUS 0 EXISTS atoms.png sel.md)
hal_cli_test(measure_selectivity_figure_rates ARGS measure selectivity ${captures}/swing.bvh ${captures}/sway.bvh --whole
  --dof Hips.Xrotation --figure atoms.png STATUS 2 STDOUT "^$" STDERR "^hal: error: --figure: the performances have different frame rates\n$"
  ABSENT atoms.png)

# hal expand: the flat script of a composed one; a composed script is not encoded
hal_cli_test(expand_help ARGS expand --help STATUS 0 STDOUT "Print the flat script.*--action NAME.*Exit status: 0 success")
hal_cli_test(expand_walk ARGS expand ${src}/examples/walk.hal STATUS 0 STDERR "^$"
  STDOUT "^hal 1\nrate 120\nskeleton \"skeletons/humanoid.bvh\"\n.*\naction walk\n  LeftHip.Xrotation .*RightHip.Xrotation .*end\n$")
hal_cli_test(expand_to_file ARGS expand ${src}/examples/squat.hal -o squat_flat.hal STATUS 0 STDOUT "^$" STDERR "^$"
  EXISTS squat_flat.hal ABSENT squat_flat.hal.hal-tmp)
hal_cli_test(expand_missing_action ARGS expand ${src}/examples/walk.hal --action run STATUS 2
  STDERR "^hal: error: '[^']*walk\\.hal' has no action 'run' \\(it has walk, left_leg, posture\\)\n$")
hal_cli_test(expand_bad_script ARGS expand ${src}/tests/lang/e041_b_to_y.hal -o out.hal STATUS 1
  STDERR "error\\[E041\\].*hal: 1 error\n$" ABSENT out.hal)
hal_cli_test(encode_composed ARGS encode ${src}/examples/walk.hal -o walk.halb STATUS 1
  STDERR "^hal: error: [^\n]*walk\\.hal: action 'walk' plays other actions: the codec stores flat scripts \\(write one with 'hal expand'\\)\n$"
  ABSENT walk.halb)
hal_cli_test(compile_composed ARGS compile ${src}/examples/sequence.hal -o sequence.bvh STATUS 0 STDOUT "^$" STDERR "^$"
  EXISTS sequence.bvh)

# hal lsp (docs/editors.md; the protocol itself: tests/lsp/, LspServer.*)
hal_cli_test(lsp_help ARGS lsp --help STATUS 0 STDOUT "--no-skeleton.*--stdio.*docs/editors\\.md.*Exit status: 0")
hal_cli_test(lsp_listed_in_help ARGS --help STATUS 0 STDOUT "Subcommands:.*lsp")
hal_cli_test(lsp_shutdown_exit ARGS lsp STATUS 0 INPUT ${src}/tests/lsp/shutdown_exit.jsonrpc
  STDOUT "\"capabilities\".*Content-Length: 38.*{\"id\":2,\"jsonrpc\":\"2\\.0\",\"result\":null}$")
hal_cli_test(lsp_exit_without_shutdown ARGS lsp STATUS 1 INPUT ${src}/tests/lsp/exit_without_shutdown.jsonrpc)
