find_package(GTest REQUIRED)
include(GoogleTest)

# ---- unit tests (GoogleTest) ----------------------------------------------
add_executable(hal_unit_tests
  unit/acclaim_corpus_test.cpp
  unit/analyze_corpus_test.cpp
  unit/acclaim_malformed_test.cpp
  unit/acclaim_test.cpp
  unit/active_set_qp_test.cpp
  unit/body_axes_test.cpp
  unit/bvh_malformed_test.cpp
  unit/bvh_test.cpp
  unit/camera_ring_test.cpp
  unit/checker_test.cpp
  unit/json_output_test.cpp
  unit/codec_corpus_test.cpp
  unit/codec_fuzz_test.cpp
  unit/codec_test.cpp
  unit/compile_test.cpp
  unit/compose_bridge_test.cpp
  unit/compose_cycles_test.cpp
  unit/compose_joins_test.cpp
  unit/compose_mirror_test.cpp
  unit/compose_part_test.cpp
  unit/compose_property_test.cpp
  unit/compression_baselines_test.cpp
  unit/compiler_fuzz_test.cpp
  unit/conversion_test.cpp
  unit/curves_test.cpp
  unit/cyclic_word_test.cpp
  unit/decimal_scan_test.cpp
  unit/cycles_corpus_test.cpp
  unit/figures_test.cpp
  unit/fixpoint_test.cpp
  unit/forward_kinematics_test.cpp
  unit/fuzz_test.cpp
  unit/gait_cycle_test.cpp
  unit/gait_words_test.cpp
  unit/holds_test.cpp
  unit/kineteme_test.cpp
  unit/lsp_server_test.cpp
  unit/lowpass_test.cpp
  unit/measures_corpus_test.cpp
  unit/mirror_test.cpp
  unit/motion_diff_test.cpp
  unit/motion_error_test.cpp
  unit/opensim_mot_test.cpp
  unit/paper_synthesis_test.cpp
  unit/parser_test.cpp
  unit/plot_axes_test.cpp
  unit/plot_charts_test.cpp
  unit/printer_test.cpp
  unit/rate_distortion_test.cpp
  unit/render_test.cpp
  unit/representative_test.cpp
  unit/reproducibility_test.cpp
  unit/rotation_test.cpp
  unit/script_writer_test.cpp
  unit/segments_test.cpp
  unit/fidelity_test.cpp
  unit/cutoff_test.cpp
  unit/glitches_test.cpp
  unit/selectivity_test.cpp
  unit/skeleton_check_test.cpp
  unit/smooth_synthesis_test.cpp
  unit/source_file_test.cpp
  unit/synthetic_truth_test.cpp
  unit/track_builder_test.cpp
  unit/track_plot_test.cpp
  unit/unwrap_test.cpp
  unit/value_text_test.cpp
  unit/view_invariance_test.cpp
  unit/viewer_page_test.cpp
  unit/cli_io_test.cpp)  # cli_io_test: the commands' file helpers (cli/io.hpp, in hal_front_end), tested alone
target_link_libraries(hal_unit_tests PRIVATE hal_lsp hal_front_end hal_compose hal_corpus hal_grammar hal_runtime hal_analyzer hal_codec hal_compiler hal_compression
  hal_figures hal_metrics hal_measures hal_viewer GTest::gtest GTest::gtest_main)
target_compile_definitions(hal_unit_tests PRIVATE
  HAL_EXAMPLES_DIR="${CMAKE_SOURCE_DIR}/examples"
  HAL_FORMATS_DIR="${CMAKE_SOURCE_DIR}/tests/formats"
  HAL_MOCAP_DIR="${HAL_MOCAP_DIR}")
gtest_discover_tests(hal_unit_tests PROPERTIES TIMEOUT 300)

