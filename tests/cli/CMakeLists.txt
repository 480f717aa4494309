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
hal_cli_test(no_subcommand ARGS "" STATUS 2 STDERR "^hal: error: a subcommand is required \\(see 'hal --help'\\)\n$")
hal_cli_test(unknown_subcommand ARGS frobnicate STATUS 2
  STDERR "^hal: error: unknown subcommand 'frobnicate' \\(see 'hal --help'\\)\n$")
hal_cli_test(unknown_subcommand_guess ARGS chek x.hal STATUS 2
  STDERR "^hal: error: unknown subcommand 'chek' \\(did you mean 'check'\\? see 'hal --help'\\)\n$")
hal_cli_test(check_without_files ARGS check STATUS 2 STDERR "^hal: error: files is required \\(see 'hal check --help'\\)\n$")
# CLI11's own errors get hal's prefix and name the subcommand's help; one line each (issue 16, 12)
hal_cli_test(usage_error_form ARGS check a.hal --bogus STATUS 2
  STDERR "^hal: error: the following argument was not expected: --bogus \\(see 'hal check --help'\\)\n$")
hal_cli_test(usage_error_nested ARGS measure cvi STATUS 2
  STDERR "^hal: error: input is required \\(see 'hal measure cvi --help'\\)\n$")
hal_cli_test(usage_bad_number ARGS compile x.hal -o y.bvh --rate abc STATUS 2
  STDERR "^hal: error: could not convert: --rate = abc \\(see 'hal compile --help'\\)\n$")
# one --help style: a rate is FPS, a file FILE, a name NAME; a flag shows no default
hal_cli_test(help_no_skeleton_flag ARGS check --help STATUS 0 STDOUT "\n  --no-skeleton +Do not check")
foreach(command info convert roundtrip)
  hal_cli_test(help_style_${command} ARGS ${command} --help STATUS 0 STDOUT "FILE REQUIRED.*\n  --asf FILE +.*\n  --rate FPS +")
endforeach()
hal_cli_test(help_style_compile ARGS compile --help STATUS 0
  STDOUT "\n  script FILE REQUIRED .*\n  -o,--output FILE REQUIRED .*\n  --rate FPS +")
hal_cli_test(check_bad_format ARGS check --format=xml x.hal STATUS 2 STDERR "xml")
hal_cli_test(fmt_in_place_and_check ARGS fmt -i --check x.hal STATUS 2 STDERR "^hal: error: [^\n]*excludes[^\n]*\\(see 'hal fmt --help'\\)\n$")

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
  STATUS 2 STDOUT "^{\"files\":\\[{\"file\":\"missing.hal\",\"errors\":1,\"diagnostics\":\\[{\"file\":\"missing.hal\",\"severity\":\"error\",\"message\":\"cannot read 'missing.hal': No such file or directory\"}\\]},{\"file\":\"[^\"]*e041_b_to_y.hal\",\"errors\":1,.*\\]}\n$"
  STDERR "cannot read 'missing.hal'")
# the JSON carries every error, an unreadable file's too (issue 16, 13)
hal_cli_test(check_json_missing ARGS check --format=json missing.hal STATUS 2
  STDOUT "^{\"files\":\\[{\"file\":\"missing.hal\",\"errors\":1,\"diagnostics\":\\[{\"file\":\"missing.hal\",\"severity\":\"error\",\"message\":\"cannot read 'missing.hal': No such file or directory\"}\\]}\\]}\n$"
  STDERR "^hal: error: cannot read 'missing.hal': No such file or directory\n$")
hal_cli_test(check_stdin ARGS check - INPUT ${src}/tests/lang/e041_b_to_y.hal STATUS 1
  STDERR "^<stdin>:[0-9]+:[0-9]+: error\\[E041\\]")

# a script on standard input finds its skeleton (and imports) in the current folder (issue 16, 14)
hal_cli_test(check_stdin_skeleton_here ARGS check - INPUT ${src}/tests/lang/skeleton_unknown_joint_and_channel.hal
  COPY ${src}/tests/lang/skeletons/mini.bvh skeletons/mini.bvh STATUS 1
  STDERR "^<stdin>:7:3: error\\[E034\\]: unknown joint 'LeftKne' in skeleton 'skeletons/mini\\.bvh'\n")
hal_cli_test(check_stdin_skeleton_not_here ARGS check - INPUT ${src}/tests/lang/skeleton_unknown_joint_and_channel.hal
  STATUS 1 STDERR "^<stdin>:5:10: error\\[E036\\]: cannot use skeleton 'skeletons/mini\\.bvh': no such file 'skeletons/mini\\.bvh' \\(a script on standard input looks from the current folder\\)\n")
# E036 says where it looked: the script's folder joined with the path (issue 16, 4)
hal_cli_test(check_skeleton_where_looked ARGS check ${src}/tests/lang/skeleton_missing_file.hal STATUS 1
  STDERR "^[^\n]*skeleton_missing_file\\.hal:4:10: error\\[E036\\]: cannot use skeleton 'skeletons/none\\.bvh': no such file '${src}/tests/lang/skeletons/none\\.bvh'\n")
# an analysis's cutoff must be below the capture's Nyquist frequency (issue 16, 14)
hal_cli_test(analyze_cutoff_above_nyquist ARGS analyze ${src}/tests/cli/captures/swing.bvh --cutoff 100 STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --cutoff 100 Hz is not below the Nyquist frequency of '[^']*swing\\.bvh', 60 Hz at 120 fps: it would filter nothing\n$")
hal_cli_test(roundtrip_cutoff_at_nyquist ARGS roundtrip ${src}/tests/cli/captures/swing.bvh --cutoff 60 STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --cutoff 60 Hz is not below the Nyquist frequency of '[^']*swing\\.bvh', 60 Hz at 120 fps: it would filter nothing\n$")
hal_cli_test(analyze_cutoff_below_nyquist ARGS analyze ${src}/tests/cli/captures/swing.bvh --cutoff 59 STATUS 0 STDOUT "^hal 1\n")

# the wrong kind of file is named in one line; control bytes are escaped; the notation's report
# is capped as the readers' are (issue 16, 5)
hal_cli_test(check_a_bvh ARGS check ${src}/examples/skeletons/humanoid.bvh STATUS 2 STDOUT "^$"
  STDERR "^hal: error: '[^']*humanoid\\.bvh' is a BVH capture, not a script: use hal info or hal analyze\n$")
hal_cli_test(check_an_amc ARGS check ${src}/tests/cli/captures/amc/step.amc STATUS 2
  STDERR "^hal: error: '[^']*step\\.amc' is an AMC capture, not a script: use hal info or hal analyze\n$")
hal_cli_test(check_an_asf ARGS check ${src}/tests/lang/skeletons/mini.asf STATUS 2
  STDERR "^hal: error: '[^']*mini\\.asf' is an ASF skeleton, not a script: use hal info\n$")
hal_cli_test(check_binary ARGS check ${CMAKE_CURRENT_SOURCE_DIR}/scripts/binary.hal STATUS 2
  STDERR "^hal: error: '[^']*binary\\.hal' is not a script: it is not text \\(it holds NUL bytes\\)\n$")
hal_cli_test(check_control_bytes_escaped ARGS check --no-skeleton ${CMAKE_CURRENT_SOURCE_DIR}/scripts/control.hal STATUS 1
  STDERR "control\\.hal:5:14: error\\[E001\\]: [^\n]*\n 5 \\|   J1\\.rx 0 \\| B\\\\x01 10f \\+1\n   \\|              \\^~~~\nhal: 1 error\n$")
hal_cli_test(info_control_bytes_escaped ARGS info ${CMAKE_CURRENT_SOURCE_DIR}/scripts/control.bvh STATUS 1
  STDERR "^[^\n]*control\\.bvh:4:1: error\\[E115\\]: unexpected end of file: expected 'OFFSET' in joint '\\\\x1b\\[31mHips'\n")
hal_cli_test(check_capped ARGS check --no-skeleton ${CMAKE_CURRENT_SOURCE_DIR}/scripts/many_errors.hal STATUS 1
  STDERR "many_errors\\.hal:24:7: error\\[E032\\]: unknown channel 'Xrot'\n[^\n]*\n[^\n]*\nnote: [^\n]*\nnote: stopped after 20 problems\nhal: 20 errors\n$")
hal_cli_test(info_asf_is_a_bvh ARGS info ${src}/tests/cli/captures/amc/step.amc --asf ${src}/examples/skeletons/humanoid.bvh STATUS 2
  STDERR "^hal: error: '[^']*humanoid\\.bvh' is a BVH capture, not an ASF skeleton\n$")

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
# height is the rest pose's extent along Y (up), the T-pose's arm span is the span (issue 16, 9)
hal_cli_test(info_height_and_span ARGS info ${humanoid} STATUS 0
  STDOUT "\nduration  0\\.00833333 s\nheight    175 units\nspan      184 units\nskeleton\n")
hal_cli_test(info_json_height_and_span ARGS info --format=json ${humanoid} STATUS 0
  STDOUT ",\"height\":175,\"span\":184,\"joints\":")
