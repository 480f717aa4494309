# libFuzzer targets, one per reader (docs/fuzzing.md). Added by the top
# CMakeLists.txt only with HAL_FUZZ=ON and clang, which then compiles every
# library with -fsanitize=fuzzer-no-link,address,undefined (coverage
# instrumentation and the sanitizers); here each target links libFuzzer's
# main. tools/fuzz.sh configures, builds and runs them.
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)
foreach(target IN LISTS HAL_FUZZ_TARGETS)
  add_executable(fuzz_${target} ${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE ${HAL_FUZZ_LIBRARIES_${target}})
  target_compile_definitions(fuzz_${target} PRIVATE HAL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