# ---- language tests: tests/lang/NAME.hal and the exact `hal check` report in
# tests/lang/NAME.expect (empty: the file is valid) ---------------------------
file(GLOB lang_cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/lang CONFIGURE_DEPENDS lang/*.hal)
foreach(case ${lang_cases})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME lang.${name}
    COMMAND ${CMAKE_COMMAND} -DHAL=$<TARGET_FILE:hal> -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/lang
            -DCASE=${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/lang/run_case.cmake)
endforeach()

# ---- formatter golden tests: tests/fmt/NAME.input -> NAME.expect ------------
file(GLOB fmt_cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/fmt CONFIGURE_DEPENDS fmt/*.input)
foreach(case ${fmt_cases})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME fmt.${name}
    COMMAND ${CMAKE_COMMAND} -DHAL=$<TARGET_FILE:hal> -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/fmt
            -DCASE=${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/fmt/run_case.cmake)
endforeach()

# ---- command-line behaviour: exit status and output -------------------------
add_subdirectory(cli)
add_subdirectory(fuzz)

# ---- the docs show what the tool does ---------------------------------------
add_test(NAME docs.notation_example
  COMMAND ${CMAKE_COMMAND} -DHAL=$<TARGET_FILE:hal> -DDOC=${CMAKE_SOURCE_DIR}/docs/notation.md
          -DSKELETONS=${CMAKE_SOURCE_DIR}/examples/skeletons
          -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_notation_example.cmake)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.diagnostics_examples
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_diagnostics_examples.py
          $<TARGET_FILE:hal> ${CMAKE_SOURCE_DIR}/docs/diagnostics.md ${CMAKE_CURRENT_BINARY_DIR}/diagnostics_examples)
# Every hal command line the documents show names a subcommand and options that hal has
# (tests/docs/check_doc_commands.py); and the check finds each kind of mistake in bad_commands.md.
file(GLOB documents ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/DEVELOPERS.md ${CMAKE_SOURCE_DIR}/docs/*.md)
add_test(NAME docs.commands
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_commands.py $<TARGET_FILE:hal> ${documents})
set_tests_properties(docs.commands PROPERTIES FAIL_REGULAR_EXPRESSION "no such subcommand|has no option|--help' fails")
add_test(NAME docs.commands_are_checked
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_commands.py
          -DHAL=$<TARGET_FILE:hal> -DDOCUMENT=${CMAKE_CURRENT_SOURCE_DIR}/docs/bad_commands.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/expect_doc_command_problems.cmake)

# ---- hal lsp: the real process over pipes, against hal check and hal fmt ----
add_test(NAME lsp.protocol
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lsp/lsp_client.py $<TARGET_FILE:hal> ${CMAKE_SOURCE_DIR})
set_tests_properties(lsp.protocol PROPERTIES TIMEOUT 600)
# a real client: headless Neovim (Debian's neovim, .ci/install-deps) reads the diagnostics
find_program(HAL_NVIM nvim DOC "Neovim, the real client of the hal lsp test")
if(HAL_NVIM)
  foreach(case skeleton_unknown_joint_and_channel skeleton_e098_pairs)
    add_test(NAME lsp.neovim.${case}
      COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/lsp/nvim_test.py ${HAL_NVIM} $<TARGET_FILE:hal>
              ${CMAKE_CURRENT_SOURCE_DIR}/lang/${case}.hal ${CMAKE_CURRENT_BINARY_DIR}/lsp_neovim)
  endforeach()
else()
  message(STATUS "The Neovim test of hal lsp is off: install neovim (.ci/install-deps)")
endif()

# ---- the TextMate grammar (editors/vscode/syntaxes/): the scopes of every
# token of the examples and of tests/editors/all_tokens.hal, through
# vscode-textmate and vscode-oniguruma (pinned, from npm, by .ci/install-deps
# into HAL_TEXTMATE_MODULES), must equal tests/editors/NAME.scopes
find_program(HAL_NODE_FOR_TEXTMATE node DOC "Node.js, for the TextMate grammar test")
set(HAL_TEXTMATE_MODULES "$ENV{HOME}/.cache/hal/textmate/node_modules" CACHE PATH
    "node_modules holding vscode-textmate and vscode-oniguruma (.ci/install-deps puts them there)")
if(HAL_NODE_FOR_TEXTMATE AND EXISTS ${HAL_TEXTMATE_MODULES}/vscode-textmate/package.json
   AND EXISTS ${HAL_TEXTMATE_MODULES}/vscode-oniguruma/package.json)
  file(GLOB textmate_cases ${CMAKE_SOURCE_DIR}/examples/*.hal ${CMAKE_CURRENT_SOURCE_DIR}/editors/*.hal)
  foreach(case ${textmate_cases})
    get_filename_component(name ${case} NAME_WE)
    add_test(NAME editors.textmate.${name}
      COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${HAL_TEXTMATE_MODULES}
              ${HAL_NODE_FOR_TEXTMATE} ${CMAKE_CURRENT_SOURCE_DIR}/editors/tokenize.js
              ${CMAKE_SOURCE_DIR}/editors/vscode/syntaxes/hal.tmLanguage.json ${case}
              ${CMAKE_CURRENT_SOURCE_DIR}/editors/${name}.scopes)
  endforeach()
else()
  message(STATUS "The TextMate grammar test is off: install node and, with npm, vscode-textmate and "
                 "vscode-oniguruma into ${HAL_TEXTMATE_MODULES} (.ci/install-deps)")
endif()

# ---- interop: Blender, three.js and Assimp load the BVH we write, and our FK
# agrees with Blender's (tests/interop/, label interop, docs/interop.md). ON by
# default when blender, assimp, node and three.js are all installed (decided
# at the first configure of a build directory); ON requires them.
find_program(HAL_BLENDER blender DOC "Blender, for the interop tests")
find_program(HAL_ASSIMP assimp DOC "Assimp's command-line tool, for the interop tests")
find_program(HAL_NODE node DOC "Node.js, for the interop tests (three.js)")
# HAL_NODE_MODULES: the top-level CMakeLists.txt
if(HAL_BLENDER AND HAL_ASSIMP AND HAL_NODE AND EXISTS ${HAL_NODE_MODULES}/three/package.json)
  set(interop_default ON)
else()
  set(interop_default OFF)
endif()
option(HAL_INTEROP "Interop tests with Blender, three.js and Assimp (needs blender, assimp, node, npm)"
       ${interop_default})
if(HAL_INTEROP)
  add_subdirectory(interop)
else()
  message(STATUS "Interop tests (label interop) are off: install blender, assimp-utils, nodejs and npm "
                 "(.ci/install-deps) and configure with -DHAL_INTEROP=ON")
endif()

# ---- browser: hal view's pages in headless Chromium (tests/browser/, label
# browser, docs/view.md). ON by default when chromium, node, playwright-core
# and three.js are all installed (decided at the first configure of a build
# directory); ON requires them.
find_program(HAL_CHROMIUM chromium DOC "Chromium, for the browser tests")
if(HAL_CHROMIUM AND HAL_NODE AND EXISTS ${HAL_NODE_MODULES}/playwright-core/package.json AND HAL_VIEW_HAS_THREE)
  set(browser_default ON)
else()
  set(browser_default OFF)
endif()
option(HAL_BROWSER "Browser tests of hal view in headless Chromium (needs chromium, node, npm's playwright-core and three)"
       ${browser_default})
if(HAL_BROWSER)
  add_subdirectory(browser)
else()
  message(STATUS "Browser tests (label browser) are off: install chromium, nodejs, npm, three and playwright-core "
                 "(.ci/install-deps) and configure with -DHAL_BROWSER=ON")
endif()