hal_cli_test(info_json_malformed ARGS info --format json ${src}/tests/formats/bvh_nan.bvh STATUS 1
  STDOUT "^{\"file\":\"[^\"]*bvh_nan\\.bvh\",\"errors\":1,\"diagnostics\":\\[{\"file\":\"[^\"]*bvh_nan\\.bvh\",\"line\":20,\"column\":10,\"end_line\":20,\"end_column\":13,\"severity\":\"error\",\"code\":\"E113\",\"message\":\"'NaN' is not a finite number\",\"notes\":\\[\\]}\\]}\n$"
  STDERR "^$")
hal_cli_test(info_json_missing ARGS info --format json missing.bvh STATUS 2
  STDOUT "^{\"file\":\"missing\\.bvh\",\"errors\":1,\"diagnostics\":\\[{\"file\":\"missing\\.bvh\",\"severity\":\"error\",\"message\":\"cannot read 'missing\\.bvh': No such file or directory\"}\\]}\n$"
  STDERR "^hal: error: cannot read 'missing\\.bvh': No such file or directory\n$")
hal_cli_test(roundtrip_json_malformed ARGS roundtrip --format json ${src}/tests/formats/bvh_nan.bvh STATUS 1
  STDOUT "^{\"file\":\"[^\"]*bvh_nan\\.bvh\",\"errors\":1,\"diagnostics\":\\[{\"file\":\"[^\"]*bvh_nan\\.bvh\",\"line\":20,\"column\":10,[^\n]*\"code\":\"E113\"[^\n]*}\\]}\n$"
  STDERR "^$")
hal_cli_test(roundtrip_json_usage ARGS roundtrip --format json ${src}/tests/cli/captures/swing.bvh --cutoff 90 STATUS 2
  STDOUT "^{\"file\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[{\"file\":\"[^\"]*swing\\.bvh\",\"severity\":\"error\",\"message\":\"--cutoff 90 Hz is not below the Nyquist frequency of '[^']*swing\\.bvh', 60 Hz at 120 fps: it would filter nothing\"}\\]}\n$"
  STDERR "^hal: error: --cutoff 90 Hz")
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
  STDERR "qualitative.hal:8:3: error\\[E070\\]: track 'RightHip.Xrotation' is qualitative: a word alone cannot be compiled\n 8 \\|   RightHip.Xrotation : RYBG\n   \\|   \\^~~~~~~~~~~~~~~~~~\n"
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
# one rate rule everywhere (load_motion.hpp's rate_problem); a motion's frames are counted before
# they are allocated, against a limit (issue 16, 1 and 2)
foreach(rate nan 1e300 2000000 0 -5)
  hal_cli_test(compile_bad_rate_${rate} ARGS compile ${src}/examples/walk.hal -o walk.bvh --rate ${rate} STATUS 2
    STDOUT "^$" STDERR "^hal: error: --rate must be above 0 and at most 1000000\n$" ABSENT walk.bvh)
endforeach()
hal_cli_test(compile_too_many_frames ARGS compile ${scripts}/too_long.hal -o out.bvh STATUS 2 STDOUT "^$"
  STDERR "^hal: error: '[^']*too_long\\.hal': action 'forever' would compile to 1999999999 frames at 120 fps: more than 1000000 \\(--max-frames raises the limit\\)\n$"
  ABSENT out.bvh)
hal_cli_test(compile_rate_too_many_frames ARGS compile ${src}/examples/walk.hal -o walk.bvh --rate 1000000 STATUS 2
  STDERR "^hal: error: '[^']*walk\\.hal': action 'walk' would compile to 4400001 frames at 1000000 fps: more than 1000000 \\(--max-frames raises the limit\\)\n$"
  ABSENT walk.bvh)
hal_cli_test(compile_max_frames ARGS compile ${src}/examples/walk.hal -o walk.bvh --max-frames 528 STATUS 2
  STDERR "would compile to 529 frames at 120 fps: more than 528 " ABSENT walk.bvh)
hal_cli_test(compile_max_frames_enough ARGS compile ${src}/examples/walk.hal -o walk.bvh --max-frames 529 STATUS 0
  EXISTS walk.bvh)
hal_cli_test(compile_bad_max_frames ARGS compile ${src}/examples/walk.hal -o walk.bvh --max-frames 0 STATUS 2
  STDERR "^hal: error: --max-frames must be at least 1\n$" ABSENT walk.bvh)
hal_cli_test(plot_too_many_frames ARGS plot ${scripts}/too_long.hal --track LeftKnee -o out.svg STATUS 2 STDOUT "^$"
  STDERR "^hal: error: '[^']*too_long\\.hal': action 'forever' would compile to 1999999999 frames at 120 fps: more than 1000000\n$"
  ABSENT out.svg)
# a foot far below the ground gets a warning, the motion is still written; the examples stand on
# the ground (issue 16, 3)
hal_cli_test(compile_below_ground ARGS compile ${scripts}/underground.hal -o out.bvh STATUS 0 STDOUT "^$"
  STDERR "^hal: warning: '[^']*underground\\.hal': LeftToe is 99\\.2 units below the ground \\(y = 0\\) at frame 30: does the script give the root its height\\? \\(Hips\\.Yposition = 96 in the skeleton file's first frame\\)\n$"
  EXISTS out.bvh)
foreach(example ${examples})
  get_filename_component(stem ${example} NAME_WE)
  hal_cli_test(compile_example_on_the_ground_${stem} ARGS compile ${example} -o out.bvh STATUS 0 STDOUT "^$" STDERR "^$"
    EXISTS out.bvh)
endforeach()
# the error names the file asked for, not the temporary sibling written first (issue 16, 6)
hal_cli_test(compile_cannot_write ARGS compile ${src}/examples/walk.hal -o nodir/x.bvh STATUS 2 STDOUT "^$"
  STDERR "^hal: error: cannot write 'nodir/x\\.bvh': No such file or directory\n$" ABSENT nodir)

# hal roundtrip: analyze, compile back, compare
hal_cli_test(roundtrip_help ARGS roundtrip --help STATUS 0 STDOUT "--method.*--format")
hal_cli_test(roundtrip_bvh ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh STATUS 0
  STDOUT "^file +[^\n]*swing.bvh \\(120 frames at 120 fps, 9 DOFs analysed\\)\nanalysis +cutoff per DOF 4-7 Hz, min swing 0.05, min speed swing 0.6 within mean 0.25, max 2 deg, holds below 1 deg/s\nmethod +smooth, ends free-translations\nscript +[0-9]+ bytes, [^\n]*\natoms +[0-9]+ [^\n]*\nangles +mean [0-9.]+ deg, max [0-9.]+ deg\npositions +mean")
hal_cli_test(roundtrip_json ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --format json --method paper
  STATUS 0 STDOUT "^\\{\"file\":[^\n]*\"method\":\"paper\"[^\n]*\"dofs\":\\[\\{\"track\":\"Hips.Xposition\"")
hal_cli_test(roundtrip_options ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --cutoff 6 --min-swing 0.1
  --min-speed-swing 0.5 --max-mean-error 0.5 --max-error 3 --ends rest STATUS 0
  STDOUT "\nanalysis +cutoff 6 Hz, min swing 0.1, min speed swing 0.5 within mean 0.5, max 3 deg, holds below 1 deg/s\nmethod +smooth, ends rest\n")
hal_cli_test(roundtrip_json_options ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --format json --ends free
  STATUS 0 STDOUT "\"method\":\"smooth\",\"ends\":\"free\",\"cutoff\":\"per DOF\",\"min_swing\":0.05,\"min_speed_swing\":0.6,\"max_mean_error\":0.25,\"max_error\":2,\"hold_speed\":1,")
hal_cli_test(roundtrip_hold_speed ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/rest.bvh --hold-speed 2 STATUS 0
  STDOUT "\nanalysis +cutoff per DOF 4-7 Hz, min swing 0.05, min speed swing 0.6 within mean 0.25, max 2 deg, holds below 2 deg/s\n")
hal_cli_test(roundtrip_hold_speed_json ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/rest.bvh --hold-speed 2 --format json
  STATUS 0 STDOUT "\"max_error\":2,\"hold_speed\":2,")
# --words: the measures' coarser words (no bound, no holds), unless the bound or the holds are given too
hal_cli_test(roundtrip_words ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --words STATUS 0
  STDOUT "\nanalysis +cutoff 4 Hz, min swing 0.05, min speed swing 0.6 \\(no bound: words\\)\nmethod")
hal_cli_test(roundtrip_words_json ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --words --format json
  STATUS 0 STDOUT "\"max_mean_error\":null,\"max_error\":null,\"hold_speed\":0,")
hal_cli_test(roundtrip_words_with_holds ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --words --hold-speed 1
  --max-error 4 STATUS 0 STDOUT "\nanalysis +cutoff 4 Hz, min swing 0.05, min speed swing 0.6 within mean inf, max 4 deg, holds below 1 deg/s\n")
hal_cli_test(analyze_bad_glitch ARGS analyze ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --glitch -3 STATUS 2
  STDERR "^hal: error: --glitch must be 0 or more\n$")
hal_cli_test(roundtrip_bad_max_error ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --max-error -1 STATUS 2
  STDERR "^hal: error: --max-error must be 0 or more\n$")
hal_cli_test(analyze_bad_max_mean_error ARGS analyze ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --max-mean-error nan STATUS 2
  STDERR "^hal: error: --max-mean-error must be 0 or more\n$")
