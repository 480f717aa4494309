# The fuzz targets' inputs replayed in every build (docs/fuzzing.md): each
# target's LLVMFuzzerTestOneInput (fuzz/<target>.cpp) linked with
# fuzz/replay_main.cpp against the normal libraries. fuzz.replay.<target>.<file>
# replays one kept input of tests/fuzz/<target>/ (what tools/fuzz.sh keeps:
# a crash, timeout or out-of-memory input, after its fix); fuzz.seeds.<target>
# replays the repository's own inputs of that format, so that every runner
# runs in every build. Under the sanitizer build a memory error or undefined
# behaviour aborts the test; in every build, so does a broken contract.
include(${CMAKE_SOURCE_DIR}/fuzz/targets.cmake)
set(src ${CMAKE_SOURCE_DIR})
set(seeds_notation ${src}/examples ${src}/tests/fmt ${src}/tests/lang)
set(seeds_bvh ${src}/tests/formats ${src}/examples/skeletons)
set(seeds_asf ${src}/tests/formats)
set(seeds_amc ${src}/tests/formats)
set(seeds_mot ${src}/tests/fuzz/mot)
set(seeds_halb ${src}/tests/cli/codec)
set(seeds_synth ${src}/examples)
foreach(target IN LISTS HAL_FUZZ_TARGETS)
  set(runner hal_fuzz_replay_${target})
  add_executable(${runner} ${src}/fuzz/${target}.cpp ${src}/fuzz/replay_main.cpp)
  target_link_libraries(${runner} PRIVATE ${HAL_FUZZ_LIBRARIES_${target}})
  target_compile_definitions(${runner} PRIVATE HAL_SOURCE_DIR="${src}")
  add_test(NAME fuzz.seeds.${target} COMMAND ${runner} ${seeds_${target}})
  set_tests_properties(fuzz.seeds.${target} PROPERTIES PASS_REGULAR_EXPRESSION "^replayed [1-9][0-9]* inputs\n$")
  file(GLOB kept CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${target}/*)
  foreach(input IN LISTS kept)
    get_filename_component(name ${input} NAME)
    add_test(NAME fuzz.replay.${target}.${name} COMMAND ${runner} ${input})
    set_tests_properties(fuzz.replay.${target}.${name} PROPERTIES PASS_REGULAR_EXPRESSION "^replayed 1 inputs\n$")
  endforeach()
endforeach()
