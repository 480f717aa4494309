cmake_minimum_required(VERSION 3.25)
project(hal VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HAL_BUILD_TESTS "Build the tests" ON)
option(HAL_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(HAL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The libFuzzer targets (fuzz/, docs/fuzzing.md; tools/fuzz.sh builds them in
# a build folder of their own): every library gets libFuzzer's coverage
# instrumentation and the sanitizers, in that build only.
option(HAL_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
set(hal_fuzz_enabled OFF)
if(HAL_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(hal_fuzz_enabled ON)
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  else()
    message(WARNING "HAL_FUZZ needs clang's libFuzzer (configure with -DCMAKE_CXX_COMPILER=clang++): no fuzz targets")
  endif()
endif()

# Debian packages only (see README.md).
find_package(Boost 1.74 REQUIRED)          # Spirit X3, Fusion (header-only)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)    # hal lsp: JSON-RPC (header-only)

set(HAL_MOCAP_DIR "${CMAKE_SOURCE_DIR}/../shared/mocap" CACHE PATH
    "motion-capture corpus read by the corpus tests (never copied into the repository)")
# npm packages, outside the repository and the build tree: three.js (the
# interop tests, hal view's pages) and playwright-core (the browser tests),
# installed there, pinned, by .ci/install-deps; the build downloads nothing.
set(HAL_NODE_MODULES "$ENV{HOME}/.cache/hal/node/node_modules" CACHE PATH
    "node_modules holding three.js and playwright-core (.ci/install-deps puts them there)")

# Every library is included by folder: #include "grammar/parser.hpp".
include_directories(${CMAKE_SOURCE_DIR})

add_subdirectory(diagnostics)
add_subdirectory(grammar)
add_subdirectory(compose)
add_subdirectory(runtime)
add_subdirectory(corpus)
add_subdirectory(analyzer)
add_subdirectory(metrics)
add_subdirectory(compiler)
add_subdirectory(codec)
add_subdirectory(compression)
add_subdirectory(measures)
add_subdirectory(plot)
add_subdirectory(figures)
add_subdirectory(viewer)
add_subdirectory(cli)
add_subdirectory(lsp)
add_subdirectory(tools)
if(hal_fuzz_enabled)
  add_subdirectory(fuzz)
endif()

if(HAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