# --script: the script the round trip measured is hal analyze's, and it checks
add_test(NAME cli.roundtrip_script_is_analyze_output
  COMMAND ${CMAKE_COMMAND} -DHAL=$<TARGET_FILE:hal> -DWORKDIR=${work}/roundtrip_script
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/captures/amc/step.amc -P ${CMAKE_CURRENT_SOURCE_DIR}/roundtrip_script.cmake)
hal_cli_test(roundtrip_script_not_hal ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh --script x.txt STATUS 2
  STDERR "^hal: error: 'x.txt': the script must be a .hal file\n$" ABSENT x.txt)
hal_cli_test(roundtrip_writes_amc ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/amc/step.amc -o back.amc STATUS 0
  EXISTS back.amc)
hal_cli_test(roundtrip_amc_from_bvh ARGS roundtrip ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -o back.amc STATUS 2
  STDERR "AMC output needs an ASF skeleton: this capture is a BVH" ABSENT back.amc)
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
  STDERR "^hal: error: 'back.txt': the compiled motion must be a .bvh or .amc file\n$" ABSENT back.txt)
hal_cli_test(roundtrip_malformed ARGS roundtrip ${src}/tests/formats/bvh_nan.bvh STATUS 1 STDERR "bvh_nan.bvh:20:10: error")

# hal diff: two motions of one skeleton compared (docs/error_metrics.md, "hal diff"); tests/cli/diff
# holds swing.bvh changed in known ways (make_motions.py), check_diff.py parses the JSON and checks
# the known answers: identical motions 0, a 1° shift exactly 1°, rates, a script against its BVH
set(diff ${CMAKE_CURRENT_SOURCE_DIR}/diff)
set(diff_captures ${CMAKE_CURRENT_SOURCE_DIR}/captures)
set(swing_bvh ${diff_captures}/swing.bvh)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(case identical shifted rates compiled)
  file(MAKE_DIRECTORY ${work}/diff_json_${case})
  add_test(NAME cli.diff_json_${case}
    COMMAND Python3::Interpreter ${diff}/check_diff.py $<TARGET_FILE:hal> ${src} ${work}/diff_json_${case} ${case})
endforeach()
hal_cli_test(diff_help ARGS diff --help STATUS 0
  STDOUT "a MOTION REQUIRED.*b MOTION REQUIRED.*--format.*--dof SELECTION.*--fail-above DEG.*--asf FILE.*--action NAME.*--method.*--ends.*the first joint or channel that differs is named.*Offsets may differ.*common span.*Exit status: 0 compared, 1 an input has problems, the skeletons differ or --fail-above is exceeded,\n2 usage or I/O error\\.")
hal_cli_test(diff_listed_in_help ARGS --help STATUS 0 STDOUT "Subcommands:.*diff")
hal_cli_test(diff_identical ARGS diff ${swing_bvh} ${swing_bvh} STATUS 0 STDERR "^$"
  STDOUT "^a +[^\n]*swing\\.bvh \\(120 frames at 120 fps\\)\nb +[^\n]*swing\\.bvh \\(120 frames at 120 fps\\)\ncompared   120 frames at 120 fps, 9 DOFs\nangles     mean 0\\.000 deg, max 0\\.000 deg\npositions  mean 0, p99 0, max 0 units \\(0%, 0%, 0% of the skeleton's size 40\\)\ntrack                   mean       max  unit\nHips\\.Xposition        0\\.0000    0\\.0000  units\n(Hips\\.[XYZ]position +0\\.0000 +0\\.0000  units\n)+(Hips\\.[XYZ]rotation +0\\.0000 +0\\.0000  deg\n)+(LeftKnee\\.[XYZ]rotation +0\\.0000 +0\\.0000  deg\n)+$")
hal_cli_test(diff_shifted ARGS diff ${swing_bvh} ${diff}/shifted.bvh STATUS 0 STDERR "^$"
  STDOUT "\ncompared   120 frames at 120 fps, 9 DOFs\nangles     mean 0\\.167 deg, max 1\\.000 deg\npositions  mean 0\\.08727, p99 0\\.1745, max 0\\.1745 units .*\nHips\\.Xrotation        0\\.0000    0\\.0000  deg\nHips\\.Yrotation        1\\.0000    1\\.0000  deg\nLeftKnee\\.Zrotation    0\\.0000    0\\.0000  deg\n")
hal_cli_test(diff_rates ARGS diff ${swing_bvh} ${diff}/60fps.bvh STATUS 0
  STDOUT "\nb +[^\n]*60fps\\.bvh \\(60 frames at 60 fps\\)\ncompared   60 frames at 60 fps, 9 DOFs; a resampled: linear between its frames\nangles     mean 0\\.000 deg, max 0\\.000 deg\npositions  mean 0, p99 0, max 0 units")
hal_cli_test(diff_script_skeleton_differs ARGS diff ${swing_bvh} ${src}/examples/wave.hal STATUS 1 STDOUT "^$"
  STDERR "^hal: error: the skeletons differ: joint 'LeftKnee' is a child of 'Hips' in '[^']*swing\\.bvh', of 'LeftHip' in '[^']*wave\\.hal'\n$")
hal_cli_test(diff_scripts ARGS diff ${src}/examples/walk.hal ${src}/examples/walk.hal --method paper STATUS 0
  STDOUT "^a +[^\n]*walk\\.hal \\(script, 529 frames at 120 fps\\)\nb +[^\n]*walk\\.hal \\(script, 529 frames at 120 fps\\)\ncompared   529 frames at 120 fps, 66 DOFs\nangles     mean 0\\.000 deg, max 0\\.000 deg\n")
hal_cli_test(diff_common_span ARGS diff ${swing_bvh} ${diff_captures}/rest.bvh STATUS 0
  STDOUT "\ncompared   120 frames at 120 fps, 9 DOFs; the common span \\(at this rate a has 120 frames, b 481\\)\nangles ")
hal_cli_test(diff_offsets ARGS diff ${swing_bvh} ${diff}/offset.bvh STATUS 0 STDERR "^$"
  STDOUT "\ncompared   120 frames at 120 fps, 9 DOFs\noffsets    differ at 1 joint \\(first 'LeftKnee', by up to 2 units\\): both motions are posed on a's bones\nangles     mean 0\\.000 deg, max 0\\.000 deg\npositions  mean 0, p99 0, max 0 units")
hal_cli_test(diff_offsets_json ARGS diff ${swing_bvh} ${diff}/offset.bvh --format json STATUS 0
  STDOUT "^\\{\"a\":\\{\"file\":\"[^\"]*swing\\.bvh\",\"script\":false,\"frames\":120,\"rate\":[0-9.]+\\},\"b\":\\{[^}]*\\},\"frames\":120,\"rate\":[0-9.]+,\"resampled\":null,\"resampling\":null,\"frames_a\":120,\"frames_b\":120,\"common_span\":false,\"offsets_differ\":1,\"first_offset\":\"LeftKnee\",\"max_offset\":2,\"mean_angle\":0,\"max_angle\":0,\"mean_position\":0,\"p99_position\":0,\"max_position\":0,\"height\":40,\"dofs\":\\[\\{\"track\":\"Hips\\.Xposition\",\"kind\":\"translation\",\"mean\":0,\"max\":0\\},[^\n]*\\]\\}\n$")
hal_cli_test(diff_amc ARGS diff ${diff_captures}/amc/step.amc ${diff_captures}/amc/step.amc --asf ${diff_captures}/amc/step.asf STATUS 0
  STDOUT "\ncompared   100 frames at 120 fps, 10 DOFs\nangles     mean 0\\.000 deg, max 0\\.000 deg\n.*\nltibia\\.rx +0\\.0000    0\\.0000  deg\n$")
hal_cli_test(diff_dof ARGS diff ${swing_bvh} ${diff}/shifted.bvh --dof LeftKnee STATUS 0
  STDOUT "\ncompared   120 frames at 120 fps, 3 DOFs\nangles     mean 0\\.000 deg, max 0\\.000 deg\npositions  mean 0, p99 0, max 0 units .*\ntrack +mean +max +unit\nLeftKnee\\.Zrotation")
hal_cli_test(diff_skeletons_differ ARGS diff ${swing_bvh} ${diff_captures}/sway.bvh STATUS 1 STDOUT "^$"
  STDERR "^hal: error: the skeletons differ: joint 'LeftKnee' of '[^']*swing\\.bvh' is not in '[^']*sway\\.bvh'\n$")
# --format=json carries it (issue 16, 13): a problem of the pair names no file
hal_cli_test(diff_skeletons_differ_other_way ARGS diff ${diff_captures}/sway.bvh ${swing_bvh} --format json STATUS 1
  STDOUT "^\\{\"a\":\"[^\"]*sway\\.bvh\",\"b\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"severity\":\"error\",\"message\":\"the skeletons differ: joint 'Spine' of '[^']*sway\\.bvh' is not in '[^']*swing\\.bvh'\"\\}\\]\\}\n$"
  STDERR "^hal: error: the skeletons differ: joint 'Spine' of '[^']*sway\\.bvh' is not in '[^']*swing\\.bvh'\n$")
hal_cli_test(diff_fail_above ARGS diff ${swing_bvh} ${diff}/shifted.bvh --fail-above 0.5 STATUS 1
  STDOUT "\nHips\\.Yrotation        1\\.0000    1\\.0000  deg\n"
  STDERR "^hal: error: the motions differ by up to 1\\.000 deg \\(Hips\\.Yrotation\\), more than --fail-above 0\\.5\n$")
hal_cli_test(diff_within_fail_above ARGS diff ${swing_bvh} ${diff}/shifted.bvh --fail-above 1 STATUS 0 STDERR "^$")
hal_cli_test(diff_bad_fail_above ARGS diff ${swing_bvh} ${swing_bvh} --fail-above -1 STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --fail-above must be 0 or more\n$")
hal_cli_test(diff_script_option_without_script ARGS diff ${swing_bvh} ${swing_bvh} --method paper STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --method is for \\.hal scripts: neither input is one\n$")
hal_cli_test(diff_asf_without_amc ARGS diff ${swing_bvh} ${swing_bvh} --asf x.asf STATUS 2
  STDERR "^hal: error: --asf is for \\.amc captures: neither input is one\n$")
hal_cli_test(diff_bad_dof ARGS diff ${swing_bvh} ${swing_bvh} --dof Knee STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --dof: unknown joint 'Knee'")
hal_cli_test(diff_bad_format ARGS diff ${swing_bvh} ${swing_bvh} --format xml STATUS 2 STDERR "--format: xml not in")
hal_cli_test(diff_needs_two ARGS diff ${swing_bvh} STATUS 2 STDERR "b is required")
hal_cli_test(diff_missing ARGS diff ${swing_bvh} missing.bvh STATUS 2 STDOUT "^$"
  STDERR "^hal: error: cannot read 'missing\\.bvh': No such file or directory\n$")
hal_cli_test(diff_skeleton_only ARGS diff ${src}/tests/lang/skeletons/mini.asf ${swing_bvh} STATUS 2
  STDERR "^hal: error: '[^']*mini\\.asf': a motion is a \\.hal script, a \\.bvh or an \\.amc file\n$")
hal_cli_test(diff_malformed ARGS diff ${swing_bvh} ${src}/tests/formats/bvh_nan.bvh STATUS 1 STDOUT "^$"
  STDERR "bvh_nan\\.bvh:20:10: error\\[E113\\]")
hal_cli_test(diff_bad_script ARGS diff ${src}/tests/lang/e041_b_to_y.hal ${swing_bvh} STATUS 1 STDOUT "^$"
  STDERR "e041_b_to_y\\.hal:[0-9]+:[0-9]+: error\\[E041\\].*hal: 1 error\n$")
hal_cli_test(diff_no_frames ARGS diff ${swing_bvh} ${diff}/no_frames.bvh STATUS 1 STDOUT "^$"
  STDERR "^hal: error: '[^']*no_frames\\.bvh' has no frames: nothing to compare\n$")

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

# an AMC written by hal names its skeleton in its header (amc_header.cmake; issue 16, 10)
foreach(case convert compile)
  if(case STREQUAL convert)
    set(in ${src}/tests/cli/captures/amc/step.amc)
    set(asf ${src}/tests/cli/captures/amc/step.asf)
  else()
    set(in ${CMAKE_CURRENT_SOURCE_DIR}/amc_header/bend.hal)
    set(asf ${src}/tests/lang/skeletons/mini.asf)
  endif()
  add_test(NAME cli.amc_header_${case} COMMAND ${CMAKE_COMMAND} -DHAL=$<TARGET_FILE:hal>
    -DWORKDIR=${work}/amc_header_${case} -DINPUT=${in} -DASF=${asf} -P ${CMAKE_CURRENT_SOURCE_DIR}/amc_header.cmake)
endforeach()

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
  STDOUT "-o,--output OUT.*--list FILE.*--asf FILE.*--rate FPS.*--dof SELECTION.*  all .*  rotations .*  lower-body .*  upper-body .*  hip-flexion .*--cutoff HZ[^)]*default: each DOF's own,[^)]*from 4 to 7 Hz, by residual analysis\\).*--rolloff F.*--min-atom DURATION.*\\(default: [0-9.]+(ms|f)\\).*--hold-speed DEG/S +A DOF slower than this for at least --min-atom is at rest: a hold, H \\(notation 2\\).*0: no holds, a notation 1 script \\(default: 1\\).*--constant-below DEG.*--decimals N.*-j,--jobs N.*-q,--quiet.*Exit status: 0 success, 1 an input has problems \\(reported file:line:col\\), 2 usage or I/O error\\.")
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
  STDOUT "--cycles +A periodic capture \\(a walk\\) as one cycle and its repetition.*--cycle-dof DOF.*default: hip-flexion.*--cycles needs at least two cycles")
hal_cli_test(analyze_cycles ARGS analyze ${cycles}/walk.amc --cycles --cycle-dof lfemur.rx STATUS 0 STDERR "^$"
  STDOUT "^hal 2\nrate 120\nskeleton \"[^\"]*tests/cli/cycles/walk\\.asf\"\nmeta source [^\n]*\nmeta analysis [^\n]*\nmeta cutoffs [^\n]*\nmeta cycles \"4 cycles between the minima of lfemur\\.rx \\(frames 30 150 270 390 510\\): 4 played as the representative, 0 written out; 4 of 10 DOFs cyclic, the others flat\"\n\naction walk\n  play lead_in\n  then cycle repeat 4\n  then tail\n  root\\.tx +=[^\n]*\n  root\\.tz +0 \\| B 599f [^\n]*\n.*\nend\n\naction lead_in\n  root\\.ty .*\nend\n\naction cycle\n  root\\.ty .*\n  lfemur\\.rx +-30 \\| B 30f +\\+25  G 30f +\\+25  R 30f +-25  Y 30f +-25\n.*\nend\n\naction tail\n.*\nend\n$")
hal_analyze_steps(analyze_cycles_check_and_expand MODE expand INPUTS ${cycles}/walk.amc OUTPUT walk.hal EXTRA --cycles
  --cycle-dof lfemur.rx)
hal_cli_test(analyze_cycles_other_dof ARGS analyze ${cycles}/walk.amc --cycles --cycle-dof lfemur.ry STATUS 0
  STDOUT "\nmeta cycles \"4 cycles between the minima of lfemur\\.ry \\(frames 71 191 311 431 551\\): ")
hal_cli_test(analyze_cycles_one_cycle ARGS analyze ${cycles}/short.amc --cycles --cycle-dof lfemur.rx -o short.hal STATUS 1 STDOUT "^$"
  STDERR "^hal: error: '[^']*short\\.amc': 2 minima of lfemur\\.rx: a repetition needs two cycles, three minima\n$"
  ABSENT short.hal)
hal_cli_test(analyze_cycles_no_hip ARGS analyze ${swing} --cycles -o swing.hal STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --cycle-dof: hip-flexion: no legs found from the skeleton's shape \\(name the DOF whose minima part the cycles, e\\.g\\. lThigh\\.Xrotation\\)\n$"
  ABSENT swing.hal)
hal_cli_test(analyze_cycle_dof_needs_cycles ARGS analyze ${cycles}/walk.amc --cycle-dof lfemur.ry STATUS 2
  STDOUT "^$" STDERR "--cycle-dof requires --cycles")
hal_cli_test(analyze_cycles_batch ARGS analyze ${cycles}/walk.amc ${cycles}/short.amc --cycles --cycle-dof lfemur.rx -o out -q
  STATUS 1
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
  # issue 16, 11: views' default joints are found from the skeleton's shape (the daz BVH's names, not
  # CMU's lfemur...), and a joint written in the wrong case gets its right name
  set(bvh_08_01 ${HAL_MOCAP_DIR}/cmu-bvh/daz-friendly/08/08_01.bvh)
  hal_cli_test(measure_views_corpus_bvh_legs ARGS measure views ${bvh_08_01} STATUS 0 STDERR "^$"
    STDOUT "\njoint +representation [^\n]*\nrThigh +external [^\n]*\nrThigh +internal [^\n]*\nlThigh +external [^\n]*\nlThigh +internal [^\n]*\nrShin +external [^\n]*\nrShin +internal [^\n]*\nlShin +external [^\n]*\nlShin +internal [^\n]*\nrFoot +external [^\n]*\nrFoot +internal [^\n]*\nlFoot +external [^\n]*\nlFoot +internal [^\n]*\n$")
  hal_cli_test(measure_cvi_corpus_joint_guess ARGS measure cvi ${bvh_08_01} --joint lshin -o shin.svg STATUS 2 STDOUT "^$"
    STDERR "^hal: error: unknown joint 'lshin' \\(did you mean 'lShin'\\?\\)\n$" ABSENT shin.svg)
  hal_cli_test(measure_views_corpus_joint_guess ARGS measure views ${bvh_08_01} --joints lShin,rshin STATUS 2 STDOUT "^$"
    STDERR "^hal: error: unknown joint 'rshin' \\(did you mean 'rShin'\\?\\)\n$")
  # the gait cycle's default curve (hip-flexion) is found from the skeleton: lThigh.Xrotation in the daz BVHs
  hal_cli_test(measure_reproducibility_corpus_bvh ARGS measure reproducibility ${bvh_08_01}
    ${HAL_MOCAP_DIR}/cmu-bvh/daz-friendly/08/08_04.bvh --skip 1 --dof lThigh.Xrotation STATUS 0 STDERR "^$"
    STDOUT "^2 performers: 08_01, 08_04\n\n[^\n]*\n[^\n]*\n\\| lThigh\\.Xrotation \\| [BGRY]+ \\| [12] of 2 \\| ")
  hal_cli_test(analyze_cycles_corpus_bvh ARGS analyze ${bvh_08_01} --cycles -o 08_01.hal STATUS 1 STDOUT "^$"
    STDERR "^hal: error: '[^']*08_01\\.bvh': 2 minima of lThigh\\.Xrotation: a repetition needs two cycles, three minima\n$"
    ABSENT 08_01.hal)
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
# what a lossless round trip keeps, and what not (issue 16, 8)
hal_cli_test(encode_help_what_is_kept ARGS encode --help STATUS 0
  STDOUT "'hal decode'\ngives back the same values, not the same text: comments, blank lines and layout are not kept\\.\n")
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

# a joint name gets a guess; views' default joints are the legs', found from the skeleton's shape (issue 16, 11)
hal_cli_test(measure_cvi_joint_guess ARGS measure cvi ${swing} --joint leftknee -o knee.svg STATUS 2 STDOUT "^$"
  STDERR "^hal: error: unknown joint 'leftknee' \\(did you mean 'LeftKnee'\\?\\)\n$" ABSENT knee.svg)
hal_cli_test(measure_views_no_legs ARGS measure views ${swing} STATUS 2 STDOUT "^$"
  STDERR "^hal: error: '[^']*swing\\.bvh' has no legs to measure: name joints with --joints\n$")
# hal measure reproducibility / selectivity: one performance twice shares every word
# (reproducibility exactly 1) and differs by nothing (0%)
hal_cli_test(measure_reproducibility_help ARGS measure reproducibility --help STATUS 0
  STDOUT "--dof.*--cycle-dof.*--whole.*--table FILE.*-o,--output FIG.*Exit status")
hal_cli_test(measure_reproducibility_identical ARGS measure reproducibility ${captures}/swing.bvh ${captures}/swing.bvh
  --whole -o rep.svg STATUS 0 EXISTS rep.svg
  STDOUT "^2 performers: swing, swing\n.*\n\\| LeftKnee\\.Xrotation \\| GRYBGRYB \\| 2 of 2 \\| 1\\.000 \\| BGRYBGRY \\(2 of 2\\) \\| 1\\.000 \\|  \\|\n")
hal_cli_test(measure_reproducibility_no_cycle_dof ARGS measure reproducibility ${captures}/swing.bvh STATUS 1
  STDERR "^hal: error: swing: hip-flexion: no legs found from the skeleton's shape\n$")
hal_cli_test(measure_reproducibility_nothing ARGS measure reproducibility STATUS 2
  STDERR "^hal: error: no performance to compare: give captures or --list\n$")
hal_cli_test(measure_reproducibility_bad_figure ARGS measure reproducibility ${captures}/swing.bvh --whole -o rep.jpg
  STATUS 2 STDERR "'rep\\.jpg': a figure is written as \\.svg or \\.png" ABSENT rep.jpg)
hal_cli_test(measure_selectivity_identical ARGS measure selectivity ${captures}/swing.bvh ${captures}/swing.bvh --whole
  --table sel.md STATUS 0 STDOUT "^$" EXISTS sel.md)
# -o is the figure in every measure subcommand, --table the table (issue 16, 11): each refuses the other's file
hal_cli_test(measure_selectivity_table_is_not_o ARGS measure selectivity ${captures}/swing.bvh ${captures}/swing.bvh --whole
  -o sel.md STATUS 2 STDOUT "^$" STDERR "^hal: error: 'sel\\.md': a figure is written as \\.svg or \\.png\n$" ABSENT sel.md)
hal_cli_test(measure_reproducibility_figure_is_not_table ARGS measure reproducibility ${captures}/swing.bvh --whole
  --table rep.svg STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --table 'rep\\.svg' names a figure: the table is markdown text \\(-o is the figure\\)\n$" ABSENT rep.svg)
hal_cli_test(measure_help_o_rule ARGS measure --help STATUS 0
  STDOUT "-o FIG is the figure in every subcommand \\(\\.svg or \\.png\\); the tables of reproducibility and\nselectivity go to standard output, or to --table FILE\\.")
foreach(sub cvi views reproducibility selectivity)
  hal_cli_test(measure_${sub}_help_o_is_figure ARGS measure ${sub} --help STATUS 0 STDOUT "\n  -o,--output FIG ")
endforeach()
hal_cli_test(measure_selectivity_stdout ARGS measure selectivity ${captures}/swing.bvh ${captures}/swing.bvh --whole STATUS 0
  STDOUT "\\| swing / swing \\| 9 of 9 \\| 0 0 0 0 0 0 0 0 0 \\| 17 \\| 0 \\| 0\\.0% \\| 0\\.0% \\|")
hal_cli_test(measure_selectivity_bad_cycle ARGS measure selectivity ${captures}/swing.bvh --whole --shortest-cycle 3
  STATUS 2 STDERR "^hal: error: --shortest-cycle must be above 0 and below --longest-cycle\n$")

# hal compress-bench --plots: one figure per clip
hal_cli_test(compress_bench_plots ARGS compress-bench ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -q --plots curves
  --plot-format png -o report.md STATUS 0 EXISTS curves/swing.png)
hal_cli_test(compress_bench_bad_plot_format ARGS compress-bench ${CMAKE_CURRENT_SOURCE_DIR}/captures/swing.bvh -q
  --plots curves --plot-format pdf STATUS 2 STDERR "--plot-format: pdf not in \\{svg,png\\}" ABSENT curves)
hal_cli_test(measure_selectivity_skip_all ARGS measure selectivity ${captures}/swing.bvh --whole --skip 200 STATUS 2
  STDERR "^hal: error: '[^']*swing\\.bvh' has 120 frames: --skip 200 leaves none\n$")
hal_cli_test(measure_selectivity_skip_to_one ARGS measure selectivity ${captures}/swing.bvh --whole --skip 119 STATUS 1
  STDERR "^hal: error: '[^']*swing\\.bvh' has no motion to measure \\(at least 2 frames after --skip 119\\)\n$")
# --skip N: every command that reads captures drops the first N frames (issue 14, item 5)
hal_cli_test(info_skip ARGS info ${captures}/swing.bvh --skip 20 STATUS 0 STDOUT "\nframes    100\n")
hal_cli_test(info_skip_amc ARGS info ${captures}/amc/step.amc --skip 10 STATUS 0 STDOUT "\nframes    90\n")
hal_cli_test(roundtrip_skip ARGS roundtrip ${captures}/swing.bvh --skip 20 STATUS 0 STDOUT "^file +[^\n]*swing\\.bvh \\(100 frames at 120 fps")
hal_cli_test(analyze_skip_all ARGS analyze ${captures}/swing.bvh --skip 120 -o s.hal STATUS 2 STDOUT "^$"
  STDERR "^hal: error: '[^']*swing\\.bvh' has 120 frames: --skip 120 leaves none\n$" ABSENT s.hal)
hal_cli_test(diff_skip ARGS diff ${captures}/swing.bvh ${captures}/swing.bvh --skip 10 STATUS 0
  STDOUT "^a +[^\n]*swing\\.bvh \\(110 frames at 120 fps\\)\nb +[^\n]*swing\\.bvh \\(110 frames at 120 fps\\)\n")
hal_cli_test(convert_skip ARGS convert ${captures}/swing.bvh --skip 20 -o short.bvh STATUS 0 EXISTS short.bvh)
hal_cli_test(skip_not_a_number ARGS plot ${captures}/swing.bvh --skip -1 -o p.svg STATUS 2 ABSENT p.svg)
hal_cli_test(measure_selectivity_figure ARGS measure selectivity ${captures}/swing.bvh ${captures}/swing.bvh --whole
  --dof Hips.Xrotation -o atoms.png --table sel.md STATUS 0 EXISTS atoms.png sel.md)
hal_cli_test(measure_selectivity_figure_rates ARGS measure selectivity ${captures}/swing.bvh ${captures}/sway.bvh --whole
  --dof Hips.Xrotation -o atoms.png STATUS 2 STDOUT "^$"
  STDERR "^hal: error: -o: the performances have different frame rates: one figure has one time axis\n$"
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

# hal plot: tracks over time, atoms coloured by kineteme (docs/plot.md); what it drew is printed
set(plot_hold ${scripts}/plot_hold.hal)
hal_cli_test(plot_help ARGS plot --help STATUS 0
  STDOUT "input FILE REQUIRED.*--track NAME .*REQUIRED.*-o,--output FIG REQUIRED.*--action NAME.*--method.*--ends.*--asf FILE.*--rate FPS.*--width PT.*--height PT.*Exit status: 0 success, 1 the input has problems \\(reported file:line:col\\), 2 usage or I/O error\\.")
hal_cli_test(plot_script ARGS plot ${scripts}/two_actions.hal --track LeftHip.Xrotation -o up.svg STATUS 0 STDERR "^$"
  STDOUT "^input    [^\n]*two_actions\\.hal: action up, smooth synthesis \\(free-translations ends\\), 31 frames at 60 fps \\(0\\.5 s\\)\ntrack    LeftHip\\.Xrotation: 2 atoms, B G; borders 0 0\\.25 0\\.5 s; values 0 10 20\nfigure   up\\.svg\n$"
  EXISTS up.svg ABSENT up.svg.hal-tmp)
hal_cli_test(plot_script_action_png ARGS plot ${scripts}/two_actions.hal --action down --track LeftHip.Xrotation
  --method paper --rate 30 -o down.png STATUS 0 STDERR "^$"
  STDOUT "^input    [^\n]*: action down, paper synthesis, 16 frames at 30 fps \\(0\\.5 s\\)\ntrack    LeftHip\\.Xrotation: 2 atoms, R Y; borders 0 0\\.25 0\\.5 s; values 20 10 0\nfigure   down\\.png\n$"
  EXISTS down.png)
# the order written; a joint is its channels in the skeleton's order; a DOF named twice is plotted once
hal_cli_test(plot_script_hold_constant_rest ARGS plot ${plot_hold} --track LeftKnee.Xrotation,LeftHip.Xrotation
  --track LeftAnkle.Xrotation LeftKnee --ends rest -o bend.svg STATUS 0 STDERR "^$"
  STDOUT "^input    [^\n]*plot_hold\\.hal: action bend, smooth synthesis \\(rest ends\\), 91 frames at 60 fps \\(1\\.5 s\\)\ntrack    LeftKnee\\.Xrotation: 5 atoms, B G H R Y; borders 0 0\\.25 0\\.5 1 1\\.25 1\\.5 s; values 0 10 20 20 10 0\ntrack    LeftHip\\.Xrotation: constant 5\ntrack    LeftAnkle\\.Xrotation: not in the action \\(its rest value 0\\)\ntrack    LeftKnee\\.Zrotation: not in the action \\(its rest value 0\\)\ntrack    LeftKnee\\.Yrotation: not in the action \\(its rest value 0\\)\nfigure   bend\\.svg\n$"
  EXISTS bend.svg)
# swing.bvh's knee is 40 sin(4πt) + 20 over 120 frames: G R Y B twice, an eighth of a second each (15 frames),
# between 60 and -20; the last atom ends at the last frame (119/120 s)
hal_cli_test(plot_capture ARGS plot ${swing} --track LeftKnee.Xrotation -o knee.png STATUS 0 STDERR "^$"
  STDOUT "^input    [^\n]*swing\\.bvh: 120 frames at 120 fps \\(0\\.991667 s\\), analysed as hal analyze does \\(low-pass per DOF, 4 to 7 Hz\\)\ntrack    LeftKnee\\.Xrotation \\(7 Hz\\): 8 atoms, G R Y B G R Y B; borders 0 0\\.125 0\\.25 0\\.375 0\\.5 0\\.625 0\\.75 0\\.875 0\\.991667 s; values 20 60 20 -20 20 60(\\.00[0-9])? (19\\.99[0-9]|20) -(19\\.99[0-9]|20) 15\\.[0-9]+\nfigure   knee\\.png\n$"
  EXISTS knee.png ABSENT knee.png.hal-tmp)
# rest.bvh's knee rests, bends to 40, rests, straightens and rests: holds
hal_cli_test(plot_capture_holds ARGS plot ${rest} --track LeftKnee.Xrotation -o rest.svg STATUS 0
  STDOUT "\ntrack    LeftKnee\\.Xrotation \\(7 Hz\\): 7 atoms, H B G H R Y H; borders 0 0\\.525 1 1\\.475 2\\.525 3 3\\.475 4 s; values "
  EXISTS rest.svg)
hal_cli_test(plot_capture_amc ARGS plot ${captures}/amc/step.amc --track ltibia.rx --track root.tx -o step.svg STATUS 0
  STDOUT "^input    [^\n]*step\\.amc: 100 frames at 120 fps \\(0\\.825 s\\)[^\n]*\ntrack    ltibia\\.rx \\(7 Hz\\): 4 atoms, B G R Y; borders [^\n]*\ntrack    root\\.tx \\(7 Hz\\): constant 0\nfigure   step\\.svg\n$"
  EXISTS step.svg)
hal_cli_test(plot_bad_track ARGS plot ${swing} --track LeftKnee.Xrotation --track Hipz -o knee.svg STATUS 2 STDOUT "^$"
  STDERR "^hal: error: --track: unknown joint 'Hipz' \\(did you mean 'Hips'\\?\\)\n$" ABSENT knee.svg)
hal_cli_test(plot_bad_track_script ARGS plot ${scripts}/two_actions.hal --track LeftHp.Xrotation -o up.svg STATUS 2
  STDOUT "^$" STDERR "^hal: error: --track: unknown joint 'LeftHp' \\(did you mean 'LeftHip'\\?\\)\n$" ABSENT up.svg)
hal_cli_test(plot_bad_channel ARGS plot ${swing} --track Hips.Qrotation -o hips.svg STATUS 2
  STDERR "^hal: error: --track: joint 'Hips' has no channel 'Qrotation' \\(it has Xposition, Yposition, Zposition, Zrotation, Xrotation, Yrotation\\)\n$"
  ABSENT hips.svg)
hal_cli_test(plot_empty_track_item ARGS plot ${swing} --track LeftKnee,,Hips -o knee.svg STATUS 2
  STDERR "^hal: error: --track: empty item in dof selection 'LeftKnee,,Hips'\n$" ABSENT knee.svg)
hal_cli_test(plot_track_selects_nothing ARGS plot ${swing} --track upper-body -o knee.svg STATUS 2
  STDERR "^hal: error: --track 'upper-body' selects no channel of '[^']*swing\\.bvh'\n$" ABSENT knee.svg)
hal_cli_test(plot_too_many_tracks ARGS plot ${scripts}/two_actions.hal --track all -o all.svg STATUS 2
  STDERR "^hal: error: --track selects 66 channels: a plot shows at most 24 \\(name fewer\\)\n$" ABSENT all.svg)
hal_cli_test(plot_needs_track ARGS plot ${swing} -o knee.svg STATUS 2 STDERR "--track is required" ABSENT knee.svg)
hal_cli_test(plot_bad_extension ARGS plot ${swing} --track LeftKnee.Xrotation -o knee.pdf STATUS 2 STDOUT "^$"
  STDERR "^hal: error: 'knee\\.pdf': a figure is written as \\.svg or \\.png\n$" ABSENT knee.pdf)
hal_cli_test(plot_missing_script ARGS plot missing.hal --track LeftKnee -o knee.svg STATUS 2 STDOUT "^$"
  STDERR "^hal: error: cannot read 'missing\\.hal': No such file or directory\n$" ABSENT knee.svg)
hal_cli_test(plot_missing_capture ARGS plot missing.bvh --track LeftKnee -o knee.svg STATUS 2
  STDERR "^hal: error: cannot read 'missing\\.bvh'" ABSENT knee.svg)
hal_cli_test(plot_not_a_motion ARGS plot ${src}/README.md --track LeftKnee -o knee.svg STATUS 2
  STDERR "^hal: error: '[^']*README\\.md': a motion is a \\.hal script, a \\.bvh or an \\.amc file\n$" ABSENT knee.svg)
hal_cli_test(plot_invalid_script ARGS plot ${src}/tests/lang/five_errors.hal --track J1 -o out.svg STATUS 1 STDOUT "^$"
  STDERR "five_errors\\.hal:[0-9]+:[0-9]+: error\\[E[0-9]+\\].*hal: 5 errors\n$" ABSENT out.svg)
hal_cli_test(plot_malformed_capture ARGS plot ${src}/tests/formats/bvh_nan.bvh --track Hips -o out.svg STATUS 1
  STDERR "^[^\n]*bvh_nan\\.bvh:20:10: error\\[E113\\]: 'NaN' is not a finite number\n" ABSENT out.svg)
hal_cli_test(plot_qualitative ARGS plot ${scripts}/qualitative.hal --track RightHip -o out.svg STATUS 1
  STDERR "qualitative\\.hal:8:3: error\\[E070\\]" ABSENT out.svg)
hal_cli_test(plot_no_skeleton ARGS plot ${scripts}/no_skeleton.hal --track Hips -o out.svg STATUS 1
  STDERR "^hal: error: '[^']*no_skeleton\\.hal' declares no skeleton" ABSENT out.svg)
hal_cli_test(plot_unknown_action ARGS plot ${scripts}/two_actions.hal --action sideways --track LeftHip -o out.svg STATUS 2
  STDERR "has no action 'sideways' \\(it has up, down\\)" ABSENT out.svg)
hal_cli_test(plot_script_option_for_capture ARGS plot ${swing} --method paper --track LeftKnee -o out.svg STATUS 2
  STDERR "^hal: error: --method is for a \\.hal script: '[^']*swing\\.bvh' is a capture\n$" ABSENT out.svg)
hal_cli_test(plot_asf_for_script ARGS plot ${scripts}/two_actions.hal --asf x.asf --track LeftHip -o out.svg STATUS 2
  STDERR "^hal: error: --asf is for an \\.amc capture: '[^']*two_actions\\.hal' is a script\n$" ABSENT out.svg)
hal_cli_test(plot_bad_method ARGS plot ${scripts}/two_actions.hal --method best --track LeftHip -o out.svg STATUS 2
  STDERR "--method: best not in" ABSENT out.svg)
hal_cli_test(plot_bad_rate ARGS plot ${swing} --rate 0 --track LeftKnee -o out.svg STATUS 2
  STDERR "^hal: error: --rate must be above 0" ABSENT out.svg)
hal_cli_test(plot_bad_width ARGS plot ${swing} --width 100 --track LeftKnee -o out.svg STATUS 2
  STDERR "^hal: error: --width must be from 400 to 4000 points\n$" ABSENT out.svg)
hal_cli_test(plot_height_too_small ARGS plot ${swing} --height 200 --track LeftKnee -o out.svg STATUS 2
  STDERR "^hal: error: --height 200 is too small for 3 tracks: at least 344 points\n$" ABSENT out.svg)
hal_cli_test(plot_size ARGS plot ${swing} --width 400 --height 344 --track LeftKnee -o knee.svg STATUS 0
  EXISTS knee.svg)
hal_cli_test(plot_cannot_write ARGS plot ${swing} --track LeftKnee.Xrotation -o nowhere/knee.svg STATUS 2 STDOUT "^$"
  STDERR "^hal: error: cannot write 'nowhere/knee\\.svg': No such file or directory\n$" ABSENT nowhere)

# hal view: one self-contained web page (docs/view.md); what the page holds is checked in a browser
# (tests/browser/, label browser); here: what hal view says, writes and refuses
hal_cli_test(view_help ARGS view --help STATUS 0
  STDOUT "inputs [A-Z]+ \\.\\.\\. REQUIRED.*-o,--output [A-Z]+ REQUIRED.*--roundtrip.*--no-analysis.*--layout.*--up.*--method.*--asf.*--rate.*--title.*docs/view\\.md.*Exit status: 0 success, 1 an input has problems, 2 usage or I/O error\\.")
hal_cli_test(view_listed_in_help ARGS --help STATUS 0 STDOUT "Subcommands:.*view")
if(HAL_VIEW_HAS_THREE)
  set(page_line "page     [a-z]+\\.html \\([0-9]+\\.[0-9] MB, three\\.js ${HAL_VIEW_HAS_THREE}\\)\n$")
  hal_cli_test(view_script ARGS view ${src}/examples/walk.hal -o walk.html STATUS 0 STDERR "^$"
    STDOUT "^motion   [^\n]*walk\\.hal: script \\(smooth\\), 529 frames at 120 fps, 21 joints, 213 atoms\n${page_line}"
    EXISTS walk.html ABSENT walk.html.hal-tmp)
  hal_cli_test(view_capture ARGS view ${swing} ${captures}/amc/step.amc -o two.html STATUS 0 STDERR "^$"
    STDOUT "^motion   [^\n]*swing\\.bvh: capture, 120 frames at 120 fps, 2 joints, 25 atoms\nmotion   [^\n]*step\\.amc: capture, 100 frames at 120 fps, 3 joints, 15 atoms\n${page_line}"
    EXISTS two.html)
  hal_cli_test(view_no_analysis ARGS view ${swing} --no-analysis -o swing.html STATUS 0
    STDOUT "^motion   [^\n]*swing\\.bvh: capture, 120 frames at 120 fps, 2 joints\n${page_line}" EXISTS swing.html)
  # the round trip's figures are hal roundtrip's (one metrics unit)
  hal_cli_test(view_roundtrip ARGS view ${swing} --roundtrip -o rt.html STATUS 0
    STDOUT "^motion   [^\n]*swing\\.bvh: capture, 120 frames at 120 fps, 2 joints\nmotion   [^\n]*swing\\.bvh \\(round trip\\): reconstruction \\(smooth\\), 120 frames at 120 fps, 2 joints, [0-9]+ atoms; round trip: mean 0\\.005 deg, max 0\\.138 deg, joint positions mean 0\\.0671% of the size\n${page_line}"
    EXISTS rt.html)
  hal_cli_test(view_roundtrip_matches_roundtrip ARGS roundtrip ${swing} STATUS 0
    STDOUT "angles +mean 0\\.005 deg, max 0\\.138 deg")
  hal_cli_test(view_action ARGS view ${src}/examples/sequence.hal --action wave_standing -o wave.html STATUS 0
    STDOUT "^motion   [^\n]*sequence\\.hal: script \\(smooth\\), [0-9]+ frames at 120 fps, 21 joints, [0-9]+ atoms\n${page_line}"
    EXISTS wave.html)
  hal_cli_test(view_unknown_action ARGS view ${src}/examples/sequence.hal --action wave -o wave.html STATUS 2 STDOUT "^$"
    STDERR "has no action 'wave' \\(it has sequence, wave_standing, stand\\)" ABSENT wave.html)
  hal_cli_test(view_roundtrip_of_scripts ARGS view ${src}/examples/walk.hal --roundtrip -o walk.html STATUS 2 STDOUT "^$"
    STDERR "^hal: error: --roundtrip is for captures \\(\\.bvh, \\.amc\\): every input is a script\n$" ABSENT walk.html)
  hal_cli_test(view_bad_extension ARGS view ${swing} -o page.pdf STATUS 2 STDOUT "^$"
    STDERR "^hal: error: 'page\\.pdf': hal view writes a web page, a \\.html file\n$" ABSENT page.pdf)
  hal_cli_test(view_missing ARGS view ${swing} missing.bvh -o page.html STATUS 2 STDOUT "^$"
    STDERR "^hal: error: cannot read 'missing\\.bvh': No such file or directory\n$" ABSENT page.html)
  hal_cli_test(view_not_a_motion ARGS view ${src}/README.md -o page.html STATUS 2
    STDERR "^hal: error: '[^']*README\\.md': a motion is a \\.hal script, a \\.bvh or an \\.amc file\n$" ABSENT page.html)
  hal_cli_test(view_invalid_script ARGS view ${src}/tests/lang/e041_b_to_y.hal -o page.html STATUS 1 STDOUT "^$"
    STDERR "e041_b_to_y\\.hal:5:23: error\\[E041\\].*hal: 1 error\n$" ABSENT page.html)
  hal_cli_test(view_malformed_capture ARGS view ${src}/tests/formats/bvh_nan.bvh -o page.html STATUS 1 STDOUT "^$"
    STDERR "^[^\n]*bvh_nan\\.bvh:20:10: error\\[E113\\]: 'NaN' is not a finite number\n" ABSENT page.html)
  hal_cli_test(view_no_frames ARGS view ${diff}/no_frames.bvh --no-analysis -o page.html STATUS 1 STDOUT "^$"
    STDERR "^hal: error: '[^']*no_frames\\.bvh' has no frames to show\n$" ABSENT page.html)
  hal_cli_test(view_bad_rate ARGS view ${swing} --rate 0 -o page.html STATUS 2
    STDERR "^hal: error: --rate must be above 0" ABSENT page.html)
  hal_cli_test(view_bad_layout ARGS view ${swing} --layout grid -o page.html STATUS 2
    STDERR "--layout: grid not in" ABSENT page.html)
  hal_cli_test(view_cannot_write ARGS view ${swing} -o nowhere/page.html STATUS 2 STDOUT "^$"
    STDERR "^hal: error: cannot write 'nowhere/page\\.html'" ABSENT nowhere)
else()
  hal_cli_test(view_without_three ARGS view ${swing} -o page.html STATUS 2 STDOUT "^$"
    STDERR "^hal: error: this hal was built without three\\.js, which hal view inlines into its pages: install it with 'bash \\.ci/install-deps' and configure the build again \\(docs/view\\.md\\)\n$"
    ABSENT page.html)
endif()
# hal lsp (docs/editors.md; the protocol itself: tests/lsp/, LspServer.*)
hal_cli_test(lsp_help ARGS lsp --help STATUS 0 STDOUT "--no-skeleton.*--stdio.*docs/editors\\.md.*Exit status: 0")
hal_cli_test(lsp_listed_in_help ARGS --help STATUS 0 STDOUT "Subcommands:.*lsp")
hal_cli_test(lsp_shutdown_exit ARGS lsp STATUS 0 INPUT ${src}/tests/lsp/shutdown_exit.jsonrpc
  STDOUT "\"capabilities\".*Content-Length: 38.*{\"id\":2,\"jsonrpc\":\"2\\.0\",\"result\":null}$")
hal_cli_test(lsp_exit_without_shutdown ARGS lsp STATUS 1 INPUT ${src}/tests/lsp/exit_without_shutdown.jsonrpc)

# --format=json carries every error, I/O errors too (issue 16, 13): a command on one input prints
# {"file","errors","diagnostics"} as check does for a file; diff {"a","b","errors","diagnostics"};
# compress-bench its report, with "errors" and "diagnostics" after the clips; a problem of no single
# file has no "file". The error is on standard error too, and the exit status is the text output's.
set(json_missing "\\{\"file\":\"missing\\.bvh\",\"severity\":\"error\",\"message\":\"cannot read 'missing\\.bvh': No such file or directory\"\\}")
set(json_readme "\\{\"file\":\"[^\"]*README\\.md\",\"severity\":\"error\",\"message\":\"'[^']*README\\.md': unknown format \\(expected \\.bvh, \\.asf or \\.amc\\)\"\\}")
set(json_asf_is_bvh "\\{\"file\":\"[^\"]*swing\\.bvh\",\"severity\":\"error\",\"message\":\"'[^']*swing\\.bvh' is a BVH capture, not an ASF skeleton\"\\}")
set(step_amc ${src}/tests/cli/captures/amc/step.amc)
set(swing_capture ${src}/tests/cli/captures/swing.bvh)
hal_cli_test(info_json_unknown_format ARGS info --format json ${src}/README.md STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*README\\.md\",\"errors\":1,\"diagnostics\":\\[${json_readme}\\]\\}\n$"
  STDERR "^hal: error: '[^']*README\\.md': unknown format")
hal_cli_test(info_json_asf_is_bvh ARGS info --format json ${step_amc} --asf ${swing_capture} STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*step\\.amc\",\"errors\":1,\"diagnostics\":\\[${json_asf_is_bvh}\\]\\}\n$")
hal_cli_test(roundtrip_json_missing ARGS roundtrip --format json missing.bvh STATUS 2
  STDOUT "^\\{\"file\":\"missing\\.bvh\",\"errors\":1,\"diagnostics\":\\[${json_missing}\\]\\}\n$"
  STDERR "^hal: error: cannot read 'missing\\.bvh': No such file or directory\n$")
hal_cli_test(roundtrip_json_unknown_format ARGS roundtrip --format json ${src}/README.md STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*README\\.md\",\"errors\":1,\"diagnostics\":\\[${json_readme}\\]\\}\n$")
hal_cli_test(roundtrip_json_asf_is_bvh ARGS roundtrip --format json ${step_amc} --asf ${swing_capture} STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*step\\.amc\",\"errors\":1,\"diagnostics\":\\[${json_asf_is_bvh}\\]\\}\n$")
# the report is printed, and -o could not be written: the report carries the error
hal_cli_test(roundtrip_json_cannot_write ARGS roundtrip --format json ${swing_capture} -o nodir/back.bvh STATUS 2
  STDOUT "^\\{\"file\":[^\n]*\"dofs\":\\[[^\n]*\\],\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"nodir/back\\.bvh\",\"severity\":\"error\",\"message\":\"cannot write 'nodir/back\\.bvh': No such file or directory\"\\}\\]\\}\n$"
  ABSENT nodir)
hal_cli_test(diff_json_missing ARGS diff --format json ${swing_capture} missing.bvh STATUS 2
  STDOUT "^\\{\"a\":\"[^\"]*swing\\.bvh\",\"b\":\"missing\\.bvh\",\"errors\":1,\"diagnostics\":\\[${json_missing}\\]\\}\n$"
  STDERR "^hal: error: cannot read 'missing\\.bvh': No such file or directory\n$")
hal_cli_test(diff_json_unknown_format ARGS diff --format json ${src}/README.md ${swing_capture} STATUS 2
  STDOUT "^\\{\"a\":\"[^\"]*README\\.md\",\"b\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"[^\"]*README\\.md\",\"severity\":\"error\",\"message\":\"'[^']*README\\.md': a motion is a \\.hal script, a \\.bvh or an \\.amc file\"\\}\\]\\}\n$")
hal_cli_test(diff_json_asf_is_bvh ARGS diff --format json ${step_amc} ${step_amc} --asf ${swing_capture} STATUS 2
  STDOUT "^\\{\"a\":\"[^\"]*step\\.amc\",\"b\":\"[^\"]*step\\.amc\",\"errors\":1,\"diagnostics\":\\[${json_asf_is_bvh}\\]\\}\n$")
# a script's diagnostics are in the JSON only, as for check --format=json
hal_cli_test(diff_json_bad_script ARGS diff --format json ${src}/tests/lang/e041_b_to_y.hal ${swing_capture} STATUS 1
  STDOUT "^\\{\"a\":\"[^\"]*e041_b_to_y\\.hal\",\"b\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"[^\"]*e041_b_to_y\\.hal\",\"line\":[0-9]+,\"column\":[0-9]+,[^\n]*\"code\":\"E041\"[^\n]*\\}\\]\\}\n$"
  STDERR "^$")
hal_cli_test(diff_json_bad_option ARGS diff --format json ${swing_capture} ${swing_capture} --fail-above -1 STATUS 2
  STDOUT "^\\{\"a\":\"[^\"]*swing\\.bvh\",\"b\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"severity\":\"error\",\"message\":\"--fail-above must be 0 or more\"\\}\\]\\}\n$")
# the report is printed and the command fails: the report carries the error
hal_cli_test(diff_json_fail_above ARGS diff --format json ${swing_capture} ${src}/tests/cli/diff/shifted.bvh --fail-above 0.5 STATUS 1
  STDOUT "^\\{\"a\":[^\n]*,\"max_angle\":1,[^\n]*\"dofs\":\\[[^\n]*\\],\"errors\":1,\"diagnostics\":\\[\\{\"severity\":\"error\",\"message\":\"the motions differ by up to 1\\.000 deg \\(Hips\\.Yrotation\\), more than --fail-above 0\\.5\"\\}\\]\\}\n$")
hal_cli_test(measure_cvi_json_missing ARGS measure cvi missing.bvh --joint x -o x.svg --format json STATUS 2
  STDOUT "^\\{\"file\":\"missing\\.bvh\",\"errors\":1,\"diagnostics\":\\[${json_missing}\\]\\}\n$"
  STDERR "^hal: error: cannot read 'missing\\.bvh': No such file or directory\n$" ABSENT x.svg)
hal_cli_test(measure_cvi_json_unknown_format ARGS measure cvi ${src}/README.md --joint x -o x.svg --format json STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*README\\.md\",\"errors\":1,\"diagnostics\":\\[${json_readme}\\]\\}\n$" ABSENT x.svg)
hal_cli_test(measure_cvi_json_malformed ARGS measure cvi ${src}/tests/formats/bvh_nan.bvh --joint x -o x.svg --format json STATUS 1
  STDOUT "^\\{\"file\":\"[^\"]*bvh_nan\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"[^\"]*bvh_nan\\.bvh\",\"line\":20,\"column\":10,[^\n]*\"code\":\"E113\"[^\n]*\\}\\]\\}\n$"
  STDERR "^$" ABSENT x.svg)
hal_cli_test(measure_cvi_json_unknown_joint ARGS measure cvi ${swing_capture} --joint leftknee -o x.svg --format json STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"[^\"]*swing\\.bvh\",\"severity\":\"error\",\"message\":\"unknown joint 'leftknee' \\(did you mean 'LeftKnee'\\?\\)\"\\}\\]\\}\n$"
  ABSENT x.svg)
hal_cli_test(measure_cvi_json_bad_figure ARGS measure cvi ${swing_capture} --joint LeftKnee -o x.pdf --format json STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"x\\.pdf\",\"severity\":\"error\",\"message\":\"'x\\.pdf': a figure is written as \\.svg or \\.png\"\\}\\]\\}\n$"
  ABSENT x.pdf)
hal_cli_test(measure_views_json_missing ARGS measure views missing.bvh --format json STATUS 2
  STDOUT "^\\{\"file\":\"missing\\.bvh\",\"errors\":1,\"diagnostics\":\\[${json_missing}\\]\\}\n$")
hal_cli_test(measure_views_json_asf_is_bvh ARGS measure views ${step_amc} --asf ${swing_capture} --format json STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*step\\.amc\",\"errors\":1,\"diagnostics\":\\[${json_asf_is_bvh}\\]\\}\n$")
hal_cli_test(measure_views_json_no_legs ARGS measure views ${swing_capture} --format json STATUS 2
  STDOUT "^\\{\"file\":\"[^\"]*swing\\.bvh\",\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"[^\"]*swing\\.bvh\",\"severity\":\"error\",\"message\":\"'[^']*swing\\.bvh' has no legs to measure: name joints with --joints\"\\}\\]\\}\n$")
hal_cli_test(compress_bench_json_missing ARGS compress-bench --format json -q missing.bvh STATUS 2
  STDOUT "^\\{\"clips\":\\[\\],\"errors\":1,\"diagnostics\":\\[${json_missing}\\]\\}\n$"
  STDERR "^hal: error: cannot read 'missing\\.bvh': No such file or directory\n$")
hal_cli_test(compress_bench_json_unknown_format ARGS compress-bench --format json -q ${src}/README.md STATUS 2
  STDOUT "^\\{\"clips\":\\[\\],\"errors\":1,\"diagnostics\":\\[${json_readme}\\]\\}\n$")
hal_cli_test(compress_bench_json_malformed ARGS compress-bench --format json -q ${src}/tests/formats/bvh_nan.bvh STATUS 1
  STDOUT "^\\{\"clips\":\\[\\],\"errors\":1,\"diagnostics\":\\[\\{\"file\":\"[^\"]*bvh_nan\\.bvh\",\"line\":20,\"column\":10,[^\n]*\"code\":\"E113\"[^\n]*\\}\\]\\}\n$"
  STDERR "^$")
hal_cli_test(compress_bench_json_nothing ARGS compress-bench --format json STATUS 2
  STDOUT "^\\{\"clips\":\\[\\],\"errors\":1,\"diagnostics\":\\[\\{\"severity\":\"error\",\"message\":\"no capture to compress: give files or --list\"\\}\\]\\}\n$")
# one clip measured, one missing: the report has the first, and the second's error after the clips
hal_cli_test(compress_bench_json_one_missing ARGS compress-bench --format json -q ${swing_capture} missing.bvh STATUS 2
  STDOUT "^\\{\"clips\":\\[\\{\"file\":\"[^\"]*swing\\.bvh\",\"frames\":120,[^\n]*\\}\\],\"errors\":1,\"diagnostics\":\\[${json_missing}\\]\\}\n$")
